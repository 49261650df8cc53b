// The joint equilibrium q_eq the EPC law pulls toward, moved a bounded step per control step so
// there is never a jump: toward the latest IK target over the IK period (a straight line in
// joint space, all joints arriving together), capped at max_joint_step [rad] and at
// velocity_fraction * max_velocity * period per joint, and always inside the joint limits shrunk
// by limit_margin. Also ramps the stiffness scale alpha at alpha_rate [1/s].
// Times in seconds; the caller passes the control period of each step.
#pragma once

#include <Eigen/Core>

namespace ajar::arm {

struct TrackerSettings {
  Eigen::VectorXd lower, upper;     // [rad] joint limits
  Eigen::VectorXd max_velocity;     // [rad/s]
  double limit_margin = 0.02;       // [rad]
  double max_joint_step = 0.001;    // [rad] per control step
  double velocity_fraction = 0.8;   // of max_velocity that q_eq may move at
  double alpha_rate = 2.0;          // [1/s] largest change of alpha per second
};

class EquilibriumTracker {
 public:
  explicit EquilibriumTracker(TrackerSettings settings);

  bool started() const { return started_; }
  /// q_eq = target = measured q (clamped inside the limits): the arm holds where it is.
  void start(const Eigen::VectorXd& q_measured, double alpha);
  void stop() { started_ = false; }
  /// Move q_eq to `target` (clamped inside the limits) in `duration` seconds, or as fast as the
  /// step limits allow when duration <= 0.
  void set_target(const Eigen::VectorXd& target, double duration);
  void set_alpha_target(double alpha) { alpha_target_ = alpha; }
  /// Advances q_eq and alpha by one control step of `period` seconds.
  void step(double period);

  const Eigen::VectorXd& q_eq() const { return q_eq_; }
  const Eigen::VectorXd& target() const { return target_; }
  double alpha() const { return alpha_; }
  bool at_target() const { return q_eq_ == target_; }
  Eigen::VectorXd clamp_inside(const Eigen::VectorXd& q) const;
  const TrackerSettings& settings() const { return settings_; }

 private:
  TrackerSettings settings_;
  Eigen::VectorXd inner_lower_, inner_upper_;
  bool started_ = false;
  Eigen::VectorXd q_eq_, target_, rate_;  // rate_ [rad/s], zero size = as fast as allowed
  double alpha_ = 1.0, alpha_target_ = 1.0;
};

}  // namespace ajar::arm
