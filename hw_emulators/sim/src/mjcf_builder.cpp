// MJCF of the robot (from RobotModel) and the scene scaffold; the fixture is in mjcf_fixture.cpp.
#include "ajar/sim/mjcf_builder.hpp"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "ajar/sim/world_file.hpp"

namespace ajar::sim {
namespace {

constexpr double kFingerMass = 0.06;  // [kg] each, part of gripper.body.mass
constexpr double kHousingBottom = 0.08;  // [m] z in S where the fingers leave the housing

struct Quat {
  double w, x, y, z;
};

Quat mul(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z, a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x, a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

// R = Rz(yaw) Ry(pitch) Rx(roll), the URDF/KDL fixed-axis convention.
Quat rpy_quat(double r, double p, double y) {
  const Quat qx{std::cos(r / 2), std::sin(r / 2), 0, 0};
  const Quat qy{std::cos(p / 2), 0, std::sin(p / 2), 0};
  const Quat qz{std::cos(y / 2), 0, 0, std::sin(y / 2)};
  return mul(qz, mul(qy, qx));
}

std::string q4(const Quat& q) {
  std::ostringstream s;
  s << std::setprecision(12) << q.w << ' ' << q.x << ' ' << q.y << ' ' << q.z;
  return s.str();
}

std::string num(double v) {
  std::ostringstream s;
  s << std::setprecision(12) << v;
  return s.str();
}

std::string inertial(double mass, const double* com, const double* inertia6) {
  std::ostringstream s;
  s << "<inertial pos=\"" << detail::vec(com) << "\" mass=\"" << num(mass) << "\" fullinertia=\""
    << detail::vec(inertia6, 6) << "\"/>\n";
  return s.str();
}

// Reflected rotor inertia of the joint drives [kg m^2]: the real arm has it, KDL's gravity term
// does not need it, and it keeps explicit 1 kHz PD control of the light wrist joints stable.
double armature_of(const ajar::config::Joint& j) { return 0.001 * j.max_torque(); }

void robot_arm(std::ostringstream& x, const ajar::config::RobotModel& r) {
  const std::string robot_geom = " contype=\"2\" conaffinity=\"1\" condim=\"3\"";
  for (int i = 0; i < r.joints_size(); ++i) {
    const auto& j = r.joints(i);
    x << "<body name=\"link_" << (i + 1) << "\" pos=\"" << detail::vec(j.origin_xyz().data()) << "\" quat=\""
      << detail::quat_from_rpy(j.origin_rpy(0), j.origin_rpy(1), j.origin_rpy(2)) << "\">\n";
    x << "<joint name=\"" << j.name() << "\" type=\"hinge\" axis=\"" << detail::vec(j.axis().data())
      << "\" range=\"" << num(j.lower()) << ' ' << num(j.upper()) << "\" damping=\"" << num(j.damping())
      << "\" armature=\"" << num(armature_of(j)) << "\"/>\n";
    x << inertial(j.link().mass(), j.link().com().data(), j.link().inertia().data());
    // The link is drawn (and collides) as a capsule from its joint to the next joint / flange.
    const double* to = i + 1 < r.joints_size() ? r.joints(i + 1).origin_xyz().data() : r.flange_to_sensor_xyz().data();
    const double len = std::sqrt(to[0] * to[0] + to[1] * to[1] + to[2] * to[2]);
    const double radius = j.link_radius() > 0 ? j.link_radius() : 0.05;
    const char* rgba = i % 2 == 0 ? "0.95 0.45 0.1 1" : "0.85 0.85 0.85 1";
    if (len > 1e-6) {
      x << "<geom type=\"capsule\" fromto=\"0 0 0 " << detail::vec(to) << "\" size=\"" << num(radius) << "\" rgba=\""
        << rgba << "\"" << robot_geom << "/>\n";
    } else {
      x << "<geom type=\"sphere\" size=\"" << num(radius) << "\" rgba=\"" << rgba << "\"" << robot_geom << "/>\n";
    }
  }
}

void gripper(std::ostringstream& x, const ajar::config::RobotModel& r) {
  const auto& g = r.gripper();
  const std::string robot_geom = " contype=\"2\" conaffinity=\"1\"";
  const PadLayout pads = pad_layout(r);
  x << "<body name=\"" << names::kGripperBody << "\" pos=\"" << detail::vec(r.flange_to_sensor_xyz().data())
    << "\" quat=\""
    << detail::quat_from_rpy(r.flange_to_sensor_rpy(0), r.flange_to_sensor_rpy(1), r.flange_to_sensor_rpy(2))
    << "\">\n";
  x << "<site name=\"" << names::kFtSite << "\" size=\"0.005\"/>\n";
  x << "<site name=\"" << names::kTcpSite << "\" pos=\"" << detail::vec(g.tcp_xyz().data()) << "\" size=\"0.004\"/>\n";
  // Housing mass = gripper mass less the fingers, its centre of mass placed so that the whole
  // gripper's centre of mass is gripper.body.com with the fingers at equal opening.
  const double m = g.body().mass();
  const double mh = m - 2 * kFingerMass;
  const double finger_com_z = (kHousingBottom + pads.tip_z) / 2;
  double com[3] = {m * g.body().com(0) / mh, m * g.body().com(1) / mh,
                   (m * g.body().com(2) - 2 * kFingerMass * finger_com_z) / mh};
  x << inertial(mh, com, g.body().inertia().data());
  x << "<geom type=\"box\" pos=\"0 0 " << num(kHousingBottom / 2) << "\" size=\"0.035 " << num(g.max_width() / 2 + 0.02)
    << ' ' << num(kHousingBottom / 2) << "\" rgba=\"0.25 0.25 0.28 1\"" << robot_geom << "/>\n";
  for (int f = 0; f < 2; ++f) {
    const double sy = f == 0 ? 1.0 : -1.0;  // finger A on +y, B on -y
    const char* name = f == 0 ? names::kFingerA : names::kFingerB;
    x << "<body name=\"" << name << "\">\n";
    x << "<joint name=\"" << name << "\" type=\"slide\" axis=\"0 " << num(sy) << " 0\" range=\"0 "
      << num(g.max_width() / 2) << "\" damping=\"2\" armature=\"0.5\"/>\n";
    x << "<inertial pos=\"0 " << num(sy * 0.008) << ' ' << num(finger_com_z) << "\" mass=\"" << num(kFingerMass)
      << "\" diaginertia=\"2e-5 2e-5 1e-5\"/>\n";
    const double bar_half = (pads.tip_z - kHousingBottom) / 2;
    x << "<geom type=\"box\" pos=\"0 " << num(sy * (PadLayout::kThickness + 0.005)) << ' '
      << num(kHousingBottom + bar_half) << "\" size=\"0.011 0.005 " << num(bar_half)
      << "\" rgba=\"0.6 0.6 0.62 1\"" << robot_geom << "/>\n";
    for (int k = 0; k < 2; ++k) {
      const int module = f * 2 + k;
      const double zc = (pads.row_z(module, 0) + pads.row_z(module, PadLayout::kRows - 1)) / 2;
      // The pad: one box per tactile module; its surface (y = 0 in the finger frame) faces the
      // other finger. condim 4 adds torsional friction, as a soft elastomer pad has.
      x << "<geom name=\"pad_" << module << "\" type=\"box\" pos=\"0 " << num(sy * PadLayout::kThickness / 2) << ' '
        << num(zc) << "\" size=\"" << num(PadLayout::kColumns * PadLayout::kPitch / 2) << ' '
        << num(PadLayout::kThickness / 2) << ' ' << num(PadLayout::kRows * PadLayout::kPitch / 2)
        << "\" rgba=\"0.1 0.1 0.1 1\" friction=\"1.2 0.01 0.0001\" condim=\"4\"" << robot_geom << "/>\n";
    }
    x << "</body>\n";
  }
  x << "</body>\n";
}

void actuators(std::ostringstream& x, const ajar::config::RobotModel& r) {
  x << "<actuator>\n";
  for (int i = 0; i < r.joints_size(); ++i) {
    const auto& j = r.joints(i);
    x << "<motor name=\"act_" << j.name() << "\" joint=\"" << j.name() << "\" ctrlrange=\"" << num(-j.max_torque())
      << ' ' << num(j.max_torque()) << "\"/>\n";
  }
  const double f = r.gripper().max_force();
  for (const char* n : {names::kFingerA, names::kFingerB}) {
    x << "<motor name=\"act_" << n << "\" joint=\"" << n << "\" ctrlrange=\"" << num(-f) << ' ' << num(f) << "\"/>\n";
  }
  if (r.has_base()) {
    for (const char* n : names::kBaseJoints) {
      x << "<velocity name=\"act_" << n << "\" joint=\"" << n << "\" kv=\"2000\"/>\n";
    }
  }
  x << "</actuator>\n";
}

}  // namespace

namespace detail {

std::string vec(const double* v, int n) {
  std::ostringstream s;
  s << std::setprecision(12);
  for (int i = 0; i < n; ++i) s << (i ? " " : "") << v[i];
  return s.str();
}

std::string quat_from_rpy(double roll, double pitch, double yaw) { return q4(rpy_quat(roll, pitch, yaw)); }

}  // namespace detail

double PadLayout::row_z(int module, int row) const {
  const int stack = module % 2;  // 0 upper (fingertip end), 1 lower
  return tip_z - (stack * kRows + row + 0.5) * kPitch;
}

std::array<double, 3> PadLayout::cell_centre_S(int module, int row, int column, double half_a, double half_b) const {
  const double y = module < 2 ? half_a : -half_b;
  return {(column - (kColumns - 1) / 2.0) * kPitch, y, row_z(module, row)};
}

PadLayout pad_layout(const ajar::config::RobotModel& robot) {
  PadLayout p;
  const auto& g = robot.gripper();
  const double length = std::max(g.finger_length(), 2 * PadLayout::kRows * PadLayout::kPitch + 0.002);
  const double margin = (length - 2 * PadLayout::kRows * PadLayout::kPitch) / 2;
  // The TCP sits between the pads' centres: the pads span tcp_z +- (length / 2 - margin).
  p.tip_z = g.tcp_xyz(2) + length / 2 - margin;
  return p;
}

PlanarPose X_WD_of(const ajar::config::World& world) {
  const auto& s = world.robot_start();  // X_DR: robot base in D
  const double c = std::cos(s.yaw()), sn = std::sin(s.yaw());
  // X_WD = X_DR^-1: R = Rz(-yaw), p = -R^T... with R_DR = Rz(yaw): p_WD = -R_DR^T p_DR.
  PlanarPose p;
  p.yaw = -s.yaw();
  p.x = -(c * s.x() + sn * s.y());
  p.y = -(-sn * s.x() + c * s.y());
  return p;
}

std::string build_mjcf(const ajar::config::RobotModel& r, const ajar::config::World& w, const std::string& world_path,
                       const BuildOptions& options) {
  std::ostringstream x;
  x << "<mujoco model=\"ajar_" << (w.name().empty() ? "world" : w.name()) << "\">\n";
  x << "<compiler angle=\"radian\" autolimits=\"true\"/>\n";
  // Euler integrates joint damping implicitly (hinge damping is exact enough for the 5 % test);
  // elliptic cones with impratio keep a pinched handle from creeping out of the grasp.
  x << "<option timestep=\"" << num(w.timestep()) << "\" integrator=\"Euler\" cone=\"elliptic\" impratio=\"3\"/>\n";
  x << "<size njmax=\"1500\" nconmax=\"300\"/>\n";
  x << "<visual><global offwidth=\"640\" offheight=\"480\"/><quality shadowsize=\"0\" offsamples=\"0\"/>"
       "<map znear=\"0.05\" zfar=\"20\"/></visual>\n";
  // Fixed extent, so the renderer's near / far planes (znear, zfar times extent) are known.
  x << "<statistic extent=\"2\" center=\"0.8 0 1\"/>\n";
  if (!options.robot_only) x << detail::fixture_preamble(w, world_path);
  x << "<worldbody>\n";
  x << "<light directional=\"true\" pos=\"0 0 4\" dir=\"0.3 0.2 -1\" diffuse=\"0.6 0.6 0.6\"/>\n";
  x << "<geom name=\"floor\" type=\"plane\" size=\"6 6 0.1\" rgba=\"0.45 0.42 0.38 1\" contype=\"1\" conaffinity=\"2\"/>\n";
  // Robot base body B: W at start.
  x << "<body name=\"robot_base\">\n";
  if (r.has_base()) {
    x << "<joint name=\"" << names::kBaseJoints[0] << "\" type=\"slide\" axis=\"1 0 0\" damping=\"10\"/>\n";
    x << "<joint name=\"" << names::kBaseJoints[1] << "\" type=\"slide\" axis=\"0 1 0\" damping=\"10\"/>\n";
    x << "<joint name=\"" << names::kBaseJoints[2] << "\" type=\"hinge\" axis=\"0 0 1\" damping=\"10\"/>\n";
    x << "<inertial pos=\"0 0 0.2\" mass=\"60\" diaginertia=\"4 4 3\"/>\n";
    x << "<geom type=\"box\" pos=\"0 0 0.12\" size=\"0.3 0.25 0.1\" rgba=\"0.3 0.3 0.35 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  // Torso column up to the arm base (drawn, not colliding: the arm never reaches it usefully).
  const double col_top = r.base_xyz(2) - 0.01;
  if (col_top > 0.05) {
    x << "<geom type=\"cylinder\" fromto=\"" << num(r.base_xyz(0)) << ' ' << num(r.base_xyz(1)) << " 0.02 "
      << num(r.base_xyz(0)) << ' ' << num(r.base_xyz(1)) << ' ' << num(col_top)
      << "\" size=\"0.11\" rgba=\"0.35 0.35 0.4 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  // Kinect: MuJoCo cameras look along their -z with y up; the optical frame C (x right, y down,
  // z forward) is the camera frame turned half a turn about x. fovy from the Kinect's focal
  // length 594.2 px over 240 px (fovy is in degrees whatever the compiler's angle unit).
  {
    const Quat q_BC = rpy_quat(r.camera_rpy(0), r.camera_rpy(1), r.camera_rpy(2));
    const Quat q_flip{0, 1, 0, 0};
    const double fovy = 2 * std::atan(240.0 / 594.2) * 180.0 / M_PI;
    x << "<camera name=\"" << names::kCamera << "\" pos=\"" << detail::vec(r.camera_xyz().data()) << "\" quat=\""
      << q4(mul(q_BC, q_flip)) << "\" fovy=\"" << num(fovy) << "\"/>\n";
  }
  x << "<body name=\"arm_base\" pos=\"" << detail::vec(r.base_xyz().data()) << "\" quat=\""
    << detail::quat_from_rpy(r.base_rpy(0), r.base_rpy(1), r.base_rpy(2)) << "\">\n";
  robot_arm(x, r);
  gripper(x, r);
  for (int i = 0; i < r.joints_size(); ++i) x << "</body>\n";
  x << "</body>\n";  // arm_base
  x << "</body>\n";  // robot_base
  if (!options.robot_only) x << detail::fixture_mjcf(w, world_path);
  x << options.extra_worldbody_xml << "\n";
  x << "</worldbody>\n";
  if (!options.robot_only) x << detail::fixture_postamble(w, world_path);
  actuators(x, r);
  x << "<sensor>\n<force name=\"" << names::kFtForce << "\" site=\"" << names::kFtSite << "\"/>\n<torque name=\""
    << names::kFtTorque << "\" site=\"" << names::kFtSite << "\"/>\n</sensor>\n";
  x << "</mujoco>\n";
  return x.str();
}

}  // namespace ajar::sim
