// World: device readings (arm encoders, F/T, tactile, gripper), ground truth and poses.
#include <cmath>

#include "ajar/sim/tactile_model.hpp"
#include "ajar/sim/world_file.hpp"
#include "world_internal.hpp"

namespace ajar::sim {
namespace {

// MuJoCo's force/torque sensors report what the parent body exerts on the child subtree (the
// gripper), in the site frame. The device reports the opposite: the load the gripper puts on the
// sensor (its weight along gravity at rest).
constexpr double kFtSign = -1.0;

Pose pose_of(const mjtNum* p, const mjtNum* R) {
  Pose out;
  for (int i = 0; i < 3; ++i) out.p[i] = p[i];
  for (int i = 0; i < 9; ++i) out.R[i] = R[i];
  return out;
}

bool is_robot_geom(const mjModel* m, int g) { return m->geom_contype[g] == 2; }

}  // namespace

ArmReading World::arm() {
  ArmReading a;
  const auto& n = world_.noise();
  for (int i = 0; i < 7; ++i) {
    a.q[i] = d_->qpos[ids_->arm_qpos[i]] + gauss(n.joint_position_sigma());
    a.qdot[i] = d_->qvel[ids_->arm_dof[i]] + gauss(n.joint_velocity_sigma());
    a.tau[i] = d_->ctrl[ids_->arm_act[i]];
  }
  if (robot_.has_base()) {
    for (int k = 0; k < 3; ++k) a.base[k] = d_->qpos[ids_->base_qpos[k]];
  }
  return a;
}

Wrench World::ft() {
  // The force / torque sensors were evaluated by the last forward pass, at the state the step
  // started from (MuJoCo's convention: one step behind qpos, 1 ms at 1 kHz).
  Wrench w;
  const auto& n = world_.noise();
  const mjtNum* f_S = d_->sensordata + ids_->ft_force_adr;
  const mjtNum* t_S = d_->sensordata + ids_->ft_torque_adr;
  // A reading is a whole number of resolution steps, as the device's counts through its
  // calibration are.
  auto counts = [](double v, double resolution) {
    return resolution > 0.0 ? std::round(v / resolution) * resolution : v;
  };
  for (int i = 0; i < 3; ++i) {
    w.force[i] = counts(kFtSign * f_S[i] + n.ft_force_bias(i) + gauss(n.ft_force_sigma()), n.ft_force_resolution());
    w.torque[i] = counts(kFtSign * t_S[i] + n.ft_torque_bias(i) + gauss(n.ft_torque_sigma()), n.ft_torque_resolution());
  }
  return w;
}

std::array<double, 112> World::tactile_pressure_kpa() const {
  const auto& I = *ids_;
  std::vector<PadContact> contacts;
  const mjtNum* p_WS = d_->xpos + 3 * I.gripper_body;
  const mjtNum* R_WS = d_->xmat + 9 * I.gripper_body;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    int module = -1, other = -1;
    for (int k = 0; k < 4; ++k) {
      if (c.geom1 == I.pad_geoms[k]) module = k, other = c.geom2;
      if (c.geom2 == I.pad_geoms[k]) module = k, other = c.geom1;
    }
    if (module < 0) continue;
    mjtNum f[6];
    mj_contactForce(m_, d_, i, f);
    mjtNum rel[3], p_S[3];
    mju_sub3(rel, c.pos, p_WS);
    mju_mulMatTVec(p_S, R_WS, rel, 3, 3);
    PadContact pc;
    pc.module = module;
    pc.u = p_S[0] / PadLayout::kPitch + (PadLayout::kColumns - 1) / 2.0;
    pc.v = (I.pads.tip_z - p_S[2]) / PadLayout::kPitch - 0.5 - (module % 2) * PadLayout::kRows;
    pc.force = f[0];
    pc.group = other;
    contacts.push_back(pc);
  }
  return TactileModel{}.pressures_kpa(contacts);
}

std::array<uint16_t, 112> World::tactile() {
  const auto kpa = tactile_pressure_kpa();
  const TactileModel model;
  std::array<uint16_t, 112> out{};
  const double sigma = world_.noise().tactile_sigma_counts();
  for (int k = 0; k < 112; ++k) out[k] = model.counts(kpa[k], gauss(sigma));
  return out;
}

GripperReading World::gripper() const {
  GripperReading g;
  const auto& I = *ids_;
  g.width = d_->qpos[I.finger_qpos[0]] + d_->qpos[I.finger_qpos[1]];
  g.velocity = d_->qvel[I.finger_dof[0]] + d_->qvel[I.finger_dof[1]];
  g.force = -(finger_force_[0] + finger_force_[1]) / 2;  // the servo's force, positive closing
  return g;
}

Truth World::truth() const {
  const auto& I = *ids_;
  Truth t;
  t.fixture_position = d_->qpos[I.fixture_qpos];
  t.is_drawer = I.is_drawer;
  t.latch_angle = I.latch_qpos >= 0 ? d_->qpos[I.latch_qpos] : 0.0;
  t.latched = latched_;
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const int b1 = m_->geom_bodyid[c.geom1], b2 = m_->geom_bodyid[c.geom2];
    const bool finger = b1 == I.finger_body[0] || b1 == I.finger_body[1] || b2 == I.finger_body[0] || b2 == I.finger_body[1];
    if (finger) ++t.gripper_contacts;
    const bool handle = b1 == I.handle_body || b2 == I.handle_body;
    if (handle && (is_robot_geom(m_, c.geom1) || is_robot_geom(m_, c.geom2))) {
      mjtNum f[6];
      mj_contactForce(m_, d_, i, f);
      t.handle_contact_force += f[0];
    }
  }
  return t;
}

Pose World::site_pose(const std::string& site) const {
  const int id = mj_name2id(m_, mjOBJ_SITE, site.c_str());
  if (id < 0) throw WorldError("site_pose: no site named '" + site + "'");
  return pose_of(d_->site_xpos + 3 * id, d_->site_xmat + 9 * id);
}

Pose World::body_pose(const std::string& body) const {
  const int id = mj_name2id(m_, mjOBJ_BODY, body.c_str());
  if (id < 0) throw WorldError("body_pose: no body named '" + body + "'");
  return pose_of(d_->xpos + 3 * id, d_->xmat + 9 * id);
}

Pose World::camera_pose() const {
  const int id = ids_->camera;
  Pose p = pose_of(d_->cam_xpos + 3 * id, d_->cam_xmat + 9 * id);
  // Optical frame = MuJoCo camera frame turned half a turn about x: negate the y and z columns.
  for (int r = 0; r < 3; ++r) {
    p.R[3 * r + 1] = -p.R[3 * r + 1];
    p.R[3 * r + 2] = -p.R[3 * r + 2];
  }
  return p;
}

}  // namespace ajar::sim
