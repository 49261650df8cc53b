#include "ajar/arm/robot_chain.hpp"

#include <cmath>
#include <sstream>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>

namespace ajar::arm {
namespace {

using google::protobuf::RepeatedField;

/// A 3-vector field: empty means zero (proto3 has no presence for repeated fields).
KDL::Vector vec3(const RepeatedField<double>& f, const std::string& where) {
  if (f.empty()) return KDL::Vector::Zero();
  if (f.size() != 3) {
    std::ostringstream os;
    os << where << " must have 3 values, got " << f.size() << " (fix the robot .pbtxt)";
    throw ModelError(os.str());
  }
  for (double v : f) {
    if (!std::isfinite(v)) throw ModelError(where + " has a non-finite value (fix the robot .pbtxt)");
  }
  return KDL::Vector(f[0], f[1], f[2]);
}

KDL::Frame frame(const RepeatedField<double>& xyz, const RepeatedField<double>& rpy,
                 const std::string& where) {
  const KDL::Vector r = vec3(rpy, where + "_rpy");
  // KDL's RPY is fixed-axis roll about X, pitch about Y, yaw about Z: R = Rz(yaw) Ry(pitch) Rx(roll).
  return KDL::Frame(KDL::Rotation::RPY(r.x(), r.y(), r.z()), vec3(xyz, where + "_xyz"));
}

KDL::RigidBodyInertia inertia(const ajar::config::Inertial& in, const std::string& where) {
  if (!(in.mass() >= 0.0) || !std::isfinite(in.mass())) {
    throw ModelError(where + ".mass must be >= 0 [kg] (fix the robot .pbtxt)");
  }
  const KDL::Vector com = vec3(in.com(), where + ".com");
  double I[6] = {0, 0, 0, 0, 0, 0};
  if (!in.inertia().empty()) {
    if (in.inertia().size() != 6) {
      std::ostringstream os;
      os << where << ".inertia must have 6 values (ixx iyy izz ixy ixz iyz), got "
         << in.inertia().size() << " (fix the robot .pbtxt)";
      throw ModelError(os.str());
    }
    for (int i = 0; i < 6; ++i) I[i] = in.inertia(i);
    if (I[0] < 0 || I[1] < 0 || I[2] < 0) {
      throw ModelError(where + ".inertia has a negative diagonal (fix the robot .pbtxt)");
    }
  }
  // KDL wants the rotational inertia about the COM, as robot.proto states it.
  return KDL::RigidBodyInertia(in.mass(), com, KDL::RotationalInertia(I[0], I[1], I[2], I[3], I[4], I[5]));
}

}  // namespace

double rotation_distance(const KDL::Rotation& a, const KDL::Rotation& b) {
  KDL::Vector axis;
  return (a.Inverse() * b).GetRotAngle(axis);
}

RobotChain::RobotChain(const ajar::config::RobotModel& model) : name_(model.name()) {
  const std::string m = "robot model '" + model.name() + "'";
  if (model.joints().empty()) throw ModelError(m + " has no joints (add `joints { ... }` entries)");
  has_base_ = model.has_base();

  chain_.addSegment(KDL::Segment("base", KDL::Joint("base_fixed", KDL::Joint::None),
                                 frame(model.base_xyz(), model.base_rpy(), m + ": base")));
  const int n = model.joints_size();
  limits_.lower.resize(n);
  limits_.upper.resize(n);
  limits_.max_velocity.resize(n);
  limits_.max_torque.resize(n);
  for (int i = 0; i < n; ++i) {
    const auto& j = model.joints(i);
    std::ostringstream w;
    w << m << ": joint " << i + 1 << " '" << j.name() << "'";
    const std::string where = w.str();
    if (j.name().empty()) throw ModelError(where + " has no name (joint_states needs one)");
    if (j.axis().size() != 3) throw ModelError(where + ": axis must have 3 values (fix the robot .pbtxt)");
    KDL::Vector axis = vec3(j.axis(), where + ": axis");
    const double norm = axis.Norm();
    if (norm < 1e-9) throw ModelError(where + ": axis is zero (give a unit vector)");
    if (std::abs(norm - 1.0) > 1e-3) throw ModelError(where + ": axis is not a unit vector (normalise it)");
    axis = axis / norm;
    if (!(j.lower() < j.upper())) throw ModelError(where + ": lower must be < upper [rad]");
    if (!(j.max_velocity() > 0)) throw ModelError(where + ": max_velocity must be > 0 [rad/s]");
    if (!(j.max_torque() > 0)) throw ModelError(where + ": max_torque must be > 0 [N m]");
    limits_.lower[i] = j.lower();
    limits_.upper[i] = j.upper();
    limits_.max_velocity[i] = j.max_velocity();
    limits_.max_torque[i] = j.max_torque();
    joint_names_.push_back(j.name());

    // Fixed placement of the joint frame, then the revolute joint whose tip is the link frame,
    // so the link inertia (given in the link frame) sits on the moving segment.
    chain_.addSegment(KDL::Segment(j.name() + "_origin", KDL::Joint(j.name() + "_origin", KDL::Joint::None),
                                   frame(j.origin_xyz(), j.origin_rpy(), where + ": origin")));
    chain_.addSegment(KDL::Segment(j.name() + "_link",
                                   KDL::Joint(j.name(), KDL::Vector::Zero(), axis, KDL::Joint::RotAxis),
                                   KDL::Frame::Identity(), inertia(j.link(), where + ": link")));
  }
  chain_.addSegment(KDL::Segment("sensor", KDL::Joint("sensor_fixed", KDL::Joint::None),
                                 frame(model.flange_to_sensor_xyz(), model.flange_to_sensor_rpy(),
                                       m + ": flange_to_sensor")));
  sensor_segment_count_ = chain_.getNrOfSegments();
  chain_.addSegment(KDL::Segment("gripper", KDL::Joint("gripper_fixed", KDL::Joint::None),
                                 KDL::Frame::Identity(), inertia(model.gripper().body(), m + ": gripper.body")));
  const auto& tcp = model.gripper().tcp_xyz();
  if (tcp.size() != 3) throw ModelError(m + ": gripper.tcp_xyz must have 3 values (fix the robot .pbtxt)");
  chain_.addSegment(KDL::Segment("tcp", KDL::Joint("tcp_fixed", KDL::Joint::None),
                                 KDL::Frame(vec3(tcp, m + ": gripper.tcp_xyz"))));

  q_.resize(n);
  zero_.resize(n);
  torque_.resize(n);
  jac_.resize(n);
  no_wrench_.assign(chain_.getNrOfSegments(), KDL::Wrench::Zero());
  fk_ = std::make_unique<KDL::ChainFkSolverPos_recursive>(chain_);
  id_ = std::make_unique<KDL::ChainIdSolver_RNE>(chain_, KDL::Vector(0, 0, -kGravity));
  jac_solver_ = std::make_unique<KDL::ChainJntToJacSolver>(chain_);
}

RobotChain::~RobotChain() = default;

void RobotChain::to_jnt(const Eigen::VectorXd& q) {
  if (q.size() != static_cast<Eigen::Index>(joint_count())) {
    std::ostringstream os;
    os << "robot '" << name_ << "': joint vector has " << q.size() << " values, the model has "
       << joint_count() << " joints";
    throw std::invalid_argument(os.str());
  }
  q_.data = q;
}

KDL::Frame RobotChain::tcp_pose(const Eigen::VectorXd& q) {
  to_jnt(q);
  KDL::Frame X;
  fk_->JntToCart(q_, X);
  return X;
}

KDL::Frame RobotChain::sensor_pose(const Eigen::VectorXd& q) {
  to_jnt(q);
  KDL::Frame X;
  fk_->JntToCart(q_, X, static_cast<int>(sensor_segment_count_));
  return X;
}

void RobotChain::gravity_torque(const Eigen::VectorXd& q, Eigen::VectorXd& tau_hold) {
  to_jnt(q);
  id_->CartToJnt(q_, zero_, zero_, no_wrench_, torque_);
  tau_hold = torque_.data;
}

void RobotChain::jacobian(const Eigen::VectorXd& q, Eigen::MatrixXd& J) {
  to_jnt(q);
  jac_solver_->JntToJac(q_, jac_);
  J = jac_.data;
}

}  // namespace ajar::arm
