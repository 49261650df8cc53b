// The arm driver's logic without DDS: one call per device state (1 kHz), returning the joint
// torques to apply. Ties together the model (RobotChain), IK (IkSolver), the joint equilibrium
// (EquilibriumTracker) and the EPC law (EpcLaw), with the safety behaviour of issue 7:
//
//  - start / reset():   the first step takes q_eq = measured q (no jump); with q_start set, q_eq
//                       then ramps to it at the step limits.
//  - TRACK EP:          X_WG (world) -> X_BG = X_WB^-1 X_WG -> IK at ik_rate_hz, seeded from the
//                       previous IK solution; q_eq moves to it over one IK period.
//  - HOLD:              q_eq ramps to the measured q at hold entry, i.e. the arm stays where it is,
//                       compliantly (contact forces relax). Entered on an EP with mode HOLD, when
//                       EPs stop for command_timeout, or when the planner is lost (on_planner_lost).
//                       A later TRACK EP resumes from the current q_eq.
//  - IK failure:        q_eq keeps its last target; an event says why.
//  - non-finite state:  the last torque command is repeated (or gravity hold at the last valid q).
// The stiffness scale alpha of each EP is clamped to [0, max_stiffness_scale] and ramped; exactly
// 0 means "not set" (1.0). Times are seconds on the deployment's clock; all frames as in
// robot_chain.hpp (W world, B robot base, G TCP, S F/T sensor). Single-threaded.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <kdl/frames.hpp>

#include "ajar/arm/epc_law.hpp"
#include "ajar/arm/equilibrium_tracker.hpp"
#include "ajar/arm/ik_solver.hpp"
#include "ajar/arm/robot_chain.hpp"

namespace ajar::arm {

enum class ArmMode { kIdle, kHolding, kTracking };
const char* to_string(ArmMode mode);

struct ArmSettings {
  EpcGains gains;
  double command_timeout = 0.5;      // [s]
  double ik_rate_hz = 100.0;         // [Hz] upper bound; each fresh EP is converted
  double max_joint_step = 0.001;     // [rad] per control step
  double joint_limit_margin = 0.02;  // [rad]
  double max_stiffness_scale = 1.5;
  double velocity_fraction = 0.8;    // q_eq moves at most at this fraction of max_velocity
  double alpha_rate = 2.0;           // [1/s]
  Eigen::VectorXd q_start;           // [rad] empty = hold the measured q at start
  IkSettings ik;
};

struct EquilibriumCommand {
  bool hold = false;             // HOLD instead of TRACK
  KDL::Frame X_WG;               // desired TCP pose in W
  double stiffness_scale = 1.0;  // alpha
};

struct ArmStepInput {
  double now = 0;                 // [s]
  double period = 0.001;          // [s] since the previous step
  Eigen::VectorXd q, qdot;        // [rad], [rad/s]
  KDL::Frame X_WB = KDL::Frame::Identity();  // robot base in W (odometry when there is a base)
};

struct ArmStepOutput {
  Eigen::VectorXd tau;        // [N m] to apply
  Eigen::VectorXd q_eq;       // [rad] commanded joint equilibrium
  Eigen::VectorXd gravity;    // [N m] holding torque G(q)
  KDL::Frame X_WG, X_WG_eq, X_WS;  // measured TCP, equilibrium TCP, measured sensor frame
  double alpha = 1.0;
  ArmMode mode = ArmMode::kIdle;
  EpcLimitFlags limits;
  bool ik_ran = false;
  bool ik_ok = false;
  bool input_rejected = false;  // a wrong-sized, non-finite or out-of-range state: last command repeated
};

struct ArmEvent {
  enum class Level { kInfo, kWarn, kError };
  Level level;
  double time;  // [s]
  std::string text;
};

class ArmController {
 public:
  /// Throws ModelError / std::invalid_argument on a bad model or settings.
  ArmController(const ajar::config::RobotModel& model, ArmSettings settings);
  ~ArmController();

  /// (Re)activation: the next step starts from the measured q (no jump), in HOLD.
  void reset();
  void on_equilibrium_point(const EquilibriumCommand& ep, double now);
  /// The planner's liveliness was lost or its EPs missed their DDS deadline: hold now.
  void on_planner_lost(double now, const std::string& why);
  const ArmStepOutput& step(const ArmStepInput& in);

  /// Events since the last call (hold reasons, IK failures, rejected inputs), for the log.
  std::vector<ArmEvent> take_events();

  ArmMode mode() const { return out_.mode; }
  RobotChain& robot() { return *robot_; }
  const ArmSettings& settings() const { return settings_; }
  std::size_t ik_failures() const { return ik_failures_; }
  /// States rejected since start: wrong size, non-finite, or out of range (see step()).
  std::size_t rejected_states() const { return rejected_states_; }

  /// A measured q this far outside a joint's limits, or a |qdot| this many times its speed limit,
  /// is no reading of this robot (a broken encoder, a corrupted sample): the state is rejected.
  static constexpr double kStateLimitSlack = 0.1;    // [rad]
  static constexpr double kStateSpeedFactor = 5.0;

 private:
  void enter_hold(const Eigen::VectorXd& q, double now, const std::string& why);
  void event(ArmEvent::Level level, double now, std::string text);

  ArmSettings settings_;
  std::unique_ptr<RobotChain> robot_;
  std::unique_ptr<IkSolver> ik_;
  std::unique_ptr<EquilibriumTracker> tracker_;
  std::unique_ptr<EpcLaw> law_;
  ArmStepOutput out_;
  std::vector<ArmEvent> events_;

  bool has_ep_ = false, ep_fresh_ = false, pending_hold_ = false;
  std::string pending_hold_reason_;
  EquilibriumCommand ep_;
  double ep_time_ = 0;
  double last_now_ = 0;
  double next_ik_time_ = 0;
  KDL::Frame X_WB_at_ik_ = KDL::Frame::Identity();
  Eigen::VectorXd ik_seed_;
  std::size_t ik_failures_ = 0;
  std::size_t rejected_states_ = 0;
};

}  // namespace ajar::arm
