// Sensor emulation (issue 6 "Must show"): the F/T sensor reads the gripper's weight at rest (plus
// its bias and noise); the tactile pressure sum matches the grip force within 10 %; the gripper
// servo holds a width in POSITION mode and a force in FORCE mode.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "ajar/sim/mjcf_builder.hpp"
#include "ajar/sim/tactile_model.hpp"
#include "sim_test_util.hpp"

namespace ajar::sim {
namespace {

using test::hold_step;

// Expected load of the gripper on the sensor, in S: m g along the world's down direction, and
// its moment about S's origin from the centre of mass at c_S.
void expected_weight(const World& w, std::array<double, 3>& f_S, std::array<double, 3>& t_S) {
  const Pose S = w.site_pose("ft_site");
  const double m = w.gripper_mass(), g = 9.81;
  for (int i = 0; i < 3; ++i) f_S[i] = -m * g * S.R[3 * 2 + i];  // R^T (0, 0, -m g)
  const auto& com = w.robot().gripper().body().com();
  t_S = {com[1] * f_S[2] - com[2] * f_S[1], com[2] * f_S[0] - com[0] * f_S[2], com[0] * f_S[1] - com[1] * f_S[0]};
}

TEST(FtSensor, ReadsTheGrippersWeightAtRestWithoutNoise) {
  auto w = test::load("default", {}, test::noise_off());
  const auto q = test::start_q(*w);
  for (int s = 0; s < 500; ++s) hold_step(*w, q);
  std::array<double, 3> f, t;
  expected_weight(*w, f, t);
  const Wrench r = w->ft();
  const double weight = w->gripper_mass() * 9.81;
  EXPECT_NEAR(weight, 0.9 * 9.81, 1e-6) << "the robot file's gripper mass, fingers included";
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r.force[i], f[i], 0.01 * weight) << "axis " << i;
    EXPECT_NEAR(r.torque[i], t[i], 0.01 * weight * 0.055 + 1e-3) << "axis " << i;
  }
}

TEST(FtSensor, AverageReadingIsWeightPlusBiasAndNoiseHasTheWorldsSigma) {
  auto w = test::load("default");
  const auto q = test::start_q(*w);
  for (int s = 0; s < 500; ++s) hold_step(*w, q);
  std::array<double, 3> f, t;
  expected_weight(*w, f, t);
  const auto& n = w->config().noise();
  constexpr int kSamples = 2000;
  double mean[3] = {0, 0, 0}, sq[3] = {0, 0, 0};
  for (int s = 0; s < kSamples; ++s) {
    // Held by exact gravity compensation (from the true state), so the arm is still and the
    // spread is the sensor's noise alone.
    w->set_arm_torque(w->gravity_compensation());
    w->step();
    const Wrench r = w->ft();
    for (int i = 0; i < 3; ++i) {
      const double e = r.force[i] - f[i] - n.ft_force_bias(i);
      mean[i] += e / kSamples;
      sq[i] += e * e / kSamples;
    }
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(mean[i], 0.0, 0.02) << "axis " << i;
    EXPECT_NEAR(std::sqrt(sq[i] - mean[i] * mean[i]), n.ft_force_sigma(), 0.3 * n.ft_force_sigma()) << "axis " << i;
  }
}

TEST(FtSensor, ReadingsAreWholeStepsOfTheSensorsResolution) {
  auto w = test::load("default");
  const auto& n = w->config().noise();
  ASSERT_DOUBLE_EQ(n.ft_force_resolution(), 0.01);  // the default: ATI Mini40, FACTS.md
  ASSERT_DOUBLE_EQ(n.ft_torque_resolution(), 0.0005);
  const auto q = test::start_q(*w);
  int distinct_steps = 0;
  double last = 0.0;
  for (int s = 0; s < 200; ++s) {
    hold_step(*w, q);
    const Wrench r = w->ft();
    for (int i = 0; i < 3; ++i) {
      const double kf = r.force[i] / n.ft_force_resolution(), kt = r.torque[i] / n.ft_torque_resolution();
      ASSERT_NEAR(kf, std::round(kf), 1e-6) << "force axis " << i << " reads " << r.force[i];
      ASSERT_NEAR(kt, std::round(kt), 1e-6) << "torque axis " << i << " reads " << r.torque[i];
    }
    if (r.force[0] != last) ++distinct_steps;
    last = r.force[0];
  }
  EXPECT_GT(distinct_steps, 50) << "the noise (sigma 0.05 N) still shows through 0.01 N steps";
}

// A fixed bar (capsule along S's x, across the pads' columns) at the centre of the upper modules,
// between the open fingers.
std::string probe_at_upper_modules(const World& w, double radius) {
  const Pose S = w.site_pose("ft_site");
  const PadLayout pads = pad_layout(w.robot());
  const double z = (pads.row_z(0, 0) + pads.row_z(0, 6)) / 2;
  double c[3], a[3];
  for (int i = 0; i < 3; ++i) {
    c[i] = S.p[i] + S.R[3 * i + 2] * z;
    a[i] = S.R[3 * i + 0];
  }
  std::ostringstream x;
  x << "<body name=\"probe\"><geom type=\"capsule\" size=\"" << radius << "\" fromto=\"";
  for (int i = 0; i < 3; ++i) x << c[i] - 0.03 * a[i] << ' ';
  for (int i = 0; i < 3; ++i) x << c[i] + 0.03 * a[i] << ' ';
  x << "\" contype=\"1\" conaffinity=\"2\" rgba=\"0.8 0.8 0.8 1\"/></body>";
  return x.str();
}

class Grip : public ::testing::Test {
 protected:
  void SetUp() override {
    auto first = test::load("default");
    World::Options o;
    o.extra_worldbody_xml = probe_at_upper_modules(*first, 0.012);
    w_ = test::load("default", o, test::noise_off());
    q_ = test::start_q(*w_);
  }
  void run(double seconds) {
    for (int s = 0; s < static_cast<int>(seconds / w_->timestep()); ++s) hold_step(*w_, q_);
  }
  std::unique_ptr<World> w_;
  std::array<double, 7> q_;
};

TEST_F(Grip, TactilePressureSumMatchesTheGripForceWithinTenPercent) {
  for (double force : {5.0, 10.0, 20.0}) {
    GripperCommandSpec cmd;
    cmd.mode = GripperCommandSpec::kForce;
    cmd.speed = 0.1;
    cmd.max_force = force;
    w_->set_gripper_command(cmd);
    run(1.5);
    const GripperReading g = w_->gripper();
    EXPECT_NEAR(g.force, force, 0.02 * force) << "FORCE mode presses with max_force";
    EXPECT_NEAR(g.width, 0.024, 0.002) << "closed on the 24 mm bar";
    const auto kpa = w_->tactile_pressure_kpa();
    const TactileModel model;
    const double finger_a = model.total_force(kpa, 0, 2), finger_b = model.total_force(kpa, 2, 2);
    EXPECT_NEAR(finger_a, force, 0.1 * force) << "finger A pads, grip " << force << " N";
    EXPECT_NEAR(finger_b, force, 0.1 * force) << "finger B pads, grip " << force << " N";
    // The load is on the upper modules (the bar lies across their middle rows).
    EXPECT_GT(model.total_force(kpa, 0, 1), 0.9 * finger_a);
    // The counts carry the same force (12 bit, 250 kPa full scale).
    const auto counts = w_->tactile();
    double from_counts = 0;
    for (int k = 0; k < 56; ++k) from_counts += counts[k] * model.kpa_per_count * 1e3 * model.pitch * model.pitch;
    EXPECT_NEAR(from_counts, finger_a, 0.02 * force);
  }
}

TEST_F(Grip, LineContactSpreadsAcrossTheColumnsOfTheMiddleRows) {
  GripperCommandSpec cmd;
  cmd.mode = GripperCommandSpec::kForce;
  cmd.max_force = 10;
  w_->set_gripper_command(cmd);
  run(1.5);
  const auto kpa = w_->tactile_pressure_kpa();
  // Row 3 of module 0 (the bar's line) carries more than rows 0 and 6, in every column.
  for (int c = 0; c < 4; ++c) {
    EXPECT_GT(kpa[3 * 4 + c], 2 * kpa[0 * 4 + c]) << "column " << c;
    EXPECT_GT(kpa[3 * 4 + c], 2 * kpa[6 * 4 + c]) << "column " << c;
    EXPECT_GT(kpa[3 * 4 + c], 1.0) << "column " << c;
  }
}

TEST_F(Grip, PositionModeOpensAndReleases) {
  GripperCommandSpec cmd;
  cmd.mode = GripperCommandSpec::kForce;
  cmd.max_force = 10;
  w_->set_gripper_command(cmd);
  run(1.5);
  EXPECT_GT(w_->truth().gripper_contacts, 0u);
  cmd.mode = GripperCommandSpec::kPosition;
  cmd.width = 0.08;
  cmd.speed = 0.1;
  w_->set_gripper_command(cmd);
  run(1.5);
  EXPECT_NEAR(w_->gripper().width, 0.08, 0.002);
  EXPECT_NEAR(w_->gripper().velocity, 0.0, 0.005);
  EXPECT_EQ(w_->truth().gripper_contacts, 0u);
  const auto kpa = w_->tactile_pressure_kpa();
  for (double p : kpa) EXPECT_EQ(p, 0.0);
}

TEST(ArmState, GravityCompensationHoldsTheArmStill) {
  auto w = test::load("default", {}, test::noise_off());
  const auto q0 = test::start_q(*w);
  for (int s = 0; s < 2000; ++s) {
    w->set_arm_torque(w->gravity_compensation());
    w->step();
  }
  const ArmReading a = w->arm();
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(a.q[i], q0[i], 2e-3) << "joint " << i;
  EXPECT_EQ(w->step_count(), 2000u);
  EXPECT_NEAR(w->time(), 2.0, 1e-9);
}

TEST(ArmState, TorqueCommandsAreClampedToTheJointLimits) {
  auto w = test::load("default", {}, test::noise_off());
  w->set_arm_torque({1000, -1000, 1000, -1000, 1000, -1000, 1000});
  w->step();
  const ArmReading a = w->arm();
  for (int i = 0; i < 7; ++i) EXPECT_EQ(std::abs(a.tau[i]), w->robot().joints(i).max_torque()) << "joint " << i;
}

}  // namespace
}  // namespace ajar::sim
