#pragma once
// Seed 001 IV-C: points to a 3-D occupancy grid, clustered by 26-connected component labelling.
// Used with the door frame's 2 cm x 0.25 cm x 2 cm cells (geometric) and 1 cm cells (recognition).
#include <vector>

#include <Eigen/Core>

namespace ajar::perception {

struct GridCluster {
  std::vector<int> points;        // indices into the input
  Eigen::Vector3d lo, hi;         // extent of the occupied cells [m], in the input's frame
};

/// `pts` in a local frame, grid over the box [lo, hi] with `cell` sizes. Each point marks the
/// cells its pixel footprint covers along y (+- `half_footprint_y[i]`, may be empty = its own
/// cell only), so a grid finer than the pixel spacing stays connected. Returns the clusters
/// largest first; points outside the box belong to none.
std::vector<GridCluster> grid_clusters(const std::vector<Eigen::Vector3d>& pts, const Eigen::Vector3d& lo,
                                       const Eigen::Vector3d& hi, const Eigen::Vector3d& cell,
                                       const std::vector<double>& half_footprint_y);

}  // namespace ajar::perception
