#include "ajar/perception/door_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ajar::perception {
namespace {

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = static_cast<std::size_t>(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

DoorPlane make_plane(Eigen::Vector3d n_W, const Eigen::Vector3d& point_W, const Eigen::Vector3d& viewer_W) {
  n_W.normalize();
  if (n_W.dot(viewer_W - point_W) < 0) n_W = -n_W;
  DoorPlane p;
  p.n_W = n_W;
  p.offset = -n_W.dot(point_W);
  return p;
}

Eigen::Isometry3d door_frame(const DoorPlane& plane, const Eigen::Vector3d& near_W) {
  Eigen::Vector3d x = -plane.n_W;
  x.z() = 0.0;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitX();  // a floor-like plane: callers reject it
  x.normalize();
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear().col(0) = x;
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = near_W - plane.n_W * plane.height_of(near_W);
  return X;
}

GraspRule default_grasp_rule(const std::string& type) {
  GraspRule r;
  if (type == "lever") {
    r.from_free_end = true;  // seed 002 type 2
    r.alpha = 0.35;
  } else if (type == "pull") {
    r.fingers_vertical = false;  // a vertical bar is closed on from the sides
  }
  return r;
}

bool describe_handle(const HandleEvidence& ev, const DoorPlane& plane, const std::string& type,
                     const GraspRule* rule, Observation& obs) {
  if (ev.handle_W.size() < 15) {
    obs.reason = "only " + std::to_string(ev.handle_W.size()) + " handle points (need 15)";
    return false;
  }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : ev.handle_W) mean += p.cast<double>();
  mean /= static_cast<double>(ev.handle_W.size());
  const Eigen::Isometry3d X_WD = door_frame(plane, mean);
  const Eigen::Isometry3d X_DW = X_WD.inverse();
  std::vector<double> ys, zs, hs;
  ys.reserve(ev.handle_W.size());
  for (const auto& pf : ev.handle_W) {
    const Eigen::Vector3d p = pf.cast<double>();
    const Eigen::Vector3d q = X_DW * p;
    ys.push_back(q.y());
    zs.push_back(q.z());
    hs.push_back(plane.height_of(p));
  }
  // Robust extents: a few flying pixels must not lengthen the handle.
  const double y0 = percentile(ys, 0.005), y1 = percentile(ys, 0.995);
  const double z0 = percentile(zs, 0.005), z1 = percentile(zs, 0.995);
  const double h_front = percentile(hs, 0.97);
  const double y_ext = y1 - y0, z_ext = z1 - z0;
  // The camera sees the front of the part; its axis lies one half-thickness behind it (a round
  // section: the silhouette's short extent is its diameter).
  const double r = 0.5 * std::min(y_ext, z_ext);
  const double h_c = h_front - r;
  const double y_c = 0.5 * (y0 + y1), z_c = 0.5 * (z0 + z1);
  const bool long_is_y = y_ext >= z_ext;
  const double s0 = long_is_y ? y0 : z0, s1 = long_is_y ? y1 : z1;
  const double length = s1 - s0;

  // Mounts (stems, neck, rosette) in the handle's footprint, by position along the long axis. A
  // lever's rosette may lie beyond the end of the part seen in front of the cut (seen on the
  // default lever: 7.7 of its 12 cm in view, the rosette 5 cm past the seen end, the pivot then
  // assumed at the wrong end and the grasped turn pressed the lever against its stop at 150 N):
  // along the axis the footprint reaches kRosetteReach past the ends.
  constexpr double kAcross = 0.015, kRosetteReach = 0.06;  // [m]
  const double a_lo = long_is_y ? kRosetteReach : kAcross, b_lo = long_is_y ? kAcross : kRosetteReach;
  int n_lo = 0, n_mid = 0, n_hi = 0;
  double s_lo_sum = 0, s_hi_sum = 0;
  for (const auto& pf : ev.mount_W) {
    const Eigen::Vector3d q = X_DW * pf.cast<double>();
    if (q.y() < y0 - a_lo || q.y() > y1 + a_lo || q.z() < z0 - b_lo || q.z() > z1 + b_lo) continue;
    const double s = long_is_y ? q.y() : q.z();
    const double t = (s - s0) / std::max(length, 1e-6);
    if (t < 0.3) { ++n_lo; s_lo_sum += s; }
    else if (t > 0.7) { ++n_hi; s_hi_sum += s; }
    else ++n_mid;
  }
  const int n_mount = n_lo + n_mid + n_hi;
  std::string t = type;
  if (t.empty()) {
    const double aspect = length / std::max(std::min(y_ext, z_ext), 1e-3);
    if (aspect < 1.7) t = "knob";
    else if (!long_is_y) t = "pull";
    else if (n_mount > 0 && n_lo > n_mount / 4 && n_hi > n_mount / 4) t = "bar";
    // A lever's rosette (5-6 cm across, twice its grip) stands beside its pivot end and is seen
    // from anywhere in front; a bar's posts are thinner than the bar and hide behind it. Nothing
    // mounted in sight: a bar (campaign of issue 13: every drawer bar called a lever had no mount
    // in sight, every lever had its rosette).
    else if (n_mount == 0) t = "bar";
    else t = "lever";
  }
  obs.handle_type = t;

  const Eigen::Vector3d y_D = X_WD.linear().col(1), z_D = X_WD.linear().col(2);
  const Eigen::Vector3d long_dir = long_is_y ? y_D : z_D;
  auto point_at = [&](double y, double z) {
    const Eigen::Vector3d p0 = X_WD * Eigen::Vector3d(0, y, z);
    return Eigen::Vector3d(p0 - plane.n_W * plane.height_of(p0) + plane.n_W * h_c);
  };
  const Eigen::Vector3d centre = point_at(y_c, z_c);
  auto along = [&](double s) { return long_is_y ? point_at(s, z_c) : point_at(y_c, s); };

  // Lever pivot: the end carrying the neck; without mount evidence the right end (as seen from
  // the robot) is assumed and said so.
  bool pivot_low = true;
  double s_pivot = s0 + r;
  if (t == "lever") {
    if (n_lo + n_hi > 0) {
      pivot_low = n_lo >= n_hi;
      s_pivot = pivot_low ? s_lo_sum / std::max(n_lo, 1) : s_hi_sum / std::max(n_hi, 1);
    } else {
      obs.reason = "lever pivot not seen, assumed at the right end";
    }
  }
  Eigen::Vector3d x_H = long_dir;
  if (t == "lever") x_H = pivot_low ? long_dir : Eigen::Vector3d(-long_dir);
  x_H = (x_H - plane.n_W * plane.n_W.dot(x_H)).normalized();
  Eigen::Isometry3d X_WH = Eigen::Isometry3d::Identity();
  X_WH.linear().col(0) = x_H;
  X_WH.linear().col(2) = plane.n_W;
  X_WH.linear().col(1) = plane.n_W.cross(x_H);
  X_WH.translation() = centre;
  obs.X_WH = X_WH;
  obs.tip_left_W = point_at(y1, z_c);
  obs.tip_right_W = point_at(y0, z_c);
  obs.handle_length = length;
  obs.handle_height = centre.z();
  obs.knob_center_W = t == "lever" ? along(s_pivot) : centre;

  const GraspRule g = rule ? *rule : default_grasp_rule(t);
  if (g.from_free_end && t == "lever") {
    const double s_free = pivot_low ? s1 : s0;
    const double s_grasp = s_free + (pivot_low ? -1.0 : 1.0) * g.alpha * length;
    obs.grasp_point_W = along(s_grasp);
  } else {
    obs.grasp_point_W = centre;
  }
  obs.finger_axis_W = g.fingers_vertical ? Eigen::Vector3d::UnitZ() : y_D;
  obs.approach_W = -plane.n_W;
  return true;
}

Eigen::Vector2d cluster_extent(const std::vector<Eigen::Vector3f>& points_W, const Eigen::Isometry3d& X_WD) {
  const Eigen::Isometry3d X_DW = X_WD.inverse();
  std::vector<double> ys, zs;
  for (const auto& p : points_W) {
    const Eigen::Vector3d q = X_DW * p.cast<double>();
    ys.push_back(q.y());
    zs.push_back(q.z());
  }
  if (ys.empty()) return Eigen::Vector2d::Zero();
  return {percentile(ys, 0.99) - percentile(ys, 0.01), percentile(zs, 0.99) - percentile(zs, 0.01)};
}

void describe_door(const DoorPlane& plane, const Eigen::Isometry3d& X_WD, double y_right, double y_left,
                   Observation& obs) {
  obs.door_normal_W = plane.n_W;
  obs.door_offset = plane.offset;
  obs.hinge_axis_W = Eigen::Vector3d::UnitZ();
  const double y_h = (X_WD.inverse() * obs.X_WH.translation()).y();
  const bool has_r = std::isfinite(y_right), has_l = std::isfinite(y_left);
  double y_hinge = std::numeric_limits<double>::quiet_NaN();
  constexpr double kTypicalWidth = 0.9;  // [m] used only when the hinge edge is out of view
  if (has_r && has_l) {
    y_hinge = std::abs(y_left - y_h) > std::abs(y_right - y_h) ? y_left : y_right;
  } else if (has_r || has_l) {
    const double e = has_r ? y_right : y_left;
    if (std::abs(e - y_h) > 0.3) y_hinge = e;  // far from the handle: the hinge edge
    else y_hinge = has_r ? e + kTypicalWidth : e - kTypicalWidth;  // latch edge seen
  }
  if (!std::isfinite(y_hinge) && obs.handle_type == "lever" && obs.reason.find("pivot not seen") == std::string::npos) {
    // No door edge in sight (a door flush with its wall shows none in depth): a lever's free
    // end points away from the latch edge, towards the hinge (so the hand clears the frame), so
    // the hinge is on the side x_H points to, a typical width away.
    const double dir = (X_WD.inverse().linear() * obs.X_WH.linear().col(0)).y();
    if (std::abs(dir) > 0.5) y_hinge = y_h + (dir > 0 ? kTypicalWidth : -kTypicalWidth);
  }
  if (!std::isfinite(y_hinge)) {
    obs.hinge_side = HingeSide::kUnknown;
    obs.hinge_axis_point_W = Eigen::Vector3d::Zero();
    return;
  }
  obs.hinge_side = y_hinge > y_h ? HingeSide::kLeft : HingeSide::kRight;
  Eigen::Vector3d p = X_WD * Eigen::Vector3d(0, y_hinge, 0);
  p.z() = 0.0;
  obs.hinge_axis_point_W = p;
}

std::pair<double, double> door_extent(const std::vector<double>& y_on_plane, double y_seen_min,
                                      double y_seen_max, double max_gap) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (y_on_plane.empty() || !(y_seen_max > y_seen_min)) return {nan, nan};
  constexpr double kBin = 0.01;
  const int n = static_cast<int>(std::ceil((y_seen_max - y_seen_min) / kBin)) + 1;
  if (n > 100000) return {nan, nan};
  std::vector<int> count(static_cast<std::size_t>(n), 0);
  for (double y : y_on_plane) {
    const int i = static_cast<int>((y - y_seen_min) / kBin);
    if (i >= 0 && i < n) ++count[static_cast<std::size_t>(i)];
  }
  int start = static_cast<int>((0.0 - y_seen_min) / kBin);
  int best = -1;
  for (int d = 0; d <= 10 && best < 0; ++d) {
    for (int c : {start - d, start + d})
      if (c >= 0 && c < n && count[static_cast<std::size_t>(c)] > 0) { best = c; break; }
  }
  if (best < 0) return {nan, nan};
  const int gap_bins = static_cast<int>(max_gap / kBin);
  int lo = best, hi = best;
  for (int i = best, gap = 0; i >= 0 && gap <= gap_bins; --i) {
    if (count[static_cast<std::size_t>(i)] > 0) { lo = i; gap = 0; } else ++gap;
  }
  for (int i = best, gap = 0; i < n && gap <= gap_bins; ++i) {
    if (count[static_cast<std::size_t>(i)] > 0) { hi = i; gap = 0; } else ++gap;
  }
  double y_r = y_seen_min + lo * kBin, y_l = y_seen_min + (hi + 1) * kBin;
  if (y_r < y_seen_min + 0.02) y_r = nan;
  if (y_l > y_seen_max - 0.02) y_l = nan;
  return {y_r, y_l};
}

std::string fixture_of(const FrameView& f, const DoorPlane& plane, const Eigen::Vector3d& handle_W) {
  // [m] from 1.5 cm above the tallest drawer's cabinet (a 35 cm front: its top panel ends 20.5 cm
  // above the handle); a camera that looks low sees only the band's lower rows.
  constexpr double kBandLow = 0.22, kBandHigh = 0.40, kHalfWidth = 0.12, kStep = 0.02;
  constexpr double kOnPlane = 0.03;  // [m] a sample's measured point this near the plane is on it
  const Eigen::Isometry3d X_WD = door_frame(plane, handle_W);
  int on = 0, past = 0;
  for (double dz = kBandLow; dz <= kBandHigh + 1e-9; dz += kStep) {
    for (double dy = -kHalfWidth; dy <= kHalfWidth + 1e-9; dy += kStep) {
      const Eigen::Vector3d q = X_WD * Eigen::Vector3d(0, dy, 0) + Eigen::Vector3d(0, 0, dz);
      const auto uvz = f.project(q);
      if (!uvz) continue;
      const int u = static_cast<int>(std::lround(uvz->x())), v = static_cast<int>(std::lround(uvz->y()));
      if (u < 0 || v < 0 || u >= f.width || v >= f.height) continue;  // out of view
      const std::uint16_t mm = f.depth_mm[static_cast<std::size_t>(v) * f.width + u];
      if (mm == 0) { ++past; continue; }  // no return: nothing within the Kinect's range there
      const double h = plane.height_of(f.point_W(u, v, mm * 1e-3));  // > 0: in front of the plane
      if (std::abs(h) <= kOnPlane) ++on;
      else if (h < 0) ++past;  // seen beyond the plane: it ends below
      // else hidden by something in front (the arm): tells nothing
    }
  }
  const int seen = on + past;
  if (seen < 8) return "unknown";  // not even most of one row of samples
  if (on >= 0.7 * seen) return "door";
  if (past >= 0.7 * seen) return "drawer";
  return "unknown";
}

}  // namespace ajar::perception
