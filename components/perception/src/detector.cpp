#include "ajar/perception/detector.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "ajar/perception/template_library.hpp"
#include "config/perception.pb.h"
#include "strategies.hpp"

namespace ajar::perception {

std::string handle_size_problem(double across, double upright, const DetectorParams& p) {
  const double longest = std::max(across, upright), thickness = std::min(across, upright);
  auto cm = [](double m) { return std::to_string(static_cast<int>(std::lround(m * 100))); };
  if (longest < p.handle_min_length) return "under " + cm(p.handle_min_length) + " cm long";
  constexpr double kRoundAspect = 1.7;  // as describe_handle tells a knob from a lever
  if (longest < kRoundAspect * thickness) {
    if (longest > p.handle_max_height) return "round and over " + cm(p.handle_max_height) + " cm across";
    return "";
  }
  if (thickness > p.grip_max_thickness) return "elongated and over " + cm(p.grip_max_thickness) + " cm thick";
  if (longest > p.grip_max_length) return "over " + cm(p.grip_max_length) + " cm long";
  return "";
}

DetectorParams params_from_config(const ajar::config::PerceptionParameters& c) {
  DetectorParams p;
  auto set = [](double& dst, double v) { if (v > 0) dst = v; };
  if (!c.strategy().empty()) p.strategy = c.strategy();
  set(p.min_segment_length, c.min_segment_length());
  set(p.max_segment_distance, c.max_segment_distance());
  if (c.max_facing_angle_deg() > 0) p.max_facing_angle = c.max_facing_angle_deg() * M_PI / 180.0;
  if (c.voi_size_size() == 3) p.voi_size = {c.voi_size(0), c.voi_size(1), c.voi_size(2)};
  else if (c.voi_size_size() != 0) throw std::invalid_argument("perception.voi_size needs 3 values (x y z in metres)");
  set(p.histogram_bin, c.histogram_bin());
  set(p.handle_min_offset, c.handle_min_offset());
  set(p.handle_max_front, c.handle_max_front());
  if (c.grid_cell_size() == 3) p.grid_cell = {c.grid_cell(0), c.grid_cell(1), c.grid_cell(2)};
  else if (c.grid_cell_size() != 0) throw std::invalid_argument("perception.grid_cell needs 3 values (x y z in metres)");
  set(p.handle_min_length, c.handle_min_length());
  set(p.handle_max_height, c.handle_max_height());
  set(p.grip_max_thickness, c.grip_max_thickness());
  set(p.grip_max_length, c.grip_max_length());
  set(p.scan_height, c.scan_height());
  set(p.passthrough_half_size, c.passthrough_half_size());
  set(p.ransac_threshold, c.ransac_threshold());
  set(p.handle_max_offset, c.handle_max_offset());
  if (!c.descriptor_type().empty()) p.descriptor = c.descriptor_type();
  if (c.door_colour_rgb_size() == 3) {
    for (auto v : c.door_colour_rgb()) {
      if (v > 255) throw std::invalid_argument("perception.door_colour_rgb values must be 0-255");
      p.door_colour_rgb.push_back(static_cast<int>(v));
    }
  } else if (c.door_colour_rgb_size() != 0) {
    throw std::invalid_argument("perception.door_colour_rgb needs 3 values (r g b, 0-255)");
  }
  set(p.colour_tolerance, c.colour_tolerance());
  return p;
}

std::unique_ptr<DoorDetector> make_detector(const DetectorParams& p, std::shared_ptr<const TemplateLibrary> lib) {
  if (p.strategy == "geometric") return make_geometric_detector(p, std::move(lib));
  if (p.strategy == "recognition") return make_recognition_detector(p, std::move(lib));
  if (p.strategy == "colour") return make_colour_detector(p, std::move(lib));
  throw std::invalid_argument("perception.strategy '" + p.strategy +
                              "' is unknown; use 'geometric', 'recognition' or 'colour'");
}

GraspRule grasp_rule_for(const TemplateLibrary* lib, const std::string& type) {
  if (lib)
    if (auto r = lib->grasp_rule(type)) return *r;
  return default_grasp_rule(type);
}

std::string input_problem(const DetectorInput& in) {
  const std::string fp = frame_problem(in.frame);
  if (!fp.empty()) return fp;
  if (!in.p_W_designated.allFinite()) return "the designated point is not finite (NaN or infinite coordinates)";
  const auto q = in.frame.project(in.p_W_designated);
  std::ostringstream os;
  os.precision(3);
  if (!q) {
    os << "the designated point (" << in.p_W_designated.transpose() << ") is behind the camera";
    return os.str();
  }
  if (q->x() < 0 || q->y() < 0 || q->x() >= in.frame.width || q->y() >= in.frame.height) {
    os << "the designated point (" << in.p_W_designated.transpose() << ") projects to pixel (" << q->x() << ", "
       << q->y() << "), outside the " << in.frame.width << "x" << in.frame.height << " image";
    return os.str();
  }
  // Any valid depth at all near the point's pixel (an all-invalid frame fails here).
  const int u = static_cast<int>(q->x()), v = static_cast<int>(q->y());
  const int r = 40;
  int valid = 0;
  for (int y = std::max(0, v - r); y < std::min(in.frame.height, v + r); ++y)
    for (int x = std::max(0, u - r); x < std::min(in.frame.width, u + r); ++x)
      if (in.frame.depth_mm[static_cast<std::size_t>(y) * in.frame.width + x] != 0) ++valid;
  if (valid < 100) return "no valid depth around the designated point's pixel (" + std::to_string(valid) + " of " +
                          std::to_string(4 * r * r) + " pixels)";
  return {};
}

}  // namespace ajar::perception
