#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "ajar/trace/mcap_writer.hpp"
#include "ajar/trace/qos_yaml.hpp"
#include "ajar/trace/schemas.hpp"
#include "ajar/trace/synth.hpp"
#include "device/ArmStatePubSubTypes.h"
#include "device/KinectFramePubSubTypes.h"
#include "device/RawWrenchPubSubTypes.h"
#include "device/TactileRawPubSubTypes.h"

namespace ajar::trace {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The phases of every scenario: approach, grasp, operate (pull), release.
struct Phase {
  double grasp_start = 1.0;  // [s] pads close
  double pull_start = 2.0;   // [s] arm pulls
  double pull_end;           // [s]
  double release;            // [s] pads open
};

template <class PubSubT>
class SynthChannel {
 public:
  SynthChannel(McapWriter& w, const std::string& topic, OfferedQos qos) : w_(w) {
    PubSubT type;
    const KnownSchema* k = find_known_schema(type.getName());
    if (!k) throw std::logic_error(std::string("no schema for ") + type.getName());
    uint16_t schema = w.add_schema(k->idl_name, "omgidl", k->idl);
    id_ = w.add_channel(topic, "cdr", schema,
                        {{"offered_qos_profiles", qos_to_yaml({qos})},
                         {"dds_type", type.getName()},
                         {"dds_topic", "rt" + topic}});
    payload_.reserve(type.m_typeSize + 4);
  }
  uint64_t write(typename PubSubT::type& sample, uint64_t t_ns) {
    PubSubT type;
    if (!type.serialize(&sample, &payload_)) throw std::runtime_error("serialization failed");
    // As a recorder receives it: RTPS pads serialized payloads with zeros to a multiple of 4.
    uint32_t n = payload_.length;
    while (n % 4 != 0 && n < payload_.max_size) payload_.data[n++] = 0;
    w_.write(id_, seq_++, t_ns, t_ns, payload_.data, n);
    return n;
  }

 private:
  McapWriter& w_;
  uint16_t id_ = 0;
  uint32_t seq_ = 0;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

OfferedQos qos(bool reliable, double deadline_s, int depth, bool data_sharing) {
  OfferedQos q;
  q.reliable = reliable;
  q.deadline_s = deadline_s;
  q.history = OfferedQos::History::kKeepLast;
  q.depth = depth;
  q.data_sharing = data_sharing;
  return q;
}

builtin_interfaces::msg::Time stamp(uint64_t ns) {
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<int32_t>(ns / 1000000000ull));
  t.nanosec(static_cast<uint32_t>(ns % 1000000000ull));
  return t;
}

double smooth(double x) {  // 0..1 smoothstep
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

struct World {
  Scenario scenario;
  Phase ph;
  // Pull force [N] along the tool and the opening progress (door angle [rad] or travel [m]).
  double pull_force(double t) const {
    if (t < ph.pull_start || t > ph.release) return 0;
    const double u = (t - ph.pull_start) / (ph.pull_end - ph.pull_start);
    switch (scenario) {
      case Scenario::kDoor: return 4 + 14 * smooth(u * 4) - 6 * smooth((u - 0.3) * 2);  // latch break-away, then swing
      case Scenario::kDrawer: return 3 + 7 * smooth(u * 5);
      case Scenario::kSlip: return u < 0.45 ? 4 + 14 * smooth(u * 4) : 1.0;  // grip lost at 45 %
      case Scenario::kLocked: return std::min(45.0, 4 + 41 * smooth(u * 1.5));  // up to the 45 N limit
    }
    return 0;
  }
  double progress(double t) const {
    if (scenario == Scenario::kLocked || t < ph.pull_start) return 0;
    double u = std::clamp((t - ph.pull_start) / (ph.pull_end - ph.pull_start), 0.0, 1.0);
    if (scenario == Scenario::kSlip) u = std::min(u, 0.45);
    return scenario == Scenario::kDrawer ? 0.25 * smooth(u) : (35 * kPi / 180) * smooth(u);
  }
  bool grasping(double t) const {
    if (scenario == Scenario::kSlip && t > ph.pull_start + 0.45 * (ph.pull_end - ph.pull_start)) return false;
    return t >= ph.grasp_start && t < ph.release;
  }
  double grip(double t) const {  // [N] pad force
    if (!grasping(t)) return 0;
    return 20 * smooth((t - ph.grasp_start) / 0.4);
  }
};

}  // namespace

const char* scenario_name(Scenario s) {
  switch (s) {
    case Scenario::kDoor: return "door";
    case Scenario::kDrawer: return "drawer";
    case Scenario::kSlip: return "slip";
    case Scenario::kLocked: return "locked";
  }
  return "?";
}

Scenario scenario_from_name(const std::string& n) {
  if (n == "door") return Scenario::kDoor;
  if (n == "drawer") return Scenario::kDrawer;
  if (n == "slip") return Scenario::kSlip;
  if (n == "locked") return Scenario::kLocked;
  throw std::invalid_argument("unknown scenario '" + n + "' (door, drawer, slip, locked)");
}

SynthStats write_synthetic_trace(const std::string& path, const SynthOptions& o) {
  WriterOptions wo;
  wo.compression = o.compression;
  wo.library = "ajar_trace_synth 0.1";
  McapWriter w(path, wo);
  SynthChannel<device::msg::RawWrenchPubSubType> ft(w, "/hw/ft/raw", qos(false, 0.05, 20, false));
  SynthChannel<device::msg::TactileRawPubSubType> tactile(w, "/hw/tactile/raw", qos(false, 0.2, 5, false));
  SynthChannel<device::msg::ArmStatePubSubType> arm(w, "/hw/arm/state", qos(true, 0.1, 1, false));
  std::unique_ptr<SynthChannel<device::msg::KinectFramePubSubType>> kinect;
  if (o.kinect_hz > 0) kinect = std::make_unique<SynthChannel<device::msg::KinectFramePubSubType>>(w, "/hw/kinect/frame", qos(false, 0, 2, true));

  World world{o.scenario, Phase{1.0, 2.0, std::max(3.0, o.duration_s - 1.5), std::max(3.5, o.duration_s - 0.7)}};
  std::mt19937 rng(o.seed);
  std::normal_distribution<double> noise(0, 1);
  SynthStats stats;
  const uint64_t t0 = 1000000000ull;  // sim time starts at 1 s
  const uint64_t steps = static_cast<uint64_t>(o.duration_s * 1000);
  device::msg::RawWrench wrench;
  device::msg::TactileRaw pads;
  device::msg::ArmState state;
  auto frame = std::make_unique<device::msg::KinectFrame>();
  const double bias[6] = {0.8, -0.5, 1.2, 0.02, -0.01, 0.005};
  const double gripper_weight = 0.9 * 9.81;  // [N] below the sensor
  const double q_start[7] = {0.0, 0.5, 0.0, -1.2, 0.0, 1.0, 0.0};
  double next_frame = 0;
  uint32_t frame_seq = 0;

  for (uint64_t k = 0; k < steps; ++k) {
    const double t = k * 1e-3;
    const uint64_t ns = t0 + k * 1000000ull;
    const double f = world.pull_force(t);
    const double p = world.progress(t);

    // F/T in S: z along the tool (pull = -z), the gripper's weight mostly along x here.
    wrench.stamp(stamp(ns));
    wrench.sequence_number(static_cast<uint32_t>(k));
    const double fs[3] = {gripper_weight * 0.2 + 0.6 * f * std::sin(p), -gripper_weight * 0.1, -f - gripper_weight * 0.97};
    for (int i = 0; i < 3; ++i) wrench.force_S()[i] = bias[i] + fs[i] + 0.05 * noise(rng);
    const double ts[3] = {0.012 * f, -0.008 * f * std::cos(p), 0.002 * f};
    for (int i = 0; i < 3; ++i) wrench.torque_S()[i] = bias[3 + i] + ts[i] + 0.002 * noise(rng);
    stats.payload_bytes += ft.write(wrench, ns);
    ++stats.messages;

    // Arm: joints follow the pull (progress maps to joints 1, 3, 5), velocities by difference.
    state.stamp(stamp(ns));
    state.step(k);
    const double reach = smooth((t - 0.2) / 0.8);
    const double dq[7] = {0.6 * p, -0.3 * reach + 0.4 * p, 0.1 * p, 0.5 * reach - 0.5 * p, 0.05 * p, -0.2 * reach, 0.3 * p};
    for (int j = 0; j < 7; ++j) {
      const double q = q_start[j] + dq[j];
      state.qdot()[j] = k == 0 ? 0 : (q - state.q()[j]) / 1e-3;
      state.q()[j] = q;
      state.tau()[j] = (j == 1 ? 30 : j == 3 ? 12 : 2) * std::cos(q) + 0.2 * f + 0.05 * noise(rng);
    }
    state.base_pose({0, 0, 0});
    state.has_base(false);
    stats.payload_bytes += arm.write(state, ns);
    ++stats.messages;

    if (k % 10 == 0) {  // tactile 100 Hz: an elliptical blob per pad, centre drifting when it slips
      pads.stamp(stamp(ns));
      pads.sequence_number(static_cast<uint32_t>(k / 10));
      const double g = world.grip(t);
      for (int m = 0; m < 4; ++m) {
        const double cx = 1.5 + 0.3 * std::sin(p + m);
        const double cy = 3.0 + (m % 2 ? 0.4 : -0.4) + (o.scenario == Scenario::kSlip ? 1.5 * smooth((t - 3) / 1.0) : 0);
        for (int row = 0; row < 7; ++row) {
          for (int col = 0; col < 4; ++col) {
            const double dx = (col - cx) / 1.2;
            const double dy = (row - cy) / 2.0;
            double v = 60 + g * 110 * std::exp(-(dx * dx + dy * dy)) + 4 * noise(rng);
            pads.counts()[m * 28 + row * 4 + col] = static_cast<uint16_t>(std::clamp(v, 0.0, 4095.0));
          }
        }
      }
      stats.payload_bytes += tactile.write(pads, ns);
      ++stats.messages;
    }

    if (kinect && t >= next_frame) {  // a door plane 1.5 m ahead, turning by the progress; a handle
      next_frame += 1.0 / o.kinect_hz;
      frame->stamp(stamp(ns));
      frame->sequence_number(frame_seq++);
      frame->depth_encoding(0);
      const double angle = o.scenario == Scenario::kDrawer ? 0 : p;
      for (int v = 0; v < 480; ++v) {
        for (int u = 0; u < 640; ++u) {
          const double x = (u - 320) / 594.2;  // ray direction, focal length 594.2 px
          const double y = (v - 240) / 594.2;
          // Plane through (0.35, 0, 1.5) (the hinge) rotated by `angle` about the vertical axis.
          const double nx = std::sin(angle);
          const double nz = std::cos(angle);
          const double d = nx * 0.35 + nz * 1.5;
          double z = d / (nx * x + nz);
          const bool handle = u > 200 && u < 260 && v > 230 && v < 245;
          if (handle) z -= 0.06;
          const bool drawer_front = o.scenario == Scenario::kDrawer && v > 300;
          if (drawer_front) z -= p;
          const size_t i = static_cast<size_t>(v) * 640 + u;
          const bool valid = z > 0.4 && z < 4.0 && !((u + v + frame_seq) % 97 == 0);
          frame->depth()[i] = valid ? static_cast<uint16_t>(z * 1000 + 2 * noise(rng) * z * z) : 0;
          const uint8_t shade = static_cast<uint8_t>(std::clamp(150 + 30 * y, 0.0, 255.0));
          frame->rgb()[3 * i + 0] = handle ? 200 : shade;
          frame->rgb()[3 * i + 1] = handle ? 190 : static_cast<uint8_t>(shade * 0.7);
          frame->rgb()[3 * i + 2] = handle ? 170 : static_cast<uint8_t>(shade * 0.45);
        }
      }
      stats.payload_bytes += kinect->write(*frame, ns);
      ++stats.messages;
    }
  }
  w.close();
  stats.file_bytes = w.stats().file_bytes;
  return stats;
}

}  // namespace ajar::trace
