#pragma once
// The door and handle detectors ("strategies"), one interface so a deployment swaps one for
// another (PerceptionParameters.strategy) without touching the rest:
//   geometric    seed 001 IV: door line from the planar scan (Hough), 5 mm depth histogram in a
//                volume of interest, handle by occupancy grid and 26-connected components;
//   recognition  seed 002 III: pass-through, RANSAC door plane, door edge and hinge, handle points
//                in front of the door, VFH / CVFH nearest neighbour in the knowledge base;
//   colour       seed 000 III: door by a colour model in the RGB image, the handle as the
//                non-door region inside it, localised in 6D with the depth.
// No DDS here; everything is in the world frame W (see frame.hpp). Never throws on bad input:
// a frame that cannot be used gives Observation::not_found with the reason.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ajar/perception/frame.hpp"
#include "ajar/perception/observation.hpp"

namespace ajar::config { class PerceptionParameters; }

namespace ajar::perception {

class TemplateLibrary;

/// Every number of the three strategies; defaults are the papers' values.
struct DetectorParams {
  std::string strategy = "geometric";
  // seed 001 IV-A: door line in the planar scan.
  double min_segment_length = 0.30;    // [m]
  double max_segment_distance = 0.50;  // [m] from the designated point
  double max_facing_angle = 0.7853981633974483;  // [rad] 45 deg
  double scan_height = 0.0;            // [m] of the scan made from the depth image; 0 = at the
                                       // designated point's height (drawer fronts at any height)
  // seed 001 IV-B/C: volume of interest, histogram, occupancy grid, cluster size.
  Eigen::Vector3d voi_size{0.40, 0.60, 0.40};  // [m] along the door frame's x (normal), y, z
  double histogram_bin = 0.005;        // [m]
  double handle_min_offset = 0.035;    // [m] in front of the door plane
  double handle_max_front = 0.10;      // [m] the handle's front at most this far out of the door
                                       // (levers, knobs and pulls stand 6-9 cm out)
  Eigen::Vector3d grid_cell{0.02, 0.0025, 0.02};  // [m]
  // Size limits per handle shape (handle_size_problem): seed 001's "at least 4 cm long, at
  // most 10 cm tall", read along the cluster's own long axis, the 10 cm for a round knob and
  // grip_max_thickness across an elongated grip (lever, bar, vertical pull: 2-3 cm thick).
  double handle_min_length = 0.04;     // [m] along the cluster's long axis (across or upright)
  double handle_max_height = 0.10;     // [m] a round knob's extent either way
  double grip_max_thickness = 0.05;    // [m] across an elongated grip's long axis
  double grip_max_length = 0.45;       // [m] along it (the longest pull handles)
  // seed 002 III: recognition.
  double passthrough_half_size = 0.45; // [m] cube around the designated point
  double ransac_threshold = 0.010;     // [m]
  double handle_max_offset = 0.15;     // [m] in front of the door plane
  double handle_recognition_min_offset = 0.02;  // [m] knob points start here
  std::string descriptor = "vfh";      // "vfh" or "cvfh"
  // seed 000 III: colour model (empty = learnt above and below the designated point).
  std::vector<int> door_colour_rgb;
  double colour_tolerance = 0.06;      // in normalised-rg chromaticity + brightness units
  double max_point_distance = 0.20;    // [m] handle cluster to designated point
};

DetectorParams params_from_config(const ajar::config::PerceptionParameters& p);

struct DetectorInput {
  FrameView frame;
  Eigen::Vector3d p_W_designated = Eigen::Vector3d::Zero();  // user's point near the handle
  const std::vector<Eigen::Vector2d>* scan_W = nullptr;      // planar scan (x, y in W), optional
};

class DoorDetector {
 public:
  virtual ~DoorDetector() = default;
  virtual Observation detect(const DetectorInput& in) const = 0;
  virtual std::string name() const = 0;
};

/// Why a cluster of `across` x `upright` extent [m] (along the door, vertical) is of no handle's
/// size, or "" when it is: round (aspect under 1.7) from handle_min_length to handle_max_height
/// either way, or elongated from handle_min_length to grip_max_length long and at most
/// grip_max_thickness thick.
std::string handle_size_problem(double across, double upright, const DetectorParams& params);

/// The detector of `params.strategy`; `library` is needed by "recognition" (else the
/// constructor throws std::invalid_argument saying so) and refines the others' grasp patterns.
std::unique_ptr<DoorDetector> make_detector(const DetectorParams& params,
                                            std::shared_ptr<const TemplateLibrary> library);

/// Checks common to every strategy (frame usable, designated point finite and in view); returns
/// the reason it is unusable or an empty string.
std::string input_problem(const DetectorInput& in);

}  // namespace ajar::perception
