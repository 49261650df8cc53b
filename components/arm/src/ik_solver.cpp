#include "ajar/arm/ik_solver.hpp"

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>

namespace ajar::arm {

IkSolver::IkSolver(RobotChain& robot, IkSettings settings) : robot_(robot), settings_(std::move(settings)) {
  const auto& lim = robot_.limits();
  lower_ = lim.lower.array() + settings_.limit_margin;
  upper_ = lim.upper.array() - settings_.limit_margin;
  for (Eigen::Index i = 0; i < lower_.size(); ++i) {
    if (lower_[i] > upper_[i]) lower_[i] = upper_[i] = 0.5 * (lim.lower[i] + lim.upper[i]);
  }
  // Position errors in metres weigh like orientation errors in units of 0.1 rad, so a 1 mm and a
  // 0.01 rad error cost the same.
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1, 1, 1, 0.1, 0.1, 0.1;
  lma_ = std::make_unique<KDL::ChainIkSolverPos_LMA>(robot_.chain(), weights, 1e-10, settings_.max_iterations, 1e-15);
  fk_ = std::make_unique<KDL::ChainFkSolverPos_recursive>(robot_.chain());
  vel_ = std::make_unique<KDL::ChainIkSolverVel_pinv>(robot_.chain());
  KDL::JntArray qmin(lower_.size()), qmax(lower_.size());
  qmin.data = lower_;
  qmax.data = upper_;
  nr_jl_ = std::make_unique<KDL::ChainIkSolverPos_NR_JL>(robot_.chain(), qmin, qmax, *fk_, *vel_,
                                                         settings_.max_iterations, 1e-7);
}

IkSolver::~IkSolver() = default;

Eigen::VectorXd IkSolver::clamp_inside(const Eigen::VectorXd& q) const {
  return q.cwiseMax(lower_).cwiseMin(upper_);
}

bool IkSolver::accept(const KDL::Frame& target, const Eigen::VectorXd& q, IkResult& r) {
  if (!q.allFinite()) return false;
  const KDL::Frame X = robot_.tcp_pose(q);
  const double pe = (X.p - target.p).Norm();
  const double oe = rotation_distance(X.M, target.M);
  const bool inside = (q.array() >= lower_.array() - 1e-9).all() && (q.array() <= upper_.array() + 1e-9).all();
  const bool ok = inside && pe <= settings_.position_tolerance && oe <= settings_.orientation_tolerance;
  // Keep the best attempt for diagnostics (weighted like the solver weighs errors), and the best
  // one inside the limits for the at-limit answer.
  if (ok || r.q.size() == 0 || pe + 0.1 * oe < r.position_error + 0.1 * r.orientation_error) {
    r.q = q;
    r.position_error = pe;
    r.orientation_error = oe;
    r.outside_limits = !inside;
  }
  if (inside && (best_inside_.size() == 0 || pe + 0.1 * oe < best_inside_pe_ + 0.1 * best_inside_oe_)) {
    best_inside_ = q;
    best_inside_pe_ = pe;
    best_inside_oe_ = oe;
  }
  r.ok = ok;
  return ok;
}

IkResult IkSolver::solve(const KDL::Frame& target, const Eigen::VectorXd& seed) {
  IkResult r;
  best_inside_.resize(0);
  const auto n = static_cast<unsigned int>(robot_.joint_count());
  KDL::JntArray q_init(n), q_out(n);
  std::vector<Eigen::VectorXd> seeds;
  seeds.push_back(clamp_inside(seed));
  for (const auto& s : settings_.fallback_seeds) {
    if (s.size() == seed.size()) seeds.push_back(clamp_inside(s));
  }
  for (const auto& s : seeds) {
    // LMA ignores limits but is robust far from the seed; accept it only inside the limits.
    q_init.data = s;
    ++r.attempts;
    lma_->CartToJnt(q_init, target, q_out);
    if (accept(target, q_out.data, r)) return r;
    // NR_JL respects the limits; start it from the LMA answer pulled inside them, then the seed.
    const Eigen::VectorXd starts[2] = {clamp_inside(q_out.data.allFinite() ? Eigen::VectorXd(q_out.data) : s), s};
    for (const auto& start : starts) {
      q_init.data = start;
      ++r.attempts;
      nr_jl_->CartToJnt(q_init, target, q_out);
      if (accept(target, q_out.data, r)) return r;
    }
  }
  // Nothing exact inside the limits: the nearest answer that is inside them (a limit-respecting
  // attempt, or the best attempt pulled inside), if it is near enough.
  std::vector<Eigen::VectorXd> near;
  if (best_inside_.size() == seed.size()) near.push_back(best_inside_);
  if (r.q.size() == seed.size() && r.q.allFinite()) near.push_back(clamp_inside(r.q));
  for (const auto& q : near) {
    const KDL::Frame X = robot_.tcp_pose(q);
    const double pe = (X.p - target.p).Norm();
    const double oe = rotation_distance(X.M, target.M);
    if (pe <= settings_.at_limit_position_tolerance && oe <= settings_.at_limit_orientation_tolerance) {
      r.q = q;
      r.position_error = pe;
      r.orientation_error = oe;
      r.outside_limits = false;
      r.at_limit = true;
      r.ok = true;
      return r;
    }
  }
  // For the report: how near the arm can get inside its limits.
  if (r.outside_limits && best_inside_.size() == seed.size()) {
    r.q = best_inside_;
    r.position_error = best_inside_pe_;
    r.orientation_error = best_inside_oe_;
  }
  r.ok = false;
  return r;
}

}  // namespace ajar::arm
