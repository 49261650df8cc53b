#pragma once
// Building the knowledge base (`ajar kb build`): every model of the handle catalogue mounted on a
// synthetic door, rendered with Kinect v1 noise from a grid of viewpoints, run through the same
// recognition front end as live frames, described by VFH and CVFH. Plus the grasp and
// door-opening patterns per handle type (seed 002 II) and empty prior knowledge.
// Deterministic: the same options give the same file.
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ajar/perception/frame.hpp"
#include "ajar/perception/synthetic_scene.hpp"

namespace ajar::config { class KnowledgeBase; }

namespace ajar::perception {

struct ViewSpec {
  double door_yaw = 0;          // [rad]
  double camera_distance = 1.5; // [m] along x from the camera to the door
  double camera_height = 0.3;   // [m] above the handle
  bool hinge_left = false;
  double door_y = 0.0;          // [m]
  double handle_height = 1.0;   // [m]
  double door_width = 0.9;      // [m]
  Eigen::Vector3d click_offset = Eigen::Vector3d(0, 0.02, 0.02);  // designated point - handle centre
  std::uint32_t seed = 1;
};

struct RenderedView {
  Frame frame;
  Eigen::Vector3d designated_W;
  synthetic::DoorTruth truth;
};

RenderedView render_handle_view(const std::string& model, const ViewSpec& v);

/// The template grid: yaw -30..30 deg (5), distance 1.1 / 1.6 m, camera 0.25 / 0.45 m above the
/// handle, and for levers both hinge sides (a lever is not mirror-symmetric).
std::vector<ViewSpec> template_views(const std::string& type);
/// Random views off the grid (yaw +-35 deg, 1.0-1.8 m, 0.2-0.5 m above, door position, width,
/// handle height, click offset up to 4 cm): held apart for the recognition benchmark and tests.
std::vector<ViewSpec> held_out_views(int n, std::uint32_t seed);

struct KbBuildOptions {
  std::vector<std::string> objects;  // empty = the whole catalogue
  int views_per_object = 0;          // 0 = the full grid; else the first N of it (tests)
  bool store_points = true;
  double normal_radius = 0.015;      // [m]
};

/// `log` (optional) gets one line per object.
ajar::config::KnowledgeBase build_knowledge_base(const KbBuildOptions& opt, std::ostream* log);

/// Grasp pattern, door-opening pattern and empty prior for lever, knob, pull and bar.
void add_type_knowledge(ajar::config::KnowledgeBase& kb);

}  // namespace ajar::perception
