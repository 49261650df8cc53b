// The planner's numbers, resolved from config::PlannerParameters (idl/config/planner.proto): a
// field left at 0 takes the papers' default (seed 000 VII, seed 001 VI, seed 002 IV). Angles are
// converted to radians here, so the core never sees degrees.
#pragma once

#include <string>

#include <Eigen/Core>

#include "ajar/planner/types.hpp"
#include "config/planner.pb.h"

namespace ajar::planner {

struct PlannerSettings {
  Strategy default_strategy = Strategy::kFused;
  double loop_period = 0.02;            // [s] 50 Hz equilibrium points
  // Seed 001 VI-C twist.
  double twist_angle = 20.0 * M_PI / 180.0;
  double twist_step = 0.005;
  double twist_period = 0.1;            // [s] 10 Hz
  double push_force = 10.0;
  double force_limit = 45.0;
  // Operations stop this far below force_limit: the arm's IK runs at 10 Hz and the filtered wrench
  // lags, so the force keeps rising for a moment after the stop decision.
  double force_stop_margin = 5.0;
  double slip_force = 2.0;
  double twist_grace = 0.5;
  double twist_max_travel = 0.15;
  // Door motion ends a twist only this long after it began: the reference scan requested at the
  // start must have been taken first [s].
  double twist_motion_delay = 0.5;
  double twist_unload = 0.005;  // [m] after the force stop, the equilibrium point this far off the door
  // Seed 001 VI-D push.
  double push_distance = 0.30;
  double push_force_limit = 30.0;
  double push_speed = 0.05;
  // Seed 000 VII pull.
  double door_decision_travel = 0.20;
  double door_decision_angle = 10.0 * M_PI / 180.0;
  // A drawer's goal lies 3 cm past what counts as open (25 cm, the evaluation's judge): the
  // gripper's travel runs a little ahead of the drawer's (seen: a knob drawer called done at
  // 0.24 m). A door's stays at 35 degrees: its angle from the handle's path is off by -10 to +7
  // degrees (a knob door called done at 33 true; lever doors at 45-60 true, where the arm met the
  // swinging leaf at 55 N when the goal was 40), and going further only finds the leaf.
  double door_done_angle = 35.0 * M_PI / 180.0;
  double drawer_done_travel = 0.28;
  // A pull or grasped push stopped short of that goal (stalled at the arm's reach, or at the force
  // stop) has still opened the door when its angle or travel is past these (seen with a door goal
  // of 40 degrees: the default door's estimate stalled at 39.3 with the leaf at 47).
  double door_open_angle = 35.0 * M_PI / 180.0;
  // A door's angle for those two tests is the scan's leaf angle (door/motion) when it is valid
  // on at least this many scan points, the handle path's otherwise: a grasp slides on its handle
  // and its path read 34.5 degrees with the leaf at 44.6 (a lever door) and 40 at 33 (a knob).
  // 0: the path's always. A pull that requests its own reference (no twist before it) waits
  // leaf_angle_delay for the reference scan before it believes the scan.
  uint32_t leaf_angle_points = 30;
  double leaf_angle_delay = 0.5;  // [s]
  // The goal and what counts as open when the scan's leaf angle decides (it is within 1.5 degrees
  // of the leaf): past the evaluation's 35 degrees by a margin (seen: knob doors done at the
  // scan's 35 were at 35.3-35.9 degrees at most). Not much more: a push door at 41 degrees had
  // the gripper backing off into its frame at 92 N (at 36, 38 N).
  double leaf_done_angle = 38.0 * M_PI / 180.0;
  double leaf_open_angle = 36.0 * M_PI / 180.0;
  double drawer_open_travel = 0.25;
  double pull_speed = 0.04;
  // A pull whose gripper has not moved pull_stall_distance in pull_stall_time is over (the arm's
  // reach, an obstacle): pulling on only winds the equilibrium point up.
  double pull_stall_time = 5.0;
  double pull_stall_distance = 0.01;
  // The pull's force stop: this many loop steps in a row at the stop level (a single spike is
  // not the limit), whatever the loop rate.
  uint32_t pull_limit_steps = 3;
  double pull_unload = 0.01;            // [m] after the stop, the equilibrium point ahead of the gripper
  // The pull stops moving its equilibrium point on while it is this far ahead of a gripper that
  // does not follow [m].
  double pull_runaway_distance = 0.08;
  // A grasped pull or push that meets probe_force before probe_travel of gripper travel meets a
  // door that does not open that way (or is latched): it ends there, and the planner tries the
  // other direction still holding the handle, instead of pulling on to the force limit and
  // grasping again (openable doors start under 10 N: a closer's 4 N m at 0.5 m, 8 N of drawer
  // friction; a stop or a latch 3 mm away, stiff).
  double probe_force = 20.0;    // [N]
  double probe_travel = 0.015;  // [m]
  double ft_position_gain = 0.003;
  double tactile_position_gain = 0.003;
  double ft_orientation_gain = 0.5;
  double ft_reset_time = 2.0;
  double tactile_orientation_gain = 2.0;
  double ft_to_tcp = 0.16;
  Eigen::Vector3d tactile_signs{-1.0, 1.0, 1.0};  // rho, theta, phi
  // Seed 000 VI grasp phases and seed 002 Procedure 1.
  double pregrasp_distance = 0.12;
  double coarse_speed = 0.15;
  double coarse_angular_speed = 0.6;
  double fine_speed = 0.03;
  double open_width = 0.09;
  double gripper_interval = 0.002;
  double arm_interval = 0.002;
  double grasp_force_threshold = 2.0;
  double grip_force = 30.0;
  double grasp_step_period = 0.1;
  double grasp_timeout = 10.0;
  double align_duration = 1.0;
  // The coarse approach (grasp) and the pre-pose (hook) are left no sooner than this after the
  // operation began, so the arm settles there before the slow approach [s].
  double pre_pose_settle_time = 0.5;
  double depart_time = 0.2;             // [s] the grasp settles before the handle is operated
  double grasp_bump_force = 10.0;       // [N] against the approach: the fine approach stops there
  double gripper_closed_width = 0.004;  // [m] Procedure 1 closed this far without touching: a miss
  // Seed 001 VI-B hook contact.
  double contact_force = 5.0;
  double back_off = 0.02;
  double hook_above = 0.06;
  double hook_standoff = 0.15;
  double tip_inset = 0.04;
  double hook_reach_past_standoff = 0.15;  // [m] no door within hook_standoff + this: a miss
  double hook_reach_below_tip = 0.08;      // [m] no lever within hook_above + this: a miss
  // Handle operation while grasped (seed 002 II-B.3).
  // Past every latch of the class (0.35-0.7 rad, stops 0.15-0.4 rad further): the grasped lever
  // lags the equilibrium point (seen: 0.44 rad of the default lever for 0.79 commanded, short of
  // its 0.5 rad latch); the handle's end stop ends the turn at the force stop level.
  double lever_turn_angle = 70.0 * M_PI / 180.0;
  double knob_turn_angle = 70.0 * M_PI / 180.0;
  double turn_speed = 30.0 * M_PI / 180.0;
  // A knob turns until the gripper measured turned knob_turn_angle, the equilibrium point leading
  // it by at most turn_max_lead (the arm's compliance and the knob's spring hold the gripper back:
  // seen 60 of 70 degrees, short of a 57-degree latch); after the nominal time plus
  // turn_extra_time it is done however far it got.
  double turn_max_lead = 25.0 * M_PI / 180.0;
  double turn_extra_time = 3.0;  // [s]
  // A handle turned the way it does not go stays where it is and the fingers slide round it: the
  // weaker finger's force falls (seen: 18 to 10 N within a second, then the grasp lost, on a knob
  // turned against its stop; 17-19 N throughout on knobs that turned). Below turn_slip_ratio of
  // its value turn_settle_time into the turn, the turn is refused: that side is not tried again.
  double turn_slip_ratio = 0.6;
  double turn_settle_time = 0.3;  // [s]
  // A lever turned the way it does not go stays at its stop and the gripper twists round it in
  // place, the fingers opening (seen on levers that turn up, turned down: the equilibrium point's
  // arc 3.7 cm, the gripper's travel 2 mm, its width 21 -> 26 mm; turned the right way, 2.4 cm of
  // 3.6). Once the arc is lever_follow_arc, a gripper that travelled less than lever_follow_ratio
  // of it refuses that sense, as a knob's sliding fingers do.
  double lever_follow_arc = 0.03;   // [m]
  double lever_follow_ratio = 0.3;
  double unwind_speed = 0.05;  // [m/s] a refused lever's turn goes back at this (and turn_speed)
  // A grasped knob holds no torque about the vertical: its two finger contacts on a round knob
  // pivot, and the loops turned the gripper past the leaf (seen on knob push doors: 37 degrees on
  // a door at 23, the wrist then at the latch-side jamb, 53 N sideways and the force stop, where
  // a lever's grasp, nearer the hinge, reached 38). Past probe_travel a knob's grasped push keeps
  // the approach axis's heading it began with, turned back at up to knob_steer_rate; the
  // position loop gives way along the knob's arc.
  double knob_steer_rate = 10.0 * M_PI / 180.0;  // [rad/s]
  // Check, retreat, retries.
  uint32_t motion_points = 20;
  double check_travel = 0.05;
  double retreat_distance = 0.10;
  double retreat_speed = 0.06;          // [m/s] backing off after the release
  double release_settle_time = 0.5;     // [s] after opening the gripper, before backing off
  uint32_t max_attempts = 3;
  bool keep_holding_after_success = false;
  // A retry waits this long for a fresh observation of the handle, taken with the arm home,
  // before it goes on with the one its last attempt started from [s].
  double retry_observation_wait = 2.0;
  double check_wait = 0.3;  // [s] CHECK gives door/motion this long to report the last scan
  // Reach and base.
  Eigen::Vector3d shoulder_W{0.0, 0.0, 0.91};
  double reach = 0.8;
  double base_speed = 0.2;
  double approach_margin = 0.1;  // [m] the base stops with the handle this far inside the reach
  uint32_t max_approaches = 2;   // base approaches before the handle counts as out of reach
  // The base backs away during a pull, so the arm never folds into its joint limits (seen: a knob
  // door pulled to 27 degrees stalled, every equilibrium point past the limits from 0.67 m between
  // gripper and shoulder): it keeps the wrist centre (joint 6, wrist_to_tcp behind the TCP along
  // z_G) at least pull_keep_wrist_distance from the shoulder (joint 2), at base_follow_gain per
  // metre short, up to base_speed and base_follow_max in all. The iiwa's elbow (joint 4) stops at
  // 120 degrees: links of 0.42 and 0.40 m then put the wrist 0.41 m from the shoulder.
  double wrist_to_tcp = 0.331;             // [m] 0.126 flange + 0.045 F/T + 0.16 TCP (FACTS.md, the robot file)
  double pull_keep_wrist_distance = 0.48;  // [m]
  // A grasped push comes after the handle going away (seen: a knob door pushed to 10 degrees
  // stalled, the arm stretched): the wrist within push_max_wrist_distance of the shoulder (links
  // of 0.42 and 0.40 m), as long as the shoulder stays base_door_clearance before the closed
  // door's plane (the base reaches 0.3 m ahead of the shoulder).
  double push_max_wrist_distance = 0.72;  // [m]
  double base_door_clearance = 0.45;      // [m]
  double base_follow_gain = 2.0;     // [1/s]
  double base_follow_max = 0.8;      // [m] per operation
  bool fixed_base = false;           // no base to move: no approach, no following (planner.proto)
  // Not found for look_back_after of PERCEIVE: the base backs away look_back_distance from the
  // designated point and perception looks again, once per task (planner.proto says why).
  double look_back_after = 4.0;     // [s]
  double look_back_distance = 0.3;  // [m] <= 0: never
  double stiffness_scale = 1.0;
  double perceive_timeout = 10.0;
  double phase_timeout = 60.0;
  // Task from the parameters.
  bool has_start_task = false;
  Eigen::Vector3d start_point_W = Eigen::Vector3d::Zero();
  bool exit_when_done = false;
  std::string knowledge_base;
};

// Resolves defaults and checks ranges. Returns false with `error` naming the field and what to do.
bool resolve_settings(const ajar::config::PlannerParameters& p, PlannerSettings& out,
                      std::string& error);

}  // namespace ajar::planner
