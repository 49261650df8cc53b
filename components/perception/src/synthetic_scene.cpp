#include "ajar/perception/synthetic_scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace ajar::perception::synthetic {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Ray o + t d (local frame of the primitive) against the primitive; returns t and the local
// normal of the first hit in front of the origin.
bool intersect(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double& t_hit,
               Eigen::Vector3d& n_hit) {
  switch (p.kind) {
    case Primitive::Kind::kBox: {
      double t0 = -kInf, t1 = kInf;
      int axis = 0;
      double sign = 1;
      for (int i = 0; i < 3; ++i) {
        const double h = p.size[i];
        if (std::abs(d[i]) < 1e-12) {
          if (o[i] < -h || o[i] > h) return false;
          continue;
        }
        double a = (-h - o[i]) / d[i], b = (h - o[i]) / d[i];
        double s = -1;
        if (a > b) { std::swap(a, b); s = 1; }
        if (a > t0) { t0 = a; axis = i; sign = s; }
        t1 = std::min(t1, b);
        if (t0 > t1) return false;
      }
      if (t0 <= 1e-9) return false;  // inside or behind: not seen from outside
      t_hit = t0;
      n_hit = Eigen::Vector3d::Zero();
      n_hit[axis] = sign;
      return true;
    }
    case Primitive::Kind::kSphere: {
      const double r = p.size.x();
      const double b = o.dot(d), c = o.squaredNorm() - r * r, a = d.squaredNorm();
      const double disc = b * b - a * c;
      if (disc < 0) return false;
      const double t = (-b - std::sqrt(disc)) / a;
      if (t <= 1e-9) return false;
      t_hit = t;
      n_hit = (o + t * d) / r;
      return true;
    }
    case Primitive::Kind::kCylinder: {
      const double r = p.size.x(), h = p.size.z();
      double best = kInf;
      Eigen::Vector3d bn;
      const double a = d.x() * d.x() + d.y() * d.y();
      if (a > 1e-12) {
        const double b = o.x() * d.x() + o.y() * d.y(), c = o.x() * o.x() + o.y() * o.y() - r * r;
        const double disc = b * b - a * c;
        if (disc >= 0) {
          const double t = (-b - std::sqrt(disc)) / a;
          const double z = o.z() + t * d.z();
          if (t > 1e-9 && std::abs(z) <= h) { best = t; bn = Eigen::Vector3d(o.x() + t * d.x(), o.y() + t * d.y(), 0) / r; }
        }
      }
      if (std::abs(d.z()) > 1e-12) {
        for (double zc : {-h, h}) {
          const double t = (zc - o.z()) / d.z();
          if (t <= 1e-9 || t >= best) continue;
          const double x = o.x() + t * d.x(), y = o.y() + t * d.y();
          if (x * x + y * y <= r * r) { best = t; bn = Eigen::Vector3d(0, 0, zc > 0 ? 1 : -1); }
        }
      }
      if (best == kInf) return false;
      t_hit = best;
      n_hit = bn;
      return true;
    }
  }
  return false;
}

// Bounding radius of a primitive about its origin.
double bound_radius(const Primitive& p) {
  switch (p.kind) {
    case Primitive::Kind::kBox: return p.size.norm();
    case Primitive::Kind::kSphere: return p.size.x();
    case Primitive::Kind::kCylinder: return std::hypot(p.size.x(), p.size.z());
  }
  return kInf;
}

}  // namespace

std::uint16_t kinect_depth_mm(double z_true, double n01, const KinectNoise& noise) {
  if (!(z_true >= noise.min_range && z_true <= noise.max_range)) return 0;
  double z = z_true;
  if (noise.enabled) {
    const double dz = z - 0.4;
    z += (0.0012 + 0.0019 * dz * dz) * n01;
    // 11-bit disparity: the depth snaps to the nearest representable raw count.
    const double raw = std::round((1.0 / z - 3.3309) / -0.00307);
    if (raw < 0 || raw > 2046) return 0;
    z = 1.0 / (-0.00307 * raw + 3.3309);
  }
  if (!(z >= noise.min_range && z <= noise.max_range)) return 0;
  return static_cast<std::uint16_t>(std::lround(z * 1000.0));
}

Eigen::Isometry3d camera_pose(const Eigen::Vector3d& position_W, double yaw, double pitch_down) {
  Eigen::Matrix3d R_BC;  // optical (x right, y down, z forward) in body (x fwd, y left, z up)
  R_BC << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  const Eigen::Matrix3d R_WB =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_down, Eigen::Vector3d::UnitY()))
          .toRotationMatrix();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_WB * R_BC;
  X.translation() = position_W;
  return X;
}

Frame render(const Scene& scene, const Intrinsics& K, const Eigen::Isometry3d& X_WC, int width, int height,
             const KinectNoise& noise) {
  Frame f;
  f.width = width;
  f.height = height;
  f.K = K;
  f.X_WC = X_WC;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  std::vector<double> z_true(n, 0.0);
  std::vector<std::array<double, 3>> colour(n, {0, 0, 0});
  // Everything in the camera frame C, so t along the ray (x', y', 1) is the depth z_C itself.
  struct Local {
    Eigen::Isometry3d X_PC;
    Eigen::Vector3d centre_C;
    double radius;
    const Primitive* p;
    int u0, u1, v0, v1;  // conservative image rectangle of the bounding sphere
  };
  std::vector<Local> locals;
  for (const auto& p : scene.primitives) {
    const Eigen::Isometry3d X_CP = X_WC.inverse() * p.X_WP;
    const Eigen::Vector3d c = X_CP.translation();
    const double r = bound_radius(p);
    Local l{X_CP.inverse(), c, r, &p, 0, width - 1, 0, height - 1};
    if (c.z() - r > 0.05) {  // wholly in front: project the sphere's box conservatively
      auto lo = [&](double a) { return std::min((a - r) / (c.z() - r), (a - r) / (c.z() + r)); };
      auto hi = [&](double a) { return std::max((a + r) / (c.z() - r), (a + r) / (c.z() + r)); };
      l.u0 = static_cast<int>(std::floor(K.cx + K.fx * lo(c.x()))) - 1;
      l.u1 = static_cast<int>(std::ceil(K.cx + K.fx * hi(c.x()))) + 1;
      l.v0 = static_cast<int>(std::floor(K.cy + K.fy * lo(c.y()))) - 1;
      l.v1 = static_cast<int>(std::ceil(K.cy + K.fy * hi(c.y()))) + 1;
    } else if (c.z() + r < 0.0) {
      continue;  // wholly behind the camera
    }
    locals.push_back(l);
  }
  const Eigen::Vector3d light_C = Eigen::Vector3d(0.3, -0.5, -1.0).normalized();
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const Eigen::Vector3d d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
      const double dn2 = d.squaredNorm();
      double best = kInf;
      const Local* hit = nullptr;
      Eigen::Vector3d n_best;
      for (const auto& l : locals) {
        if (u < l.u0 || u > l.u1 || v < l.v0 || v > l.v1) continue;
        // Bounding sphere test: distance from the centre to the ray.
        const double tc = l.centre_C.dot(d) / dn2;
        if ((l.centre_C - tc * d).squaredNorm() > l.radius * l.radius) continue;
        if (tc - l.radius / std::sqrt(dn2) > best) continue;
        double t;
        Eigen::Vector3d nl;
        if (intersect(*l.p, l.X_PC * Eigen::Vector3d::Zero(), l.X_PC.linear() * d, t, nl) && t < best) {
          best = t;
          hit = &l;
          n_best = l.X_PC.linear().transpose() * nl;
        }
      }
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      if (!hit) continue;
      z_true[i] = best;
      const double shade = 0.55 + 0.45 * std::abs(n_best.dot(light_C));
      for (int c = 0; c < 3; ++c) colour[i][c] = hit->p->rgb[c] * shade;
    }
  }
  std::mt19937 rng(noise.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  f.depth_mm.assign(n, 0);
  f.rgb.assign(n * 3, 0);
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * width + u;
      // Colour noise: uniform with the standard deviation rgb_noise (one draw for three channels).
      const std::uint32_t bits = noise.enabled ? rng() : 0x808080u;
      for (int c = 0; c < 3; ++c) {
        const double unit = ((bits >> (8 * c)) & 0xFF) / 255.0 - 0.5;  // [-0.5, 0.5], sd 0.289
        const double val = colour[i][c] + (noise.enabled ? noise.rgb_noise * 3.464 * unit : 0.0);
        f.rgb[i * 3 + c] = static_cast<std::uint8_t>(std::clamp(std::lround(val), 0L, 255L));
      }
      const double z = z_true[i];
      if (z <= 0) continue;
      if (noise.enabled) {
        if (uni(rng) < noise.dropout) continue;
        // Projector shadow / mixed pixels next to a depth discontinuity.
        bool edge = false;
        for (int du : {-1, 1}) {
          const int uu = u + du;
          if (uu < 0 || uu >= width) continue;
          const double zn = z_true[i + du];
          if (zn <= 0 || std::abs(zn - z) > noise.shadow_jump) edge = true;
        }
        if (edge && uni(rng) < noise.shadow_prob) continue;
      }
      f.depth_mm[i] = kinect_depth_mm(z, noise.enabled ? gauss(rng) : 0.0, noise);
    }
  }
  return f;
}

DoorScene make_door_scene(const DoorSceneSpec& s) {
  DoorScene out;
  const double c = std::cos(s.door_yaw), sn = std::sin(s.door_yaw);
  const Eigen::Vector3d x_D(c, sn, 0), y_D(-sn, c, 0), z_D = Eigen::Vector3d::UnitZ();
  Eigen::Matrix3d R_WD;
  R_WD.col(0) = x_D;
  R_WD.col(1) = y_D;
  R_WD.col(2) = z_D;
  const Eigen::Vector3d O_D(s.door_x, s.door_y, 0.0);
  auto box = [&](const Eigen::Vector3d& centre_D, const Eigen::Vector3d& half, std::array<std::uint8_t, 3> rgb,
                 Label label) {
    Primitive p;
    p.kind = Primitive::Kind::kBox;
    p.X_WP = Eigen::Isometry3d::Identity();
    p.X_WP.linear() = R_WD;
    p.X_WP.translation() = O_D + R_WD * centre_D;
    p.size = half;
    p.rgb = rgb;
    p.label = label;
    out.scene.primitives.push_back(p);
  };
  const double w = s.door_width, h = s.door_height, t = s.door_thickness;
  // Floor.
  {
    Primitive p;
    p.kind = Primitive::Kind::kBox;
    p.X_WP.translation() = Eigen::Vector3d(2.5, 0, -0.01);
    p.size = Eigen::Vector3d(3.0, 3.0, 0.01);
    p.rgb = {110, 110, 115};
    p.label = Label::kFloor;
    out.scene.primitives.push_back(p);
  }
  const double wall_front = s.recessed ? -0.04 : 0.0;
  const double gap = 0.01, side = 1.5, top = 2.6;
  const double wall_half_t = 0.06;
  const Eigen::Vector3d wall_c(wall_front + wall_half_t, 0, 0);
  if (s.with_door) {
    box(Eigen::Vector3d(t / 2, 0, h / 2), Eigen::Vector3d(t / 2, w / 2, h / 2), s.door_rgb, Label::kDoor);
    const double yl = w / 2 + gap;
    box(wall_c + Eigen::Vector3d(0, yl + side / 2, top / 2), Eigen::Vector3d(wall_half_t, side / 2, top / 2),
        s.wall_rgb, Label::kWall);
    box(wall_c + Eigen::Vector3d(0, -yl - side / 2, top / 2), Eigen::Vector3d(wall_half_t, side / 2, top / 2),
        s.wall_rgb, Label::kWall);
    box(wall_c + Eigen::Vector3d(0, 0, (h + gap + top) / 2), Eigen::Vector3d(wall_half_t, yl, (top - h - gap) / 2),
        s.wall_rgb, Label::kWall);
  } else {
    box(wall_c + Eigen::Vector3d(0, 0, top / 2), Eigen::Vector3d(wall_half_t, side + w, top / 2), s.wall_rgb,
        Label::kWall);
  }
  const HandleModel& m = handle_model(s.handle);
  // Bars and pulls sit with their whole length on the door.
  const double inset = m.type == "bar" ? std::max(s.handle_inset, m.length / 2 + 0.04) : s.handle_inset;
  const double y_mount = s.hinge_left ? -w / 2 + inset : w / 2 - inset;
  Eigen::Isometry3d X_WM = Eigen::Isometry3d::Identity();
  X_WM.linear().col(0) = -y_D;  // viewer's right
  X_WM.linear().col(1) = z_D;
  X_WM.linear().col(2) = -x_D;  // out of the door
  X_WM.translation() = O_D + y_D * y_mount + z_D * s.handle_height;
  // Lever models point to +x_M (viewer's right); mirror them when the hinge is on the left.
  const bool mirror = m.type == "lever" && s.lever_towards_hinge == s.hinge_left;
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (mirror) S(0, 0) = -1;
  if (s.with_door) {
    for (const auto& part : m.parts) {
      Primitive p = part;
      Eigen::Isometry3d X_MP = part.X_WP;
      X_MP.linear() = S * X_MP.linear() * S;
      X_MP.translation() = S * X_MP.translation();
      p.X_WP = X_WM * X_MP;
      p.rgb = s.handle_rgb;
      p.label = Label::kHandle;
      out.scene.primitives.push_back(p);
    }
  }
  DoorTruth& tr = out.truth;
  tr.normal_W = -x_D;
  tr.offset = -tr.normal_W.dot(O_D);
  tr.X_WM = X_WM;
  tr.p_WH = X_WM * (S * m.centre_M);
  tr.pivot_W = X_WM * (S * m.pivot_M);
  tr.type = m.type;
  tr.hinge_left = s.hinge_left;
  tr.hinge_point_W = O_D + y_D * (s.hinge_left ? w / 2 : -w / 2);
  return out;
}

}  // namespace ajar::perception::synthetic
