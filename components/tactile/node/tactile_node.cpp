#include "tactile_node.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <stdexcept>

#include "ajar/runtime/config.hpp"
#include "ajar/tactile/config.hpp"

namespace ajar::tactile {

namespace {

constexpr std::uint16_t kMaxCount = 4095;  // 12-bit counts (idl/msg/device/TactileRaw.idl)

TactileConfig config_of(const runtime::NodeContext& ctx) {
  try {
    return tactile_config_from_parameters(ctx.component().tactile());
  } catch (const std::invalid_argument& e) {
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() + "': " + e.what());
  }
}

void to_msg(const ModuleFeatures& f, ajar::msg::TactileModuleFeatures& m) {
  m.m00(f.m00);
  m.x_c(f.x_c);
  m.y_c(f.y_c);
  m.mu20(f.mu20);
  m.mu02(f.mu02);
  m.mu11(f.mu11);
  m.eccentricity(f.eccentricity);
  m.theta(f.theta);
  m.contact(f.contact);
  m.shape_valid(f.shape_valid);
  m.loaded_cells(f.loaded_cells);
  m.saturated_cells(f.saturated_cells);
}

}  // namespace

TactileNode::TactileNode(runtime::NodeContext& ctx) : runtime::Node(ctx), processor_(config_of(ctx)) {
  const auto& params = ctx.component().tactile();
  frame_msg_.header().frame_id("tactile");
  frame_msg_.cell_area(static_cast<float>(processor_.cell_area_mm2()));
  features_msg_.header().frame_id("tactile");

  frame_writer_ = ctx.make_writer<ajar::msg::TactileFramePubSubType>("tactile/frame", "sensor");
  features_writer_ = ctx.make_writer<ajar::msg::TactileFeaturesPubSubType>("tactile/features", "sensor");
  gripper_reader_ = ctx.make_reader<device::msg::GripperStatePubSubType>(
      "hw/gripper/state", "sensor", [this](const device::msg::GripperState& s) {
        std::lock_guard<std::mutex> lock(mutex_);
        finger_distances_m_.put(runtime::from_msg(s.stamp()), std::isfinite(s.width()) && s.width() > 0.0 ? s.width() : 0.0);
      });

  switch (ctx.component().source()) {
    case ajar::config::SOURCE_BUS:
    case ajar::config::SOURCE_REPLAY:  // the player publishes hw/* as the device would
      raw_reader_ = ctx.make_reader<device::msg::TactileRawPubSubType>(
          "hw/tactile/raw", "sensor", [this](const device::msg::TactileRaw& raw) {
            on_raw(raw.stamp(), raw.sequence_number(), raw.counts());
          });
      ctx.on_deadline_missed(raw_reader_, [this] {
        if (!deadline_reported_.exchange(true)) {
          ctx_.log().warn("no {} sample within its QoS deadline: tactile outputs paused", raw_reader_->topic());
        }
      });
      stream_guard_ = runtime::StreamGuard(params.rate_hz() > 0 ? params.rate_hz() : kDefaultRateHz);
      guard_frames_ = true;
      ctx.log().info("source bus: {} -> {}, {} (h from {})", raw_reader_->topic(), frame_writer_->topic(),
                     features_writer_->topic(), gripper_reader_->topic());
      break;
    case ajar::config::SOURCE_HARDWARE: {
      device_ = make_tactile_device(params);
      std::string error;
      if (!device_->open(error)) throw std::runtime_error(error);
      const double rate = params.rate_hz() > 0 ? params.rate_hz() : kDefaultRateHz;
      ctx.add_periodic("poll", runtime::from_seconds(1.0 / rate), [this](runtime::Time now, runtime::Duration) {
        TactileReading reading;
        std::string err;
        if (!device_->read(reading, err)) {
          ctx_.log().error("{}", err);
          return;
        }
        on_raw(runtime::to_msg(now), reading.sequence_number, reading.counts);
      });
      ctx.log().info("source hardware: device {} at {} Hz", device_->name(), rate);
      break;
    }
    default:
      throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() +
                                 "': unknown source " + std::to_string(ctx.component().source()) +
                                 "; expected SOURCE_BUS, SOURCE_REPLAY or SOURCE_HARDWARE");
  }
}

void TactileNode::on_raw(const builtin_interfaces::msg::Time& raw_stamp, std::uint32_t sequence_number,
                         const std::array<std::uint16_t, kCells>& counts) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!accept(raw_stamp, sequence_number, counts)) return;
  if (deadline_reported_.exchange(false)) ctx_.log().info("{} samples again", raw_reader_ ? raw_reader_->topic() : "device");
  // A device without timestamps (stamp 0) gets the node's Clock, so stamps stay monotonic.
  const builtin_interfaces::msg::Time stamp =
      (raw_stamp.sec() == 0 && raw_stamp.nanosec() == 0) ? runtime::to_msg(ctx_.clock().now()) : raw_stamp;
  const double* h = finger_distances_m_.before(runtime::from_msg(stamp));
  processor_.process(counts, h ? *h : 0.0, frame_, features_);

  frame_msg_.header().stamp(stamp);
  frame_msg_.sequence_number(sequence_number);
  frame_msg_.pressure() = frame_.pressure_kpa;
  frame_msg_.saturated() = frame_.saturated;
  frame_writer_->publish(frame_msg_);

  features_msg_.header().stamp(stamp);
  features_msg_.sequence_number(sequence_number);
  for (std::size_t m = 0; m < kModules; ++m) to_msg(features_.modules[m], features_msg_.modules()[m]);
  for (std::size_t p = 0; p < kPairs; ++p) {
    auto& out = features_msg_.pairs()[p];
    out.phi(features_.pairs[p].phi);
    out.rho(features_.pairs[p].rho);
    out.force_difference(features_.pairs[p].force_difference);
    out.valid(features_.pairs[p].valid);
  }
  features_msg_.finger_distance(features_.finger_distance_m);
  features_msg_.total_force_a(features_.total_force_a);
  features_msg_.total_force_b(features_.total_force_b);
  features_writer_->publish(features_msg_);

  if (!first_frame_logged_) {
    first_frame_logged_ = true;
    ctx_.log().info("first frame #{}: finger A {:.3f} N, finger B {:.3f} N, h {:.4f} m", sequence_number,
                    features_.total_force_a, features_.total_force_b, features_.finger_distance_m);
  }
}

// Under mutex_. False: the frame is dropped (logged here).
bool TactileNode::accept(const builtin_interfaces::msg::Time& stamp, std::uint32_t sequence_number,
                         const std::array<std::uint16_t, kCells>& counts) {
  for (std::size_t i = 0; i < kCells; ++i) {
    if (counts[i] <= kMaxCount) continue;
    if (runtime::StreamGuard::should_log(++out_of_range_frames_)) {
      ctx_.log().warn("dropped hw/tactile/raw #{}: cell {} of module {} reads {} counts, past the 12-bit range "
                      "(0..{}): a broken frame ({} such frames so far)",
                      sequence_number, i % kCellsPerModule, i / kCellsPerModule, counts[i], kMaxCount,
                      out_of_range_frames_);
    }
    return false;
  }
  if (!guard_frames_ || (stamp.sec() == 0 && stamp.nanosec() == 0)) return true;
  const double t = runtime::to_seconds(runtime::from_msg(stamp));
  const double last = stream_guard_.last_taken();
  switch (stream_guard_.check(t)) {
    case runtime::StreamGuard::Verdict::kTake:
      return true;
    case runtime::StreamGuard::Verdict::kRestart:
      ctx_.log().warn("hw/tactile/raw stamps went back {:.3f} s (more than {} s): the source started again (a looped "
                      "trace, a device reset); taken",
                      last - t, runtime::StreamGuard::kRestartS);
      return true;
    case runtime::StreamGuard::Verdict::kStampBack:
      if (runtime::StreamGuard::should_log(stream_guard_.stamp_back_dropped())) {
        ctx_.log().warn("dropped hw/tactile/raw #{} stamped {:.6f} s, before the previous frame ({:.6f} s): out of "
                        "order or the device's clock stepped back ({} dropped so far)",
                        sequence_number, t, last, stream_guard_.stamp_back_dropped());
      }
      return false;
    case runtime::StreamGuard::Verdict::kFlood:
      if (runtime::StreamGuard::should_log(stream_guard_.flood_dropped())) {
        ctx_.log().warn("hw/tactile/raw comes faster than rate_hz {:.0f} Hz (frame #{} {:.6f} s after the last taken): "
                        "frames past the rate dropped ({} so far); set tactile.rate_hz to the device's rate",
                        1.0 / stream_guard_.nominal_period(), sequence_number, t - last, stream_guard_.flood_dropped());
      }
      return false;
  }
  return true;
}

}  // namespace ajar::tactile
