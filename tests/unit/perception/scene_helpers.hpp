#pragma once
// Test helpers: synthetic door scenes at given poses and the error measures of the must-show
// criteria (handle position within 1.5 cm, door normal within 3 degrees).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "ajar/perception/detector.hpp"
#include "ajar/perception/kb_builder.hpp"
#include "ajar/perception/synthetic_scene.hpp"

namespace ajar::perception::test {

inline double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180.0 / M_PI;
}

struct Pose {
  std::string handle;
  double yaw_deg;
  double distance;
  double camera_up;
  bool hinge_left;
};

inline RenderedView view_of(const Pose& p, std::uint32_t seed = 7) {
  ViewSpec v;
  v.door_yaw = p.yaw_deg * M_PI / 180.0;
  v.camera_distance = p.distance;
  v.camera_height = p.camera_up;
  v.hinge_left = p.hinge_left;
  v.click_offset = Eigen::Vector3d(0.0, 0.03, -0.03);  // the user clicks a few cm off the handle
  v.seed = seed;
  return render_handle_view(p.handle, v);
}

inline DetectorInput input_of(const RenderedView& rv) {
  DetectorInput in;
  in.frame = rv.frame.view();
  in.p_W_designated = rv.designated_W;
  return in;
}

inline std::string describe(const Pose& p) {
  return p.handle + " yaw " + std::to_string(p.yaw_deg) + " deg at " + std::to_string(p.distance) + " m, camera +" +
         std::to_string(p.camera_up) + " m, hinge " + (p.hinge_left ? "left" : "right");
}

// Readable CTest names for parameterised poses: handle_yaw<deg>_<index>.
struct PoseName {
  std::string operator()(const ::testing::TestParamInfo<Pose>& info) const {
    const int yaw = static_cast<int>(std::lround(info.param.yaw_deg));
    return info.param.handle + "_yaw" + (yaw < 0 ? "m" : "") + std::to_string(std::abs(yaw)) + "_" +
           std::to_string(info.index);
  }
};

}  // namespace ajar::perception::test
