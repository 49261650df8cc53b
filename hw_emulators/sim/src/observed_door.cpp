#include "ajar/sim/observed_door.hpp"

#include <algorithm>

namespace ajar::sim {

ajar::msg::DoorObservation observed_door(const DoorGeometry& g, const std::string& task_id,
                                         const std::string& strategy) {
  namespace C = ajar::msg::DoorObservation_Constants;
  ajar::msg::DoorObservation o;
  o.task_id(task_id);
  o.status(C::FOUND);
  o.strategy(strategy);
  o.fixture(g.fixture);
  o.door_normal_W().x(-1.0);
  o.door_offset(g.robot_x);  // plane n . p + offset = 0 with the face at x = -robot_x in W
  const double x = -g.robot_x - g.standoff, y0 = -g.robot_y, z = g.height;
  o.handle_height(z);
  o.handle_length(g.length);
  o.handle_type(g.type);
  o.confidence(1.0);
  o.approach_W().x(1.0);
  o.X_WH().position().x(x);
  o.X_WH().position().y(y0);
  o.X_WH().position().z(z);
  if (g.type == "lever") {
    o.hinge_side(g.hinge_right ? C::HINGE_RIGHT : C::HINGE_LEFT);
    const double t = g.hinge_right ? -1.0 : 1.0;  // along y towards the hinge
    const double y_end = y0 + t * g.length;
    o.tip_left_W().x(x); o.tip_left_W().y(std::max(y0, y_end)); o.tip_left_W().z(z);
    o.tip_right_W().x(x); o.tip_right_W().y(std::min(y0, y_end)); o.tip_right_W().z(z);
    o.grasp_point_W().x(x); o.grasp_point_W().y(y0 + 0.7 * t * g.length); o.grasp_point_W().z(z);
    // x_H along the handle (pivot to free end), z_H out of the door: columns x_H = (0, t, 0),
    // y_H = z_H x x_H = (0, 0, -t), z_H = (-1, 0, 0); quaternion 0.5 (1, -t, -1, t).
    o.X_WH().orientation().w(0.5);
    o.X_WH().orientation().x(-0.5 * t);
    o.X_WH().orientation().y(-0.5);
    o.X_WH().orientation().z(0.5 * t);
  } else {
    o.hinge_side(g.type == "bar" ? C::HINGE_UNKNOWN : (g.hinge_right ? C::HINGE_RIGHT : C::HINGE_LEFT));
    o.X_WH().orientation().w(1.0);
    o.tip_left_W().x(x); o.tip_left_W().y(y0 + g.length / 2); o.tip_left_W().z(z);
    o.tip_right_W().x(x); o.tip_right_W().y(y0 - g.length / 2); o.tip_right_W().z(z);
    o.grasp_point_W().x(x); o.grasp_point_W().y(y0); o.grasp_point_W().z(z);
    o.knob_center_W().x(x); o.knob_center_W().y(y0); o.knob_center_W().z(z);
  }
  return o;
}

}  // namespace ajar::sim
