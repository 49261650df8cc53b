// Joint-space equilibrium point control (seed 001, section VI-A, eq. 1), with the safety limits.
//
//   tau = G(q) + alpha * (-Kp (q - q_eq) - Kd qdot)
//
// Sign convention: tau is the joint torque to APPLY (what hw/arm/torque_cmd carries, MuJoCo's
// actuator force). G(q) is the holding torque of RobotChain::gravity_torque (KDL's inverse
// dynamics at rest), so +G(q) cancels gravity; seed 001 writes the same term as -g(q), g being
// the torque gravity exerts. Kp, Kd diagonal [N m/rad], [N m s/rad]; alpha the stiffness scale.
//
// Limits, in this order:
//  - velocity: on a joint moving faster than max_velocity, the spring term is dropped when it
//    would speed the joint up further (damping and gravity compensation stay);
//  - torque: each joint's total is clipped to +-max_torque.
// Position limits are the caller's: q_eq is kept inside them (EquilibriumTracker).
#pragma once

#include <Eigen/Core>

#include "ajar/arm/robot_chain.hpp"

namespace ajar::arm {

struct EpcGains {
  Eigen::VectorXd kp;  // [N m/rad]
  Eigen::VectorXd kd;  // [N m s/rad]
};

/// What the limits did on the last step (for diagnostics and tests).
struct EpcLimitFlags {
  int torque_clipped = 0;    // joints clipped to max_torque
  int velocity_guarded = 0;  // joints whose spring term was dropped for overspeed
};

class EpcLaw {
 public:
  /// Throws std::invalid_argument when the gain sizes differ from the limits' or a gain is < 0.
  EpcLaw(EpcGains gains, JointLimits limits);

  /// tau = G + alpha (-Kp (q - q_eq) - Kd qdot), limited. All vectors have joint_count() values.
  EpcLimitFlags compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                        const Eigen::VectorXd& q_eq, double alpha,
                        const Eigen::VectorXd& gravity_hold, Eigen::VectorXd& tau) const;

  const EpcGains& gains() const { return gains_; }
  const JointLimits& limits() const { return limits_; }

 private:
  EpcGains gains_;
  JointLimits limits_;
};

}  // namespace ajar::arm
