#include "ajar/perception/frame.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace ajar::perception {

std::string frame_problem(const FrameView& f) {
  if (!f.depth_mm) return "the frame has no depth buffer";
  if (f.width <= 0 || f.height <= 0 || f.width > 4096 || f.height > 4096)
    return "the frame size " + std::to_string(f.width) + "x" + std::to_string(f.height) + " is not usable";
  const double k[] = {f.K.fx, f.K.fy, f.K.cx, f.K.cy};
  for (double v : k)
    if (!std::isfinite(v)) return "the camera intrinsics are not finite (fx fy cx cy)";
  if (!(f.K.fx > 1.0) || !(f.K.fy > 1.0)) return "the focal lengths fx, fy must be positive pixels";
  if (!f.X_WC.matrix().allFinite()) return "the camera pose X_WC is not finite";
  const double det = f.X_WC.linear().determinant();
  if (std::abs(det - 1.0) > 1e-3) return "the camera pose X_WC has no rotation (quaternion not unit?)";
  return {};
}

std::vector<Eigen::Vector3f> points_in_box(const FrameView& f, const Eigen::Vector3d& lo,
                                           const Eigen::Vector3d& hi, std::vector<int>* pixel_index) {
  std::vector<Eigen::Vector3f> out;
  if (pixel_index) pixel_index->clear();
  // Image rectangle and depth range spanned by the box's corners; a corner behind the camera
  // widens the rectangle to the whole image.
  int u0 = f.width, u1 = -1, v0 = f.height, v1 = -1;
  double z_min = 1e9, z_max = 0;
  bool behind = false;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p((c & 1) ? hi.x() : lo.x(), (c & 2) ? hi.y() : lo.y(), (c & 4) ? hi.z() : lo.z());
    const auto q = f.project(p);
    if (!q) { behind = true; z_min = 0; continue; }
    u0 = std::min(u0, static_cast<int>(std::floor(q->x())));
    u1 = std::max(u1, static_cast<int>(std::ceil(q->x())));
    v0 = std::min(v0, static_cast<int>(std::floor(q->y())));
    v1 = std::max(v1, static_cast<int>(std::ceil(q->y())));
    z_min = std::min(z_min, q->z());
    z_max = std::max(z_max, q->z());
  }
  if (behind) { u0 = 0; v0 = 0; u1 = f.width - 1; v1 = f.height - 1; z_max = 1e9; }
  u0 = std::max(u0, 0); v0 = std::max(v0, 0);
  u1 = std::min(u1, f.width - 1); v1 = std::min(v1, f.height - 1);
  if (u0 > u1 || v0 > v1) return out;
  const auto zmin_mm = static_cast<int>(std::floor(z_min * 1000.0)) - 1;
  const auto zmax_mm = static_cast<int>(std::min(std::ceil(z_max * 1000.0) + 1, 70000.0));
  const Eigen::Matrix3f R = f.X_WC.linear().cast<float>();
  const Eigen::Vector3f t = f.X_WC.translation().cast<float>();
  const Eigen::Vector3f lof = lo.cast<float>(), hif = hi.cast<float>();
  const float ifx = static_cast<float>(1.0 / f.K.fx), ify = static_cast<float>(1.0 / f.K.fy);
  const float cx = static_cast<float>(f.K.cx), cy = static_cast<float>(f.K.cy);
  out.reserve(static_cast<std::size_t>((u1 - u0 + 1) * (v1 - v0 + 1)) / 2);
  for (int v = v0; v <= v1; ++v) {
    const std::uint16_t* row = f.depth_mm + static_cast<std::ptrdiff_t>(v) * f.width;
    const float yn = (static_cast<float>(v) - cy) * ify;
    for (int u = u0; u <= u1; ++u) {
      const int d = row[u];
      if (d == 0 || d < zmin_mm || d > zmax_mm) continue;
      const float z = static_cast<float>(d) * 0.001f;
      const Eigen::Vector3f p = R * Eigen::Vector3f((static_cast<float>(u) - cx) * ifx * z, yn * z, z) + t;
      if ((p.array() < lof.array()).any() || (p.array() > hif.array()).any()) continue;
      out.push_back(p);
      if (pixel_index) pixel_index->push_back(v * f.width + u);
    }
  }
  return out;
}

}  // namespace ajar::perception
