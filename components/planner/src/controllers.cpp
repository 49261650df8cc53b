#include "ajar/planner/controllers.hpp"

#include <algorithm>
#include <cmath>

namespace ajar::planner {

Eigen::Vector3d torque_about_tcp(const WrenchView& w, const Pose& X_WG, double ft_to_tcp) {
  // tau_TCP = tau_S - (p_TCP - p_S) x F, with p_TCP - p_S = ft_to_tcp * z_G.
  const Eigen::Vector3d r = ft_to_tcp * X_WG.linear().col(2);
  return w.torque_W - r.cross(w.force_W);
}

Eigen::Vector3d project_normal_to_axis(const Eigen::Vector3d& force, const Eigen::Vector3d& axis) {
  return axis.cross(force).cross(axis);
}

Eigen::Vector3d tactile_rotation_G(const TactileView& t, const Eigen::Vector3d& signs) {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  if (t.pair_valid) {
    r.x() = signs.x() * t.rho;
    r.z() = signs.z() * t.phi;
  }
  if (t.theta_valid) r.y() = signs.y() * t.theta;
  return r;
}

Eigen::Matrix3d orthonormalized(const Eigen::Matrix3d& R) {
  // Gram-Schmidt from z (the approach axis, the one operations aim), then y (finger A).
  const Eigen::Vector3d z = R.col(2).normalized();
  Eigen::Vector3d y = R.col(1) - R.col(1).dot(z) * z;
  y = y.norm() > 1e-9 ? Eigen::Vector3d(y.normalized()) : z.unitOrthogonal();
  Eigen::Matrix3d out;
  out.col(0) = y.cross(z);
  out.col(1) = y;
  out.col(2) = z;
  return out;
}

Pose rotate_in_world(const Pose& X, const Eigen::Vector3d& omega_W) {
  Pose out = X;
  const double a = omega_W.norm();
  if (a > 1e-12) out.linear() = Eigen::AngleAxisd(a, omega_W / a).toRotationMatrix() * X.linear();
  return out;
}

Pose rotate_about_axis(const Pose& X, const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                       double angle) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  Pose out = X;
  out.translation() = point + R * (X.translation() - point);
  out.linear() = R * X.linear();
  return out;
}

double turn_about(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R1, const Eigen::Vector3d& axis) {
  const Eigen::AngleAxisd aa(R1 * R0.transpose());
  return aa.angle() * aa.axis().dot(axis.normalized());
}

double rotation_angle(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R1) {
  return Eigen::AngleAxisd(R0.transpose() * R1).angle();
}

Eigen::Matrix3d gripper_orientation(const Eigen::Vector3d& approach, const Eigen::Vector3d& up_hint) {
  const Eigen::Vector3d z = approach.normalized();
  Eigen::Vector3d y = up_hint - up_hint.dot(z) * z;
  if (y.norm() < 1e-6) {
    // Approach parallel to the hint: any y normal to z.
    y = z.unitOrthogonal();
  }
  y.normalize();
  Eigen::Matrix3d R;
  R.col(0) = y.cross(z);
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

Eigen::Vector3d compliant_correction(const Eigen::Vector3d& f_W, double gain, double dt) {
  Eigen::Vector3d dx = gain * f_W * dt;
  const double max_lin = 0.1 * dt;
  if (dx.norm() > max_lin) dx *= max_lin / dx.norm();
  return dx;
}

Eigen::Vector3d base_follow_velocity(const Eigen::Vector3d& wrist_W, const Eigen::Vector3d& shoulder_W,
                                     double min_distance, double max_distance, double gain, double max_speed) {
  const double distance = (wrist_W - shoulder_W).norm();
  Eigen::Vector3d towards_wrist = wrist_W - shoulder_W;
  towards_wrist.z() = 0.0;
  if (towards_wrist.norm() < 1e-3) return Eigen::Vector3d::Zero();
  // Signed: < 0 backs away, > 0 comes closer.
  const double outside = distance < min_distance ? distance - min_distance
                         : distance > max_distance ? distance - max_distance : 0.0;
  const double speed = std::clamp(gain * outside, -max_speed, max_speed);
  return towards_wrist.normalized() * speed;
}

bool step_towards(Pose& X, const Pose& target, double v, double w, double dt, double tol_pos,
                  double tol_rot) {
  Eigen::Vector3d d = target.translation() - X.translation();
  const double dist = d.norm();
  const double max_step = v * dt;
  if (dist > max_step) X.translation() += d / dist * max_step;
  else X.translation() = target.translation();
  // Both rotations as unit quaternions: Eigen's matrix-to-quaternion conversion assumes an
  // orthonormal matrix, and fed back step after step its error grew about 3x per step (seen: a
  // 90-degree turn of the fingers for an upright pull handle sent the arm quaternions 9 % off unit
  // within a second, which it rightly refused, and the grasp never arrived).
  const Eigen::Quaterniond q0 = Eigen::Quaterniond(orthonormalized(X.linear())).normalized();
  const Eigen::Quaterniond q1 = Eigen::Quaterniond(orthonormalized(target.linear())).normalized();
  const double ang = q0.angularDistance(q1);
  const double max_rot = w * dt;
  if (ang > max_rot) X.linear() = q0.slerp(max_rot / ang, q1).normalized().toRotationMatrix();
  else X.linear() = q1.toRotationMatrix();
  return dist <= max_step + tol_pos && ang <= max_rot + tol_rot;
}

Pose PullController::update(const Pose& ep, const Pose& X_WG,
                            const std::optional<WrenchView>& wrench,
                            const std::optional<TactileView>& tactile, Strategy strategy,
                            double dt, double speed) {
  const Eigen::Matrix3d R = ep.linear();
  const Eigen::Vector3d z = R.col(2), y = R.col(1);
  const bool use_ft = wrench && strategy != Strategy::kTactileOnly;
  const bool tactile_contact = tactile && (tactile->pair_valid || tactile->theta_valid);
  const bool use_tactile = tactile_contact && strategy != Strategy::kFtOnly;

  dx_ft.setZero(); dx_tactile.setZero(); dtheta_ft.setZero(); dtheta_tactile.setZero();
  if (use_ft) {
    const Eigen::Vector3d tau = torque_about_tcp(*wrench, X_WG, s_.ft_to_tcp);
    torque_integral_ += tau * dt;
    // Anti-windup: the integral never asks for more than the proportional part of 5 N m would.
    const double cap = 5.0 * s_.ft_reset_time;
    for (int i = 0; i < 3; ++i) torque_integral_[i] = std::clamp(torque_integral_[i], -cap, cap);
    dtheta_ft = s_.ft_orientation_gain * (tau + torque_integral_ / s_.ft_reset_time) * dt;
    dx_ft = s_.ft_position_gain * project_normal_to_axis(wrench->force_W, z) * dt;
  }
  if (use_tactile) {
    dtheta_tactile = R * (s_.tactile_orientation_gain * tactile_rotation_G(*tactile, s_.tactile_signs)) * dt;
    dx_tactile = s_.tactile_position_gain * tactile->force_difference * y * dt;
  }
  auto fuse = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) -> Eigen::Vector3d {
    if (use_ft && use_tactile) return 0.5 * (a + b);
    return use_ft ? a : b;  // b is zero when neither is used
  };
  Eigen::Vector3d dtheta = fuse(dtheta_ft, dtheta_tactile);
  if (hold_turn_) dtheta -= dtheta.dot(z) * z;
  // A door's hinge is vertical and a drawer runs level: the handle never pitches, so no
  // correction tilts the approach axis out of the horizontal (the rotation about the horizontal
  // axis normal to z_G). Left to the loops, the default lever door's spring torque was integrated
  // into a 45-degree upward tilt: the pull, along -z_G, then dragged the lever down to its stop
  // and the door's angle from the handle's path read 8 degrees at 32 (48 N).
  const Eigen::Vector3d pitch_axis = Eigen::Vector3d::UnitZ().cross(z);
  if (pitch_axis.norm() > 0.2) {
    const Eigen::Vector3d h = pitch_axis.normalized();
    dtheta -= dtheta.dot(h) * h;
  }
  Eigen::Vector3d dx = fuse(dx_ft, dx_tactile);
  // Safety caps: 0.5 rad/s and 0.1 m/s of correction.
  const double max_rot = 0.5 * dt, max_lin = 0.1 * dt;
  if (dtheta.norm() > max_rot) dtheta *= max_rot / dtheta.norm();
  if (dx.norm() > max_lin) dx *= max_lin / dx.norm();

  Pose out = rotate_in_world(ep, dtheta);
  // Yaw and roll composed still tilt z_G a little (second order): give it back ep's tilt. A
  // positive turn about up x z lowers z.
  const Eigen::Vector3d z1 = out.linear().col(2);
  const Eigen::Vector3d level_axis = Eigen::Vector3d::UnitZ().cross(z1);
  if (pitch_axis.norm() > 0.2 && level_axis.norm() > 0.2) {
    const double tilt_now = std::asin(std::clamp(z1.z(), -1.0, 1.0));
    const double tilt_was = std::asin(std::clamp(z.z(), -1.0, 1.0));
    out = rotate_in_world(out, (tilt_now - tilt_was) * level_axis.normalized());
  }
  out.translation() += dx;
  out.translation() -= speed * dt * out.linear().col(2);
  return out;
}

}  // namespace ajar::planner
