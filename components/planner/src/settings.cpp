#include "ajar/planner/settings.hpp"

#include <cmath>
#include <sstream>

namespace ajar::planner {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A field left at 0 keeps the default; a negative or non-finite one is an error.
bool take(double value, const char* field, double& target, std::string& error,
          double scale = 1.0) {
  if (!std::isfinite(value) || value < 0.0) {
    std::ostringstream os;
    os << "planner parameter " << field << " = " << value
       << " is invalid: give a positive number or leave it out for the default";
    error = os.str();
    return false;
  }
  if (value > 0.0) target = value * scale;
  return true;
}

bool take_vector(const google::protobuf::RepeatedField<double>& values, const char* field,
                 Eigen::Vector3d& target, bool& present, std::string& error) {
  present = false;
  if (values.empty()) return true;
  if (values.size() != 3) {
    error = std::string("planner parameter ") + field + " needs exactly 3 numbers, got " +
            std::to_string(values.size());
    return false;
  }
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(values[i])) {
      error = std::string("planner parameter ") + field + " has a non-finite value";
      return false;
    }
    target[i] = values[i];
  }
  present = true;
  return true;
}

}  // namespace

bool resolve_settings(const ajar::config::PlannerParameters& p, PlannerSettings& s,
                      std::string& error) {
  s = PlannerSettings{};
  if (!parse_strategy(p.default_strategy(), Strategy::kFused, s.default_strategy)) {
    error = "planner parameter default_strategy = \"" + p.default_strategy() +
            "\" is unknown: use fused, ft_only or tactile_only";
    return false;
  }
  double rate = 0.0, twist_rate = 0.0;
  bool ok = take(p.loop_rate_hz(), "loop_rate_hz", rate, error) &&
            take(p.twist_rate_hz(), "twist_rate_hz", twist_rate, error) &&
            take(p.twist_angle_deg(), "twist_angle_deg", s.twist_angle, error, kDeg) &&
            take(p.twist_step(), "twist_step", s.twist_step, error) &&
            take(p.push_force(), "push_force", s.push_force, error) &&
            take(p.force_limit(), "force_limit", s.force_limit, error) &&
            take(p.force_stop_margin(), "force_stop_margin", s.force_stop_margin, error) &&
            take(p.slip_force(), "slip_force", s.slip_force, error) &&
            take(p.twist_grace(), "twist_grace", s.twist_grace, error) &&
            take(p.twist_max_travel(), "twist_max_travel", s.twist_max_travel, error) &&
            take(p.push_distance(), "push_distance", s.push_distance, error) &&
            take(p.push_force_limit(), "push_force_limit", s.push_force_limit, error) &&
            take(p.push_speed(), "push_speed", s.push_speed, error) &&
            take(p.door_decision_travel(), "door_decision_travel", s.door_decision_travel, error) &&
            take(p.door_decision_angle_deg(), "door_decision_angle_deg", s.door_decision_angle, error, kDeg) &&
            take(p.door_done_angle_deg(), "door_done_angle_deg", s.door_done_angle, error, kDeg) &&
            take(p.drawer_done_travel(), "drawer_done_travel", s.drawer_done_travel, error) &&
            take(p.door_open_angle_deg(), "door_open_angle_deg", s.door_open_angle, error, kDeg) &&
            take(p.drawer_open_travel(), "drawer_open_travel", s.drawer_open_travel, error) &&
            take(p.pull_speed(), "pull_speed", s.pull_speed, error) &&
            take(p.pull_stall_time(), "pull_stall_time", s.pull_stall_time, error) &&
            take(p.pull_stall_distance(), "pull_stall_distance", s.pull_stall_distance, error) &&
            take(p.ft_position_gain(), "ft_position_gain", s.ft_position_gain, error) &&
            take(p.tactile_position_gain(), "tactile_position_gain", s.tactile_position_gain, error) &&
            take(p.ft_orientation_gain(), "ft_orientation_gain", s.ft_orientation_gain, error) &&
            take(p.ft_reset_time(), "ft_reset_time", s.ft_reset_time, error) &&
            take(p.tactile_orientation_gain(), "tactile_orientation_gain", s.tactile_orientation_gain, error) &&
            take(p.ft_to_tcp(), "ft_to_tcp", s.ft_to_tcp, error) &&
            take(p.pregrasp_distance(), "pregrasp_distance", s.pregrasp_distance, error) &&
            take(p.coarse_speed(), "coarse_speed", s.coarse_speed, error) &&
            take(p.coarse_angular_speed(), "coarse_angular_speed", s.coarse_angular_speed, error) &&
            take(p.fine_speed(), "fine_speed", s.fine_speed, error) &&
            take(p.open_width(), "open_width", s.open_width, error) &&
            take(p.gripper_interval(), "gripper_interval", s.gripper_interval, error) &&
            take(p.arm_interval(), "arm_interval", s.arm_interval, error) &&
            take(p.grasp_force_threshold(), "grasp_force_threshold", s.grasp_force_threshold, error) &&
            take(p.grip_force(), "grip_force", s.grip_force, error) &&
            take(p.grasp_step_period(), "grasp_step_period", s.grasp_step_period, error) &&
            take(p.grasp_timeout(), "grasp_timeout", s.grasp_timeout, error) &&
            take(p.align_duration(), "align_duration", s.align_duration, error) &&
            take(p.contact_force(), "contact_force", s.contact_force, error) &&
            take(p.back_off(), "back_off", s.back_off, error) &&
            take(p.hook_above(), "hook_above", s.hook_above, error) &&
            take(p.hook_standoff(), "hook_standoff", s.hook_standoff, error) &&
            take(p.tip_inset(), "tip_inset", s.tip_inset, error) &&
            take(p.lever_turn_angle_deg(), "lever_turn_angle_deg", s.lever_turn_angle, error, kDeg) &&
            take(p.knob_turn_angle_deg(), "knob_turn_angle_deg", s.knob_turn_angle, error, kDeg) &&
            take(p.turn_speed_deg(), "turn_speed_deg", s.turn_speed, error, kDeg) &&
            take(p.check_travel(), "check_travel", s.check_travel, error) &&
            take(p.retreat_distance(), "retreat_distance", s.retreat_distance, error) &&
            take(p.reach(), "reach", s.reach, error) &&
            take(p.base_speed(), "base_speed", s.base_speed, error) &&
            take(p.stiffness_scale(), "stiffness_scale", s.stiffness_scale, error) &&
            take(p.perceive_timeout(), "perceive_timeout", s.perceive_timeout, error) &&
            take(p.phase_timeout(), "phase_timeout", s.phase_timeout, error) &&
            take(p.pre_pose_settle_time(), "pre_pose_settle_time", s.pre_pose_settle_time, error) &&
            take(p.release_settle_time(), "release_settle_time", s.release_settle_time, error) &&
            take(p.twist_motion_delay(), "twist_motion_delay", s.twist_motion_delay, error) &&
            take(p.pull_runaway_distance(), "pull_runaway_distance", s.pull_runaway_distance, error) &&
            take(p.gripper_closed_width(), "gripper_closed_width", s.gripper_closed_width, error) &&
            take(p.hook_reach_past_standoff(), "hook_reach_past_standoff", s.hook_reach_past_standoff, error) &&
            take(p.hook_reach_below_tip(), "hook_reach_below_tip", s.hook_reach_below_tip, error) &&
            take(p.check_wait(), "check_wait", s.check_wait, error) &&
            take(p.depart_time(), "depart_time", s.depart_time, error) &&
            take(p.grasp_bump_force(), "grasp_bump_force", s.grasp_bump_force, error) &&
            take(p.twist_unload(), "twist_unload", s.twist_unload, error) &&
            take(p.pull_unload(), "pull_unload", s.pull_unload, error) &&
            take(p.retreat_speed(), "retreat_speed", s.retreat_speed, error) &&
            take(p.approach_margin(), "approach_margin", s.approach_margin, error) &&
            take(p.pull_keep_wrist_distance(), "pull_keep_wrist_distance", s.pull_keep_wrist_distance, error) &&
            take(p.wrist_to_tcp(), "wrist_to_tcp", s.wrist_to_tcp, error) &&
            take(p.turn_max_lead_deg(), "turn_max_lead_deg", s.turn_max_lead, error, kDeg) &&
            take(p.turn_extra_time(), "turn_extra_time", s.turn_extra_time, error) &&
            take(p.turn_slip_ratio(), "turn_slip_ratio", s.turn_slip_ratio, error) &&
            take(p.lever_follow_arc(), "lever_follow_arc", s.lever_follow_arc, error) &&
            take(p.lever_follow_ratio(), "lever_follow_ratio", s.lever_follow_ratio, error) &&
            take(p.knob_steer_rate_deg(), "knob_steer_rate_deg", s.knob_steer_rate, error, kDeg) &&
            take(p.probe_force(), "probe_force", s.probe_force, error) &&
            take(p.probe_travel(), "probe_travel", s.probe_travel, error) &&
            take(p.turn_settle_time(), "turn_settle_time", s.turn_settle_time, error) &&
            take(p.push_max_wrist_distance(), "push_max_wrist_distance", s.push_max_wrist_distance, error) &&
            take(p.base_door_clearance(), "base_door_clearance", s.base_door_clearance, error) &&
            take(p.base_follow_gain(), "base_follow_gain", s.base_follow_gain, error) &&
            take(p.base_follow_max(), "base_follow_max", s.base_follow_max, error) &&
            take(p.look_back_after(), "look_back_after", s.look_back_after, error);
  if (!ok) return false;
  if (rate > 0.0) {
    if (rate < 10.0 || rate > 100.0) {
      error = "planner parameter loop_rate_hz = " + std::to_string(rate) +
              " is outside the arm's 10-100 Hz equilibrium point range";
      return false;
    }
    s.loop_period = 1.0 / rate;
  }
  if (twist_rate > 0.0) s.twist_period = 1.0 / twist_rate;
  if (p.motion_points() > 0) s.motion_points = p.motion_points();
  if (p.max_attempts() > 0) s.max_attempts = p.max_attempts();
  if (p.pull_limit_steps() > 0) s.pull_limit_steps = p.pull_limit_steps();
  if (p.max_approaches() > 0) s.max_approaches = p.max_approaches();
  s.fixed_base = p.fixed_base();
  if (!std::isfinite(p.look_back_distance())) {
    error = "planner parameter look_back_distance is not a number: give metres, or a negative value for never";
    return false;
  }
  if (p.look_back_distance() != 0.0) s.look_back_distance = p.look_back_distance();
  if (s.approach_margin >= s.reach) {
    error = "planner parameter approach_margin must be below reach";
    return false;
  }
  if (s.force_stop_margin >= s.force_limit) {
    error = "planner parameter force_stop_margin must be below force_limit";
    return false;
  }
  if (s.door_open_angle > s.door_done_angle || s.leaf_open_angle > s.leaf_done_angle ||
      s.drawer_open_travel > s.drawer_done_travel) {
    error = "planner parameters door_open_angle_deg / leaf_open_angle / drawer_open_travel (what counts as open) "
            "must not exceed door_done_angle_deg / leaf_done_angle / drawer_done_travel (the goal the pull aims at)";
    return false;
  }
  if (s.slip_force >= s.force_limit) {
    error = "planner parameter slip_force must be below force_limit";
    return false;
  }
  bool present = false;
  if (!take_vector(p.shoulder_w(), "shoulder_W", s.shoulder_W, present, error)) return false;
  if (!take_vector(p.designated_point_w(), "designated_point_W", s.start_point_W,
                   s.has_start_task, error))
    return false;
  Eigen::Vector3d signs = s.tactile_signs;
  if (!take_vector(p.tactile_signs(), "tactile_signs", signs, present, error)) return false;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(std::abs(signs[i]) - 1.0) > 1e-9) {
      error = "planner parameter tactile_signs must hold -1 or 1 values";
      return false;
    }
  }
  s.tactile_signs = signs;
  s.exit_when_done = p.exit_when_done();
  s.keep_holding_after_success = p.keep_holding_after_success();
  s.knowledge_base = p.knowledge_base();
  return true;
}

}  // namespace ajar::planner
