#include "ajar/arm/epc_law.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ajar::arm {

EpcLaw::EpcLaw(EpcGains gains, JointLimits limits) : gains_(std::move(gains)), limits_(std::move(limits)) {
  const auto n = limits_.lower.size();
  if (gains_.kp.size() != n || gains_.kd.size() != n) {
    throw std::invalid_argument("arm: kp and kd need one value per joint (" + std::to_string(n) +
                                "), got " + std::to_string(gains_.kp.size()) + " and " +
                                std::to_string(gains_.kd.size()));
  }
  if ((gains_.kp.array() < 0).any() || (gains_.kd.array() < 0).any()) {
    throw std::invalid_argument("arm: kp and kd must be >= 0");
  }
}

EpcLimitFlags EpcLaw::compute(const Eigen::VectorXd& q, const Eigen::VectorXd& qdot,
                              const Eigen::VectorXd& q_eq, double alpha,
                              const Eigen::VectorXd& gravity_hold, Eigen::VectorXd& tau) const {
  EpcLimitFlags flags;
  const auto n = q.size();
  tau.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    double spring = -alpha * gains_.kp[i] * (q[i] - q_eq[i]);
    const double damper = -alpha * gains_.kd[i] * qdot[i];
    // Overspeed: never let the spring push a too-fast joint further along its motion.
    if (std::abs(qdot[i]) > limits_.max_velocity[i] && spring * qdot[i] > 0) {
      spring = 0.0;
      ++flags.velocity_guarded;
    }
    double t = gravity_hold[i] + spring + damper;
    const double lim = limits_.max_torque[i];
    if (t > lim || t < -lim) {
      t = std::clamp(t, -lim, lim);
      ++flags.torque_clipped;
    }
    tau[i] = t;
  }
  return flags;
}

}  // namespace ajar::arm
