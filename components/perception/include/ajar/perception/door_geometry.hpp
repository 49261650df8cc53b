#pragma once
// Geometry shared by the strategies: the door plane and the door frame D of seed 001 (origin on
// the door plane, x into the door, y along the door to the robot's left, z up), and the handle
// description computed from the handle's points (centre, tips, pivot, type by shape, grasp).
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ajar/perception/frame.hpp"
#include "ajar/perception/observation.hpp"

namespace ajar::perception {

struct DoorPlane {
  Eigen::Vector3d n_W = -Eigen::Vector3d::UnitX();  // unit, from the door towards the robot
  double offset = 0.0;                              // n . p + offset = 0 on the door
  double height_of(const Eigen::Vector3d& p_W) const { return n_W.dot(p_W) + offset; }  // [m] in front
};

/// Plane through `point_W` with normal `n_W` (flipped if needed so it faces `viewer_W`).
DoorPlane make_plane(Eigen::Vector3d n_W, const Eigen::Vector3d& point_W, const Eigen::Vector3d& viewer_W);

/// Door frame D: x = -n projected on the floor plane, z = up, origin = `near_W` projected on the plane.
Eigen::Isometry3d door_frame(const DoorPlane& plane, const Eigen::Vector3d& near_W);

/// How a handle type is grasped (seed 002 II-A); the knowledge base can override the defaults.
struct GraspRule {
  bool from_free_end = false;  // type 2: at alpha * length from the free end; else the centre (type 1)
  double alpha = 0.35;         // seed 002: 0.2 to 0.5
  bool fingers_vertical = true;  // the fingers close along z (top and bottom of the part)
};
GraspRule default_grasp_rule(const std::string& handle_type);

struct HandleEvidence {
  std::vector<Eigen::Vector3f> handle_W;  // points of the graspable part (beyond the offset cut)
  std::vector<Eigen::Vector3f> mount_W;   // points between the door and the cut (stems, necks)
};

/// Fills the handle fields of `obs` (X_WH, tips, length, height, knob_center, grasp, approach,
/// finger axis) and, when `type` is empty, the type guessed from the shape and mounts
/// (aspect ratio, where the stems are); returns false with obs.reason when the points are too few.
bool describe_handle(const HandleEvidence& ev, const DoorPlane& plane, const std::string& type,
                     const GraspRule* rule, Observation& obs);

/// Robust size of a cluster in the door frame: (extent along y_D, extent along z) [m], 1st to
/// 99th percentile.
Eigen::Vector2d cluster_extent(const std::vector<Eigen::Vector3f>& points_W, const Eigen::Isometry3d& X_WD);

/// Fills the door fields of `obs` from the plane and the door's extent along y_D
/// [y_right, y_left] (edges; NaN when unseen). The hinge is the edge farther from the handle;
/// with no edge in sight, a lever's (whose pivot was seen) is on the side its free end points to.
void describe_door(const DoorPlane& plane, const Eigen::Isometry3d& X_WD, double y_right, double y_left,
                   Observation& obs);

/// Door or drawer, from what the camera sees of the plane above the handle: a door leaf goes on
/// to 0.85 m and more above any handle (doors are 2 m tall, handles at most 1.2 m up), a drawer
/// front and its cabinet end within a drawer's height (at most about 0.2 m above its handle).
/// Samples the plane 0.22-0.40 m above `handle_W`, 12 cm either side along the door: "door"
/// when most samples in view find the plane there, "drawer" when most see past it (farther
/// than the plane, or no return), "unknown" when too few are in view or they are hidden by
/// something in front.
std::string fixture_of(const FrameView& frame, const DoorPlane& plane, const Eigen::Vector3d& handle_W);

/// Door edges along y_D from the points lying on the door plane: the run of occupied 1 cm bins
/// that contains y = 0 (the designated point), allowing gaps of `max_gap` (a knob hides up to
/// 7 cm of the door in the rows it occupies; noise).
/// Returns {y_right, y_left}; an edge within 2 cm of the end of what was seen at all
/// [y_seen_min, y_seen_max] (the image border) is NaN: the door may go on beyond it.
std::pair<double, double> door_extent(const std::vector<double>& y_on_plane, double y_seen_min,
                                      double y_seen_max, double max_gap = 0.12);

}  // namespace ajar::perception
