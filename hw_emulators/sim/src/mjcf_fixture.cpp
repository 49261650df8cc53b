// MJCF of the fixture in frame D (world.proto): a door in its wall, a drawer in its cabinet, or a
// user's door model spliced in. The hinge (or slide) is `fixture_joint`, positive = opening; the
// lever or knob rotation is `latch_joint`, positive = towards unlatching; the grip is body `handle`.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "ajar/sim/mjcf_builder.hpp"
#include "ajar/sim/world_file.hpp"
#include "mjcf_external.hpp"

namespace ajar::sim {
namespace {

using ajar::config::Handle;

const char* kEnv = " contype=\"1\" conaffinity=\"2\"";  // touched by the robot only
const char* kWallRgba = "0.82 0.80 0.74 1";
const char* kDoorRgba = "0.55 0.36 0.2 1";
const char* kMetalRgba = "0.75 0.75 0.78 1";

std::string n(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

std::string box(double cx, double cy, double cz, double hx, double hy, double hz, const char* rgba) {
  std::ostringstream s;
  s << "<geom type=\"box\" pos=\"" << n(cx) << ' ' << n(cy) << ' ' << n(cz) << "\" size=\"" << n(hx) << ' ' << n(hy)
    << ' ' << n(hz) << "\" rgba=\"" << rgba << "\"" << kEnv << "/>\n";
  return s.str();
}

// Handle geoms: priority 1 so that their friction decides a contact with the pads (MuJoCo takes
// the larger of two friction coefficients otherwise, and the slip test could never lower it).
std::string capsule(const double a[3], const double b[3], double r, const char* rgba, double friction, const char* type = "capsule") {
  std::ostringstream s;
  s << "<geom type=\"" << type << "\" fromto=\"" << n(a[0]) << ' ' << n(a[1]) << ' ' << n(a[2]) << ' ' << n(b[0]) << ' '
    << n(b[1]) << ' ' << n(b[2]) << "\" size=\"" << n(r) << "\" rgba=\"" << rgba << "\" friction=\"" << n(friction)
    << " 0.005 0.0001\" priority=\"1\"" << kEnv << "/>\n";
  return s.str();
}

// A stiff limit (5 ms time constant instead of MuJoCo's 20 ms): the latch, stop and obstacle
// give way by a fraction of a millimetre under 50 N, as a steel bolt or a wooden stop does.
std::string joint_params(double stiffness, double springref, double damping, double friction) {
  std::ostringstream s;
  s << " stiffness=\"" << n(stiffness) << "\" springref=\"" << n(springref) << "\" damping=\"" << n(damping)
    << "\" frictionloss=\"" << n(friction) << "\" solreflimit=\"0.005 1\"";
  return s.str();
}

// The handle body at the mount point (the handle axis on the door face), in its parent's frame
// at `pos`. `toward_hinge` is +1 / -1: the side of the door the hinge is on (a lever points there).
std::string handle_body(const Handle& h, const double pos[3], double toward_hinge, bool movable) {
  std::ostringstream x;
  const double so = h.standoff(), r = h.radius(), L = h.length(), mu = h.friction();
  x << "<body name=\"" << names::kHandleBody << "\" pos=\"" << detail::vec(pos) << "\">\n";
  const double o[3] = {0, 0, 0};
  switch (h.kind()) {
    case ajar::config::LEVER: {
      // Turning down moves the free end (at y = toward_hinge * L) to -z: a rotation about
      // -toward_hinge * x. The spring rests against the stop at 0 with a preload.
      const double ax = h.turn() == ajar::config::TURN_UP ? toward_hinge : -toward_hinge;
      const double ref = h.spring() > 0 ? -h.preload() / h.spring() : 0;
      if (movable) {
        x << "<joint name=\"" << names::kLatchJoint << "\" type=\"hinge\" axis=\"" << n(ax) << " 0 0\" range=\"0 "
          << n(h.max_angle()) << "\"" << joint_params(h.spring(), ref, h.damping(), h.joint_friction()) << "/>\n";
      }
      x << "<inertial pos=\"" << n(-so) << ' ' << n(toward_hinge * L / 2) << " 0\" mass=\"" << n(h.mass())
        << "\" diaginertia=\"" << n(h.mass() * L * L / 12 + 1e-5) << " 1e-5 " << n(h.mass() * L * L / 12 + 1e-5) << "\"/>\n";
      const double rose[3] = {-0.01, 0, 0};
      x << capsule(o, rose, 0.028, kMetalRgba, mu, "cylinder");
      const double tip[3] = {-so, 0, 0};
      x << capsule(o, tip, 0.009, kMetalRgba, mu, "cylinder");
      const double end[3] = {-so, toward_hinge * L, 0};
      x << capsule(tip, end, r, kMetalRgba, mu);
      break;
    }
    case ajar::config::KNOB: {
      const double ax = h.turn() == ajar::config::TURN_UP ? -1.0 : 1.0;  // +x: clockwise seen from the robot
      const bool both = h.turn() == ajar::config::TURN_BOTH;
      const double ref = (!both && h.spring() > 0) ? -h.preload() / h.spring() : 0;
      if (movable) {
        x << "<joint name=\"" << names::kLatchJoint << "\" type=\"hinge\" axis=\"" << n(ax) << " 0 0\" range=\""
          << n(both ? -h.max_angle() : 0.0) << ' ' << n(h.max_angle()) << "\""
          << joint_params(h.spring(), ref, h.damping(), h.joint_friction()) << "/>\n";
      }
      x << "<inertial pos=\"" << n(-so + L / 2) << " 0 0\" mass=\"" << n(h.mass()) << "\" diaginertia=\""
        << n(h.mass() * r * r / 2 + 1e-5) << ' ' << n(h.mass() * r * r / 4 + 1e-5) << ' ' << n(h.mass() * r * r / 4 + 1e-5)
        << "\"/>\n";
      const double rose[3] = {-0.01, 0, 0};
      x << capsule(o, rose, r + 0.012, kMetalRgba, mu, "cylinder");
      const double neck[3] = {-so + L, 0, 0};
      x << capsule(o, neck, 0.01, kMetalRgba, mu, "cylinder");
      const double face[3] = {-so, 0, 0};
      x << capsule(neck, face, r, kMetalRgba, mu, "cylinder");
      break;
    }
    case ajar::config::PULL_HANDLE:
    case ajar::config::CABINET_BAR:
    default: {
      // A bar on two posts: vertical (pull handle) or horizontal (cabinet bar).
      const bool vertical = h.kind() == ajar::config::PULL_HANDLE;
      x << "<inertial pos=\"" << n(-so) << " 0 0\" mass=\"" << n(h.mass()) << "\" diaginertia=\"1e-4 1e-4 1e-4\"/>\n";
      const double post = L / 2 - 0.015;
      for (double s : {-1.0, 1.0}) {
        const double a[3] = {0, vertical ? 0 : s * post, vertical ? s * post : 0};
        const double b[3] = {-so, a[1], a[2]};
        x << capsule(a, b, 0.006, kMetalRgba, mu, "cylinder");
      }
      const double a[3] = {-so, vertical ? 0 : -L / 2, vertical ? -L / 2 : 0};
      const double b[3] = {-so, vertical ? 0 : L / 2, vertical ? L / 2 : 0};
      x << capsule(a, b, r, kMetalRgba, mu);
      break;
    }
  }
  x << "</body>\n";
  return x.str();
}

bool has_latch(const Handle& h) { return h.kind() == ajar::config::LEVER || h.kind() == ajar::config::KNOB; }

std::string door(const ajar::config::Door& d) {
  std::ostringstream x;
  const double w = d.width(), t = d.thickness(), H = d.height(), e = d.handle().offset_from_edge();
  const bool right = d.hinge() == ajar::config::HINGE_RIGHT;
  const bool pull = d.opens() == ajar::config::PULL;
  const double y_latch = right ? e : -e;
  const double y_hinge = right ? e - w : w - e;
  const double toward_hinge = right ? -1.0 : 1.0;
  const double gap = 0.004;
  const double y_lo = std::min(y_latch, y_hinge) - gap, y_hi = std::max(y_latch, y_hinge) + gap;
  const double wall_t = 0.12, wall_half_len = 2.5, wall_top = std::max(H + 0.4, 2.5);
  // Wall around the opening, its robot-side face at x = 0 (flush with a closed door's face).
  x << box(wall_t / 2, (y_hi + wall_half_len) / 2, wall_top / 2, wall_t / 2, (wall_half_len - y_hi) / 2, wall_top / 2, kWallRgba);
  x << box(wall_t / 2, (y_lo - wall_half_len) / 2, wall_top / 2, wall_t / 2, (wall_half_len + y_lo) / 2, wall_top / 2, kWallRgba);
  x << box(wall_t / 2, (y_lo + y_hi) / 2, (H + gap + wall_top) / 2, wall_t / 2, (y_hi - y_lo) / 2, (wall_top - H - gap) / 2, kWallRgba);
  // Hinge on the face the door swings towards; axis sign so that opening is positive.
  const double x_h = pull ? 0.0 : t;
  const double axis_z = (right == pull) ? 1.0 : -1.0;
  const double stop = d.blocked_at() > 0 ? d.blocked_at() : d.max_angle();
  double stiffness = d.spring(), springref = 0, damping = d.damping();
  if (d.closer().enabled()) {
    // Closer: closing torque torque_closed + stiffness * angle, i.e. a spring whose rest angle
    // lies behind the closed position; plus its hydraulic damping.
    stiffness += d.closer().stiffness();
    springref = stiffness > 0 ? -d.closer().torque_closed() / stiffness : 0;
    damping += d.closer().damping();
  }
  x << "<body name=\"door\" pos=\"" << n(x_h) << ' ' << n(y_hinge) << " 0\">\n";
  x << "<joint name=\"" << names::kFixtureJoint << "\" type=\"hinge\" axis=\"0 0 " << n(axis_z) << "\" range=\"0 "
    << n(stop) << "\"" << joint_params(stiffness, springref, damping, d.friction()) << "/>\n";
  const double cx = t / 2 - x_h, cy = (y_latch - y_hinge) / 2, cz = H / 2 + 0.005;
  const double m = d.mass();
  x << "<inertial pos=\"" << n(cx) << ' ' << n(cy) << ' ' << n(cz) << "\" mass=\"" << n(m) << "\" diaginertia=\""
    << n(m * (w * w + H * H) / 12) << ' ' << n(m * (t * t + H * H) / 12) << ' ' << n(m * (t * t + w * w) / 12) << "\"/>\n";
  x << box(cx, cy, cz, t / 2, w / 2, H / 2 - 0.005, kDoorRgba);
  const double mount[3] = {-x_h, -y_hinge, d.handle().height()};
  x << handle_body(d.handle(), mount, toward_hinge, has_latch(d.handle()));
  x << "</body>\n";
  return x.str();
}

std::string drawer(const ajar::config::Drawer& d) {
  std::ostringstream x;
  const double W = d.width(), H = d.height(), D = d.depth(), fh = d.front_height(), ft = 0.02, b = 0.02;
  const double top = fh + H / 2 + 0.01, bottom = fh - H / 2 - 0.01;
  // Cabinet carcass: sides, top, back and plinth, its front face at x = 0.
  x << box(D / 2 + ft, W / 2 + 0.01 + b / 2, top / 2 + b / 2, D / 2 + ft, b / 2, top / 2 + b / 2, kWallRgba);
  x << box(D / 2 + ft, -W / 2 - 0.01 - b / 2, top / 2 + b / 2, D / 2 + ft, b / 2, top / 2 + b / 2, kWallRgba);
  x << box(D / 2 + ft, 0, top + b / 2, D / 2 + ft, W / 2 + 0.01 + b, b / 2, kWallRgba);
  x << box(D + 2 * ft + b / 2, 0, top / 2, b / 2, W / 2 + 0.01, top / 2, kWallRgba);
  x << box(D / 2 + ft, 0, bottom / 2, D / 2 + ft, W / 2 + 0.01, bottom / 2, kWallRgba);
  const double stop = d.blocked_at() > 0 ? d.blocked_at() : d.travel();
  x << "<body name=\"drawer\">\n";
  x << "<joint name=\"" << names::kFixtureJoint << "\" type=\"slide\" axis=\"-1 0 0\" range=\"0 " << n(stop) << "\""
    << joint_params(0, 0, d.damping(), d.friction()) << "/>\n";
  x << "<inertial pos=\"" << n(D / 2) << " 0 " << n(fh - H / 4) << "\" mass=\"" << n(d.mass()) << "\" diaginertia=\""
    << n(d.mass() * (W * W + H * H) / 12) << ' ' << n(d.mass() * (D * D + H * H) / 12) << ' '
    << n(d.mass() * (D * D + W * W) / 12) << "\"/>\n";
  x << box(ft / 2, 0, fh, ft / 2, W / 2, H / 2, kDoorRgba);
  x << box(ft + D / 2, 0, fh - H / 2 + 0.01, D / 2, W / 2 - 0.01, 0.006, kDoorRgba);
  x << box(ft + D / 2, W / 2 - 0.016, fh - 0.02, D / 2, 0.006, H / 2 - 0.03, kDoorRgba);
  x << box(ft + D / 2, -W / 2 + 0.016, fh - 0.02, D / 2, 0.006, H / 2 - 0.03, kDoorRgba);
  const double mount[3] = {0, 0, fh};
  x << handle_body(d.handle(), mount, 1.0, false);  // drawer handles are fixed
  x << "</body>\n";
  return x.str();
}

}  // namespace

std::string detail::fixture_mjcf(const ajar::config::World& w, const std::string& world_path) {
  const PlanarPose X = X_WD_of(w);
  std::ostringstream x;
  x << "<body name=\"fixture_frame\" pos=\"" << n(X.x) << ' ' << n(X.y) << " 0\" quat=\"" << n(std::cos(X.yaw / 2))
    << " 0 0 " << n(std::sin(X.yaw / 2)) << "\"" << (w.has_external() ? std::string(" childclass=\"") + kExternalClass + "\"" : "")
    << ">\n";
  if (w.has_door()) x << door(w.door());
  else if (w.has_drawer()) x << drawer(w.drawer());
  else x << read_external_mjcf(resolve_relative_to(world_path, w.external().mjcf()), world_path).bodies;
  x << "</body>\n";
  return x.str();
}

std::string detail::fixture_preamble(const ajar::config::World& w, const std::string& world_path) {
  if (!w.has_external()) return "";
  const ExternalMjcf e = read_external_mjcf(resolve_relative_to(world_path, w.external().mjcf()), world_path);
  std::string x;
  if (!e.assets.empty()) x += "<asset>\n" + e.assets + "\n</asset>\n";
  x += std::string("<default><default class=\"") + kExternalClass + "\">\n" + e.defaults + "\n</default></default>\n";
  return x;
}

std::string detail::fixture_postamble(const ajar::config::World& w, const std::string& world_path) {
  if (!w.has_external()) return "";
  const ExternalMjcf e = read_external_mjcf(resolve_relative_to(world_path, w.external().mjcf()), world_path);
  return e.contact.empty() ? "" : "<contact>\n" + e.contact + "\n</contact>\n";
}

}  // namespace ajar::sim
