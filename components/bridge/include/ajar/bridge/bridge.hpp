// The Foxglove bridge: serves the DDS bus over the Foxglove WebSocket protocol v1 (protocol.hpp)
// with websocketpp on standalone asio, so Foxglove (app or browser) watches a running system.
//
// - Channels: every topic with a writer that discovery finds (runtime::GraphMonitor), except DDS
//   bookkeeping, and a topic clients may publish as soon as it has a reader; as "/ft/wrench" with
//   encoding `cdr`, schema encoding `omgidl` and the schema the traces carry (the self-contained
//   IDL of idl/msg, trace/schemas.hpp), schema name the IDL struct ("geometry_msgs::msg::WrenchStamped"). A type ajar has no schema for is not advertised
//   (logged once). Topics are advertised once found and stay advertised.
// - Views for Foxglove's panels (views.hpp): camera/frame also as /camera/image (foxglove::RawImage)
//   and /camera/cloud (foxglove::PointCloud), door/observation as /door/markers
//   (foxglove::SceneUpdate: door plane, handle, grasp point).
// - Forwarding: a topic is read (trace::RawTopicReader, QoS following its writers) only while a
//   client subscribes to one of its channels; each sample goes out as Message Data with its
//   reception time (wall clock, ns). A client with more than `max_queued_bytes` not yet sent
//   loses samples (counted) rather than the bridge growing without bound.
// - Client publish (`clientPublish`, encoding `cdr`): a client advertises a channel on an allowed
//   topic (publish_policy.hpp, `task/goal` by default) with the type's schema name; its samples
//   are checked against the schema (decoded in full) before they are written to DDS (reliable,
//   transient local, which the planner's `event` profile reads; keep last 1, so a planner that
//   starts later gets the newest goal, not old ones). Anything else,
//   malformed JSON, unknown ids, short frames, samples that do not decode, is answered with a
//   status message (level 2) and reaches nothing.
// - Listens on 127.0.0.1 unless told otherwise; one thread serves the sockets, DDS threads only
//   hand samples to it.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ajar/runtime/network.hpp"

namespace ajar::bridge {

class BridgeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct BridgeOptions {
  uint32_t domain_id = 0;
  std::string qos_file;             // Fast DDS XML profiles for the bridge's participant; empty = defaults
  runtime::NetworkPlan network;     // a deployment host's transports and discovery
  std::string name = "ajar_bridge"; // participant name (on the bus) and serverInfo name
  std::string address = "127.0.0.1";
  uint16_t port = 8765;             // 0 = any free port (port() tells which)
  std::vector<std::string> topics;  // forward only these (any spelling); empty = every topic
  std::vector<std::string> publish = {"task/goal"};  // topics clients may publish (publish_policy.hpp)
  bool views = true;                // the image, cloud and marker views of camera/frame and door/observation
  size_t max_queued_bytes = 32u << 20;  // per client
  std::function<void(const std::string&)> log;  // one line per event (listening, clients, refusals)
};

struct BridgeStats {
  uint64_t clients = 0;         // connected now
  uint64_t channels = 0;        // advertised
  uint64_t forwarded = 0;       // Message Data frames sent
  uint64_t dropped = 0;         // frames not sent to a client that was too far behind
  uint64_t published = 0;       // client samples written to DDS
  uint64_t refused = 0;         // client advertisements and samples refused
  uint64_t bad_input = 0;       // malformed client messages answered with a status
};

class Bridge {
 public:
  // Joins the domain and listens. Throws BridgeError when the address or port cannot be bound and
  // std::invalid_argument for a publish list that names a robot command.
  explicit Bridge(BridgeOptions options);
  ~Bridge();
  Bridge(const Bridge&) = delete;
  Bridge& operator=(const Bridge&) = delete;

  uint16_t port() const;
  // Serves until `stop` becomes true (checked every 100 ms), then closes every connection.
  void run(const std::atomic<bool>& stop);
  BridgeStats stats() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ajar::bridge
