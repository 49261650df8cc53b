#include "ajar/arm/arm_controller.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ajar::arm {

const char* to_string(ArmMode mode) {
  switch (mode) {
    case ArmMode::kIdle: return "IDLE";
    case ArmMode::kHolding: return "HOLD";
    case ArmMode::kTracking: return "TRACK";
  }
  return "?";
}

namespace {
std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}
bool frame_finite(const KDL::Frame& X) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(X.p(i))) return false;
    for (int j = 0; j < 3; ++j) {
      if (!std::isfinite(X.M(i, j))) return false;
    }
  }
  return true;
}
}  // namespace

ArmController::ArmController(const ajar::config::RobotModel& model, ArmSettings settings)
    : settings_(std::move(settings)), robot_(std::make_unique<RobotChain>(model)) {
  const auto n = static_cast<Eigen::Index>(robot_->joint_count());
  if (settings_.q_start.size() != 0 && settings_.q_start.size() != n) {
    throw std::invalid_argument("arm: q_start needs " + std::to_string(n) + " values (one per joint), got " +
                                std::to_string(settings_.q_start.size()));
  }
  if (!(settings_.ik_rate_hz > 0)) throw std::invalid_argument("arm: ik_rate_hz must be > 0");
  if (!(settings_.command_timeout > 0)) throw std::invalid_argument("arm: command_timeout must be > 0 [s]");
  if (!(settings_.max_joint_step > 0)) throw std::invalid_argument("arm: max_joint_step must be > 0 [rad]");
  settings_.ik.limit_margin = settings_.joint_limit_margin;
  law_ = std::make_unique<EpcLaw>(settings_.gains, robot_->limits());
  ik_ = std::make_unique<IkSolver>(*robot_, settings_.ik);
  TrackerSettings ts;
  ts.lower = robot_->limits().lower;
  ts.upper = robot_->limits().upper;
  ts.max_velocity = robot_->limits().max_velocity;
  ts.limit_margin = settings_.joint_limit_margin;
  ts.max_joint_step = settings_.max_joint_step;
  ts.velocity_fraction = settings_.velocity_fraction;
  ts.alpha_rate = settings_.alpha_rate;
  tracker_ = std::make_unique<EquilibriumTracker>(ts);
  out_.tau = Eigen::VectorXd::Zero(n);
  out_.gravity = Eigen::VectorXd::Zero(n);
}

ArmController::~ArmController() = default;

void ArmController::event(ArmEvent::Level level, double now, std::string text) {
  // Bounded: a node that never drains must not grow without limit.
  if (events_.size() < 256) events_.push_back({level, now, std::move(text)});
}

std::vector<ArmEvent> ArmController::take_events() {
  std::vector<ArmEvent> e;
  e.swap(events_);
  return e;
}

void ArmController::reset() {
  tracker_->stop();
  has_ep_ = ep_fresh_ = pending_hold_ = false;
  out_.mode = ArmMode::kIdle;
}

void ArmController::on_equilibrium_point(const EquilibriumCommand& ep, double now) {
  if (!frame_finite(ep.X_WG) || !std::isfinite(ep.stiffness_scale) || ep.stiffness_scale < 0) {
    event(ArmEvent::Level::kWarn, now, "equilibrium point rejected: non-finite pose or negative stiffness scale");
    return;
  }
  ep_ = ep;
  if (ep_.stiffness_scale == 0) ep_.stiffness_scale = 1.0;  // unset field
  if (ep_.stiffness_scale > settings_.max_stiffness_scale) ep_.stiffness_scale = settings_.max_stiffness_scale;
  ep_time_ = now;
  has_ep_ = true;
  if (ep.hold) {
    if (out_.mode == ArmMode::kTracking) {
      pending_hold_ = true;
      pending_hold_reason_ = "the planner asked to hold";
    }
    ep_fresh_ = false;
  } else {
    // After a hold, convert at once rather than waiting for the IK period.
    if (out_.mode != ArmMode::kTracking) next_ik_time_ = now;
    ep_fresh_ = true;
  }
}

void ArmController::on_planner_lost(double now, const std::string& why) {
  if (out_.mode == ArmMode::kTracking) {
    pending_hold_ = true;
    pending_hold_reason_ = why;
  }
  ep_fresh_ = false;
  has_ep_ = false;
}

void ArmController::enter_hold(const Eigen::VectorXd& q, double now, const std::string& why) {
  tracker_->set_target(q, 0.0);
  out_.mode = ArmMode::kHolding;
  has_ep_ = ep_fresh_ = false;
  event(ArmEvent::Level::kWarn, now, "HOLD at the measured pose: " + why);
}

const ArmStepOutput& ArmController::step(const ArmStepInput& in) {
  const auto n = static_cast<Eigen::Index>(robot_->joint_count());
  out_.ik_ran = false;
  out_.input_rejected = false;
  // Nonsense from the device (README "Faults"): the last torque again, never a torque computed
  // from it (-Kp (q - q_eq) of a q 100 rad off would be a kick). Logged the first time, then every
  // 1000th (a broken bus at 1 kHz must not flood the log).
  std::string bad;
  if (in.q.size() != n || in.qdot.size() != n || !in.q.allFinite() || !in.qdot.allFinite() ||
      !std::isfinite(in.now) || !frame_finite(in.X_WB)) {
    bad = "wrong size or non-finite values";
  } else {
    const auto& limits = robot_->limits();
    for (Eigen::Index i = 0; i < n && bad.empty(); ++i) {
      if (in.q[i] < limits.lower[i] - kStateLimitSlack || in.q[i] > limits.upper[i] + kStateLimitSlack) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "joint %d at %.3f rad, outside its limits [%.3f, %.3f] by more than %.2f rad",
                      static_cast<int>(i) + 1, in.q[i], limits.lower[i], limits.upper[i], kStateLimitSlack);
        bad = buf;
      } else if (std::abs(in.qdot[i]) > kStateSpeedFactor * limits.max_velocity[i]) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "joint %d at %.3f rad/s, more than %.0f times its speed limit %.3f rad/s",
                      static_cast<int>(i) + 1, in.qdot[i], kStateSpeedFactor, limits.max_velocity[i]);
        bad = buf;
      }
    }
  }
  if (!bad.empty()) {
    out_.input_rejected = true;
    if (rejected_states_++ % 1000 == 0) {
      event(ArmEvent::Level::kError, in.now,
            "arm state rejected (" + bad + "): repeating the last torque (" + std::to_string(rejected_states_) +
                " rejected so far)");
    }
    return out_;
  }
  const double period = std::isfinite(in.period) ? std::clamp(in.period, 0.0, 0.01) : 0.0;

  if (!tracker_->started() || in.now + 1e-6 < last_now_) {
    if (tracker_->started()) {
      event(ArmEvent::Level::kWarn, in.now, "clock went backwards: restarting from the measured pose");
      has_ep_ = ep_fresh_ = false;
    }
    tracker_->start(in.q, 1.0);
    out_.mode = ArmMode::kHolding;
    pending_hold_ = false;
    next_ik_time_ = in.now;
    if (has_ep_) ep_time_ = in.now;  // an EP that came before the first state counts from now
    ik_seed_ = tracker_->q_eq();
    if (settings_.q_start.size() == n) {
      tracker_->set_target(settings_.q_start, 0.0);
      ik_seed_ = tracker_->target();
      event(ArmEvent::Level::kInfo, in.now, "started: ramping q_eq from the measured pose to q_start");
    } else {
      event(ArmEvent::Level::kInfo, in.now, "started: holding the measured pose");
    }
  }
  last_now_ = in.now;

  if (pending_hold_) {
    pending_hold_ = false;
    enter_hold(in.q, in.now, pending_hold_reason_);
  }
  if (out_.mode == ArmMode::kTracking && has_ep_ && in.now - ep_time_ > settings_.command_timeout) {
    enter_hold(in.q, in.now, fmt("no equilibrium point for %.3f s (command_timeout %.3f s)",
                                 in.now - ep_time_, settings_.command_timeout));
  }
  // A base that moved changes X_BG for the same X_WG: convert again.
  if (has_ep_ && !ep_.hold && out_.mode == ArmMode::kTracking && robot_->has_base()) {
    const KDL::Twist d = KDL::diff(X_WB_at_ik_, in.X_WB);
    if (d.vel.Norm() > 1e-3 || d.rot.Norm() > 1e-3) ep_fresh_ = true;
  }
  if (has_ep_ && ep_fresh_ && in.now >= next_ik_time_) {
    const double ik_period = 1.0 / settings_.ik_rate_hz;
    next_ik_time_ = in.now + ik_period;
    ep_fresh_ = false;
    out_.ik_ran = true;
    const KDL::Frame X_BG = in.X_WB.Inverse() * ep_.X_WG;
    const IkResult r = ik_->solve(X_BG, ik_seed_.size() == n ? ik_seed_ : tracker_->q_eq());
    out_.ik_ok = r.ok;
    if (r.ok) {
      X_WB_at_ik_ = in.X_WB;
      ik_seed_ = r.q;
      if (out_.mode != ArmMode::kTracking) {
        event(ArmEvent::Level::kInfo, in.now, "TRACK: following equilibrium points");
      }
      out_.mode = ArmMode::kTracking;
      tracker_->set_target(r.q, ik_period);
      tracker_->set_alpha_target(ep_.stiffness_scale);
    } else {
      ++ik_failures_;
      if (ik_failures_ == 1 || ik_failures_ % 20 == 0) {
        event(ArmEvent::Level::kWarn, in.now,
              fmt("IK failed for the equilibrium point at (%.3f, %.3f, %.3f) m in W", ep_.X_WG.p.x(),
                  ep_.X_WG.p.y(), ep_.X_WG.p.z()) +
                  (r.outside_limits
                       ? fmt(" (reached only past the joint limits; nearest inside them %.4f m, %.4f rad off)",
                             r.position_error, r.orientation_error)
                       : fmt(" (unreachable: best %.4f m, %.4f rad off)", r.position_error, r.orientation_error)) +
                  ": keeping the last q_eq" +
                  " [" + std::to_string(ik_failures_) + " failures]");
      }
    }
  }

  tracker_->step(period);
  robot_->gravity_torque(in.q, out_.gravity);
  out_.q_eq = tracker_->q_eq();
  out_.alpha = tracker_->alpha();
  out_.limits = law_->compute(in.q, in.qdot, out_.q_eq, out_.alpha, out_.gravity, out_.tau);
  out_.X_WG = in.X_WB * robot_->tcp_pose(in.q);
  out_.X_WS = in.X_WB * robot_->sensor_pose(in.q);
  out_.X_WG_eq = in.X_WB * robot_->tcp_pose(out_.q_eq);
  return out_;
}

}  // namespace ajar::arm
