// The `play` component: replays an MCAP trace on the bus (parameters: idl/config/play.proto).
// Also the replay emulator of a driver with `source: SOURCE_REPLAY`: then it plays the trace's
// raw device topics of that driver's kind (see play.proto) on the driver's remapped topics.
// Topics and QoS: those recorded in the trace. Clock: the trace's, published on `clock` when the
// parameters say so. Publishes on a participant of its own (recorded types are published as raw
// CDR, which cannot share a participant with compiled types of the same name).
#pragma once

#include <atomic>
#include <memory>
#include <thread>

#include "ajar/runtime/node.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "ajar/trace/player.hpp"

namespace ajar::trace {

// The hw/* topics a driver of `kind` reads from its device; empty = all hw/* but commands.
std::vector<std::string> replay_topics_for_kind(const std::string& kind);

class PlayNode : public runtime::Node {
 public:
  explicit PlayNode(runtime::NodeContext& ctx);
  ~PlayNode() override;
  void on_activate() override;
  void on_deactivate() override;

 private:
  void run();
  std::unique_ptr<McapReader> trace_;
  std::unique_ptr<runtime::Participant> participant_;
  std::unique_ptr<Player> player_;
  double wait_for_readers_s_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace ajar::trace
