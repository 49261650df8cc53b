// PCL translation unit 2 of 2: normals, VFH and CVFH (seed 002 III: knob recognition).
#include <pcl/features/cvfh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/features/vfh.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "ajar/perception/pcl_backend.hpp"

namespace ajar::perception {
namespace {

struct Prepared {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud{new pcl::PointCloud<pcl::PointXYZ>};
  pcl::PointCloud<pcl::Normal>::Ptr normals{new pcl::PointCloud<pcl::Normal>};
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree{new pcl::search::KdTree<pcl::PointXYZ>};
};

Prepared prepare(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& vp, double radius) {
  Prepared p;
  p.cloud->points.reserve(points.size());
  for (const auto& q : points) p.cloud->points.emplace_back(q.x(), q.y(), q.z());
  p.cloud->width = static_cast<std::uint32_t>(p.cloud->points.size());
  p.cloud->height = 1;
  p.tree->setInputCloud(p.cloud);
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(p.cloud);
  ne.setSearchMethod(p.tree);
  ne.setRadiusSearch(radius);
  ne.setViewPoint(vp.x(), vp.y(), vp.z());
  ne.compute(*p.normals);
  // Points without enough neighbours get NaN normals; VFH and CVFH must not see them.
  pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::PointCloud<pcl::Normal>::Ptr n(new pcl::PointCloud<pcl::Normal>);
  for (std::size_t i = 0; i < p.normals->size(); ++i) {
    const auto& nn = (*p.normals)[i];
    if (!std::isfinite(nn.normal_x) || !std::isfinite(nn.normal_y) || !std::isfinite(nn.normal_z)) continue;
    c->points.push_back((*p.cloud)[i]);
    n->points.push_back(nn);
  }
  if (c->size() != p.cloud->size()) {
    c->width = static_cast<std::uint32_t>(c->points.size());
    c->height = 1;
    n->width = c->width;
    n->height = 1;
    p.cloud = c;
    p.normals = n;
    p.tree.reset(new pcl::search::KdTree<pcl::PointXYZ>);
    p.tree->setInputCloud(p.cloud);
  }
  return p;
}

Histogram308 to_array(const pcl::VFHSignature308& s) {
  Histogram308 h;
  for (int i = 0; i < 308; ++i) h[static_cast<std::size_t>(i)] = s.histogram[i];
  return h;
}

}  // namespace

std::optional<Histogram308> vfh_descriptor(const std::vector<Eigen::Vector3f>& points,
                                           const Eigen::Vector3f& viewpoint, double normal_radius) {
  if (points.size() < 10) return std::nullopt;
  Prepared p = prepare(points, viewpoint, normal_radius);
  if (p.cloud->size() < 10) return std::nullopt;
  pcl::VFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> vfh;
  vfh.setInputCloud(p.cloud);
  vfh.setInputNormals(p.normals);
  vfh.setSearchMethod(p.tree);
  vfh.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  vfh.setNormalizeBins(true);
  pcl::PointCloud<pcl::VFHSignature308> out;
  vfh.compute(out);
  if (out.size() != 1) return std::nullopt;
  return to_array(out[0]);
}

std::vector<Histogram308> cvfh_descriptor(const std::vector<Eigen::Vector3f>& points,
                                          const Eigen::Vector3f& viewpoint, double normal_radius) {
  std::vector<Histogram308> result;
  if (points.size() < 10) return result;
  Prepared p = prepare(points, viewpoint, normal_radius);
  if (p.cloud->size() < 10) return result;
  pcl::CVFHEstimation<pcl::PointXYZ, pcl::Normal, pcl::VFHSignature308> cvfh;
  cvfh.setInputCloud(p.cloud);
  cvfh.setInputNormals(p.normals);
  cvfh.setSearchMethod(p.tree);
  cvfh.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  // Smooth regions: normals within 5 deg, curvature below 1; clusters closer than 1 cm join.
  cvfh.setEPSAngleThreshold(static_cast<float>(5.0 / 180.0 * M_PI));
  cvfh.setCurvatureThreshold(1.0f);
  cvfh.setClusterTolerance(0.01f);
  cvfh.setMinPoints(10);
  cvfh.setNormalizeBins(true);
  pcl::PointCloud<pcl::VFHSignature308> out;
  cvfh.compute(out);
  for (const auto& s : out) result.push_back(to_array(s));
  return result;
}

float histogram_distance(const Histogram308& a, const Histogram308& b) {
  float d = 0.f;
  for (std::size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
  return d;
}

}  // namespace ajar::perception
