#include "arm_messages.hpp"

#include <cmath>

namespace ajar::arm {

geometry_msgs::msg::Pose to_pose(const KDL::Frame& X) {
  geometry_msgs::msg::Pose p;
  p.position().x(X.p.x());
  p.position().y(X.p.y());
  p.position().z(X.p.z());
  double x, y, z, w;
  X.M.GetQuaternion(x, y, z, w);
  p.orientation().x(x);
  p.orientation().y(y);
  p.orientation().z(z);
  p.orientation().w(w);
  return p;
}

std::optional<KDL::Frame> to_frame(const geometry_msgs::msg::Pose& p) {
  const auto& o = p.orientation();
  const double n = std::sqrt(o.x() * o.x() + o.y() * o.y() + o.z() * o.z() + o.w() * o.w());
  if (!std::isfinite(n) || std::abs(n - 1.0) > 0.01) return std::nullopt;
  const auto& t = p.position();
  if (!std::isfinite(t.x()) || !std::isfinite(t.y()) || !std::isfinite(t.z())) return std::nullopt;
  return KDL::Frame(KDL::Rotation::Quaternion(o.x() / n, o.y() / n, o.z() / n, o.w() / n),
                    KDL::Vector(t.x(), t.y(), t.z()));
}

std::optional<EquilibriumCommand> equilibrium_command_from_msg(const ajar::msg::EquilibriumPoint& ep, std::string* why) {
  const auto X = to_frame(ep.X_WG());
  if (!X || ep.mode() > ajar::msg::EquilibriumPoint_Constants::HOLD || !std::isfinite(ep.stiffness_scale())) {
    if (why) {
      *why = "equilibrium point rejected: mode " + std::to_string(static_cast<int>(ep.mode())) +
             " (0 TRACK, 1 HOLD), a unit quaternion and finite values are required";
    }
    return std::nullopt;
  }
  EquilibriumCommand cmd;
  cmd.hold = ep.mode() == ajar::msg::EquilibriumPoint_Constants::HOLD;
  cmd.X_WG = *X;
  cmd.stiffness_scale = ep.stiffness_scale();
  return cmd;
}

}  // namespace ajar::arm
