#include "ajar/arm/equilibrium_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace ajar::arm {

EquilibriumTracker::EquilibriumTracker(TrackerSettings settings) : settings_(std::move(settings)) {
  inner_lower_ = settings_.lower.array() + settings_.limit_margin;
  inner_upper_ = settings_.upper.array() - settings_.limit_margin;
  for (Eigen::Index i = 0; i < inner_lower_.size(); ++i) {
    if (inner_lower_[i] > inner_upper_[i]) {
      inner_lower_[i] = inner_upper_[i] = 0.5 * (settings_.lower[i] + settings_.upper[i]);
    }
  }
}

Eigen::VectorXd EquilibriumTracker::clamp_inside(const Eigen::VectorXd& q) const {
  return q.cwiseMax(inner_lower_).cwiseMin(inner_upper_);
}

void EquilibriumTracker::start(const Eigen::VectorXd& q_measured, double alpha) {
  q_eq_ = clamp_inside(q_measured);
  target_ = q_eq_;
  rate_.resize(0);
  alpha_ = alpha_target_ = alpha;
  started_ = true;
}

void EquilibriumTracker::set_target(const Eigen::VectorXd& target, double duration) {
  target_ = clamp_inside(target);
  if (duration > 0) {
    rate_ = (target_ - q_eq_) / duration;
  } else {
    rate_.resize(0);
  }
}

void EquilibriumTracker::step(double period) {
  if (!started_) return;
  period = std::max(period, 0.0);
  // Alpha: a bounded ramp, so a new stiffness scale is not a torque step.
  const double da = settings_.alpha_rate * period;
  alpha_ += std::clamp(alpha_target_ - alpha_, -da, da);

  const Eigen::VectorXd remaining = target_ - q_eq_;
  if (remaining.cwiseAbs().maxCoeff() <= 0.0) return;
  Eigen::VectorXd delta = rate_.size() == remaining.size() ? Eigen::VectorXd(rate_ * period) : remaining;
  // Never past the target.
  for (Eigen::Index i = 0; i < delta.size(); ++i) {
    if (std::abs(delta[i]) > std::abs(remaining[i]) || delta[i] * remaining[i] < 0) delta[i] = remaining[i];
  }
  // One common scale keeps the joint-space direction (all joints arrive together).
  double scale = 1.0;
  for (Eigen::Index i = 0; i < delta.size(); ++i) {
    const double cap = std::min(settings_.max_joint_step,
                                settings_.velocity_fraction * settings_.max_velocity[i] * period);
    const double d = std::abs(delta[i]);
    if (d > cap) scale = std::min(scale, cap / d);
  }
  delta *= scale;
  q_eq_ = clamp_inside(q_eq_ + delta);
  // Snap when within rounding of the target.
  if ((target_ - q_eq_).cwiseAbs().maxCoeff() < 1e-12) q_eq_ = target_;
}

}  // namespace ajar::arm
