// Test support for emulated runs: a deployment made runnable from a temporary file (its paths made
// absolute), and an Observer that joins the run as one of its components (`external: true`), so
// the lockstep world waits for it too: it takes every sample of task/status, task/event, sim/truth
// and ft/wrench_world, whatever the machine's load, and what it publishes (a test's perfect
// perception) arrives at the same sim time on every run.
#pragma once

#include <google/protobuf/text_format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "ajar/DoorMotionPubSubTypes.h"
#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "device/GripperCommandPubSubTypes.h"
#include "device/GripperStatePubSubTypes.h"
#include "sensor_msgs/LaserScanPubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/SimTruthPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/runtime/config.hpp"
#include "ajar/runtime/node.hpp"
#include "e2e_support.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace ajar::test {

constexpr const char* kObserverName = "observer";

/// `source` (a deployment file) written to `out` with every path made absolute, the domain set,
/// an external component named kObserverName added, and `edit` applied before writing.
inline void write_runnable_deployment(const std::string& source, const std::string& out, int domain,
                                      const std::function<void(ajar::config::Deployment&)>& edit = {}) {
  auto d = ajar::runtime::load_deployment(source);
  auto abs = [&](std::string* path) {
    if (!path->empty()) *path = ajar::runtime::resolve_relative_to(source, *path);
  };
  d.set_domain_id(static_cast<uint32_t>(domain));
  abs(d.mutable_qos_file());
  for (auto& c : *d.mutable_components()) {
    abs(c.mutable_trace());
    if (c.has_sim()) abs(c.mutable_sim()->mutable_world());
    if (c.has_arm()) abs(c.mutable_arm()->mutable_robot());
    if (c.has_camera()) abs(c.mutable_camera()->mutable_robot());
    if (c.has_planner()) abs(c.mutable_planner()->mutable_knowledge_base());
    if (c.has_perception()) abs(c.mutable_perception()->mutable_knowledge_base());
  }
  auto* observer = d.add_components();
  observer->set_name(kObserverName);
  observer->set_kind("observer");
  observer->set_external(true);
  if (edit) edit(d);
  std::string text;
  google::protobuf::TextFormat::PrintToString(d, &text);
  std::ofstream(out) << "# written by a test from " << source << "\n" << text;
}

/// What a run showed, as the observer took it (every sample: it is in the lockstep).
struct RunRecord {
  struct Stamped {
    double t;  // sim time [s]
    int value;
    bool operator==(const Stamped& o) const { return t == o.t && value == o.value; }
  };
  std::vector<Stamped> phases;  // task/status phase changes
  std::vector<Stamped> events;  // task/event kinds
  std::vector<ajar::msg::SemanticEvent> event_samples;
  std::vector<std::pair<double, ajar::msg::SimTruth>> truth;  // (sim time, sample)
  struct Reason {
    double t;                   // sim time of the task/status that first carried it [s]
    std::string sub_operation;  // the planner's step then (the one the transition entered)
    std::string left;           // the step of the status before (the one it left)
    std::string text;           // task/status reason
  };
  std::vector<Reason> reasons;  // each change of task/status reason
  struct Motion {
    double t;                   // sim time of the door/motion sample [s]
    uint32_t moved_points;      // against the reference scan
    uint32_t compared_points;
  };
  std::vector<Motion> motion;   // door/motion samples with a valid reference (seed 001 VI-C)
  // Per topic, every sample as (its stamp [s], a hash of its CDR bytes), when the observer was
  // started with trails: the first pair that differs between two runs says where they parted.
  struct Fingerprint {
    double t;
    uint64_t hash;
    bool operator==(const Fingerprint& o) const { return t == o.t && hash == o.hash; }
  };
  std::map<std::string, std::vector<Fingerprint>> trails;
  double max_force = 0;         // |F| on ft/wrench_world [N]
  double status_max_force = 0;  // the planner's own figure
  std::string outcome;
  double sim_now = 0;           // of the latest sim/truth

  const ajar::msg::SemanticEvent* final_event() const {
    for (const auto& e : event_samples) if (e.final()) return &e;
    return nullptr;
  }
  /// The latest sim/truth at or before sim time t (nullptr when none).
  const ajar::msg::SimTruth* truth_at(double t) const {
    const ajar::msg::SimTruth* best = nullptr;
    for (const auto& [ts, s] : truth) if (ts <= t + 1e-12) best = &s;
    return best;
  }
  /// Where this run's trails first differ from `other`'s, topic by topic ("" when none differs).
  std::string first_differences(const RunRecord& other) const {
    std::string out;
    for (const auto& [topic, mine] : trails) {
      const auto it = other.trails.find(topic);
      if (it == other.trails.end()) continue;
      const auto& theirs = it->second;
      const size_t n = std::min(mine.size(), theirs.size());
      size_t i = 0;
      while (i < n && mine[i] == theirs[i]) ++i;
      if (i == n && mine.size() == theirs.size()) continue;
      out += "  " + topic + ": sample " + std::to_string(i) + " of " + std::to_string(mine.size()) + "/" +
             std::to_string(theirs.size());
      if (i < n) out += " (stamps " + std::to_string(mine[i].t) + " s / " + std::to_string(theirs[i].t) + " s)";
      out += "\n";
    }
    return out;
  }
  std::string reason_list() const {
    std::string out;
    for (const auto& r : reasons) out += (out.empty() ? "" : "; ") + r.left + " -> " + r.sub_operation + ": " + r.text;
    return out;
  }
  /// The first reason equal to `text` (nullptr when never given).
  const Reason* first_reason(const std::string& text) const {
    for (const auto& r : reasons) if (r.text == text) return &r;
    return nullptr;
  }
};

inline double seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + 1e-9 * t.nanosec(); }

class Observer {
 public:
  /// Joins `deployment` (written by write_runnable_deployment) on `domain`. `on_goal` / `on_status`,
  /// when set, run in the DDS callbacks (under no lock of this class) with a writer they may use.
  Observer(const std::string& deployment, int domain)
      : ctx_(std::make_unique<ajar::runtime::NodeContext>(deployment, kObserverName, domain)) {}

  ajar::runtime::NodeContext& context() { return *ctx_; }

  /// Also records RunRecord::trails of the topics that carry the closed loop (call before start).
  /// Each is one more reader the world waits for: for tests that compare runs. The 1 kHz device
  /// topics are left out (they cost the most); ft/wrench_world shows a change in them at once.
  void record_trails() {
    trail<device::msg::GripperStatePubSubType>("hw/gripper/state", "sensor", [](const auto& m) { return seconds(m.stamp()); });
    trail<device::msg::GripperCommandPubSubType>("hw/gripper/cmd", "command", [](const auto&) { return 0.0; });
    trail<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench_world", "sensor_1khz",
                                                       [](const auto& m) { return seconds(m.header().stamp()); });
    trail<ajar::msg::GripperPosePubSubType>("arm/gripper_pose", "state", [](const auto& m) { return seconds(m.header().stamp()); });
    trail<ajar::msg::EquilibriumPointPubSubType>("arm/equilibrium_point", "command",
                                                 [](const auto& m) { return seconds(m.header().stamp()); });
    trail<ajar::msg::TactileFeaturesPubSubType>("tactile/features", "sensor",
                                                [](const auto& m) { return seconds(m.header().stamp()); });
    trail<sensor_msgs::msg::LaserScanPubSubType>("camera/scan", "sensor", [](const auto& m) { return seconds(m.header().stamp()); });
    trail<ajar::msg::DoorObservationPubSubType>("door/observation", "state",
                                                [](const auto& m) { return seconds(m.header().stamp()); });
    trail<ajar::msg::TaskStatusPubSubType>("task/status", "state", [](const auto& m) { return seconds(m.header().stamp()); });
  }

  /// Subscribes and becomes active (the world waits for this before its first step).
  void start(std::function<void(const ajar::msg::TaskGoal&)> on_goal = {},
             std::function<void(const ajar::msg::TaskStatus&, double sim_now)> on_status = {}) {
    on_goal_ = std::move(on_goal);
    on_status_ = std::move(on_status);
    namespace msg = ajar::msg;
    if (on_goal_) {
      goals_ = ctx_->make_reader<msg::TaskGoalPubSubType>("task/goal", "event",
                                                          [this](const msg::TaskGoal& g) { on_goal_(g); });
    }
    events_ = ctx_->make_reader<msg::SemanticEventPubSubType>("task/event", "event", [this](const msg::SemanticEvent& e) {
      box_.update([&] {
        record_.events.push_back({seconds(e.header().stamp()), e.kind()});
        record_.event_samples.push_back(e);
      });
    });
    truth_ = ctx_->make_reader<msg::SimTruthPubSubType>("sim/truth", "sensor", [this](const msg::SimTruth& t) {
      box_.update([&] {
        record_.sim_now = seconds(t.header().stamp());
        record_.truth.emplace_back(record_.sim_now, t);
      });
    });
    wrench_ = ctx_->make_reader<geometry_msgs::msg::WrenchStampedPubSubType>(
        "ft/wrench_world", "sensor_1khz", [this](const geometry_msgs::msg::WrenchStamped& w) {
          const auto& f = w.wrench().force();
          const double n = std::sqrt(f.x() * f.x() + f.y() * f.y() + f.z() * f.z());
          box_.update([&] { record_.max_force = std::max(record_.max_force, n); });
        });
    motion_ = ctx_->make_reader<msg::DoorMotionPubSubType>("door/motion", "sensor", [this](const msg::DoorMotion& m) {
      if (!m.reference_valid()) return;
      box_.update([&] { record_.motion.push_back({seconds(m.header().stamp()), m.moved_points(), m.compared_points()}); });
    });
    status_ = ctx_->make_reader<msg::TaskStatusPubSubType>("task/status", "state", [this](const msg::TaskStatus& s) {
      double now = 0;
      box_.update([&] {
        record_.status_max_force = std::max(record_.status_max_force, s.max_force());
        if (!s.outcome().empty()) record_.outcome = s.outcome();
        if (record_.phases.empty() || record_.phases.back().value != s.phase()) {
          record_.phases.push_back({seconds(s.header().stamp()), s.phase()});
        }
        if (!s.reason().empty() && (record_.reasons.empty() || record_.reasons.back().text != s.reason())) {
          record_.reasons.push_back({seconds(s.header().stamp()), s.sub_operation(), last_sub_operation_, s.reason()});
        }
        last_sub_operation_ = s.sub_operation();
        now = record_.sim_now;
      });
      if (on_status_) on_status_(s, now);
    });
    ctx_->set_state(ajar::runtime::LifecycleState::kActive);
  }

  /// Waits (wall time) until a final event has arrived.
  bool wait_for_final(std::chrono::milliseconds timeout) {
    return box_.wait([&] { return record_.final_event() != nullptr; }, timeout);
  }

  /// Leaves the run and returns what it saw.
  RunRecord finish() {
    ctx_->set_state(ajar::runtime::LifecycleState::kInactive);
    goals_.reset(); events_.reset(); truth_.reset(); wrench_.reset(); status_.reset(); motion_.reset();
    trail_readers_.clear();
    return box_.read([&] { return record_; });
  }

 private:
  // A reader on `topic` that appends (stamp_of(sample), FNV-1a of its CDR bytes) to the trail.
  template <typename PubSubT, typename StampOf>
  void trail(const std::string& topic, const std::string& profile, StampOf stamp_of) {
    using Msg = typename PubSubT::type;
    auto type = std::make_shared<PubSubT>();
    trail_readers_.push_back(ctx_->make_reader<PubSubT>(topic, profile, [this, topic, type, stamp_of](const Msg& sample) {
      Msg m = sample;
      // Perception's processing time is a wall-clock measurement, reported and never acted on.
      if constexpr (std::is_same_v<Msg, ajar::msg::DoorObservation>) m.processing_time(0.0);
      eprosima::fastrtps::rtps::SerializedPayload_t payload(type->getSerializedSizeProvider(&m)());
      uint64_t h = 1469598103934665603ull;
      if (type->serialize(&m, &payload)) {
        for (uint32_t i = 0; i < payload.length; ++i) h = (h ^ payload.data[i]) * 1099511628211ull;
      }
      const double t = stamp_of(m);
      box_.update([&] { record_.trails[topic].push_back({t, h}); });
    }));
  }

  std::unique_ptr<ajar::runtime::NodeContext> ctx_;
  Box box_;
  RunRecord record_;
  std::string last_sub_operation_;  // of the latest task/status (under box_)
  std::function<void(const ajar::msg::TaskGoal&)> on_goal_;
  std::function<void(const ajar::msg::TaskStatus&, double)> on_status_;
  std::shared_ptr<ajar::runtime::ReaderBase> goals_, events_, truth_, wrench_, status_, motion_;
  std::vector<std::shared_ptr<ajar::runtime::ReaderBase>> trail_readers_;
};

}  // namespace ajar::test
