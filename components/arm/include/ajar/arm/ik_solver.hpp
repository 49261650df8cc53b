// Inverse kinematics of the TCP with joint limits (KDL), for turning a Cartesian equilibrium
// point X_BG into a joint equilibrium q_eq (seed 001, VI-A).
//
// Strategy, first accepted wins: KDL's Levenberg-Marquardt (ChainIkSolverPos_LMA) from the seed,
// then Newton-Raphson with joint limits (ChainIkSolverPos_NR_JL) from the seed, then both from
// each fallback seed (e.g. a ready pose). A solution is accepted when it is inside the joint
// limits (shrunk by `limit_margin`) and FK(q) is within the position / orientation tolerances.
// Seeding from the previous q_eq keeps the redundant 7th degree of freedom continuous.
// When nothing is accepted but the best attempt, pulled inside the limits, is within the
// `at_limit_*` tolerances, that is the answer (at_limit = true): an equilibrium point just past a
// joint limit becomes the nearest one the arm can take, instead of a stale q_eq the planner would
// push against.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <kdl/frames.hpp>

#include "ajar/arm/robot_chain.hpp"

namespace KDL {
class ChainIkSolverPos_LMA;
class ChainIkSolverPos_NR_JL;
class ChainIkSolverVel_pinv;
class ChainFkSolverPos_recursive;
}  // namespace KDL

namespace ajar::arm {

struct IkSettings {
  double position_tolerance = 1e-3;     // [m]
  double orientation_tolerance = 1e-2;  // [rad]
  double limit_margin = 0.02;           // [rad] solutions stay this far inside the limits
  int max_iterations = 300;             // per solver attempt
  double at_limit_position_tolerance = 0.01;     // [m] for the at-limit answer
  double at_limit_orientation_tolerance = 0.05;  // [rad]
  std::vector<Eigen::VectorXd> fallback_seeds;  // tried when the seed fails
};

struct IkResult {
  bool ok = false;
  Eigen::VectorXd q;               // the solution (or the best attempt when !ok)
  double position_error = 0;       // [m] |p(FK(q)) - p_target|
  double orientation_error = 0;    // [rad]
  int attempts = 0;                // solver runs used
  bool at_limit = false;           // ok, but pulled inside the joint limits (errors say how far)
  bool outside_limits = false;     // !ok: exact only past the joint limits (q and the errors are then
                                   // the nearest attempt inside them, when there is one)
};

class IkSolver {
 public:
  /// `robot` must outlive the solver (its chain is referenced by the KDL solvers).
  IkSolver(RobotChain& robot, IkSettings settings);
  ~IkSolver();
  IkSolver(const IkSolver&) = delete;
  IkSolver& operator=(const IkSolver&) = delete;

  /// Solves X_BG(q) = target starting from `seed`.
  IkResult solve(const KDL::Frame& X_BG_target, const Eigen::VectorXd& seed);

  const IkSettings& settings() const { return settings_; }

 private:
  bool accept(const KDL::Frame& target, const Eigen::VectorXd& q, IkResult& r);
  Eigen::VectorXd clamp_inside(const Eigen::VectorXd& q) const;

  RobotChain& robot_;
  IkSettings settings_;
  Eigen::VectorXd lower_, upper_;  // limits shrunk by the margin
  Eigen::VectorXd best_inside_;    // per solve(): best attempt inside the limits
  double best_inside_pe_ = 0, best_inside_oe_ = 0;
  std::unique_ptr<KDL::ChainIkSolverPos_LMA> lma_;
  std::unique_ptr<KDL::ChainFkSolverPos_recursive> fk_;
  std::unique_ptr<KDL::ChainIkSolverVel_pinv> vel_;
  std::unique_ptr<KDL::ChainIkSolverPos_NR_JL> nr_jl_;
};

}  // namespace ajar::arm
