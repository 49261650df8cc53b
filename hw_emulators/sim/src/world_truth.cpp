#include "ajar/sim/world_truth.hpp"

#include <algorithm>
#include <cmath>

#include "ajar/sim/mjcf_builder.hpp"

namespace ajar::sim {
namespace {

Vec3 to_W(const PlanarPose& X_WD, const Vec3& p_D) {
  const double c = std::cos(X_WD.yaw), s = std::sin(X_WD.yaw);
  return {X_WD.x + c * p_D[0] - s * p_D[1], X_WD.y + s * p_D[0] + c * p_D[1], p_D[2]};
}

std::string type_name(ajar::config::HandleKind k) {
  switch (k) {
    case ajar::config::LEVER: return "lever";
    case ajar::config::KNOB: return "knob";
    case ajar::config::PULL_HANDLE: return "pull_handle";
    case ajar::config::CABINET_BAR: return "bar";
    default: return "unknown";
  }
}

// The grip segment in D of a handle mounted at (0, 0, z) on a face at x = 0; `toward_hinge` is the
// side (+1 left, -1 right) a lever points to (mjcf_fixture.cpp handle_body).
void grip_in_D(const ajar::config::Handle& h, double z, double toward_hinge, Vec3& a, Vec3& b, Vec3& grip) {
  const double so = h.standoff(), L = h.length();
  switch (h.kind()) {
    case ajar::config::LEVER:
      a = {-so, 0, z};
      b = {-so, toward_hinge * L, z};
      grip = {-so, 0.7 * toward_hinge * L, z};
      return;
    case ajar::config::KNOB:
      a = {-so + L, 0, z};
      b = {-so, 0, z};
      grip = {-so + L / 2, 0, z};
      return;
    case ajar::config::PULL_HANDLE:
      a = {-so, 0, z - L / 2};
      b = {-so, 0, z + L / 2};
      grip = {-so, 0, z};
      return;
    default:
      a = {-so, -L / 2, z};
      b = {-so, L / 2, z};
      grip = {-so, 0, z};
      return;
  }
}

}  // namespace

HandleTruth handle_truth(const ajar::config::World& w) {
  HandleTruth t;
  const PlanarPose X_WD = X_WD_of(w);
  const Vec3 n_D{-1, 0, 0};
  const Vec3 n_W = to_W({0, 0, X_WD.yaw}, n_D);
  t.door_normal_W = n_W;
  Vec3 a{}, b{}, g{};
  if (w.has_door()) {
    t.fixture = "door";
    t.handle_type = type_name(w.door().handle().kind());
    const double toward_hinge = w.door().hinge() == ajar::config::HINGE_RIGHT ? -1.0 : 1.0;
    grip_in_D(w.door().handle(), w.door().handle().height(), toward_hinge, a, b, g);
  } else if (w.has_drawer()) {
    t.fixture = "drawer";
    t.handle_type = type_name(w.drawer().handle().kind());
    grip_in_D(w.drawer().handle(), w.drawer().front_height(), 1.0, a, b, g);
  } else {
    t.fixture = "external";
    t.handle_type = "external";
    return t;
  }
  t.known = true;
  t.segment_a_W = to_W(X_WD, a);
  t.segment_b_W = to_W(X_WD, b);
  t.grip_point_W = to_W(X_WD, g);
  return t;
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  Vec3 ab{}, ap{};
  double len2 = 0, dot = 0;
  for (int i = 0; i < 3; ++i) {
    ab[i] = b[i] - a[i];
    ap[i] = p[i] - a[i];
    len2 += ab[i] * ab[i];
    dot += ab[i] * ap[i];
  }
  const double u = len2 > 0 ? std::clamp(dot / len2, 0.0, 1.0) : 0.0;
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double e = ap[i] - u * ab[i];
    d2 += e * e;
  }
  return std::sqrt(d2);
}

}  // namespace ajar::sim
