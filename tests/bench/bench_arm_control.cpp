// build/bin/bench_arm_control [robot.pbtxt]: cost of the arm driver's core on one core.
//   - control step: gravity (KDL RNE) + EPC law + FK of X_WG, X_WS, X_WG_eq (what runs per 1 kHz
//     state), without IK; budget 1 ms.
//   - IK: one equilibrium point conversion (KDL LMA / NR_JL with limits), seeded from the previous
//     solution, on seed 001's 0.5 cm steps at door-handle height; runs at ik_rate_hz (10 Hz).
//   - gravity alone.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "ajar/arm/arm_config.hpp"

using Clock = std::chrono::steady_clock;

static double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(p * (v.size() - 1))];
}

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "deployments/robots/iiwa14.pbtxt";
  const auto model = ajar::arm::load_robot_model(path);
  const auto config = ajar::arm::resolve_arm_config(ajar::config::ArmParameters(), model);
  ajar::arm::ArmController controller(model, config.settings);
  const Eigen::VectorXd q0 = ajar::arm::ready_pose(model);

  // Control step, holding (no IK in the loop).
  const int n = 200000;
  std::vector<double> us;
  us.reserve(n);
  ajar::arm::ArmStepInput in;
  in.q = q0;
  in.qdot = Eigen::VectorXd::Zero(7);
  in.period = 0.001;
  double sink = 0;
  for (int i = 0; i < n; ++i) {
    in.now = i * 0.001;
    in.q[0] = q0[0] + 1e-4 * (i % 100);
    const auto t0 = Clock::now();
    sink += controller.step(in).tau[1];
    us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  double mean = 0;
  for (double u : us) mean += u;
  mean /= n;
  std::printf("control step (gravity + EPC + 3 FK): mean %.2f us, p50 %.2f, p99 %.2f, max %.2f us (%d steps)\n",
              mean, percentile(us, 0.5), percentile(us, 0.99), *std::max_element(us.begin(), us.end()), n);

  ajar::arm::RobotChain robot(model);
  Eigen::VectorXd g;
  const int ng = 200000;
  auto t0 = Clock::now();
  for (int i = 0; i < ng; ++i) {
    in.q[0] = q0[0] + 1e-4 * (i % 100);
    robot.gravity_torque(in.q, g);
    sink += g[1];
  }
  std::printf("gravity (KDL RNE, 7 joints + payload): %.2f us\n",
              std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / ng);

  // IK along seed 001's twisting line: 0.5 cm steps, seeded from the previous solution.
  ajar::arm::IkSettings s = config.settings.ik;
  s.limit_margin = config.settings.joint_limit_margin;
  ajar::arm::IkSolver ik(robot, s);
  Eigen::VectorXd seed = q0;
  const KDL::Rotation R = KDL::Rotation::RotY(M_PI / 2);
  std::vector<double> ik_us;
  int failed = 0;
  for (int rep = 0; rep < 20; ++rep) {
    for (int k = 0; k < 40; ++k) {
      const KDL::Vector p(0.78, -0.1 + 0.005 * k * std::sin(0.35), 1.1 - 0.005 * k * std::cos(0.35));
      const auto a = Clock::now();
      const auto r = ik.solve(KDL::Frame(R, p), seed);
      ik_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - a).count());
      if (r.ok) seed = r.q; else ++failed;
    }
  }
  double ik_mean = 0;
  for (double u : ik_us) ik_mean += u;
  ik_mean /= ik_us.size();
  std::printf("IK (0.5 cm steps, seeded): mean %.1f us, p50 %.1f, p99 %.1f, max %.1f us, %d of %zu failed\n",
              ik_mean, percentile(ik_us, 0.5), percentile(ik_us, 0.99), *std::max_element(ik_us.begin(), ik_us.end()),
              failed, ik_us.size());
  // A far jump (from the ready pose to a pose 15 cm away): the worst case at a new task.
  const auto a = Clock::now();
  const auto r = ik.solve(KDL::Frame(R, KDL::Vector(0.72, 0.15, 0.95)), q0);
  std::printf("IK (15 cm from the seed): %.1f us, ok %d, %d attempts\n",
              std::chrono::duration<double, std::micro>(Clock::now() - a).count(), r.ok, r.attempts);
  return sink == 12345.678 ? 1 : 0;
}
