// The arm's kinematic and dynamic model as a KDL chain, built from ajar.config.RobotModel
// (idl/config/robot.proto, e.g. deployments/robots/iiwa14.pbtxt), the same file the emulated
// world builds its MJCF from, so controller and world agree by construction.
//
// Chain, root = robot frame B (on the floor, x forward, y left, z up; the world frame W is B at
// start, or X_WB from the mobile base's odometry):
//   base      fixed  Frame(RPY(base_rpy), base_xyz)
//   per joint fixed  Frame(RPY(origin_rpy), origin_xyz)   to the joint frame (R = Rz Ry Rx)
//             revolute about `axis` (joint frame), carrying the link inertia (link frame)
//   sensor    fixed  flange -> F/T sensor frame S
//   gripper   fixed  the gripper body inertia (a payload in S)
//   tcp       fixed  TCP frame G at gripper.tcp_xyz in S (same orientation as S)
// Units SI. Not thread-safe (KDL solvers keep scratch state): one RobotChain per thread.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "config/robot.pb.h"

namespace KDL {
class ChainFkSolverPos_recursive;
class ChainIdSolver_RNE;
class ChainJntToJacSolver;
}  // namespace KDL

namespace ajar::arm {

/// A robot model that cannot be turned into a chain: the message names the model, the joint and
/// the field, and says what to fix.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct JointLimits {
  Eigen::VectorXd lower;         // [rad]
  Eigen::VectorXd upper;         // [rad]
  Eigen::VectorXd max_velocity;  // [rad/s]
  Eigen::VectorXd max_torque;    // [N m]
};

class RobotChain {
 public:
  /// Standard gravity in B (z up) [m/s^2].
  static constexpr double kGravity = 9.81;

  /// Throws ModelError on a malformed model (missing or wrong-sized fields, lower >= upper, ...).
  explicit RobotChain(const ajar::config::RobotModel& model);
  ~RobotChain();
  RobotChain(const RobotChain&) = delete;
  RobotChain& operator=(const RobotChain&) = delete;

  std::size_t joint_count() const { return joint_names_.size(); }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  const JointLimits& limits() const { return limits_; }
  const std::string& name() const { return name_; }
  bool has_base() const { return has_base_; }
  /// Chain from B to the TCP G (what the IK solves on).
  const KDL::Chain& chain() const { return chain_; }

  /// X_BG: TCP pose in B.
  KDL::Frame tcp_pose(const Eigen::VectorXd& q);
  /// X_BS: F/T sensor frame in B.
  KDL::Frame sensor_pose(const Eigen::VectorXd& q);
  /// Joint torques [N m] that hold the arm (with the gripper payload) static against gravity:
  /// the G(q) of M(q) qdd + C qd + G(q) = tau, i.e. -g(q) in seed 001's eq. (1).
  void gravity_torque(const Eigen::VectorXd& q, Eigen::VectorXd& tau_hold);
  /// Geometric Jacobian of G (reference point the TCP, expressed in B), 6 x n.
  void jacobian(const Eigen::VectorXd& q, Eigen::MatrixXd& J);

 private:
  void to_jnt(const Eigen::VectorXd& q);

  std::string name_;
  bool has_base_ = false;
  std::vector<std::string> joint_names_;
  JointLimits limits_;
  KDL::Chain chain_;
  unsigned int sensor_segment_count_ = 0;  // segments from the root through the sensor frame
  KDL::JntArray q_, zero_, torque_;
  KDL::Jacobian jac_;
  std::vector<KDL::Wrench> no_wrench_;  // no external wrench on any segment
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk_;
  std::unique_ptr<KDL::ChainIdSolver_RNE> id_;
  std::unique_ptr<KDL::ChainJntToJacSolver> jac_solver_;
};

/// Rotation angle [rad] of R_a^T R_b (0 when equal).
double rotation_distance(const KDL::Rotation& a, const KDL::Rotation& b);

}  // namespace ajar::arm
