// The launch's voice on the bus (README "Swapping components and standby drivers"):
//   out  launch/events   ajar::msg::LaunchEvent ["event": reliable, transient local, keep last
//                        100]: STARTED and EXITED of every process this launch runs, SWAP when it
//                        replaced one component by another (the answer to a request)
//   in   launch/control  ajar::msg::LaunchEvent ["trigger": reliable, volatile, keep last 10]:
//                        SWAP_REQUEST from `ajar swap NAME --with NAME2` (swap.cpp); a volatile
//                        topic, so a launch started later never replays an old request
// A participant of this host's network plan named "launch" ("launch@HOST" with --host), on the
// deployment's domain and QoS file. Who reads the events: the lockstep world (a SWAP changes
// whom it waits for), a standby driver (its primary's EXITED), the monitor (an announced change
// of writer is not a loss).
#pragma once

#include <chrono>
#include <deque>
#include <memory>
#include <mutex>
#include <string>

#include "ajar/LaunchEventPubSubTypes.h"
#include "ajar/runtime/participant.hpp"
#include "config/deployment.pb.h"
#include "launcher.hpp"

namespace ajar::cli {

class LaunchBus {
 public:
  /// Throws std::runtime_error when the participant cannot be made.
  LaunchBus(const ajar::config::Deployment& d, const LaunchOptions& options);
  /// Publishes an event; `wait_acked`: blocks until every matched reader has it (or 2 s).
  void announce(uint8_t kind, const std::string& component, const std::string& other, const std::string& detail,
                uint64_t request_id = 0, bool wait_acked = false);
  /// The oldest SWAP_REQUEST not handled yet, if any.
  bool next_request(ajar::msg::LaunchEvent& out);

 private:
  std::string host_;
  std::unique_ptr<ajar::runtime::Participant> participant_;
  std::shared_ptr<ajar::runtime::Writer<ajar::msg::LaunchEventPubSubType>> events_;
  std::shared_ptr<ajar::runtime::Reader<ajar::msg::LaunchEventPubSubType>> control_;
  std::mutex mutex_;
  std::deque<ajar::msg::LaunchEvent> requests_;
};

}  // namespace ajar::cli
