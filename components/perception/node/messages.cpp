#include "messages.hpp"

#include <cmath>
#include <limits>

namespace ajar::perception {
namespace {

geometry_msgs::msg::Point point(const Eigen::Vector3d& v) {
  geometry_msgs::msg::Point p;
  p.x(v.x());
  p.y(v.y());
  p.z(v.z());
  return p;
}
geometry_msgs::msg::Vector3 vec(const Eigen::Vector3d& v) {
  geometry_msgs::msg::Vector3 p;
  p.x(v.x());
  p.y(v.y());
  p.z(v.z());
  return p;
}

}  // namespace

std::optional<Eigen::Isometry3d> from_msg(const geometry_msgs::msg::Pose& p) {
  const Eigen::Quaterniond q(p.orientation().w(), p.orientation().x(), p.orientation().y(), p.orientation().z());
  const Eigen::Vector3d t(p.position().x(), p.position().y(), p.position().z());
  if (!q.coeffs().allFinite() || !t.allFinite() || std::abs(q.norm() - 1.0) > 1e-3) return std::nullopt;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = t;
  return X;
}

geometry_msgs::msg::Pose to_msg(const Eigen::Isometry3d& X) {
  geometry_msgs::msg::Pose p;
  p.position(point(X.translation()));
  const Eigen::Quaterniond q(X.linear());
  p.orientation().x(q.x());
  p.orientation().y(q.y());
  p.orientation().z(q.z());
  p.orientation().w(q.w());
  return p;
}

FrameView view_of(const ajar::msg::CameraFrame& f) {
  FrameView v;
  v.depth_mm = f.depth_mm().data();
  v.rgb = f.rgb().data();
  v.width = static_cast<int>(f.width());
  v.height = static_cast<int>(f.height());
  // The arrays are sized for 640x480; a frame claiming more would read past them.
  if (static_cast<std::size_t>(v.width) * static_cast<std::size_t>(v.height) > f.depth_mm().size()) v.width = v.height = 0;
  v.K = {f.fx(), f.fy(), f.cx(), f.cy()};
  const auto X = from_msg(f.X_WC());
  if (X) v.X_WC = *X;
  else v.X_WC.matrix().setConstant(std::numeric_limits<double>::quiet_NaN());
  return v;
}

ajar::msg::DoorObservation to_message(const Observation& o, const std::string& task_id,
                                      const builtin_interfaces::msg::Time& stamp, std::uint32_t frame_sequence) {
  namespace C = ajar::msg::DoorObservation_Constants;
  ajar::msg::DoorObservation m;
  m.header().stamp(stamp);
  m.header().frame_id("world");
  m.task_id(task_id);
  m.status(o.found ? C::FOUND : C::NOT_FOUND);
  m.reason(o.reason);
  m.strategy(o.strategy);
  m.door_normal_W(vec(o.door_normal_W));
  m.door_offset(o.door_offset);
  m.hinge_side(o.hinge_side == HingeSide::kLeft ? C::HINGE_LEFT
                                                : o.hinge_side == HingeSide::kRight ? C::HINGE_RIGHT : C::HINGE_UNKNOWN);
  m.hinge_axis_point_W(point(o.hinge_axis_point_W));
  m.hinge_axis_W(vec(o.hinge_axis_W));
  m.X_WH(to_msg(o.X_WH));
  m.tip_left_W(point(o.tip_left_W));
  m.tip_right_W(point(o.tip_right_W));
  m.handle_height(o.handle_height);
  m.handle_length(o.handle_length);
  m.handle_type(o.found ? o.handle_type : "unknown");
  m.confidence(o.found ? o.confidence : 0.0);
  m.grasp_point_W(point(o.grasp_point_W));
  m.approach_W(vec(o.approach_W));
  m.finger_axis_W(vec(o.finger_axis_W));
  m.knob_center_W(point(o.knob_center_W));
  m.processing_time(o.processing_time);
  m.frame_sequence(frame_sequence);
  m.fixture(o.found ? o.fixture : "unknown");
  return m;
}

}  // namespace ajar::perception
