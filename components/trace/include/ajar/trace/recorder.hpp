// Recorder: records DDS topics into an MCAP trace, including types ajar was not compiled with.
//
// Topics are found by discovery (runtime::GraphMonitor); for each wanted topic with a writer the
// recorder subscribes with the discovered type name through RawPayloadType and stores the CDR
// bytes as they arrived. Per channel: topic "/name", message encoding `cdr`, schema `omgidl`
// (the self-contained IDL, when ajar knows the type), metadata `offered_qos_profiles` (rosbag2
// YAML, one entry per writer seen), `dds_type`, `dds_topic`. Per message: log_time = reception
// timestamp, publish_time = source timestamp (ns, the hosts' wall clocks), sequence = the DDS
// sequence number the writer assigned (low 32 bits).
//
// Reader QoS follows the writers (as rosbag2): reliable only if every writer is, transient local
// only if every writer is (so late-joiner data is recorded), exclusive ownership if they are;
// keep last 1000 samples (16 for samples above 256 KiB) so bursts are not dropped.
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include "ajar/runtime/graph.hpp"
#include "ajar/runtime/participant.hpp"
#include "ajar/trace/mcap_writer.hpp"
#include "ajar/trace/qos_yaml.hpp"

namespace ajar::trace {

struct RecordOptions {
  std::string output;               // .mcap path
  bool all = false;                 // every topic with a writer (except DDS/ROS internals)
  std::vector<std::string> topics;  // else these ("hw/ft/raw", "/hw/ft/raw" or "rt/hw/ft/raw")
  std::vector<std::string> exclude;
  WriterOptions writer;
};

struct RecordStats {
  uint64_t messages = 0;
  uint64_t bytes = 0;
  size_t channels = 0;
  uint64_t file_bytes = 0;  // after close()
};

class Recorder {
 public:
  // Writes to options.output at once (Header); throws TraceError if it cannot be created.
  Recorder(runtime::Participant& participant, const runtime::GraphMonitor& graph, RecordOptions options);
  ~Recorder();  // closes
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Subscribes to wanted topics whose writers were discovered since the last call. Call it
  // periodically (the CLI does every 50 ms). Returns the number of new subscriptions.
  size_t poll();
  // Calls poll() every `period` until `stop` is true (the CLI's and tests' discovery loop).
  void poll_until(const std::atomic<bool>& stop, std::chrono::milliseconds period = std::chrono::milliseconds(50));
  // The channel topics subscribed so far ("/hw/ft/raw").
  std::vector<std::string> subscribed() const;
  // Readers of `topic` matched with writers (0 if not subscribed). Lets tests wait for matching.
  size_t matched(const std::string& topic) const;
  RecordStats stats() const;
  // Stops the readers and finishes the file (summary, footer). Idempotent.
  void close();

  // Wanted by the options? `wire` is the wire topic name.
  bool wants(const std::string& wire) const;

 private:
  class Subscription;
  void subscribe(const std::string& wire, const std::string& type, const std::vector<runtime::EndpointInfo>& writers);
  void on_sample(uint16_t channel, const uint8_t* data, size_t size, uint64_t log_time, uint64_t publish_time,
                 uint32_t sequence);

  runtime::Participant& participant_;
  const runtime::GraphMonitor& graph_;
  RecordOptions options_;
  std::set<std::string> topics_;   // normalized
  std::set<std::string> exclude_;  // normalized
  mutable std::mutex mutex_;       // guards writer_, stats_
  std::unique_ptr<McapWriter> writer_;
  RecordStats stats_;
  std::map<std::string, std::unique_ptr<Subscription>> subscriptions_;  // by wire topic
  std::atomic<bool> closed_{false};
};

// OfferedQos of a discovered writer (history unknown: DDS does not announce it).
OfferedQos offered_qos_of(const runtime::EndpointInfo& writer);

}  // namespace ajar::trace
