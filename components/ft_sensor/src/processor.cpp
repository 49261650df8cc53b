#include "ajar/ft_sensor/processor.hpp"

#include <cmath>

namespace ajar::ft_sensor {

FtProcessor::FtProcessor(const FtConfig& config)
    : config_(config),
      filter_(config.median_window, config.average_window),
      R_GS_(config.q_GS.normalized().toRotationMatrix()) {
  tare_pending_ = config_.tare_on_start;
}

void FtProcessor::set_gripper_orientation(double t, const Eigen::Quaterniond& q_WG) {
  set_sensor_orientation(t, q_WG.normalized().toRotationMatrix() * R_GS_);
}

void FtProcessor::set_sensor_orientation(double t, const Eigen::Matrix3d& R_WS) {
  R_WS_ = R_WS;
  has_orientation_ = true;
  orientation_time_ = t;
}

void FtProcessor::clear_tare() {
  bias_S_.fill(0.0);
  tared_ = false;
  tare_pending_ = false;
}

bool FtProcessor::process(double t, const Vector6& raw_S, FtOutput& out) {
  for (double v : raw_S) {
    if (!std::isfinite(v)) {
      ++rejected_;
      last_rejection_ = Rejection::kNotFinite;
      return false;
    }
  }
  if (has_last_t_ && t < last_t_) {
    if (last_t_ - t <= kSourceRestartS) {
      // Out of order: a filter fed samples in the wrong order, and consumers fed stamps going
      // back, would both be wrong; the last good output stands.
      ++rejected_;
      last_rejection_ = Rejection::kStampBack;
      return false;
    }
    ++source_restarts_;
  }
  has_last_t_ = true;
  last_t_ = t;
  last_rejection_ = Rejection::kNone;
  const auto span = static_cast<std::uint32_t>(filter_.span());
  bool any = false;
  for (std::size_t a = 0; a < 6; ++a) {
    if (std::fabs(raw_S[a]) >= config_.range[a]) {
      saturation_hold_[a] = span;
    } else if (saturation_hold_[a] > 0) {
      --saturation_hold_[a];
    }
    out.saturated[a] = saturation_hold_[a] > 0;
    any = any || out.saturated[a];
  }
  out.any_saturated = any;

  const Vector6 filtered = filter_.push(raw_S);
  out.settled = filter_.settled();

  const bool compensate = config_.gravity_compensation && has_orientation_;
  Vector6 weight{};
  if (compensate) weight = gravity_wrench_S(config_.load, R_WS_);

  const bool orientation_ready = has_orientation_ || !config_.gravity_compensation;
  if (tare_pending_ && out.settled && orientation_ready) {
    for (std::size_t a = 0; a < 6; ++a) bias_S_[a] = filtered[a] - weight[a];
    tared_ = true;
    tare_pending_ = false;
  }

  for (std::size_t a = 0; a < 6; ++a) out.wrench_S[a] = filtered[a] - weight[a] - bias_S_[a];
  out.world_valid = has_orientation_;
  if (has_orientation_) {
    out.wrench_W = rotate_to_world(out.wrench_S, R_WS_);
  } else {
    out.wrench_W.fill(0.0);
  }
  out.gravity_compensated = compensate;
  out.tared = tared_;
  out.tare_pending = tare_pending_;
  out.bias_S = bias_S_;
  out.pose_age = has_orientation_ ? t - orientation_time_ : 0.0;
  out.rejected_samples = rejected_;
  return true;
}

}  // namespace ajar::ft_sensor
