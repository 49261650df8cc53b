// The handle catalogue: parametric door handles and look-alike distractors built from boxes,
// spheres and cylinders in the mount frame M (x to the viewer's right along the door, y up, z out
// of the door). Dimensions are those of common hardware (lever bars 11-15 cm at 5-6 cm from the
// door, knobs 50-65 mm, pull handles 20-30 cm, cabinet bars 128-192 mm hole spacing).
#include <stdexcept>

#include "ajar/perception/synthetic_scene.hpp"

namespace ajar::perception::synthetic {
namespace {

using Kind = Primitive::Kind;

Primitive prim(Kind k, const Eigen::Vector3d& centre, const Eigen::Vector3d& size, const Eigen::Matrix3d& R) {
  Primitive p;
  p.kind = k;
  p.X_WP = Eigen::Isometry3d::Identity();
  p.X_WP.linear() = R;
  p.X_WP.translation() = centre;
  p.size = size;
  return p;
}

const Eigen::Matrix3d kAlongZ = Eigen::Matrix3d::Identity();
// Cylinder axes: local z rotated onto M's x or y.
const Eigen::Matrix3d kAlongX = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
const Eigen::Matrix3d kAlongY = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();

Primitive cyl_z(double x, double y, double z0, double z1, double r) {
  return prim(Kind::kCylinder, {x, y, (z0 + z1) / 2}, {r, r, (z1 - z0) / 2}, kAlongZ);
}
Primitive cyl_x(double x0, double x1, double y, double z, double r) {
  return prim(Kind::kCylinder, {(x0 + x1) / 2, y, z}, {r, r, (x1 - x0) / 2}, kAlongX);
}
Primitive cyl_y(double x, double y0, double y1, double z, double r) {
  return prim(Kind::kCylinder, {x, (y0 + y1) / 2, z}, {r, r, (y1 - y0) / 2}, kAlongY);
}
Primitive box(const Eigen::Vector3d& c, const Eigen::Vector3d& half) { return prim(Kind::kBox, c, half, kAlongZ); }
Primitive sphere(const Eigen::Vector3d& c, double r) { return prim(Kind::kSphere, c, {r, r, r}, kAlongZ); }

HandleModel lever(const std::string& name, double len, double r, double standoff, bool flat, bool drop) {
  HandleModel m{name, "lever", {}, {}, {}, len};
  m.parts.push_back(cyl_z(0, 0, 0, 0.01, 0.026));                  // rosette
  m.parts.push_back(cyl_z(0, 0, 0.01, standoff, 0.009));           // neck
  const double x0 = -0.012, x1 = len + x0;
  if (flat) m.parts.push_back(box({(x0 + x1) / 2, 0, standoff}, {(x1 - x0) / 2, 0.011, 0.0065}));
  else m.parts.push_back(cyl_x(x0, x1, 0, standoff, r));
  if (drop) m.parts.push_back(box({x1 - 0.008, -0.015, standoff}, {0.008, 0.015, r}));
  m.centre_M = Eigen::Vector3d((x0 + x1) / 2, 0, standoff);
  m.pivot_M = Eigen::Vector3d(0, 0, standoff);
  return m;
}

HandleModel knob(const std::string& name, double r, double z, bool disk, double half_depth) {
  HandleModel m{name, "knob", {}, {}, {}, 2 * r};
  m.parts.push_back(cyl_z(0, 0, 0, 0.008, 0.028));  // rosette
  m.parts.push_back(cyl_z(0, 0, 0.008, z, 0.011));  // stem
  if (disk) m.parts.push_back(cyl_z(0, 0, z - half_depth, z + half_depth, r));
  else m.parts.push_back(sphere({0, 0, z}, r));
  m.centre_M = Eigen::Vector3d(0, 0, z);
  m.pivot_M = m.centre_M;
  return m;
}

// Two standoffs and a grip along `vertical ? y : x`.
HandleModel bar(const std::string& name, const std::string& type, double spacing, double r, double standoff,
                bool vertical, bool square) {
  const double len = spacing + 0.04;
  HandleModel m{name, type, {}, {}, {}, len};
  for (double s : {-spacing / 2, spacing / 2}) {
    if (vertical) m.parts.push_back(cyl_z(0, s, 0, standoff, 0.007));
    else m.parts.push_back(cyl_z(s, 0, 0, standoff, 0.007));
  }
  if (square) {
    const Eigen::Vector3d half = vertical ? Eigen::Vector3d(r, len / 2, r) : Eigen::Vector3d(len / 2, r, r);
    m.parts.push_back(box({0, 0, standoff}, half));
  } else if (vertical) {
    m.parts.push_back(cyl_y(0, -len / 2, len / 2, standoff, r));
  } else {
    m.parts.push_back(cyl_x(-len / 2, len / 2, 0, standoff, r));
  }
  m.centre_M = Eigen::Vector3d(0, 0, standoff);
  m.pivot_M = m.centre_M;
  return m;
}

HandleModel distractor(const std::string& name, std::vector<Primitive> parts, const Eigen::Vector3d& centre) {
  HandleModel m{name, "distractor", std::move(parts), centre, centre, 0.0};
  return m;
}

std::vector<HandleModel> build() {
  std::vector<HandleModel> c;
  c.push_back(lever("lever_round_13", 0.13, 0.0095, 0.055, false, false));
  c.push_back(lever("lever_round_11", 0.11, 0.009, 0.052, false, false));
  c.push_back(lever("lever_round_15", 0.15, 0.011, 0.060, false, false));
  c.push_back(lever("lever_flat_13", 0.13, 0.0065, 0.055, true, false));
  c.push_back(lever("lever_drop_14", 0.14, 0.0095, 0.058, false, true));
  c.push_back(knob("knob_sphere_55", 0.0275, 0.065, false, 0));
  c.push_back(knob("knob_sphere_65", 0.0325, 0.070, false, 0));
  c.push_back(knob("knob_mushroom_60", 0.030, 0.062, true, 0.012));
  c.push_back(knob("knob_cylinder_48", 0.024, 0.058, true, 0.020));
  c.push_back(bar("pull_round_25", "pull", 0.21, 0.0125, 0.060, true, false));
  c.push_back(bar("pull_round_32", "pull", 0.28, 0.0125, 0.060, true, false));
  c.push_back(bar("pull_square_22", "pull", 0.18, 0.011, 0.055, true, true));
  c.push_back(bar("bar_round_17", "bar", 0.128, 0.007, 0.042, false, false));
  c.push_back(bar("bar_round_23", "bar", 0.192, 0.008, 0.045, false, false));
  c.push_back(bar("bar_square_18", "bar", 0.14, 0.007, 0.042, false, true));
  // Look-alikes: things on doors that protrude like handles but are not.
  c.push_back(distractor("thermostat", {box({0, 0, 0.025}, {0.045, 0.06, 0.025})}, {0, 0, 0.025}));
  c.push_back(distractor("coat_hook", {cyl_z(0, 0, 0, 0.06, 0.008), cyl_y(0, 0, 0.035, 0.06, 0.008)},
                         {0, 0.01, 0.05}));
  c.push_back(distractor("ball_stop", {cyl_z(0, 0, 0, 0.03, 0.01), sphere({0, 0, 0.045}, 0.018)}, {0, 0, 0.045}));
  c.push_back(distractor("name_block", {box({0, 0, 0.025}, {0.08, 0.03, 0.025})}, {0, 0, 0.025}));
  c.push_back(distractor("t_peg", {cyl_z(0, 0, 0, 0.05, 0.01), cyl_y(0, -0.035, 0.035, 0.055, 0.01)},
                         {0, 0, 0.055}));
  c.push_back(distractor("cube_6", {box({0, 0, 0.03}, {0.03, 0.03, 0.03})}, {0, 0, 0.03}));
  return c;
}

}  // namespace

const std::vector<HandleModel>& handle_catalogue() {
  static const std::vector<HandleModel> catalogue = build();  // immutable, built once
  return catalogue;
}

const HandleModel& handle_model(const std::string& name) {
  for (const auto& m : handle_catalogue())
    if (m.name == name) return m;
  std::string known;
  for (const auto& m : handle_catalogue()) known += " " + m.name;
  throw std::invalid_argument("unknown handle model '" + name + "'; known:" + known);
}

}  // namespace ajar::perception::synthetic
