// Seed 000 VII-B/C: the model-free pulling controller. Each step the equilibrium point moves back
// along -z_G, and perpendicular corrections come from two sensors, averaged (fused) or alone:
//   orientation  F/T: PI on the torque about the TCP (tau_des = 0), integrated to an angle step;
//                tactile: P on (rho, theta, phi) from the pads (eq. 9-11), desired 0;
//   position     F/T: P on the force projected into the plane normal to z_G (eq. 12);
//                tactile: P on the opposing pads' force difference, along y_G.
// Both corrections comply: the gripper moves and turns the way the handle pushes and turns it,
// but never pitches: the approach axis keeps its tilt from the horizontal (a door turns about a
// vertical hinge, a drawer runs level).
#pragma once

#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "ajar/planner/settings.hpp"
#include "ajar/planner/types.hpp"

namespace ajar::planner {

// Torque about the TCP from a wrench about the sensor origin (ft_to_tcp behind the TCP on z_G).
Eigen::Vector3d torque_about_tcp(const WrenchView& w, const Pose& X_WG, double ft_to_tcp);

// eq. 12: F_act = (x_TCP x F) x x_TCP, the part of F normal to the TCP axis.
Eigen::Vector3d project_normal_to_axis(const Eigen::Vector3d& force, const Eigen::Vector3d& axis);

// Tactile rotation of the handle relative to the gripper, as a rotation vector in G [rad].
Eigen::Vector3d tactile_rotation_G(const TactileView& t, const Eigen::Vector3d& signs);

class PullController {
 public:
  explicit PullController(const PlannerSettings& s) : s_(s) {}
  void reset() { torque_integral_.setZero(); }
  // A turned knob is held turned: no correction about the approach axis z_G, the axis it turned
  // about (else the loops give way to its spring and it latches again: seen on
  // a knob turned 60 degrees, back to 52 and latched half a second into the pull).
  void hold_turn(bool hold) { hold_turn_ = hold; }
  // New equilibrium point: `ep` moved by speed * dt along its -z_G (speed > 0 pulls towards the
  // robot, < 0 pushes into the door, 0 holds), plus the corrections of `strategy`. X_WG: measured
  // gripper. [m/s]
  Pose update(const Pose& ep, const Pose& X_WG, const std::optional<WrenchView>& wrench,
              const std::optional<TactileView>& tactile, Strategy strategy, double dt, double speed);

  // Last contributions, for diagnostics and tests [m], [rad] in W.
  Eigen::Vector3d dx_ft = Eigen::Vector3d::Zero(), dx_tactile = Eigen::Vector3d::Zero();
  Eigen::Vector3d dtheta_ft = Eigen::Vector3d::Zero(), dtheta_tactile = Eigen::Vector3d::Zero();

 private:
  const PlannerSettings& s_;
  Eigen::Vector3d torque_integral_ = Eigen::Vector3d::Zero();
  bool hold_turn_ = false;
};
// Signed angle [rad] the orientation R1 turned from R0 about the unit `axis` (the component of
// the relative rotation vector along it).
double turn_about(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R1, const Eigen::Vector3d& axis);

// Rotates `X` by the rotation vector `omega_W` (in W) about its own origin.
Pose rotate_in_world(const Pose& X, const Eigen::Vector3d& omega_W);
// Rotates `X` about the axis (point, unit direction) by `angle` [rad] (position and orientation).
Pose rotate_about_axis(const Pose& X, const Eigen::Vector3d& point, const Eigen::Vector3d& axis,
                       double angle);
// Angle of the relative rotation between two orientations [rad].
double rotation_angle(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R1);
// A gripper orientation with z_G = approach and y_G (finger A) as close to `up_hint` as possible.
Eigen::Matrix3d gripper_orientation(const Eigen::Vector3d& approach, const Eigen::Vector3d& up_hint);
// The rotation nearest R keeping its z axis (and y's side): rounding in rotations composed step
// after step is removed before it grows.
Eigen::Matrix3d orthonormalized(const Eigen::Matrix3d& R);
// The equilibrium point's move [m] that gives way to the force `f_W` [N] on a held handle:
// gain [m/(N s)] times dt, capped at the pull's 0.1 m/s of correction.
Eigen::Vector3d compliant_correction(const Eigen::Vector3d& f_W, double gain, double dt);
// The base velocity [m/s, in W, horizontal] that keeps the wrist between min_distance and
// max_distance [m] from the shoulder: backing away from a wrist too close, coming after one too
// far, at gain [1/s] per metre outside the band, at most max_speed, along the floor line through
// both. Zero inside the band (or with the wrist right above the shoulder).
Eigen::Vector3d base_follow_velocity(const Eigen::Vector3d& wrist_W, const Eigen::Vector3d& shoulder_W,
                                     double min_distance, double max_distance, double gain, double max_speed);
// Moves `X` towards `target` with at most v [m/s] and w [rad/s] for dt; true when reached.
bool step_towards(Pose& X, const Pose& target, double v, double w, double dt,
                  double tol_pos = 1e-4, double tol_rot = 1e-3);

}  // namespace ajar::planner
