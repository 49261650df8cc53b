// Player: publishes a trace's messages on DDS with the recorded timing and QoS.
//
// - Each channel gets a writer of its recorded DDS type (RawPayloadType: the bytes as recorded)
//   on its recorded wire topic (or a remap), with the offered QoS of its first recorded writer:
//   reliability, durability, deadline, liveliness, ownership and strength, history when known
//   (else keep last 10 best effort, 100 reliable).
// - Timing: message i is written at start + (log_time_i - log_time_0) / rate on the steady
//   clock (sleep, then a short spin: sub-millisecond accuracy). rate 0 = as fast as possible;
//   reliable writers then keep all and block while readers have not taken 256 samples, so the
//   pace is the slowest reliable reader's (best-effort readers get no flow control in DDS).
// - clock: publishes rosgraph_msgs/Clock (the trace's log_time) on `clock` (reliable, keep last
//   1) at most clock_rate_hz, before the messages of that time, so components on a sim clock run
//   on the trace's time; a recorded `/clock` channel is then not replayed.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "ajar/runtime/participant.hpp"
#include "ajar/trace/mcap_reader.hpp"

namespace ajar::trace {

struct PlayOptions {
  double rate = 1.0;       // 0 = as fast as possible
  bool loop = false;
  double start_s = 0;      // [s] from the first message of the trace
  std::set<std::string> topics;   // empty = all ("hw/ft/raw", "/hw/ft/raw" or "rt/hw/ft/raw")
  std::set<std::string> exclude;
  std::vector<std::string> topic_prefixes;  // keep only channels starting with one ("/hw/")
  std::map<std::string, std::string> remap;  // channel topic ("/hw/ft/raw") -> wire topic
  bool clock = false;
  double clock_rate_hz = 1000;
  uint32_t max_loops = 0;  // with loop: stop after this many passes (0 = until stopped)
  // Publish every channel reliably, whatever was recorded (golden tests: with rate 0 and
  // keep-all readers, every sample reaches the component under test, in order).
  bool reliable = false;
  // Called on the publishing thread after each write with the channel topic ("/hw/ft/raw"): a
  // golden test paces the replay on the component's outputs through it. Empty = none.
  std::function<void(const std::string&)> after_write;
};

struct PlayStats {
  uint64_t messages = 0;
  uint64_t bytes = 0;
  uint64_t passes = 0;
  double seconds = 0;  // wall time spent publishing
  // Timing counters of the publishing thread (where replay time goes, without a profiler):
  double cpu_seconds = 0;    // CPU time of the publishing thread (CLOCK_THREAD_CPUTIME_ID)
  double read_seconds = 0;   // wall time in the trace cursor (index, decompression, CRC if asked)
  double write_seconds = 0;  // wall time in DataWriter::write (serialize, transport, flow control)
  double wait_seconds = 0;   // wall time waiting for the recorded timing (rate > 0)
  std::map<std::string, uint64_t> messages_per_topic;  // channel topic -> messages written
};

// Puts the calling thread (and the threads it creates afterwards, e.g. a DDS participant's) on
// SCHED_FIFO `priority`, so replay timing holds on a loaded machine. Needs CAP_SYS_NICE (root);
// returns false (and changes nothing) without it.
bool try_realtime_priority(int priority = 10);

class Player {
 public:
  // Creates the writers. Throws TraceError for a channel it cannot publish (no DDS type).
  Player(runtime::Participant& participant, const McapReader& trace, PlayOptions options);
  ~Player();
  Player(const Player&) = delete;
  Player& operator=(const Player&) = delete;

  // Channel topics ("/hw/ft/raw") that will be played.
  std::vector<std::string> topics() const;
  // Waits until every writer has at least one matched reader. False on timeout.
  bool wait_for_readers(std::chrono::milliseconds timeout) const;
  // Publishes until the end of the trace (all passes with loop), or until `stop` becomes true.
  PlayStats run(const std::atomic<bool>& stop);
  // Readers matched with the writer of `topic` (channel topic, any spelling).
  size_t matched(const std::string& topic) const;
  // Waits until the readers of `topic` acknowledged what was written (reliable writers). False on
  // timeout or an unknown topic.
  bool wait_for_acknowledgments(const std::string& topic, std::chrono::milliseconds timeout) const;

 private:
  struct Output;
  runtime::Participant& participant_;
  const McapReader& trace_;
  PlayOptions options_;
  std::map<uint16_t, std::unique_ptr<Output>> outputs_;  // by channel id
  std::unique_ptr<Output> clock_;
};

}  // namespace ajar::trace
