#include "ajar/eval/trace_series.hpp"

#include <cstring>
#include <map>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "ajar/GripperPosePubSubTypes.h"
#include "ajar/SemanticEventPubSubTypes.h"
#include "ajar/SimTruthPubSubTypes.h"
#include "ajar/TactileFramePubSubTypes.h"
#include "ajar/TaskGoalPubSubTypes.h"
#include "ajar/trace/cdr.hpp"
#include "ajar/trace/idl.hpp"
#include "ajar/trace/mcap_reader.hpp"
#include "geometry_msgs/WrenchStampedPubSubTypes.h"

namespace ajar::eval {
namespace {

template <class PubSub, class Msg>
bool decode(const ajar::trace::MessageView& m, Msg& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<uint32_t>(m.size));
  std::memcpy(payload.data, m.data, m.size);
  payload.length = static_cast<uint32_t>(m.size);
  PubSub type;
  return type.deserialize(&payload, &out);
}

double stamp(const builtin_interfaces::msg::Time& t) { return t.sec() + 1e-9 * t.nanosec(); }

// task/status by the trace's own schema: its type has grown since older traces were recorded
// (the typed planner-monitor contract), and the compiled type does not read those bytes.
struct StatusFields : ajar::trace::cdr::Visitor {
  int depth = 0;
  std::string name, phase_name, variant, task_id;
  std::map<std::string, double> stamp;  // header.stamp.sec / nanosec
  std::string struct_path;
  void begin_struct(const std::string&) override { ++depth; }
  void end_struct() override { --depth; }
  void field(const std::string& n) override {
    name = n;
    if (depth == 1) struct_path = n;
  }
  void value_string(const std::string& v) override {
    if (depth != 1) return;
    if (name == "phase_name") phase_name = v;
    if (name == "variant") variant = v;
    if (name == "task_id") task_id = v;
  }
  void value_int(int64_t v) override { number(static_cast<double>(v)); }
  void value_uint(uint64_t v) override { number(static_cast<double>(v)); }
  void number(double v) {
    if (depth == 3 && struct_path == "header") stamp[name] = v;
  }
};

class SchemaCache {
 public:
  const ajar::trace::idl::Schema* of(const ajar::trace::MessageView& m) {
    if (!m.schema || m.schema->encoding != "omgidl") return nullptr;
    auto it = parsed_.find(m.schema->id);
    if (it == parsed_.end()) {
      try {
        it = parsed_.emplace(m.schema->id, std::make_unique<ajar::trace::idl::Schema>(ajar::trace::idl::parse(m.schema->data))).first;
      } catch (const std::exception&) {
        it = parsed_.emplace(m.schema->id, nullptr).first;
      }
    }
    return it->second.get();
  }

 private:
  std::map<uint16_t, std::unique_ptr<ajar::trace::idl::Schema>> parsed_;
};

}  // namespace

TraceSeries read_trace(const std::string& path) {
  TraceSeries s;
  ajar::trace::McapReader reader(path);
  auto cursor = reader.messages();
  ajar::trace::MessageView m;
  std::vector<TraceSeries::Tactile> frames;  // every 10th, to pick from
  std::string last_phase;
  SchemaCache schemas;
  double last_wrench = -1;
  size_t frame_count = 0;
  while (cursor.next(m)) {
    ++s.messages;
    const std::string& topic = m.channel->topic;
    if (topic == "/sim/truth") {
      ajar::msg::SimTruth x;
      if (decode<ajar::msg::SimTruthPubSubType>(m, x)) {
        s.truth.push_back({stamp(x.header().stamp()), x.door_angle(), x.drawer_travel(), x.latch_angle()});
      }
    } else if (topic == "/ft/wrench_world") {
      geometry_msgs::msg::WrenchStamped x;
      if (decode<geometry_msgs::msg::WrenchStampedPubSubType>(m, x)) {
        const double t = stamp(x.header().stamp());
        if (t < last_wrench + 0.01) continue;
        last_wrench = t;
        const auto& f = x.wrench().force();
        const auto& q = x.wrench().torque();
        s.wrench.push_back({t, {f.x(), f.y(), f.z()}, {q.x(), q.y(), q.z()}});
      }
    } else if (topic == "/arm/gripper_pose") {
      ajar::msg::GripperPose x;
      if (decode<ajar::msg::GripperPosePubSubType>(m, x)) {
        const auto& a = x.X_WG().position();
        const auto& b = x.X_WG_eq().position();
        s.gripper.push_back({stamp(x.header().stamp()), {a.x(), a.y(), a.z()}, {b.x(), b.y(), b.z()}, x.gripper_width()});
      }
    } else if (topic == "/task/status") {
      StatusFields x;
      bool ok = false;
      if (const auto* schema = schemas.of(m)) {
        try {
          ajar::trace::cdr::decode(*schema, m.schema->name, m.data, m.size, x);
          ok = true;
        } catch (const std::exception&) {
        }
      }
      if (ok) {
        const std::string label = x.phase_name + (x.variant.empty() ? "" : " " + x.variant);
        const double t = x.stamp["sec"] + 1e-9 * x.stamp["nanosec"];
        if (label != last_phase) s.phases.push_back({t, label});
        last_phase = label;
        if (s.task_id.empty()) s.task_id = x.task_id;
      }
    } else if (topic == "/task/event") {
      ajar::msg::SemanticEvent x;
      if (decode<ajar::msg::SemanticEventPubSubType>(m, x)) s.events.push_back({stamp(x.header().stamp()), x.kind_name()});
    } else if (topic == "/task/goal") {
      ajar::msg::TaskGoal x;
      if (decode<ajar::msg::TaskGoalPubSubType>(m, x) && s.goal_at < 0) s.goal_at = stamp(x.header().stamp());
    } else if (topic == "/tactile/frame") {
      if (frame_count++ % 10 != 0) continue;
      ajar::msg::TactileFrame x;
      if (decode<ajar::msg::TactileFramePubSubType>(m, x)) {
        frames.push_back({stamp(x.header().stamp()), "", std::vector<float>(x.pressure().begin(), x.pressure().end())});
      }
    }
  }
  // Key moments: the frame nearest each phase change (a little after it), and the most loaded one.
  auto nearest = [&](double t) -> const TraceSeries::Tactile* {
    const TraceSeries::Tactile* best = nullptr;
    for (const auto& f : frames) {
      if (!best || std::abs(f.t - t) < std::abs(best->t - t)) best = &f;
    }
    return best;
  };
  for (size_t i = 0; i < s.phases.size() && s.tactile.size() < 8; ++i) {
    const double until = i + 1 < s.phases.size() ? s.phases[i + 1].t : s.phases[i].t + 1.0;
    if (const auto* f = nearest((s.phases[i].t + until) / 2)) {
      s.tactile.push_back({f->t, s.phases[i].text, f->pressure});
    }
  }
  const TraceSeries::Tactile* peak = nullptr;
  double peak_sum = 0;
  for (const auto& f : frames) {
    double sum = 0;
    for (float p : f.pressure) sum += p;
    if (sum > peak_sum) { peak_sum = sum; peak = &f; }
  }
  if (peak) s.tactile.push_back({peak->t, "most pressed", peak->pressure});
  return s;
}

}  // namespace ajar::eval
