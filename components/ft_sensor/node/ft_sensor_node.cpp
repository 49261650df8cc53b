#include "ft_sensor_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ajar/ft_sensor/config.hpp"
#include "device_report.hpp"
#include "ajar/runtime/config.hpp"

namespace ajar::ft_sensor {

namespace {

FtConfig config_of(const runtime::NodeContext& ctx) {
  try {
    return ft_config_from_parameters(ctx.component().ft_sensor());
  } catch (const std::invalid_argument& e) {
    throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() + "': " + e.what());
  }
}

double seconds(const builtin_interfaces::msg::Time& t) { return t.sec() + 1e-9 * t.nanosec(); }

void fill(geometry_msgs::msg::Wrench& w, const Vector6& v) {
  w.force().x(v[0]);
  w.force().y(v[1]);
  w.force().z(v[2]);
  w.torque().x(v[3]);
  w.torque().y(v[4]);
  w.torque().z(v[5]);
}

}  // namespace

FtSensorNode::FtSensorNode(runtime::NodeContext& ctx) : runtime::Node(ctx), processor_(config_of(ctx)) {
  const auto& params = ctx.component().ft_sensor();
  wrench_msg_.header().frame_id("ft_sensor");
  world_msg_.header().frame_id("world");
  status_msg_.header().frame_id("ft_sensor");

  wrench_writer_ = ctx.make_writer<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench", "sensor_1khz_owned");
  world_writer_ = ctx.make_writer<geometry_msgs::msg::WrenchStampedPubSubType>("ft/wrench_world", "sensor_1khz_owned");
  status_writer_ = ctx.make_writer<ajar::msg::WrenchStatusPubSubType>("ft/status", "sensor_1khz_owned");
  pose_reader_ = ctx.make_reader<ajar::msg::GripperPosePubSubType>(
      "arm/gripper_pose", "state", [this](const ajar::msg::GripperPose& p) { on_pose(p); });
  tare_reader_ = ctx.make_reader<ajar::msg::TriggerPubSubType>(
      "ft/tare", "trigger", [this](const ajar::msg::Trigger& t) { on_tare(t); });

  switch (ctx.component().source()) {
    case ajar::config::SOURCE_BUS:
    case ajar::config::SOURCE_REPLAY:  // the player publishes hw/* as the device would
      raw_reader_ = ctx.make_reader<device::msg::RawWrenchPubSubType>(
          "hw/ft/raw", "sensor_1khz", [this](const device::msg::RawWrench& raw) {
            const auto& f = raw.force_S();
            const auto& t = raw.torque_S();
            on_raw(raw.stamp(), {f[0], f[1], f[2], t[0], t[1], t[2]});
          });
      ctx.on_deadline_missed(raw_reader_, [this] {
        if (!deadline_reported_.exchange(true)) {
          ctx_.log().warn("no {} sample within its QoS deadline: F/T outputs paused", raw_reader_->topic());
        }
      });
      flood_guard_ = runtime::StreamGuard(params.rate_hz() > 0 ? params.rate_hz() : 1000.0);
      flood_check_ = true;
      ctx.log().info("source bus: {} -> {}, {}, {} (pose from {}, tare on {})", raw_reader_->topic(),
                     wrench_writer_->topic(), world_writer_->topic(), status_writer_->topic(),
                     pose_reader_->topic(), tare_reader_->topic());
      break;
    case ajar::config::SOURCE_HARDWARE: {
      if (!(params.rate_hz() >= 0 && params.rate_hz() <= 100000) ||
          !(params.device_timeout() >= 0 && params.device_timeout() <= 60)) {  // also NaN
        throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() +
                                   "': ft_sensor.rate_hz must be 0..100000 Hz and ft_sensor.device_timeout 0..60 s "
                                   "(0 = default 1000 Hz, 0.1 s)");
      }
      device_ = make_wrench_device(params);
      std::string error;
      if (!device_->open(error)) throw std::runtime_error(error);
      device_rate_hz_ = params.rate_hz() > 0 ? params.rate_hz() : 1000.0;
      const double timeout = params.device_timeout() > 0 ? params.device_timeout() : 0.1;
      device_timeout_ = std::chrono::milliseconds(std::max<long>(1, std::lround(timeout * 1000.0)));
      ctx.log().info("source hardware: device {} streaming at {} Hz expected, silent after {} ms -> {}, {}, {}",
                     device_->name(), device_rate_hz_, device_timeout_.count(), wrench_writer_->topic(),
                     world_writer_->topic(), status_writer_->topic());
      break;
    }
    default:
      throw runtime::ConfigError(ctx.deployment_path() + ": component '" + ctx.name() +
                                 "': unknown source " + std::to_string(ctx.component().source()) +
                                 "; expected SOURCE_BUS, SOURCE_REPLAY or SOURCE_HARDWARE");
  }
}

FtSensorNode::~FtSensorNode() { stop_device_thread(); }

void FtSensorNode::on_activate() {
  if (!device_) return;
  device_stop_ = false;
  device_thread_ = std::thread([this] { run_device(); });
}

void FtSensorNode::on_deactivate() {
  stop_device_thread();
  if (device_) device_->close();
}

void FtSensorNode::stop_device_thread() {
  {
    std::lock_guard<std::mutex> lock(device_mutex_);
    device_stop_ = true;
  }
  device_cv_.notify_all();
  if (device_thread_.joinable()) device_thread_.join();
}

// One device sample -> one output, as on the bus. The device carries no time stamp (a Net F/T
// record has none): samples are stamped with the node's Clock on arrival.
void FtSensorNode::run_device() {
  using Steady = std::chrono::steady_clock;
  // On sim time an emulated box streams at the world's pace, not at its rate of wall time: no
  // rate check there.
  DeviceReport report(device_->name(), ctx_.clock().is_sim() ? 0.0 : device_rate_hz_, device_timeout_);
  // Reads in slices of at most 50 ms, so a stop request is served soon even with a long
  // device_timeout; a silence is device_timeout without a sample (or since the last request).
  const auto slice = std::min<std::chrono::milliseconds>(device_timeout_, std::chrono::milliseconds(50));
  auto last_activity = Steady::now();
  while (!device_stop_) {
    WrenchReading reading;
    std::string error;
    const auto before = device_->counters();
    const auto result = device_->read(reading, slice, error);
    const auto now = Steady::now();
    switch (result) {
      case WrenchDevice::Read::kSample:
        report.sample(now, reading, device_->counters(), ctx_.log());
        last_activity = now;
        last_sample_ = ctx_.clock().now();
        have_sample_ = true;
        on_raw(builtin_interfaces::msg::Time{}, reading.wrench_S);
        break;
      case WrenchDevice::Read::kTimeout:
        if (now - last_activity < device_timeout_) break;
        // On sim time an emulated box is fed by the world: while the world waits for a slow
        // component (lockstep) sim time stands still and so does the box. Silence is then
        // counted in sim time, the deployment's time, as every other deadline of the run.
        if (ctx_.clock().is_sim() && have_sample_ && ctx_.clock().now() - last_sample_ < device_timeout_) break;
        report.silent(now, ctx_.log());
        last_activity = now;  // the next request one timeout later
        if (!device_->restart(error)) report.failure(error, ctx_.log());
        break;
      case WrenchDevice::Read::kFailed: {
        report.failure(error, ctx_.log());
        if (device_->counters().bad_status == before.bad_status) {
          // Not a record the box marked as faulty but the socket: wait before trying again, so
          // a broken interface does not spin this thread.
          std::unique_lock<std::mutex> lock(device_mutex_);
          device_cv_.wait_for(lock, device_timeout_, [this] { return device_stop_.load(); });
        }
        break;
      }
    }
  }
}

void FtSensorNode::on_pose(const ajar::msg::GripperPose& pose) {
  const auto& q = pose.X_WG().orientation();
  const Eigen::Quaterniond q_WG(q.w(), q.x(), q.y(), q.z());
  const double n = q_WG.norm();
  if (!(n > 0.5 && n < 1.5)) {  // also rejects NaN
    ctx_.log().warn("ignoring {} with a non-unit orientation (norm {})", pose_reader_->topic(), n);
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  orientations_.put(runtime::from_msg(pose.header().stamp()), Orientation{seconds(pose.header().stamp()), q_WG});
}

void FtSensorNode::on_tare(const ajar::msg::Trigger& trigger) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (trigger.request().empty() || trigger.request() == "tare") {
    processor_.request_tare();
    ctx_.log().info("tare requested: the bias is taken once the filters have settled");
  } else if (trigger.request() == "clear") {
    processor_.clear_tare();
    ctx_.log().info("bias cleared");
  } else {
    ctx_.log().warn("{}: unknown request '{}'; expected \"\", \"tare\" or \"clear\"", tare_reader_->topic(),
                    trigger.request());
  }
}

void FtSensorNode::on_raw(const builtin_interfaces::msg::Time& raw_stamp, const Vector6& raw_S) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (deadline_reported_.exchange(false)) ctx_.log().info("F/T samples again");
  // A device without timestamps (stamp 0) gets the node's Clock, so stamps stay monotonic.
  const builtin_interfaces::msg::Time stamp =
      (raw_stamp.sec() == 0 && raw_stamp.nanosec() == 0) ? runtime::to_msg(ctx_.clock().now()) : raw_stamp;
  if (const auto* o = orientations_.before(runtime::from_msg(stamp))) processor_.set_gripper_orientation(o->stamp, o->q_WG);
  const std::uint32_t rejected_before = out_.rejected_samples;
  // The rate is judged on samples that are otherwise sound: a NaN taken into the schedule would
  // push the next good sample out as a flood (the processor drops and counts the NaN).
  if (flood_check_ && std::all_of(raw_S.begin(), raw_S.end(), [](double v) { return std::isfinite(v); }) &&
      flood_guard_.check(seconds(stamp)) == runtime::StreamGuard::Verdict::kFlood) {
    if (runtime::StreamGuard::should_log(flood_guard_.flood_dropped())) {
      ctx_.log().warn("hw/ft/raw comes faster than rate_hz {:.0f} Hz (a sample {:.6f} s after the last taken, at "
                      "{:.6f} s): samples past the rate dropped ({} so far); set the device's rate or rate_hz",
                      1.0 / flood_guard_.nominal_period(), seconds(stamp) - flood_guard_.last_taken(),
                      flood_guard_.last_taken(), flood_guard_.flood_dropped());
    }
    return;  // counted by the guard: ft/status reports the processor's rejections and these
  }
  const double last_stamp = processor_.last_stamp();
  const std::uint32_t restarts_before = processor_.source_restarts();
  if (!processor_.process(seconds(stamp), raw_S, out_)) {
    if (rejected_before % 1000 == 0) {  // first, then every 1000th: a broken bus must not flood the log
      if (processor_.last_rejection() == FtProcessor::Rejection::kStampBack) {
        ctx_.log().warn("dropped a raw wrench stamped {:.6f} s, before the previous one ({:.6f} s): out of order or "
                        "the device's clock stepped back ({} dropped so far)",
                        seconds(stamp), last_stamp, rejected_before + 1);
      } else {
        ctx_.log().warn("dropped a raw wrench with a non-finite value (NaN or inf) from the device ({} dropped so far)",
                        rejected_before + 1);
      }
    }
    ++out_.rejected_samples;  // keeps the count for the throttle until the next good sample
    return;
  }
  if (processor_.source_restarts() != restarts_before) {
    ctx_.log().warn("raw wrench stamps went back {:.3f} s (more than {} s): the source started again (a looped "
                    "trace, a device reset); taken",
                    last_stamp - seconds(stamp), FtProcessor::kSourceRestartS);
  }

  wrench_msg_.header().stamp(stamp);
  fill(wrench_msg_.wrench(), out_.wrench_S);
  wrench_writer_->publish(wrench_msg_);
  if (out_.world_valid) {
    world_msg_.header().stamp(stamp);
    fill(world_msg_.wrench(), out_.wrench_W);
    world_writer_->publish(world_msg_);
  }
  status_msg_.header().stamp(stamp);
  status_msg_.saturated() = out_.saturated;
  status_msg_.any_saturated(out_.any_saturated);
  status_msg_.settled(out_.settled);
  status_msg_.gravity_compensated(out_.gravity_compensated);
  status_msg_.tared(out_.tared);
  status_msg_.tare_pending(out_.tare_pending);
  status_msg_.bias_S() = out_.bias_S;
  status_msg_.pose_age(out_.pose_age);
  status_msg_.rejected_samples(out_.rejected_samples + static_cast<std::uint32_t>(flood_guard_.flood_dropped()));
  status_writer_->publish(status_msg_);

  if (out_.any_saturated && !was_saturated_) {
    ctx_.log().warn("F/T saturated (Fx Fy Fz Tx Ty Tz: {} {} {} {} {} {}): readings are clipped",
                    out_.saturated[0], out_.saturated[1], out_.saturated[2], out_.saturated[3],
                    out_.saturated[4], out_.saturated[5]);
  }
  was_saturated_ = out_.any_saturated;
  if (out_.settled && !was_settled_) ctx_.log().info("filters settled");
  was_settled_ = out_.settled;
  if (!out_.world_valid && processor_.config().gravity_compensation && !warned_no_pose_) {
    warned_no_pose_ = true;
    ctx_.log().warn("no {} yet: ft/wrench still carries the gripper weight, ft/wrench_world waits",
                    pose_reader_->topic());
  }
}

}  // namespace ajar::ft_sensor
