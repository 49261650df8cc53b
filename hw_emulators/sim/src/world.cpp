// World: model building, stepping, latch, slip and gripper servo (readings in world_sensors.cpp).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "ajar/sim/world_file.hpp"
#include "world_internal.hpp"

namespace ajar::sim {
namespace {

int need_id(const mjModel* m, int type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw WorldError(std::string("world model: no ") + what + " named '" + name + "'");
  return id;
}

mjModel* compile(const std::string& xml, const std::string& where) {
  // mj_loadXML reads files only; the generated document goes through a one-file virtual FS.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "ajar_world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    throw WorldError(where + ": cannot allocate the model text");
  }
  const int i = mj_findFileVFS(vfs.get(), name);
  std::memcpy(vfs->filedata[i], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) throw WorldError(where + ": MuJoCo rejected the world model: " + error);
  return m;
}

}  // namespace

std::unique_ptr<World> World::load(const std::string& world_path, const Options& options,
                                   const ajar::config::WorldOverrides& overrides) {
  ajar::config::World w = load_world(world_path);
  apply_overrides(w, overrides);
  validate(w, world_path);
  const auto robot = load_robot(robot_path_of(w, world_path));
  return std::make_unique<World>(w, robot, world_path, options);
}

World::World(const ajar::config::World& world, const ajar::config::RobotModel& robot, const std::string& world_path,
             const Options& options)
    : world_(world), robot_(robot), ids_(std::make_unique<Ids>()), rng_(std::make_unique<Rng>(options.seed)) {
  BuildOptions bo;
  bo.extra_worldbody_xml = options.extra_worldbody_xml;
  mjcf_ = build_mjcf(robot_, world_, world_path, bo);
  m_ = compile(mjcf_, world_path);
  d_ = mj_makeData(m_);
  auto& I = *ids_;
  for (int i = 0; i < 7; ++i) {
    const std::string jn = robot_.joints(i).name();
    const int j = need_id(m_, mjOBJ_JOINT, jn, "joint");
    I.arm_qpos[i] = m_->jnt_qposadr[j];
    I.arm_dof[i] = m_->jnt_dofadr[j];
    I.arm_act[i] = need_id(m_, mjOBJ_ACTUATOR, "act_" + jn, "actuator");
  }
  const char* fingers[2] = {names::kFingerA, names::kFingerB};
  for (int f = 0; f < 2; ++f) {
    const int j = need_id(m_, mjOBJ_JOINT, fingers[f], "joint");
    I.finger_qpos[f] = m_->jnt_qposadr[j];
    I.finger_dof[f] = m_->jnt_dofadr[j];
    I.finger_act[f] = need_id(m_, mjOBJ_ACTUATOR, std::string("act_") + fingers[f], "actuator");
    I.finger_body[f] = need_id(m_, mjOBJ_BODY, fingers[f], "body");
  }
  if (robot_.has_base()) {
    for (int k = 0; k < 3; ++k) {
      I.base_qpos[k] = m_->jnt_qposadr[need_id(m_, mjOBJ_JOINT, names::kBaseJoints[k], "joint")];
      I.base_act[k] = need_id(m_, mjOBJ_ACTUATOR, std::string("act_") + names::kBaseJoints[k], "actuator");
    }
  }
  for (int k = 0; k < 4; ++k) I.pad_geoms[k] = need_id(m_, mjOBJ_GEOM, "pad_" + std::to_string(k), "geom");
  I.gripper_body = need_id(m_, mjOBJ_BODY, names::kGripperBody, "body");
  I.ft_site = need_id(m_, mjOBJ_SITE, names::kFtSite, "site");
  I.tcp_site = need_id(m_, mjOBJ_SITE, names::kTcpSite, "site");
  I.camera = need_id(m_, mjOBJ_CAMERA, names::kCamera, "camera");
  I.ft_force_adr = m_->sensor_adr[need_id(m_, mjOBJ_SENSOR, names::kFtForce, "sensor")];
  I.ft_torque_adr = m_->sensor_adr[need_id(m_, mjOBJ_SENSOR, names::kFtTorque, "sensor")];
  I.pads = pad_layout(robot_);

  std::string fixture = names::kFixtureJoint, latch = names::kLatchJoint, handle = names::kHandleBody;
  if (world_.has_door()) {
    const auto& d = world_.door();
    I.fixture_stop = d.blocked_at() > 0 ? d.blocked_at() : d.max_angle();
    I.latch_play = d.latch_play();
    I.latch_release = d.handle().latch_angle();
    I.latch_both_ways = d.handle().turn() == ajar::config::TURN_BOTH;
    I.locked = d.locked();
  } else if (world_.has_drawer()) {
    const auto& d = world_.drawer();
    I.fixture_stop = d.blocked_at() > 0 ? d.blocked_at() : d.travel();
    I.latch_play = d.latch_play();
    I.locked = d.locked();
    I.is_drawer = true;
  } else {
    const auto& e = world_.external();
    fixture = e.hinge_joint();
    latch = e.latch_joint();
    handle = e.handle_body();
    I.latch_play = e.latch_play();
    I.latch_release = e.latch_angle();
    I.latch_both_ways = true;
    I.locked = e.locked();
    I.is_drawer = e.is_drawer();
  }
  I.fixture_joint = need_id(m_, mjOBJ_JOINT, fixture, "fixture joint");
  I.fixture_qpos = m_->jnt_qposadr[I.fixture_joint];
  I.fixture_dof = m_->jnt_dofadr[I.fixture_joint];
  if (world_.has_external()) {
    m_->jnt_limited[I.fixture_joint] = 1;
    I.fixture_stop = m_->jnt_range[2 * I.fixture_joint + 1];
    if (I.fixture_stop <= 0) I.fixture_stop = I.is_drawer ? 0.4 : 1.75;
  }
  if (!latch.empty() && mj_name2id(m_, mjOBJ_JOINT, latch.c_str()) >= 0) {
    I.latch_joint = mj_name2id(m_, mjOBJ_JOINT, latch.c_str());
    I.latch_qpos = m_->jnt_qposadr[I.latch_joint];
    I.latch_dof = m_->jnt_dofadr[I.latch_joint];
  }
  if (!handle.empty()) {
    I.handle_body = mj_name2id(m_, mjOBJ_BODY, handle.c_str());
    if (I.handle_body < 0) throw WorldError(world_path + ": no handle body named '" + handle + "' in the model");
    for (int g = 0; g < m_->ngeom; ++g) {
      if (m_->geom_bodyid[g] == I.handle_body) {
        I.handle_geoms.push_back(g);
        handle_friction_.push_back(m_->geom_friction[3 * g]);
      }
    }
  }
  // Start: arm at robot_start.q, gripper open, latch engaged (when there is one, or locked).
  for (int i = 0; i < 7; ++i) d_->qpos[I.arm_qpos[i]] = world_.robot_start().q(i);
  for (int f = 0; f < 2; ++f) {
    d_->qpos[I.finger_qpos[f]] = robot_.gripper().max_width() / 2;
    finger_ref_[f] = robot_.gripper().max_width() / 2;
  }
  gripper_cmd_.width = robot_.gripper().max_width();
  latched_ = I.locked || I.latch_joint >= 0;
  update_latch();
  mj_forward(m_, d_);
  tau_cmd_ = gravity_compensation();
}

World::~World() {
  if (d_) mj_deleteData(d_);
  if (m_) mj_deleteModel(m_);
}

double World::time() const { return static_cast<double>(steps_) * m_->opt.timestep; }
double World::timestep() const { return m_->opt.timestep; }

void World::set_arm_torque(const std::array<double, 7>& tau) { tau_cmd_ = tau; }
void World::set_gripper_command(const GripperCommandSpec& cmd) { gripper_cmd_ = cmd; }
void World::set_base_velocity(double vx, double vy, double wz) {
  base_cmd_[0] = vx;
  base_cmd_[1] = vy;
  base_cmd_[2] = wz;
}
void World::set_fixture_effort(double e) { fixture_effort_ = e; }
void World::set_latch_effort(double e) { latch_effort_ = e; }

void World::set_external_force(const std::string& body, const std::array<double, 3>& p_W, const std::array<double, 3>& f_W) {
  ext_body_ = mj_name2id(m_, mjOBJ_BODY, body.c_str());
  if (ext_body_ < 0) throw WorldError("set_external_force: no body named '" + body + "'");
  ext_p_ = p_W;
  ext_f_ = f_W;
}

std::array<double, 7> World::gravity_compensation() const {
  std::array<double, 7> g{};
  for (int i = 0; i < 7; ++i) g[i] = d_->qfrc_bias[ids_->arm_dof[i]];
  return g;
}

void World::set_arm_state(const std::array<double, 7>& q) {
  for (int i = 0; i < 7; ++i) {
    d_->qpos[ids_->arm_qpos[i]] = q[i];
    d_->qvel[ids_->arm_dof[i]] = 0;
  }
  mj_forward(m_, d_);
}

// The latch bolt holds the door (or drawer) within `latch_play` of closed. Turning the lever or
// knob past its latch angle retracts it; it springs back when the handle is released, and catches
// again once the door is back in the frame. A locked fixture never lets go.
void World::update_latch() {
  auto& I = *ids_;
  const double a = I.latch_qpos >= 0 ? d_->qpos[I.latch_qpos] : 0.0;
  const bool turned = (I.latch_both_ways ? std::abs(a) : a) >= I.latch_release && I.latch_qpos >= 0;
  const double pos = d_->qpos[I.fixture_qpos];
  if (I.locked) {
    latched_ = true;
  } else if (latched_ && turned) {
    latched_ = false;
  } else if (!latched_ && !turned && I.latch_qpos >= 0 && pos <= I.latch_play) {
    latched_ = true;
  }
  m_->jnt_range[2 * I.fixture_joint + 1] = latched_ ? I.latch_play : I.fixture_stop;
}

// Slip test: past `slip.at` the handle's friction drops; unless the slip is permanent it comes
// back once the robot has not touched the handle for 0.5 s (the planner let go to retry).
void World::update_slip() {
  const auto& s = world_.slip();
  if (s.at() <= 0) return;
  if (!slipped_ && d_->qpos[ids_->fixture_qpos] >= s.at() && slip_state_ == 0) {
    slipped_ = true;
    slip_state_ = 1;
    for (int g : ids_->handle_geoms) m_->geom_friction[3 * g] = s.friction();
    return;
  }
  if (slip_state_ != 1 || s.permanent()) return;
  released_steps_ = truth().handle_contact_force > 0 ? 0 : released_steps_ + 1;
  if (released_steps_ * m_->opt.timestep >= 0.5) {
    slip_state_ = 2;
    for (size_t k = 0; k < ids_->handle_geoms.size(); ++k) m_->geom_friction[3 * ids_->handle_geoms[k]] = handle_friction_[k];
  }
}

// Each finger tracks a reference that moves at half the commanded width speed; a PD servo
// limited to max_force drives it. The reference never runs further than the force limit's
// worth ahead of the finger, so on contact the finger presses with exactly max_force (FORCE mode
// closes towards zero width) or with the position error's force, capped (POSITION mode).
void World::gripper_servo() {
  const auto& g = robot_.gripper();
  const double dt = m_->opt.timestep;
  const double fmax = std::clamp(gripper_cmd_.max_force > 0 ? gripper_cmd_.max_force : g.max_force(), 0.0, g.max_force());
  const double speed = (gripper_cmd_.speed > 0 ? gripper_cmd_.speed : 0.1) / 2;
  const double target = gripper_cmd_.mode == GripperCommandSpec::kForce
                            ? 0.0
                            : std::clamp(gripper_cmd_.width, 0.0, g.max_width()) / 2;
  constexpr double kp = 2000.0, kd = 45.0;
  for (int f = 0; f < 2; ++f) {
    const double q = d_->qpos[ids_->finger_qpos[f]], qd = d_->qvel[ids_->finger_dof[f]];
    double& r = finger_ref_[f];
    const double step = std::clamp(target - r, -speed * dt, speed * dt);
    r += step;
    const double lead = fmax / kp + 0.002;  // how far the reference may run ahead of the finger
    r = std::clamp(r, q - lead, q + lead);
    const double rd = std::abs(target - r) > 1e-9 ? step / dt : 0.0;
    const double force = std::clamp(kp * (r - q) + kd * (rd - qd), -fmax, fmax);
    finger_force_[f] = force;
    // The servo also carries the finger's own weight (qfrc_bias along the slide), so the force
    // at the pad is the commanded one whichever way the gripper points.
    d_->ctrl[ids_->finger_act[f]] = force + d_->qfrc_bias[ids_->finger_dof[f]];
  }
}

void World::step() {
  auto& I = *ids_;
  update_latch();
  update_slip();
  gripper_servo();
  for (int i = 0; i < 7; ++i) {
    const double lim = robot_.joints(i).max_torque();
    d_->ctrl[I.arm_act[i]] = std::clamp(tau_cmd_[i], -lim, lim);
  }
  if (robot_.has_base()) {
    // Velocity in the base frame turned into world-frame joint rates.
    const double yaw = d_->qpos[I.base_qpos[2]];
    d_->ctrl[I.base_act[0]] = std::cos(yaw) * base_cmd_[0] - std::sin(yaw) * base_cmd_[1];
    d_->ctrl[I.base_act[1]] = std::sin(yaw) * base_cmd_[0] + std::cos(yaw) * base_cmd_[1];
    d_->ctrl[I.base_act[2]] = base_cmd_[2];
  }
  mju_zero(d_->qfrc_applied, m_->nv);
  d_->qfrc_applied[I.fixture_dof] += fixture_effort_;
  if (I.latch_dof >= 0) d_->qfrc_applied[I.latch_dof] += latch_effort_;
  mju_zero(d_->xfrc_applied, 6 * m_->nbody);
  if (ext_body_ >= 0 && (ext_f_[0] != 0 || ext_f_[1] != 0 || ext_f_[2] != 0)) {
    mj_applyFT(m_, d_, ext_f_.data(), nullptr, ext_p_.data(), ext_body_, d_->qfrc_applied);
  }
  mj_step(m_, d_);
  ++steps_;
}

double World::fixture_inertia() const {
  std::vector<mjtNum> M(static_cast<size_t>(m_->nv) * m_->nv);
  mj_fullM(m_, M.data(), d_->qM);
  const int k = ids_->fixture_dof;
  return M[static_cast<size_t>(k) * m_->nv + k];
}

double World::gripper_mass() const { return m_->body_subtreemass[ids_->gripper_body]; }

std::vector<double> World::qpos() const { return std::vector<double>(d_->qpos, d_->qpos + m_->nq); }

double World::gauss(double sigma) { return sigma > 0 ? sigma * rng_->normal(rng_->engine) : 0.0; }

}  // namespace ajar::sim
