#include "convert.hpp"

#include <cmath>
#include <initializer_list>
#include <utility>

#include "ajar/task/vocabulary_idl.hpp"

namespace ajar::planner {
namespace {

Eigen::Vector3d vec(const geometry_msgs::msg::Vector3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d vec(const geometry_msgs::msg::Point& v) { return {v.x(), v.y(), v.z()}; }

// No pose [m], force [N], torque [N m] or angle of this robot comes near 1e6; a value beyond it
// is a broken publisher, and squared in a norm it overflows to inf (found by fuzz_samples: a
// wrench of 1e300 N made the task's max_force inf).
constexpr double kMaxMagnitude = 1e6;

// The name of the first non-finite (or beyond kMaxMagnitude) of (name, value) pairs, prefixed;
// empty when all are usable.
std::string first_non_finite(const std::string& prefix, std::initializer_list<std::pair<const char*, double>> values) {
  for (const auto& [name, v] : values)
    if (!(std::abs(v) <= kMaxMagnitude)) return prefix + name;  // also true for NaN
  return {};
}
std::string non_finite(const std::string& prefix, const geometry_msgs::msg::Vector3& v) {
  return first_non_finite(prefix, {{".x", v.x()}, {".y", v.y()}, {".z", v.z()}});
}
std::string non_finite(const std::string& prefix, const geometry_msgs::msg::Point& v) {
  return first_non_finite(prefix, {{".x", v.x()}, {".y", v.y()}, {".z", v.z()}});
}
std::string non_finite(const std::string& prefix, const geometry_msgs::msg::Pose& p) {
  std::string f = non_finite(prefix + ".position", p.position());
  if (f.empty()) {
    const auto& q = p.orientation();
    f = first_non_finite(prefix + ".orientation", {{".x", q.x()}, {".y", q.y()}, {".z", q.z()}, {".w", q.w()}});
  }
  return f;
}
// The first non-empty of the names.
std::string either(std::initializer_list<std::string> names) {
  for (const auto& n : names)
    if (!n.empty()) return n;
  return {};
}

}  // namespace

std::string non_finite_field(const ajar::msg::DoorObservation& o) {
  return either({non_finite("door_normal_W", o.door_normal_W()), non_finite("X_WH", o.X_WH()),
                 non_finite("tip_left_W", o.tip_left_W()), non_finite("tip_right_W", o.tip_right_W()),
                 non_finite("grasp_point_W", o.grasp_point_W()), non_finite("approach_W", o.approach_W()),
                 non_finite("knob_center_W", o.knob_center_W())});
}

std::string non_finite_field(const ajar::msg::TactileFeatures& f) {
  std::string n = first_non_finite("", {{"total_force_a", f.total_force_a()}, {"total_force_b", f.total_force_b()}});
  for (size_t i = 0; n.empty() && i < f.modules().size(); ++i) {
    const auto& m = f.modules()[i];
    n = first_non_finite("modules[" + std::to_string(i) + "]", {{".theta", m.theta()}, {".eccentricity", m.eccentricity()}});
  }
  for (size_t i = 0; n.empty() && i < f.pairs().size(); ++i) {
    const auto& p = f.pairs()[i];
    n = first_non_finite("pairs[" + std::to_string(i) + "]",
                         {{".phi", p.phi()}, {".rho", p.rho()}, {".force_difference", p.force_difference()}});
  }
  return n;
}

std::string non_finite_field(const geometry_msgs::msg::WrenchStamped& w) {
  return either({non_finite("wrench.force", w.wrench().force()), non_finite("wrench.torque", w.wrench().torque())});
}

std::string non_finite_field(const ajar::msg::GripperPose& g) {
  return either({non_finite("X_WG", g.X_WG()), non_finite("X_WG_eq", g.X_WG_eq()),
                 first_non_finite("", {{"gripper_width", g.gripper_width()}, {"gripper_force", g.gripper_force()}})});
}

Pose from_msg(const geometry_msgs::msg::Pose& p) {
  Eigen::Quaterniond q(p.orientation().w(), p.orientation().x(), p.orientation().y(), p.orientation().z());
  // An all-zero quaternion (an unset field) means identity rather than a degenerate rotation.
  if (q.norm() < 1e-9) q = Eigen::Quaterniond::Identity();
  q.normalize();
  Pose X = Pose::Identity();
  X.linear() = q.toRotationMatrix();
  X.translation() = vec(p.position());
  return X;
}

geometry_msgs::msg::Pose to_msg(const Pose& X) {
  geometry_msgs::msg::Pose p;
  const Eigen::Quaterniond q(X.linear());
  p.position().x(X.translation().x());
  p.position().y(X.translation().y());
  p.position().z(X.translation().z());
  p.orientation().x(q.x());
  p.orientation().y(q.y());
  p.orientation().z(q.z());
  p.orientation().w(q.w());
  return p;
}

DoorView from_msg(const ajar::msg::DoorObservation& o) {
  DoorView d;
  d.task_id = o.task_id();
  d.stamp = o.header().stamp().sec() + 1e-9 * o.header().stamp().nanosec();
  d.found = o.status() == ajar::msg::DoorObservation_Constants::FOUND;
  d.reason = o.reason();
  const Eigen::Vector3d n = vec(o.door_normal_W());
  if (n.norm() > 1e-6) d.normal_W = n.normalized();
  d.hinge_side = o.hinge_side();
  d.X_WH = from_msg(o.X_WH());
  d.tip_left_W = vec(o.tip_left_W());
  d.tip_right_W = vec(o.tip_right_W());
  d.type = parse_handle_type(o.handle_type());
  d.grasp_point_W = vec(o.grasp_point_W());
  const Eigen::Vector3d a = vec(o.approach_W());
  d.approach_W = a.norm() > 1e-6 ? a.normalized() : Eigen::Vector3d(-d.normal_W);
  d.knob_center_W = vec(o.knob_center_W());
  d.fixture = o.fixture() == "door" ? ObjectKind::kDoor : o.fixture() == "drawer" ? ObjectKind::kDrawer : ObjectKind::kUnknown;
  return d;
}

TactileView from_msg(const ajar::msg::TactileFeatures& f, double min_eccentricity) {
  TactileView t;
  t.force_a = f.total_force_a();
  t.force_b = f.total_force_b();
  double theta = 0.0;
  int n_theta = 0;
  for (const auto& m : f.modules()) {
    if (m.shape_valid() && m.eccentricity() >= min_eccentricity) {
      theta += m.theta();
      ++n_theta;
    }
  }
  t.theta_valid = n_theta > 0;
  t.theta = n_theta > 0 ? theta / n_theta : 0.0;
  double phi = 0.0, rho = 0.0;
  int n_pairs = 0;
  for (const auto& p : f.pairs()) {
    t.force_difference += p.force_difference();
    if (p.valid()) {
      phi += p.phi();
      rho += p.rho();
      ++n_pairs;
    }
  }
  t.pair_valid = n_pairs > 0;
  if (n_pairs > 0) {
    t.phi = phi / n_pairs;
    t.rho = rho / n_pairs;
  }
  return t;
}

WrenchView from_msg(const geometry_msgs::msg::WrenchStamped& w) {
  WrenchView v;
  v.force_W = vec(w.wrench().force());
  v.torque_W = vec(w.wrench().torque());
  return v;
}

GripperView from_msg(const ajar::msg::GripperPose& g) {
  GripperView v;
  v.X_WG = from_msg(g.X_WG());
  v.X_WG_eq = from_msg(g.X_WG_eq());
  v.width = g.gripper_width();
  v.force = g.gripper_force();
  return v;
}

MotionView from_msg(const ajar::msg::DoorMotion& m) {
  MotionView v;
  v.reference_valid = m.reference_valid();
  v.moved_points = m.moved_points();
  v.compared_points = m.compared_points();
  v.receded_points = m.receded_points();
  v.leaf_angle_valid = m.leaf_angle_valid() && std::isfinite(m.leaf_angle()) && m.leaf_angle() >= 0.0f;
  v.leaf_angle = v.leaf_angle_valid ? static_cast<double>(m.leaf_angle()) : 0.0;
  v.leaf_inlier_points = m.leaf_inlier_points();
  return v;
}

bool from_msg(const ajar::msg::TaskGoal& g, Strategy default_strategy, Goal& out, std::string& error) {
  out = Goal{};
  out.task_id = g.task_id();
  out.designated_point_W = vec(g.designated_point_W());
  if (!out.designated_point_W.allFinite()) {
    error = "task/goal '" + g.task_id() + "': designated_point_W is not finite";
    return false;
  }
  if (!parse_strategy(g.strategy(), default_strategy, out.strategy)) {
    error = "task/goal '" + g.task_id() + "': strategy \"" + g.strategy() +
            "\" is unknown: use fused, ft_only or tactile_only";
    return false;
  }
  if (!parse_direction(g.direction(), out.direction)) {
    error = "task/goal '" + g.task_id() + "': direction \"" + g.direction() +
            "\" is unknown: use auto, push or pull";
    return false;
  }
  out.max_attempts = g.max_attempts();
  return true;
}

ajar::msg::TaskStatus to_msg(const Status& s) {
  ajar::msg::TaskStatus m;
  m.task_id(s.task_id);
  m.phase(task::wire(s.phase));
  m.phase_name(to_string(s.phase));
  m.operation(task::wire(s.operation));
  m.sub_operation(s.sub_operation);
  m.progress(s.progress);
  m.object_kind(task::wire(s.object_kind));
  m.angle(s.angle);
  m.travel(s.travel);
  m.attempt(s.attempt);
  m.max_force(s.max_force);
  m.direction(task::wire(s.variant.direction));
  m.side(task::wire(s.variant.side));
  m.variant(task::to_string(s.variant));
  m.variants_total(s.variants_total);
  m.grasped(s.grasped);
  m.outcome_kind(task::wire(s.outcome));
  m.outcome(to_string(s.outcome));
  m.reason(s.reason);
  return m;
}

}  // namespace ajar::planner
