#include "ajar/runtime/standby.hpp"

#include <spdlog/spdlog.h>

namespace ajar::runtime {
namespace K = ajar::msg::LaunchEvent_Constants;

StandbyWatch::StandbyWatch(Participant& participant, std::string self, std::string primary, uint32_t takeover_strength,
                           std::shared_ptr<spdlog::logger> log)
    : participant_(participant),
      self_(std::move(self)),
      primary_(std::move(primary)),
      takeover_strength_(takeover_strength),
      log_(std::move(log)) {
  writer_ = participant_.make_writer<ajar::msg::LaunchEventPubSubType>(kLaunchEventsTopic, "event");
  writer_->set_lockstep_exempt();
  // Not gated by the lifecycle: a primary may die while this one still configures.
  reader_ = participant_.make_reader<ajar::msg::LaunchEventPubSubType>(
      kLaunchEventsTopic, "event", [this](const ajar::msg::LaunchEvent& e) { on_event(e); });
  reader_->set_lockstep_exempt();
  log_->info("standby for '{}': takes over (ownership strength {}) when the launch says it has ended", primary_,
             takeover_strength_);
}

void StandbyWatch::on_event(const ajar::msg::LaunchEvent& e) {
  if (e.kind() != K::EXITED || e.name() != primary_ || taken_over_.exchange(true)) return;
  // Told first (the monitor accepts the change of writer it announces), then the raise.
  ajar::msg::LaunchEvent t;
  t.kind(K::TAKEOVER);
  t.name(self_);
  t.other(primary_);
  t.detail(primary_ + " " + e.detail().to_string() + "; " + self_ + " owns its topics at strength " + std::to_string(takeover_strength_));
  writer_->publish(t);
  size_t raised = 0;
  for (WriterBase* w : participant_.writers()) {
    if (w->ownership_strength() == kSharedOwnership) continue;
    if (w->set_ownership_strength(takeover_strength_)) {
      ++raised;
    } else {
      log_->error("taking over from '{}': cannot raise the ownership strength of {}'s writer", primary_, w->topic());
    }
  }
  log_->warn("'{}' {}: taking over its topics ({} exclusive writer(s) now at strength {})", primary_, e.detail().to_string(), raised,
             takeover_strength_);
}

}  // namespace ajar::runtime
