// A hot standby driver (deployment.proto Component.standby_for) and the launch's announcements
// it takes over on (README "Swapping components and standby drivers").
//
//   in   launch/events  ajar::msg::LaunchEvent ["event"]: EXITED of the primary = take over
//   out  launch/events  ajar::msg::LaunchEvent ["event"]: TAKEOVER (name = this one,
//                       other = its primary), before its first owned sample
//
// The standby runs as its primary does, on the same inputs; its writers with EXCLUSIVE ownership
// (profile "sensor_1khz_owned") have the deployment's lower ownership_strength, so readers take
// the primary's samples. When the launch says the primary's process ended, the standby raises
// the strength of those writers to its primary's plus its own: a reader takes a writer of greater
// strength than its current owner at its first sample (DDS ownership), so the standby's next
// sample is taken by every reader at once, without waiting for the readers' deadline (50 ms of
// wall time) to pass the dead owner by. In lockstep the world sees the raise in the standby's
// progress report and stops waiting for the dead primary (lockstep_barrier.hpp: an outranked
// member is not waited for). A primary that comes back (restarted) has its own, lower, strength:
// the standby stays the owner.
// Both endpoints are left out of the lockstep reports: the launch is no member, and the world
// reads the takeover from the strengths in the standby's report, not from this topic.
#pragma once

#include <atomic>
#include <memory>
#include <string>

#include "ajar/LaunchEventPubSubTypes.h"
#include "ajar/runtime/participant.hpp"

namespace spdlog { class logger; }

namespace ajar::runtime {

/// The wire-independent names of the launch's topics.
inline constexpr char kLaunchEventsTopic[] = "launch/events";
inline constexpr char kLaunchControlTopic[] = "launch/control";

class StandbyWatch {
 public:
  /// `primary`: the component this one stands by for; `takeover_strength`: the strength its
  /// exclusive writers get when it takes over. Every writer of `participant` existing when the
  /// takeover comes is raised (create it after the node's writers).
  StandbyWatch(Participant& participant, std::string self, std::string primary, uint32_t takeover_strength,
               std::shared_ptr<spdlog::logger> log);
  bool taken_over() const { return taken_over_.load(); }

 private:
  void on_event(const ajar::msg::LaunchEvent& e);

  Participant& participant_;
  std::string self_, primary_;
  uint32_t takeover_strength_;
  std::shared_ptr<spdlog::logger> log_;
  std::atomic<bool> taken_over_{false};
  std::shared_ptr<Writer<ajar::msg::LaunchEventPubSubType>> writer_;
  std::shared_ptr<Reader<ajar::msg::LaunchEventPubSubType>> reader_;
};

}  // namespace ajar::runtime
