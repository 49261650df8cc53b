#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "ajar/perception/grid_clusters.hpp"
#include "ajar/perception/pcl_backend.hpp"
#include "ajar/perception/recognition.hpp"
#include "strategies.hpp"

namespace ajar::perception {
namespace {

// Least-squares plane through the points within `tol` of `plane` (PCA), facing `viewer`.
DoorPlane refine_plane(const std::vector<Eigen::Vector3f>& pts, DoorPlane plane, double tol,
                       const Eigen::Vector3d& viewer) {
  for (int round = 0; round < 3; ++round) {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    int n = 0;
    for (const auto& p : pts)
      if (std::abs(plane.height_of(p.cast<double>())) < tol) { m += p.cast<double>(); ++n; }
    if (n < 10) return plane;
    m /= n;
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const auto& p : pts) {
      const Eigen::Vector3d q = p.cast<double>();
      if (std::abs(plane.height_of(q)) < tol) C += (q - m) * (q - m).transpose();
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
    plane = make_plane(es.eigenvectors().col(0), m, viewer);
    tol *= 0.7;
  }
  return plane;
}

}  // namespace

std::pair<double, double> door_edges_from_frame(const FrameView& f, const DoorPlane& plane,
                                                const Eigen::Isometry3d& X_WD) {
  const Eigen::Vector3d o = X_WD.translation();
  const Eigen::Vector3d c = f.X_WC.translation();
  const double reach = (o - c).head<2>().norm() + 2.0;
  const Eigen::Vector3d lo(c.x() - reach, c.y() - reach, o.z() - 0.1), hi(c.x() + reach, c.y() + reach, o.z() + 0.1);
  const Eigen::Isometry3d X_DW = X_WD.inverse();
  std::vector<double> on_plane;
  double y_min = 1e9, y_max = -1e9;
  for (const auto& p : points_in_box(f, lo, hi)) {
    const Eigen::Vector3d q = p.cast<double>();
    const double y = (X_DW * q).y();
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
    if (std::abs(plane.height_of(q)) < 0.015) on_plane.push_back(y);
  }
  return door_extent(on_plane, y_min, y_max);
}

std::optional<HandleCandidate> extract_handle_candidate(const DetectorInput& in, const DetectorParams& p,
                                                        std::string& why) {
  const FrameView& f = in.frame;
  const Eigen::Vector3d viewer = f.X_WC.translation();
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(p.passthrough_half_size);
  const auto pts = points_in_box(f, in.p_W_designated - half, in.p_W_designated + half);  // pass-through
  if (pts.size() < 300) {
    why = "only " + std::to_string(pts.size()) + " valid depth points within " +
          std::to_string(p.passthrough_half_size) + " m of the designated point";
    return std::nullopt;
  }
  // RANSAC on a subsample (the plane needs thousands of points, not a hundred thousand).
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 4000);
  std::vector<Eigen::Vector3f> sub;
  for (std::size_t i = 0; i < pts.size(); i += stride) sub.push_back(pts[i]);
  const Eigen::Vector3d fwd = f.X_WC.linear().col(2);
  const Eigen::Vector2d heading = fwd.head<2>().normalized();
  std::optional<DoorPlane> door;
  std::string rejected;
  for (int attempt = 0; attempt < 3 && !door; ++attempt) {
    // Enough iterations that a tilted plane through door and wall (4 cm apart) does not win.
    const auto fit = ransac_plane(sub, p.ransac_threshold, std::max<int>(100, static_cast<int>(sub.size() / 10)), 1000);
    if (!fit) break;
    const DoorPlane cand = make_plane(fit->n, sub[static_cast<std::size_t>(fit->inliers.front())].cast<double>(), viewer);
    const bool vertical = std::abs(cand.n_W.z()) < std::sin(20.0 * M_PI / 180.0);
    const bool facing = -cand.n_W.head<2>().normalized().dot(heading) > std::cos(p.max_facing_angle + 0.17);
    if (vertical && facing) { door = cand; break; }
    rejected += vertical ? " not facing the robot;" : " not vertical;";
    std::vector<char> in_plane(sub.size(), 0);
    for (int i : fit->inliers) in_plane[static_cast<std::size_t>(i)] = 1;
    std::vector<Eigen::Vector3f> rest;
    for (std::size_t i = 0; i < sub.size(); ++i)
      if (!in_plane[i]) rest.push_back(sub[i]);
    sub.swap(rest);
  }
  if (!door) {
    why = "no door plane near the designated point (RANSAC:" + (rejected.empty() ? std::string(" no plane") : rejected) + ")";
    return std::nullopt;
  }
  HandleCandidate hc;
  hc.plane = refine_plane(pts, *door, p.ransac_threshold, viewer);
  hc.viewpoint_W = viewer.cast<float>();
  Eigen::Isometry3d X_WD = door_frame(hc.plane, in.p_W_designated);
  const auto [y_r, y_l] = door_edges_from_frame(f, hc.plane, X_WD);
  hc.y_right = y_r;
  hc.y_left = y_l;
  // Knob points: in front of the door, within the door's extent, near the designated point.
  const Eigen::Isometry3d X_DW = X_WD.inverse();
  std::vector<Eigen::Vector3d> front_D;
  std::vector<Eigen::Vector3f> front_W, mount_W;
  for (const auto& q : pts) {
    const Eigen::Vector3d pw = q.cast<double>();
    const double h = hc.plane.height_of(pw);
    if (h < 0.008 || h > p.handle_max_offset) continue;
    const Eigen::Vector3d d = X_DW * pw;
    if ((std::isfinite(y_r) && d.y() < y_r + 0.005) || (std::isfinite(y_l) && d.y() > y_l - 0.005)) continue;
    if ((pw - in.p_W_designated).norm() > 0.3) continue;
    if (h < p.handle_recognition_min_offset) { mount_W.push_back(q); continue; }
    front_D.push_back(d);
    front_W.push_back(q);
  }
  const Eigen::Vector3d c_D = X_DW * in.p_W_designated;
  const auto clusters = grid_clusters(front_D, c_D - Eigen::Vector3d::Constant(0.32), c_D + Eigen::Vector3d::Constant(0.32),
                                      Eigen::Vector3d::Constant(0.01), {});
  const GridCluster* best = nullptr;
  double best_d = 1e9;
  for (const auto& cl : clusters) {
    if (cl.points.size() < 30) continue;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int i : cl.points) m += front_D[static_cast<std::size_t>(i)];
    m /= static_cast<double>(cl.points.size());
    const double d = (m - c_D).norm();
    if (d < best_d) { best_d = d; best = &cl; }
  }
  if (!best || best_d > p.max_point_distance + 0.1) {
    why = "no object in front of the door near the designated point (" + std::to_string(clusters.size()) + " clusters)";
    return std::nullopt;
  }
  for (int i : best->points) {
    const Eigen::Vector3f& q = front_W[static_cast<std::size_t>(i)];
    hc.cluster_W.push_back(q);
    if (hc.plane.height_of(q.cast<double>()) >= p.handle_min_offset) hc.evidence.handle_W.push_back(q);
    else hc.evidence.mount_W.push_back(q);
  }
  if (hc.evidence.handle_W.size() < 15) hc.evidence.handle_W = hc.cluster_W;
  hc.evidence.mount_W.insert(hc.evidence.mount_W.end(), mount_W.begin(), mount_W.end());
  hc.X_WD = X_WD;
  return hc;
}

}  // namespace ajar::perception
