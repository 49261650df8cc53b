// Quasi-static worlds for the planner's unit tests: the equilibrium point drags a gripper that is
// either free (it sits at the equilibrium point) or constrained by a handle. Forces are the arm's
// spring K (EP - p) seen from the other side, as the F/T driver reports them (force on the
// gripper). Not physics: just enough geometry for the behaviours to be tested with fixed steps.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "ajar/planner/planner.hpp"

namespace ajar::planner::test {

inline DoorView door_view(HandleType type, const Eigen::Vector3d& grasp) {
  DoorView d;
  d.found = true;
  d.type = type;
  d.normal_W = -Eigen::Vector3d::UnitX();
  d.X_WH.linear().col(0) = Eigen::Vector3d::UnitY();
  d.X_WH.linear().col(1) = Eigen::Vector3d::UnitZ();
  d.X_WH.linear().col(2) = -Eigen::Vector3d::UnitX();
  d.grasp_point_W = grasp;
  d.approach_W = Eigen::Vector3d::UnitX();
  d.tip_left_W = grasp + Eigen::Vector3d(0, 0.05, 0);
  d.tip_right_W = grasp - Eigen::Vector3d(0, 0.05, 0);
  d.knob_center_W = grasp;
  return d;
}

inline Pose start_pose() {
  Pose X = Pose::Identity();
  X.linear() = gripper_orientation(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ());
  X.translation() = Eigen::Vector3d(0.35, 0.0, 1.0);
  return X;
}

// A handle grasped with a parallel gripper, on a hinged door (pull, opens towards the robot) or a
// drawer. The handle is a horizontal bar along y at `handle0`.
class GraspWorld {
 public:
  bool drawer = false;
  bool locked = false;
  bool slippery = false;          // the grasp is lost (Procedure 2 test)
  bool opens_away = false;        // a push door: the handle's arc goes away from the robot
  Eigen::Vector3d handle0{0.70, 0.0, 1.0};
  Eigen::Vector3d hinge{0.70, 0.59, 1.0};  // seed 000's 0.59 m reference door
  double handle_radius = 0.012;
  double K = 1500.0;      // [N/m] arm translational stiffness
  double K_rot = 15.0;    // [N m/rad] handle against gripper rotation
  double resist = 4.0;    // [N] door friction at the handle
  double q = 0.0;         // door angle [rad] or drawer travel [m]
  // The arm's reach: an equilibrium point nearer the robot than this x is held at it (the arm
  // driver keeps the last reachable q_eq), so the gripper stops while the planner pulls on.
  double reach_min_x = -1e9;
  double base_x = 0.0;  // [m] how far the base moved along x: the reach moves with it
  // The elbow's limit: an equilibrium point whose wrist centre (0.331 m behind the TCP along z_G)
  // comes nearer than this to the shoulder (which moves with the base) is held at that distance.
  double min_wrist_distance = 0.0;  // [m]
  Eigen::Vector3d shoulder0{-0.2, 0.0, 0.91};
  double width = 0.09;
  bool force_mode = false;
  bool grasped = false;
  Pose X_WG = start_pose();
  Pose R0 = start_pose();  // gripper orientation when the grasp closed
  double max_force = 0.0;

  Eigen::Vector3d handle(double qq) const {
    if (drawer) return handle0 + qq * Eigen::Vector3d(-1, 0, 0);
    const Eigen::Vector3d r = handle0 - hinge;
    return hinge + Eigen::AngleAxisd((opens_away ? 1.0 : -1.0) * qq, Eigen::Vector3d::UnitZ()) * r;
  }
  Eigen::Vector3d tangent(double qq) const {
    const double e = 1e-5;
    return (handle(qq + e) - handle(qq)).normalized();
  }
  double handle_yaw() const { return drawer ? 0.0 : (opens_away ? q : -q); }

  Inputs step(const Outputs& out, double dt) {
    if (out.gripper) {
      force_mode = out.gripper->mode == GripperCmd::kForce;
      if (!force_mode) width = std::clamp(out.gripper->width, 0.0, 0.1);
      if (!force_mode && width > 2 * handle_radius + 0.01) grasped = false;
    }
    if (out.base) base_x += out.base->vx * dt;
    Pose ep = out.X_WG_eq;
    ep.translation().x() = std::max(ep.translation().x(), reach_min_x + base_x);
    if (min_wrist_distance > 0.0) {
      const Eigen::Vector3d shoulder = shoulder0 + Eigen::Vector3d(base_x, 0.0, 0.0);
      const Eigen::Vector3d back = 0.331 * ep.linear().col(2);
      const Eigen::Vector3d d = ep.translation() - back - shoulder;
      if (d.norm() < min_wrist_distance) ep.translation() = shoulder + min_wrist_distance * d.normalized() + back;
    }
    Inputs in;
    TactileView t;
    WrenchView w;
    if (grasped && !slippery) {
      for (int i = 0; i < 5; ++i) {
        const double f_t = K * (ep.translation() - handle(q)).dot(tangent(q));
        if (!locked && std::abs(f_t) > resist) {
          const double move = (std::abs(f_t) - resist) / K * (f_t > 0 ? 1 : -1);
          q = std::max(0.0, q + (drawer ? move : move / (handle0 - hinge).norm()));
        }
      }
      X_WG = ep;
      X_WG.translation() = handle(q);
      w.force_W = K * (handle(q) - ep.translation());
      const double yaw_g = std::atan2(X_WG.linear()(1, 2), X_WG.linear()(0, 2)) -
                           std::atan2(R0.linear()(1, 2), R0.linear()(0, 2));
      const double mismatch = handle_yaw() - yaw_g;
      const Eigen::Vector3d tau_tcp = K_rot * mismatch * Eigen::Vector3d::UnitZ();
      w.torque_W = tau_tcp + (0.16 * X_WG.linear().col(2)).cross(w.force_W);
      const double fd = 0.3 * w.force_W.dot(X_WG.linear().col(1));
      t.force_a = 15.0 + 0.5 * fd;
      t.force_b = 15.0 - 0.5 * fd;
      t.force_difference = fd;
      t.theta = mismatch;
      t.theta_valid = true;
      t.pair_valid = true;
    } else {
      X_WG = ep;
      // Fingers around the handle: A at +y_G (up), B at -y_G.
      const Eigen::Vector3d rel = handle(q) - X_WG.translation();
      const double along_z = rel.dot(X_WG.linear().col(2));
      const double off = rel.dot(X_WG.linear().col(1));  // handle height over the TCP
      if (!slippery && std::abs(along_z) < 0.02 && std::abs(rel.dot(X_WG.linear().col(0))) < 0.05) {
        const double pen_a = (off + handle_radius) - width / 2;   // A comes down onto the top
        const double pen_b = -(off - handle_radius) - width / 2;  // B comes up under the bottom
        t.force_a = std::max(0.0, 3000.0 * pen_a);
        t.force_b = std::max(0.0, 3000.0 * pen_b);
        if (force_mode && t.force_a > 1.0 && t.force_b > 1.0) {
          grasped = true;
          R0 = X_WG;
        }
      }
    }
    max_force = std::max(max_force, w.force_W.norm());
    GripperView g;
    g.X_WG = X_WG;
    g.X_WG_eq = ep;
    g.width = width;
    in.gripper = g;
    in.tactile = t;
    in.wrench = w;
    return in;
  }
};

// Seed 001's setting: a closed gripper pushes a lever handle down near its tip and pushes the
// door, whose surface is the plane x = door_x. Lever pivot at `pivot`, free tip at +y.
class LeverWorld {
 public:
  bool locked = false;
  bool no_lever = false;  // the lever is gone: the end effector finds nothing (slip-off test)
  double door_x = 0.70;
  Eigen::Vector3d pivot{0.66, -0.05, 1.0};
  double length = 0.12;
  double k_lever = 2.0;        // [N m/rad]
  double unlatch = 0.5;        // [rad]
  double end_stop = 0.7;       // [rad]
  double K_n = 1800.0, K_y = 250.0, K_z = 200.0;  // seed 001's stiffness
  double resist = 5.0;         // [N] door swing friction at the contact
  double psi = 0.0, door_s = 0.0;
  bool unlatched = false;
  Pose X_WG = start_pose();
  double max_force = 0.0;

  Inputs step(const Outputs& out, double dt) {
    const Eigen::Vector3d e = out.X_WG_eq.translation();
    Eigen::Vector3d p = e;
    Eigen::Vector3d F = Eigen::Vector3d::Zero();
    // Door surface (moves away once unlatched and pushed harder than `resist`). While the end
    // effector sits on the lever, the lever's face (2 cm off the door) takes the push.
    const double l_y = e.y() - pivot.y();
    const bool on_lever = !no_lever && l_y > 0.0 && l_y < length && door_s < 0.01 &&
                          e.z() < pivot.z() + 0.012 && e.z() > pivot.z() - 0.2;
    const double surface = door_x + door_s - (on_lever ? 0.02 : 0.0);
    if (e.x() > surface) {
      const double push = K_n * (e.x() - surface);
      if (unlatched && push > resist) door_s += (push - resist) / K_n;
      p.x() = std::min(surface, e.x());
      F.x() = K_n * (p.x() - e.x());
    }
    // Lever top surface, under the gripper when it is over the lever and in front of the door.
    const double l = e.y() - pivot.y();
    if (!no_lever && l > 0.0 && l < length && p.x() > pivot.x() - 0.03 && door_s < 0.01) {
      const double z0 = pivot.z() + 0.01;
      if (e.z() < z0 - l * std::tan(psi) || psi > 0.0) {
        double ps = K_z * l * (z0 - e.z()) / (k_lever + K_z * l * l);
        ps = std::clamp(ps, 0.0, end_stop);
        psi = ps;
        if (psi >= unlatch && !locked) unlatched = true;
        const double zs = z0 - l * std::tan(psi);
        if (e.z() < zs) {
          p.z() = zs;
          F.z() = K_z * (p.z() - e.z());
        }
      }
    }
    X_WG = out.X_WG_eq;
    X_WG.translation() = p;
    max_force = std::max(max_force, F.norm());
    Inputs in;
    GripperView g;
    g.X_WG = X_WG;
    g.X_WG_eq = out.X_WG_eq;
    in.gripper = g;
    WrenchView w;
    w.force_W = F;
    in.wrench = w;
    in.tactile = TactileView{};
    MotionView m;
    m.reference_valid = true;
    m.moved_points = door_s > 0.01 ? 200 : 0;
    m.receded_points = m.moved_points;  // the leaf going away lengthens the beams
    m.compared_points = 500;
    in.motion = m;
    return in;
  }
};

// The last base command in a run's outputs (none when the base was never commanded).
inline std::optional<BaseCmd> last_base_command(const std::vector<Outputs>& history) {
  std::optional<BaseCmd> last;
  for (const Outputs& o : history)
    if (o.base) last = o.base;
  return last;
}

}  // namespace ajar::planner::test
