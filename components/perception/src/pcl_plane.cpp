// PCL translation unit 1 of 2: RANSAC plane (seed 002 III: the door plane).
#include <pcl/ModelCoefficients.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "ajar/perception/pcl_backend.hpp"

namespace ajar::perception {

std::optional<PlaneFit> ransac_plane(const std::vector<Eigen::Vector3f>& points, double threshold,
                                     int min_inliers, int max_iterations) {
  if (static_cast<int>(points.size()) < std::max(min_inliers, 3)) return std::nullopt;
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->points.reserve(points.size());
  for (const auto& p : points) cloud->points.emplace_back(p.x(), p.y(), p.z());
  cloud->width = static_cast<std::uint32_t>(cloud->points.size());
  cloud->height = 1;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(threshold);
  seg.setMaxIterations(max_iterations);
  seg.setInputCloud(cloud);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coeff;
  seg.segment(inliers, coeff);
  if (static_cast<int>(inliers.indices.size()) < min_inliers || coeff.values.size() != 4) return std::nullopt;
  PlaneFit fit;
  Eigen::Vector3d n(coeff.values[0], coeff.values[1], coeff.values[2]);
  const double norm = n.norm();
  if (!(norm > 1e-9)) return std::nullopt;
  fit.n = n / norm;
  fit.offset = coeff.values[3] / norm;
  fit.inliers = std::move(inliers.indices);
  return fit;
}

}  // namespace ajar::perception
