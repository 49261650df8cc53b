#pragma once
// Seed 001 VI-C door motion detector (`door/motion`): the current planar scan against a reference
// scan taken on request (`door/motion_reference`), beam by beam; a beam "moved" when both ranges
// are valid and differ by more than the threshold (0.5 cm in the seed).
//
// The robot's own gripper and forearm are in the scan while it works the handle, and they move:
// a gripper pushing a locked door 2 cm, or turning a lever, moved 20-40 beams and was taken for
// the door giving way (the planner stopped twisting, the monitor saw motion of a locked door).
// A beam whose point, in the reference or now, lies within a radius of the robot's body as seen
// from the scan (`BodyInScan`) is left out of the comparison: what remains is the door.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ajar/perception/scan.hpp"

namespace ajar::perception {

struct MotionCount {
  bool reference_valid = false;
  std::uint32_t moved = 0;     // beams that moved more than the threshold
  std::uint32_t compared = 0;  // beams valid in both scans and clear of the robot's body
  std::uint32_t receded = 0;   // of `moved`, beams now longer than the reference (a surface gone away)
  std::uint32_t masked = 0;    // beams valid in both scans but left out: on the robot's body
};

/// A LaserScan's layout: beam i points at angle_min + i * angle_increment [rad] in the scan frame
/// S (x forward, y left); ranges [m] outside [range_min, range_max] are no return.
struct ScanLayout {
  double angle_min = 0, angle_increment = 0, range_min = 0, range_max = 0;
};

/// The robot's body in the scan plane: segments in S [m] (the gripper and forearm projected onto
/// the plane), each widened by `radius` [m]. Empty: nothing is left out.
struct BodyInScan {
  struct Segment {
    double ax = 0, ay = 0, bx = 0, by = 0;
  };
  std::vector<Segment> segments;
  double radius = 0;
  bool covers(double x, double y) const;
};

class DoorMotionDetector {
 public:
  explicit DoorMotionDetector(double threshold_m = 0.005) : threshold_(threshold_m) {}
  /// Ranges [m]; NaN, inf, or values outside [range_min, range_max] are invalid beams. Beams on
  /// `body` (where the robot was when the reference was taken) are never compared.
  void set_reference(const std::vector<float>& ranges, const ScanLayout& layout, const BodyInScan& body = {});
  MotionCount compare(const std::vector<float>& ranges, const ScanLayout& layout, const BodyInScan& body = {}) const;
  bool has_reference() const { return has_reference_; }
  double threshold() const { return threshold_; }

 private:
  double threshold_;
  bool has_reference_ = false;
  std::vector<float> reference_;  // NaN where invalid
  std::vector<bool> reference_on_body_;
};

/// Which scan becomes the reference after a `door/motion_reference` request.
///
/// Why not "the next scan to arrive": in a lockstep run the planner's request stamped t and the
/// scan of the frame exposed at t go out in the same world step, and reach perception in either
/// order; the reference was then the scan of t in one run and the scan a frame later in another
/// (`EvalDeterminism`: a lever push's twist ended 40 ms apart in two runs of one world). On sim
/// time the reference is the first scan stamped strictly after the request: the same in every
/// run. On the wall clock a scan's stamp (the device's) need not share the planner's time base,
/// so there it is the next scan to arrive, as before.
class ReferenceRequest {
 public:
  /// A request stamped `stamp_ns` [ns of sim time]; `by_stamp` true on sim time.
  void request(std::int64_t stamp_ns, bool by_stamp) {
    pending_ = true;
    after_ = by_stamp ? std::optional<std::int64_t>(stamp_ns) : std::nullopt;
  }
  /// True when the scan stamped `scan_stamp` [ns] is to become the reference (the request is then done).
  bool take(std::int64_t scan_stamp) {
    if (!pending_ || (after_ && !(scan_stamp > *after_))) return false;
    pending_ = false;
    return true;
  }
  bool pending() const { return pending_; }

 private:
  bool pending_ = false;
  std::optional<std::int64_t> after_;
};

/// A line in the plane: a point on it and its unit direction.
struct PlaneLine {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  Eigen::Vector2d direction = Eigen::Vector2d::UnitX();
};

struct LeafAngleParams {
  double closed_radius = 0.6;     // [m] reference points this near the designated point fit the closed door's line
  double leaf_radius = 1.3;       // [m] current points this near it may be the leaf (doors are at most 1.2 m wide)
  double inlier_distance = 0.01;  // [m] a point on a line
  double off_line = 0.02;         // [m] a point this far off the closed line has moved off it
  // [m] the leaf's line meets the closed one (the hinge) this far from the designated point's foot
  // on it: a door's width at most, and not at the handle itself (the forearm reaching the handle
  // makes a line there).
  double min_hinge_distance = 0.30, max_hinge_distance = 1.3;
  // [m] the leaf's inliers begin this near the hinge, beyond the stretch that has not moved off_line
  // yet (off_line / sin(angle)): a leaf turns about its own hinge, an arm floats free of it.
  double max_hinge_gap = 0.15;
  // [m] once a leaf reaching its hinge was seen (the gap above) at min_hinge_fix_angle or more, a
  // line through that hinge, within this, is the leaf even when the part near the hinge is hidden.
  double hinge_tolerance = 0.05;
  double min_hinge_fix_angle = 5.0 * 3.14159265358979323846 / 180.0;  // [rad] below, the hinge is ill-posed
  double min_angle = 0.5 * 3.14159265358979323846 / 180.0;  // [rad] below: no hinge to test, not a leaf
  double min_span = 0.10;         // [m] the leaf's inliers span at least this along its line
  std::uint32_t min_closed_inliers = 20;
  std::uint32_t min_leaf_inliers = 10;
  int iterations = 400;           // RANSAC samples (fixed seed: the same answer in every run)
};

struct LeafAngle {
  bool valid = false;
  double angle = 0.0;           // [rad] >= 0, between the closed line and the leaf's line; 0 if not valid
  std::uint32_t inliers = 0;    // current points on the leaf's line
  std::uint32_t candidates = 0;  // current points that moved off the closed line (the leaf's, the arm's, ...)
  PlaneLine closed, leaf;       // in W (or S, as the poses given)
  std::string why;              // when not valid
};

/// The door leaf's angle from two planar scans (door/motion's leaf_angle). In the reference
/// scan (the door closed), the closed door's line: RANSAC over the points within closed_radius of
/// the designated point (the handle), refined by total least squares; the wall beside the door
/// is on it too, the handle and the gripper holding it are not. In a current scan the leaf is
/// among the beams that moved (range changed by more than the detector's threshold, or no return
/// in the reference) and whose points lie more than off_line off the closed line: RANSAC over
/// those for the line with the most inliers whose intersection with the closed line (the hinge)
/// is between min_hinge_distance and max_hinge_distance from the designated point's foot on the
/// closed line, and whose inliers reach to within max_hinge_gap of that hinge when the hinge is in
/// the scan's view (beyond it, the leaf is seen up to the view's edge only). The robot's arm and gripper in the
/// scan are outliers to it (they fit no line through the hinge) and, with `body`, left out. Once a
/// leaf that reached its hinge was seen at min_hinge_fix_angle or more, that hinge is kept (until
/// the next reference): a later line through it within hinge_tolerance is the leaf without the
/// gap test (the arm in front of the part near the hinge, as the door opens towards the robot).
///
/// Points are placed in W by the scan's pose (`X_WS`, the scan frame S's position and yaw), so
/// the angle holds when the base moves between the scans; with identity poses all is in S.
class LeafAngleEstimator {
 public:
  explicit LeafAngleEstimator(LeafAngleParams p = {}, double moved_threshold_m = 0.005)
      : params_(p), threshold_(moved_threshold_m) {}
  /// The reference scan (the door closed) and the designated point near the handle in W [m].
  /// Returns whether the closed door's line was found (`closed_why()` otherwise).
  bool set_reference(const std::vector<float>& ranges, const ScanLayout& layout, const ScanPose& X_WS,
                     const BodyInScan& body, const Eigen::Vector2d& designated_W);
  LeafAngle measure(const std::vector<float>& ranges, const ScanLayout& layout, const ScanPose& X_WS,
                    const BodyInScan& body = {});
  bool has_closed_line() const { return closed_.has_value(); }
  const std::string& closed_why() const { return closed_why_; }

 private:
  LeafAngleParams params_;
  double threshold_;
  std::vector<float> reference_;  // NaN where invalid
  std::optional<PlaneLine> closed_;
  std::string closed_why_ = "no reference scan";
  Eigen::Vector2d designated_W_ = Eigen::Vector2d::Zero();
  std::optional<Eigen::Vector2d> hinge_W_;  // the hinge of the last leaf seen reaching it
};

/// RANSAC line through `points` (fixed seed), refined by total least squares on its inliers
/// within `inlier_distance`. `accept` (optional) rejects candidate lines. Empty below 2 points.
struct LineFit {
  PlaneLine line;
  std::vector<std::size_t> inliers;
};
std::optional<LineFit> ransac_line(const std::vector<Eigen::Vector2d>& points, double inlier_distance, int iterations,
                                   const std::function<bool(const PlaneLine&)>& accept = {});

}  // namespace ajar::perception
