// The door leaf's angle from two planar scans (ajar/perception/door_motion.hpp, LeafAngleEstimator),
// on scans ray-cast here: the scanner at the origin of S looking along +x, a wall along y at
// x = 1.0 with a 0.9 m opening, the hinge at (1.0, -0.45), the handle 8 cm from the free edge and
// 6 cm in front of the leaf, the room's far wall at x = 3. The robot's gripper holds the handle
// and its forearm reaches back towards the scanner (a row of 5 cm discs): outliers the fit must
// not follow. Ranges carry +-1.5 mm of noise (fixed seed).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "ajar/perception/door_motion.hpp"

namespace {

using ajar::perception::BodyInScan;
using ajar::perception::LeafAngle;
using ajar::perception::LeafAngleEstimator;
using ajar::perception::ScanLayout;
using ajar::perception::ScanPose;
using Eigen::Vector2d;

constexpr double kDeg = M_PI / 180.0;
const Vector2d kHinge(1.0, -0.45);
constexpr double kLeaf = 0.9;
const ScanLayout kLayout{-0.5, 1.0 / 640.0, 0.3, 6.0};
constexpr int kBeams = 640;

struct Segment {
  Vector2d a, b;
};
struct Disc {
  Vector2d c;
  double r;
};

// The leaf turned by `angle` [rad] about the hinge: towards the scanner (pull, +1) or away (push, -1).
Vector2d leaf_dir(double angle, int sense) { return {-sense * std::sin(angle), std::cos(angle)}; }
Vector2d handle(double angle, int sense) {
  const Vector2d d = leaf_dir(angle, sense);
  const Vector2d towards_robot(-d.y(), d.x());  // the leaf's normal on the scanner's side (+x flipped)
  const Vector2d n = towards_robot.x() < 0 ? towards_robot : Vector2d(-towards_robot);
  return kHinge + (kLeaf - 0.08) * d + 0.06 * n;
}

double ray_segment(const Vector2d& u, const Segment& s) {
  const Vector2d e = s.b - s.a;
  const double den = u.x() * (-e.y()) - u.y() * (-e.x());
  if (std::abs(den) < 1e-12) return std::numeric_limits<double>::infinity();
  // t u = a + k e
  const double t = (s.a.x() * (-e.y()) - s.a.y() * (-e.x())) / den;
  const double k = (u.x() * s.a.y() - u.y() * s.a.x()) / den;
  return t > 0 && k >= 0 && k <= 1 ? t : std::numeric_limits<double>::infinity();
}

double ray_disc(const Vector2d& u, const Disc& d) {
  const double b = u.dot(d.c), c = d.c.squaredNorm() - d.r * d.r, disc = b * b - c;
  if (disc < 0) return std::numeric_limits<double>::infinity();
  const double t = b - std::sqrt(disc);
  return t > 0 ? t : std::numeric_limits<double>::infinity();
}

struct Scene {
  double angle = 0.0;
  int sense = 1;
  bool arm = true;
  Vector2d arm_shift = Vector2d::Zero();  // the gripper off the handle (a slip, a twist)
  bool screen = false;  // something between the scanner and the part of the leaf near its hinge
};

std::vector<float> scan(const Scene& sc, unsigned seed, const ScanLayout& layout = kLayout) {
  std::vector<Segment> segs{{{1.0, -3.0}, {1.0, -0.45}}, {{1.0, 0.45}, {1.0, 3.0}}, {{3.0, -3.0}, {3.0, 3.0}},
                            {kHinge, kHinge + kLeaf * leaf_dir(sc.angle, sc.sense)}};
  if (sc.screen) segs.push_back({{0.7, -0.6}, {0.7, -0.05}});
  std::vector<Disc> discs;
  const Vector2d h = handle(sc.angle, sc.sense);
  discs.push_back({h, 0.015});  // the handle's knob or lever at scan height
  if (sc.arm) {
    const Vector2d g = h + sc.arm_shift + Vector2d(-0.04, 0.0);
    const Vector2d elbow(0.5, 0.05);
    for (int i = 0; i <= 20; ++i) discs.push_back({g + (elbow - g) * (i / 20.0), 0.05});
  }
  std::mt19937 gen(seed);
  std::vector<float> r(kBeams);
  for (int i = 0; i < kBeams; ++i) {
    const double a = layout.angle_min + i * layout.angle_increment;
    const Vector2d u(std::cos(a), std::sin(a));
    double t = std::numeric_limits<double>::infinity();
    for (const auto& s : segs) t = std::min(t, ray_segment(u, s));
    for (const auto& d : discs) t = std::min(t, ray_disc(u, d));
    const double noise = (static_cast<double>(gen() % 3001) / 1000.0 - 1.5) * 1e-3;
    r[static_cast<std::size_t>(i)] = std::isfinite(t) ? static_cast<float>(t + noise) : std::numeric_limits<float>::infinity();
  }
  return r;
}

const Vector2d kDesignated = handle(0.0, 1);

LeafAngle measure(const Scene& now, const ScanPose& pose = {}) {
  LeafAngleEstimator est;
  EXPECT_TRUE(est.set_reference(scan(Scene{}, 1), kLayout, {}, BodyInScan{}, kDesignated)) << est.closed_why();
  // The current scan from `pose` in W: the same scene seen from a moved base.
  return est.measure(scan(now, 2), kLayout, pose);
}

class LeafAngleTurned : public ::testing::TestWithParam<std::tuple<int, double>> {};

TEST_P(LeafAngleTurned, IsRecoveredWithinOneAndAHalfDegrees) {
  const auto [sense, deg] = GetParam();
  const LeafAngle a = measure(Scene{deg * kDeg, sense});
  ASSERT_TRUE(a.valid) << a.why << " (" << a.candidates << " candidates)";
  EXPECT_NEAR(a.angle / kDeg, deg, 1.5) << a.inliers << " inliers of " << a.candidates << "; leaf through ("
                                        << a.leaf.point.transpose() << ") along (" << a.leaf.direction.transpose()
                                        << "), closed (" << a.closed.point.transpose() << ") along ("
                                        << a.closed.direction.transpose() << ")";
  EXPECT_GE(a.inliers, 20u);
}

INSTANTIATE_TEST_SUITE_P(PullAndPush, LeafAngleTurned,
                         ::testing::Combine(::testing::Values(1, -1), ::testing::Values(5.0, 10.0, 20.0, 35.0, 45.0)));

TEST(LeafAngle, NoLeafMotionIsNoAngle) {
  const LeafAngle a = measure(Scene{});
  EXPECT_TRUE(!a.valid || a.angle < 1.0 * kDeg) << a.angle / kDeg << " deg, " << a.inliers << " inliers";
}

// The arm alone moves (the gripper slid 3 cm along the closed door and 2 cm off it): not a leaf.
TEST(LeafAngle, TheArmMovingAloneIsNoAngle) {
  Scene s;
  s.arm_shift = Vector2d(-0.02, -0.03);
  const LeafAngle a = measure(s);
  EXPECT_TRUE(!a.valid || a.angle < 1.0 * kDeg) << a.angle / kDeg << " deg, " << a.inliers << " inliers";
}

// The arm's blob in front of a turned leaf, bigger and nearer: the leaf still wins.
TEST(LeafAngle, TheArmInFrontDoesNotPullTheFit) {
  Scene s{30.0 * kDeg, 1};
  s.arm_shift = Vector2d(-0.05, 0.02);
  const LeafAngle a = measure(s);
  ASSERT_TRUE(a.valid) << a.why;
  EXPECT_NEAR(a.angle / kDeg, 30.0, 1.5);
}

TEST(LeafAngle, WithoutAReferenceThereIsNoAngle) {
  LeafAngleEstimator est;
  const LeafAngle a = est.measure(scan(Scene{20.0 * kDeg, 1}, 2), kLayout, {});
  EXPECT_FALSE(a.valid);
  EXPECT_FALSE(a.why.empty());
}

// The robot's body as given to door/motion is left out of both scans.
TEST(LeafAngle, TheBodyMaskIsLeftOut) {
  LeafAngleEstimator est;
  BodyInScan body;
  body.segments.push_back({0.9, 0.3, 0.45, -0.05});
  body.radius = 0.08;
  ASSERT_TRUE(est.set_reference(scan(Scene{}, 1), kLayout, {}, body, kDesignated));
  const LeafAngle a = est.measure(scan(Scene{25.0 * kDeg, 1}, 2), kLayout, {}, body);
  ASSERT_TRUE(a.valid) << a.why;
  EXPECT_NEAR(a.angle / kDeg, 25.0, 1.5);
}

}  // namespace

// The hinge out of the scanner's view (a robot before the handle, the hinge 0.8 m beside it): the
// leaf is seen only up to the edge of the view, 0.3 m short of its hinge, and its angle holds.
// Unmasked, the forearm's line (its hinge out of view too) would win: its points end well short
// of the view's edge, the leaf's reach it.
TEST(LeafAngle, AHingeOutOfViewStillGivesTheLeaf) {
  const ScanLayout narrow{-0.15, 1.0 / 640.0, 0.3, 6.0};  // the view begins 0.15 m right of the hinge's line
  for (const int sense : {1, -1}) {
    for (const double deg : {20.0, 35.0}) {
      // The forearm masked as the node masks it (the TCP and a point back along the approach).
      const auto forearm = [](double angle, int sense) {
        const Vector2d g = handle(angle, sense) + Vector2d(-0.04, 0.0);
        BodyInScan body;
        body.segments.push_back({g.x(), g.y(), 0.5, 0.05});
        body.radius = 0.07;
        return body;
      };
      LeafAngleEstimator est;
      ASSERT_TRUE(est.set_reference(scan(Scene{}, 1, narrow), narrow, {}, forearm(0.0, sense), kDesignated))
          << est.closed_why();
      const LeafAngle a = est.measure(scan(Scene{deg * kDeg, sense}, 2, narrow), narrow, {}, forearm(deg * kDeg, sense));
      ASSERT_TRUE(a.valid) << "sense " << sense << ", " << deg << " deg: " << a.why;
      EXPECT_NEAR(a.angle / kDeg, deg, 1.5) << "sense " << sense << ": " << a.inliers << " inliers of " << a.candidates << "; leaf through (" << a.leaf.point.transpose() << ") along (" << a.leaf.direction.transpose() << "), closed (" << a.closed.point.transpose() << ") along (" << a.closed.direction.transpose() << ")";
    }
  }
}

// The same view without the forearm's mask: the forearm's line has its hinge out of view too, but
// its points end short of the view's edge; it is not taken for the leaf (no angle, or the leaf's).
TEST(LeafAngle, AnUnmaskedForearmIsNotTakenForALeafWhoseHingeIsOutOfView) {
  const ScanLayout narrow{-0.15, 1.0 / 640.0, 0.3, 6.0};
  for (const int sense : {1, -1}) {
    for (const double deg : {20.0, 35.0}) {
      LeafAngleEstimator est;
      ASSERT_TRUE(est.set_reference(scan(Scene{}, 1, narrow), narrow, {}, BodyInScan{}, kDesignated));
      const LeafAngle a = est.measure(scan(Scene{deg * kDeg, sense}, 2, narrow), narrow, {});
      EXPECT_TRUE(!a.valid || std::abs(a.angle / kDeg - deg) <= 1.5)
          << "sense " << sense << ", " << deg << " deg: " << a.angle / kDeg << " deg, leaf through ("
          << a.leaf.point.transpose() << ") along (" << a.leaf.direction.transpose() << ")";
    }
  }
}

// The part of the leaf near its hinge hidden by the robot's arm (masked as the node masks it, so
// its own points are left out), as a door opening towards the robot brings it: the leaf's points
// begin 0.4 m from its hinge. Once a leaf reaching that hinge was seen, a line through it is the
// leaf; a fresh estimator, which never saw the hinge, says no.
TEST(LeafAngle, AHingeSeenOnceKeepsTheLeafWhenThePartNearItIsHidden) {
  Scene hidden{20.0 * kDeg, 1};
  hidden.arm = false;
  hidden.screen = true;
  BodyInScan arm;
  arm.segments.push_back({0.7, -0.6, 0.7, -0.05});
  arm.radius = 0.03;
  {
    LeafAngleEstimator fresh;
    ASSERT_TRUE(fresh.set_reference(scan(Scene{}, 1), kLayout, {}, BodyInScan{}, kDesignated));
    const LeafAngle a = fresh.measure(scan(hidden, 3), kLayout, {}, arm);
    EXPECT_FALSE(a.valid) << a.angle / kDeg << " deg";
    EXPECT_NE(a.why.find("from its hinge: not a leaf"), std::string::npos) << a.why;
  }
  LeafAngleEstimator est;
  ASSERT_TRUE(est.set_reference(scan(Scene{}, 1), kLayout, {}, BodyInScan{}, kDesignated));
  const LeafAngle seen = est.measure(scan(Scene{10.0 * kDeg, 1}, 2), kLayout, {});
  ASSERT_TRUE(seen.valid) << seen.why;
  const LeafAngle a = est.measure(scan(hidden, 3), kLayout, {}, arm);
  ASSERT_TRUE(a.valid) << a.why;
  EXPECT_NEAR(a.angle / kDeg, 20.0, 1.5);
  // A new reference forgets the hinge.
  ASSERT_TRUE(est.set_reference(scan(Scene{}, 1), kLayout, {}, BodyInScan{}, kDesignated));
  EXPECT_FALSE(est.measure(scan(hidden, 3), kLayout, {}, arm).valid);
}
