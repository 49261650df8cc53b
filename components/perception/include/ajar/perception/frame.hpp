#pragma once
// One registered depth + RGB frame as perception sees it (the payload of `camera/frame`,
// ajar::msg::CameraFrame), as a non-owning view so a loaned DDS sample is never copied.
// Pixel (u, v) = (column, row) at index v * width + u. Depth is the optical-axis distance z_C in
// millimetres, 0 = invalid. Camera optical frame C: x right, y down, z forward; X_WC is C in the
// world W (robot base at start: x forward, y left, z up, origin on the floor).
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

namespace ajar::perception {

struct Intrinsics {
  double fx = 594.2, fy = 594.2;  // [px] Kinect v1 depth focal length
  double cx = 319.5, cy = 239.5;  // [px]
};

struct FrameView {
  const std::uint16_t* depth_mm = nullptr;  // width * height [mm], 0 = invalid
  const std::uint8_t* rgb = nullptr;        // width * height * 3 (rgb8), may be null
  int width = 0;
  int height = 0;
  Intrinsics K;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();

  /// Point in W of pixel (u, v) at depth z [m].
  Eigen::Vector3d point_W(double u, double v, double z) const {
    return X_WC * Eigen::Vector3d((u - K.cx) / K.fx * z, (v - K.cy) / K.fy * z, z);
  }
  /// Pixel (u, v) and depth z_C of a point in W; empty when behind the camera.
  std::optional<Eigen::Vector3d> project(const Eigen::Vector3d& p_W) const {
    const Eigen::Vector3d p_C = X_WC.inverse() * p_W;
    if (!(p_C.z() > 1e-6)) return std::nullopt;
    return Eigen::Vector3d(K.fx * p_C.x() / p_C.z() + K.cx, K.fy * p_C.y() / p_C.z() + K.cy, p_C.z());
  }
};

/// An owning frame (synthetic scenes, tests, the knowledge-base builder).
struct Frame {
  int width = 640;
  int height = 480;
  Intrinsics K;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  std::vector<std::uint16_t> depth_mm;
  std::vector<std::uint8_t> rgb;

  FrameView view() const {
    FrameView v;
    v.depth_mm = depth_mm.data();
    v.rgb = rgb.empty() ? nullptr : rgb.data();
    v.width = width;
    v.height = height;
    v.K = K;
    v.X_WC = X_WC;
    return v;
  }
};

/// Pixels of `frame` inside the axis-aligned box [lo, hi] of W, as points in W (invalid depth and
/// points outside the box dropped). Only the image rectangle the box projects to is visited, so
/// the cost is that of the box, not of the frame. `pixel_index` (optional) gets v * width + u.
std::vector<Eigen::Vector3f> points_in_box(const FrameView& frame, const Eigen::Vector3d& lo,
                                           const Eigen::Vector3d& hi,
                                           std::vector<int>* pixel_index = nullptr);

/// Checks that a frame can be used at all; returns an empty string or the reason it cannot
/// (null buffers, bad size, non-finite intrinsics or pose).
std::string frame_problem(const FrameView& frame);

}  // namespace ajar::perception
