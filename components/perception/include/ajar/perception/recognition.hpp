#pragma once
// Seed 002 III front end, shared by the recognition strategy and the knowledge-base builder (so
// templates are extracted exactly as live views are): pass-through box around the designated
// point, RANSAC door plane (vertical, facing the robot), door edges, the handle's points in front
// of the door within the door's extent, clustered, nearest the designated point.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "ajar/perception/detector.hpp"
#include "ajar/perception/door_geometry.hpp"

namespace ajar::perception {

struct HandleCandidate {
  DoorPlane plane;
  Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();  // door frame at the designated point
  std::vector<Eigen::Vector3f> cluster_W;   // points 2 to 15 cm in front of the door (descriptor input)
  HandleEvidence evidence;                  // split at the 3.5 cm offset for describe_handle
  double y_right = 0, y_left = 0;           // door edges in D (NaN unseen)
  Eigen::Vector3f viewpoint_W = Eigen::Vector3f::Zero();  // the camera
};

std::optional<HandleCandidate> extract_handle_candidate(const DetectorInput& in, const DetectorParams& p,
                                                        std::string& why);

}  // namespace ajar::perception
