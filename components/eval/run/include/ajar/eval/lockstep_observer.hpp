// Joining an emulated run as one of its components, for tools and tests (`ajar eval`, the e2e and
// lockstep tests): a deployment made runnable from a temporary file (its paths made absolute), and
// an Observer that joins the run as the deployment's `external: true` component kObserverName, so
// the lockstep world waits for it too: it takes every sample of task/goal, task/status,
// task/event, door/observation, sim/truth and ft/wrench_world, whatever the machine's load, and
// what it publishes (a test's perfect perception) arrives at the same sim time on every run.
// Times are sim time [s] (the samples' source stamps); forces [N]; positions in W [m].
#pragma once

#include <google/protobuf/text_format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "ajar/DoorObservationPubSubTypes.h"
#include "ajar/DoorMotionPubSubTypes.h"
#include "ajar/EquilibriumPointPubSubTypes.h"
#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/TactileFeaturesPubSubTypes.h"
#include "device/GripperStatePubSubTypes.h"
#include "sensor_msgs/LaserScanPubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/SimTruthPubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/TaskStatusPubSubTypes.h"
#include "ajar/runtime/config.hpp"
#include "ajar/runtime/node.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace ajar::eval {

/// State shared between DDS listener threads and the waiting thread (condition variable with a
/// timeout, never a sleep).
class SampleBox {
 public:
  template <class Fn>
  void update(Fn&& fn) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      fn();
    }
    cv_.notify_all();
  }
  /// Waits until `pred` (called under the lock) holds. False on timeout.
  bool wait(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, pred);
  }
  template <class Fn>
  auto read(Fn&& fn) {
    std::lock_guard<std::mutex> lock(mutex_);
    return fn();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
};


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
  std::ofstream(out) << "# written from " << source << " (ajar/eval/lockstep_observer.hpp)\n" << text;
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
  double max_force = 0;         // |F| on ft/wrench_world [N]
  double status_max_force = 0;  // the planner's own figure
  std::string outcome;
  double sim_now = 0;           // of the latest sim/truth
  double goal_at = -1;          // stamp of the first task/goal, -1 none
  // task/status samples that changed phase, variant, attempt or outcome (the first of each).
  std::vector<ajar::msg::TaskStatus> status_changes;
  std::vector<ajar::msg::DoorObservation> observations;  // every door/observation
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
  /// Where this run's trails first differ from `other`'s, topic by topic ("" when none differs),
  /// over the samples stamped at or before `until` [s] (a run's last steps, while its processes
  /// stop, depend on the wall clock).
  std::string first_differences(const RunRecord& other, double until) const {
    std::string out;
    auto upto = [until](const std::vector<Fingerprint>& v) {
      size_t n = 0;
      while (n < v.size() && v[n].t <= until + 1e-9) ++n;
      return n;
    };
    for (const auto& [topic, all_mine] : trails) {
      const auto it = other.trails.find(topic);
      if (it == other.trails.end()) continue;
      const std::vector<Fingerprint> mine(all_mine.begin(), all_mine.begin() + static_cast<long>(upto(all_mine)));
      const std::vector<Fingerprint> theirs(it->second.begin(), it->second.begin() + static_cast<long>(upto(it->second)));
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

  /// Forces stamped after `t` [s of sim time] leave RunRecord::max_force and status_max_force as
  /// they were (call before start): a run stopped at a sim-time limit goes on for a moment of
  /// wall time while it is stopped, and what it did then differs from run to run.
  void count_forces_until(double t) { forces_until_ = t; }

  /// Also records RunRecord::trails of the topics that carry the closed loop (call before start).
  /// Each is one more reader the world waits for: for tests that compare runs. The 1 kHz device
  /// topics are left out (they cost the most); ft/wrench_world shows a change in them at once.
  void record_trails() {
    trail<device::msg::GripperStatePubSubType>("hw/gripper/state", "sensor", [](const auto& m) { return seconds(m.stamp()); });
    trail<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench_world", "sensor_1khz_owned",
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
    goals_ = ctx_->make_reader<msg::TaskGoalPubSubType>("task/goal", "event", [this](const msg::TaskGoal& g) {
      box_.update([&] {
        if (record_.goal_at < 0) record_.goal_at = seconds(g.header().stamp());
      });
      if (on_goal_) on_goal_(g);
    });
    observations_ = ctx_->make_reader<msg::DoorObservationPubSubType>(
        "door/observation", "state",
        [this](const msg::DoorObservation& o) { box_.update([&] { record_.observations.push_back(o); }); });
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
        "ft/wrench_world", "sensor_1khz_owned", [this](const geometry_msgs::msg::WrenchStamped& w) {
          if (seconds(w.header().stamp()) > forces_until_) return;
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
        if (seconds(s.header().stamp()) <= forces_until_) {
          record_.status_max_force = std::max(record_.status_max_force, s.max_force());
        }
        if (!s.outcome().empty()) record_.outcome = s.outcome();
        if (record_.phases.empty() || record_.phases.back().value != s.phase()) {
          record_.phases.push_back({seconds(s.header().stamp()), s.phase()});
        }
        const auto* last = record_.status_changes.empty() ? nullptr : &record_.status_changes.back();
        if (!last || last->phase() != s.phase() || last->variant() != s.variant() || last->attempt() != s.attempt() ||
            last->outcome() != s.outcome()) {
          record_.status_changes.push_back(s);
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
  /// Waits (wall time) until `pred` holds for the record so far (called under the lock).
  bool wait(const std::function<bool(const RunRecord&)>& pred, std::chrono::milliseconds timeout) {
    return box_.wait([&] { return pred(record_); }, timeout);
  }
  /// Sim time [s] of the latest sim/truth taken.
  double sim_now() { return box_.read([&] { return record_.sim_now; }); }
  /// Wakes every wait() to test its predicate again (e.g. after the launch ended).
  void notify() { box_.update([] {}); }

  /// Leaves the run and returns what it saw.
  RunRecord finish() {
    ctx_->set_state(ajar::runtime::LifecycleState::kInactive);
    goals_.reset(); observations_.reset(); events_.reset(); truth_.reset(); wrench_.reset(); status_.reset(); motion_.reset();
    trail_readers_.clear();
    return box_.read([&] { return record_; });
  }

 private:
  // FNV-1a of a sample's CDR bytes.
  template <typename PubSubT>
  static uint64_t cdr_hash(PubSubT& type, const typename PubSubT::type& m) {
    auto* data = const_cast<typename PubSubT::type*>(&m);  // Fast DDS 2.9's serialize takes void*
    eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
    uint64_t h = 1469598103934665603ull;
    if (type.serialize(data, &payload)) {
      for (uint32_t i = 0; i < payload.length; ++i) h = (h ^ payload.data[i]) * 1099511628211ull;
    }
    return h;
  }

  // A reader on `topic` that appends (stamp_of(sample), FNV-1a of its CDR bytes) to the trail.
  template <typename PubSubT, typename StampOf>
  void trail(const std::string& topic, const std::string& profile, StampOf stamp_of) {
    using Msg = typename PubSubT::type;
    auto type = std::make_shared<PubSubT>();
    trail_readers_.push_back(ctx_->make_reader<PubSubT>(topic, profile, [this, topic, type, stamp_of](const Msg& m) {
      uint64_t h;
      if constexpr (std::is_same_v<Msg, ajar::msg::DoorObservation>) {
        // Perception's processing time is a wall-clock measurement, reported and never acted on.
        Msg without_time = m;
        without_time.processing_time(0.0);
        h = cdr_hash(*type, without_time);
      } else {
        h = cdr_hash(*type, m);
      }
      const double t = stamp_of(m);
      box_.update([&] { record_.trails[topic].push_back({t, h}); });
    }));
  }

  std::unique_ptr<ajar::runtime::NodeContext> ctx_;
  double forces_until_ = std::numeric_limits<double>::infinity();  // [s] count_forces_until
  SampleBox box_;
  RunRecord record_;
  std::string last_sub_operation_;  // of the latest task/status (under box_)
  std::function<void(const ajar::msg::TaskGoal&)> on_goal_;
  std::function<void(const ajar::msg::TaskStatus&, double)> on_status_;
  std::shared_ptr<ajar::runtime::ReaderBase> goals_, observations_, events_, truth_, wrench_, status_, motion_;
  std::vector<std::shared_ptr<ajar::runtime::ReaderBase>> trail_readers_;
};

}  // namespace ajar::eval
