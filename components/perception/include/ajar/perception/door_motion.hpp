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
#include <optional>
#include <vector>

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

}  // namespace ajar::perception
