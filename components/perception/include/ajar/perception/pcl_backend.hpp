#pragma once
// The only door to PCL: RANSAC plane fitting and the VFH / CVFH global descriptors. PCL headers
// stay inside src/pcl_plane.cpp and src/pcl_descriptors.cpp (they are slow to compile); callers
// pass and get plain Eigen / std types.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace ajar::perception {

struct PlaneFit {
  Eigen::Vector3d n = Eigen::Vector3d::UnitX();  // unit (sign arbitrary)
  double offset = 0.0;                          // n . p + offset = 0
  std::vector<int> inliers;                     // indices into the input
};

/// PCL SACSegmentation (SACMODEL_PLANE, RANSAC) on `points` with inlier `threshold` [m];
/// coefficients refined on the inliers. Empty when no plane has at least `min_inliers`.
std::optional<PlaneFit> ransac_plane(const std::vector<Eigen::Vector3f>& points, double threshold,
                                     int min_inliers, int max_iterations = 200);

using Histogram308 = std::array<float, 308>;

/// VFH (PCL VFHEstimation, 308 bins, bins normalised) of a cluster seen from `viewpoint` [W],
/// with normals from a `normal_radius` neighbourhood. Empty with fewer than 10 points.
std::optional<Histogram308> vfh_descriptor(const std::vector<Eigen::Vector3f>& points,
                                           const Eigen::Vector3f& viewpoint, double normal_radius);

/// CVFH (PCL CVFHEstimation): one histogram per smooth region of the cluster.
std::vector<Histogram308> cvfh_descriptor(const std::vector<Eigen::Vector3f>& points,
                                          const Eigen::Vector3f& viewpoint, double normal_radius);

/// L1 distance between two histograms (the metric of the nearest-neighbour match).
float histogram_distance(const Histogram308& a, const Histogram308& b);

}  // namespace ajar::perception
