// A minimal rigid-body arm for closed-loop unit tests: KDL forward dynamics (articulated RNE) of
// the same robot model, semi-implicit Euler at the control period, with the model's joint
// damping and joint-limit stops. A stand-in for the MuJoCo world where only the controller's
// stability and tracking are under test.
#pragma once

#include <kdl/chainfdsolver_recursive_newton_euler.hpp>

#include "ajar/arm/robot_chain.hpp"

namespace ajar::arm::test {

class KdlSimArm {
 public:
  KdlSimArm(const ajar::config::RobotModel& model, const Eigen::VectorXd& q0)
      : robot_(model), fd_(robot_.chain(), KDL::Vector(0, 0, -RobotChain::kGravity)) {
    const int n = model.joints_size();
    q_ = KDL::JntArray(n);
    qd_ = KDL::JntArray(n);
    qdd_ = KDL::JntArray(n);
    tau_ = KDL::JntArray(n);
    q_.data = q0;
    damping_.resize(n);
    for (int i = 0; i < n; ++i) damping_[i] = model.joints(i).damping();
    wrenches_.assign(robot_.chain().getNrOfSegments(), KDL::Wrench::Zero());
  }
  /// One step of `dt` seconds under the applied joint torques `tau` [N m] (no external wrench).
  void step(const Eigen::VectorXd& tau, double dt) {
    tau_.data = tau - damping_.cwiseProduct(qd_.data);
    fd_.CartToJnt(q_, qd_, tau_, wrenches_, qdd_);
    qd_.data += dt * qdd_.data;
    q_.data += dt * qd_.data;
    const auto& l = robot_.limits();
    for (int i = 0; i < q_.data.size(); ++i) {
      if (q_(i) < l.lower[i] || q_(i) > l.upper[i]) {
        q_(i) = std::clamp(q_(i), l.lower[i], l.upper[i]);
        qd_(i) = 0;
      }
    }
  }
  Eigen::VectorXd q() const { return q_.data; }
  Eigen::VectorXd qdot() const { return qd_.data; }
  RobotChain& robot() { return robot_; }

 private:
  RobotChain robot_;
  KDL::ChainFdSolver_RNE fd_;
  KDL::JntArray q_, qd_, qdd_, tau_;
  Eigen::VectorXd damping_;
  std::vector<KDL::Wrench> wrenches_;
};

}  // namespace ajar::arm::test
