// World files: every shipped world loads and builds; defaults; errors name file, line, field;
// random worlds are reproducible, within DoorGym's ranges and the building code's force.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <set>

#include "ajar/sim/random_world.hpp"
#include "ajar/sim/world.hpp"
#include "ajar/sim/world_file.hpp"

namespace ajar::sim {
namespace {

std::string source_dir() {
  // Absolute: the path is written into temporary world files elsewhere.
  const char* root = std::getenv("AJAR_SOURCE_DIR");
  return std::filesystem::absolute(root ? root : ".").string();
}
std::string world_path(const std::string& name) { return source_dir() + "/hw_emulators/worlds/" + name + ".pbtxt"; }

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// Loading `path` throws a WorldError whose message holds each of `parts`.
void expect_world_error(const std::string& path, std::initializer_list<const char*> parts) {
  try {
    load_world(path);
    FAIL() << "expected a WorldError";
  } catch (const WorldError& e) {
    for (const char* part : parts) EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

class ShippedWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedWorld, LoadsBuildsAndStartsLatchedOrFree) {
  auto w = World::load(world_path(GetParam()), {});
  ASSERT_NE(w, nullptr);
  for (int s = 0; s < 100; ++s) {
    w->set_arm_torque(w->gravity_compensation());
    w->step();
  }
  const Truth t = w->truth();
  EXPECT_NEAR(t.fixture_position, 0.0, 0.004) << "closed at the start";
  EXPECT_EQ(t.gripper_contacts, 0u) << "the start pose touches nothing";
  // The handle is within the arm's reach: grasped along +x of W, the wrist (joint 6, 0.286 m
  // behind the TCP) must lie between 0.41 m (joint 4 at its 120 deg limit) and 0.82 m (arm
  // stretched) from the shoulder (joint 2).
  const Pose h = w->body_pose("handle");
  const Pose shoulder = w->body_pose("link_2");
  const double standoff = w->config().has_door() ? w->config().door().handle().standoff() : w->config().drawer().handle().standoff();
  const double wrist[3] = {h.p[0] - standoff - 0.286, h.p[1], h.p[2]};
  const double d = std::hypot(wrist[0] - shoulder.p[0], wrist[1] - shoulder.p[1], wrist[2] - shoulder.p[2]);
  if (w->robot().has_base()) {
    // A far start (seed 001): out of the arm's reach until the base drives up.
    EXPECT_GT(d, 0.80) << GetParam();
    return;
  }
  EXPECT_GT(d, 0.42) << GetParam();
  EXPECT_LT(d, 0.80) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Worlds, ShippedWorld,
                         ::testing::Values("default", "lever_pull", "lever_push", "knob_pull", "drawer", "locked",
                                           "blocked", "slippery", "lever_pull_far"));

TEST(WorldFile, DefaultsFillAnEmptyWorld) {
  ajar::config::World w;
  apply_defaults(w);
  ASSERT_TRUE(w.has_door());
  EXPECT_DOUBLE_EQ(w.door().width(), 0.9);
  EXPECT_DOUBLE_EQ(w.door().damping(), 1.5);
  EXPECT_DOUBLE_EQ(w.door().handle().latch_angle(), 0.5);
  EXPECT_DOUBLE_EQ(w.timestep(), 0.001);
  EXPECT_EQ(w.robot_start().q_size(), 7);
  EXPECT_NO_THROW(validate(w, "empty"));
}

TEST(WorldFile, ExplicitZeroIsKeptForOptionalFields) {
  const auto path = write_temp("zero.pbtxt", "door { friction: 0 spring: 0 }\n");
  const auto w = load_world(path);
  EXPECT_EQ(w.door().friction(), 0.0);
  EXPECT_EQ(w.door().spring(), 0.0);
  EXPECT_DOUBLE_EQ(w.door().damping(), 1.5);
}

TEST(WorldFile, SyntaxErrorNamesFileLineAndColumn) {
  const auto path = write_temp("typo.pbtxt", "name: \"x\"\ndoor {\n  widht: 0.9\n}\n");
  expect_world_error(path, {"typo.pbtxt:3:", "widht"});
}

TEST(WorldFile, OutOfRangeValueNamesTheField) {
  const auto path = write_temp("wide.pbtxt", "door { width: 3.0 }\n");
  expect_world_error(path, {"door.width"});
}

TEST(WorldFile, MissingFileSaysSo) {
  EXPECT_THROW(load_world("/nonexistent/world.pbtxt"), WorldError);
}

TEST(WorldFile, OverridesMakeTheHandleSlipperyAndTheSensorsIdeal) {
  auto w = load_world(world_path("default"));
  ajar::config::WorldOverrides o;
  o.set_handle_friction(0.2);
  o.set_noise_off(true);
  apply_overrides(w, o);
  EXPECT_DOUBLE_EQ(w.door().handle().friction(), 0.2);
  EXPECT_EQ(w.noise().ft_force_sigma(), 0.0);
  EXPECT_EQ(w.noise().ft_force_bias(0), 0.0);
}

TEST(WorldFile, KinectDownsampleDefaultsToFullResolutionAndIsChecked) {
  auto w = load_world(world_path("default"));
  EXPECT_EQ(w.kinect().downsample(), 1u);
  ajar::config::WorldOverrides o;
  o.set_kinect_downsample(2);
  apply_overrides(w, o);
  EXPECT_EQ(w.kinect().downsample(), 2u);
  const auto path = write_temp("ds3.pbtxt", "kinect { downsample: 3 }\n");
  expect_world_error(path, {"kinect.downsample"});
}

TEST(WorldFile, ExternalDoorModelIsSplicedAndDriven) {
  const auto mjcf = write_temp("ext_door.xml", R"(<mujoco>
  <body name="my_door" pos="0 -0.8 0">
    <joint name="my_hinge" type="hinge" axis="0 0 1" range="0 1.5" damping="1"/>
    <geom type="box" pos="0.02 0.4 1" size="0.02 0.4 1" mass="15" contype="1" conaffinity="2"/>
    <body name="my_handle" pos="0 0.8 1">
      <joint name="my_latch" type="hinge" axis="1 0 0" range="-1 1" stiffness="1"/>
      <geom type="capsule" fromto="-0.06 0 0 -0.06 -0.12 0" size="0.01" mass="0.2" contype="1" conaffinity="2"/>
    </body>
  </body>
</mujoco>
)");
  const auto path = write_temp("ext.pbtxt", "robot: \"" + source_dir() + "/deployments/robots/iiwa14.pbtxt\"\n"
                                           "external { mjcf: \"ext_door.xml\" hinge_joint: \"my_hinge\" latch_joint: \"my_latch\" handle_body: \"my_handle\" latch_angle: 0.5 }\n");
  auto w = World::load(path, {});
  EXPECT_TRUE(w->truth().latched);
  w->set_arm_state({0, 0, 0, 0, 0, 0, 0});
  w->set_latch_effort(-2.0);  // either way unlatches an external latch
  w->set_fixture_effort(5.0);
  for (int s = 0; s < 1000; ++s) {
    w->set_arm_torque(w->gravity_compensation());
    w->step();
  }
  EXPECT_FALSE(w->truth().latched);
  EXPECT_GT(w->truth().fixture_position, 0.05);
}

// A whole MJCF file as other projects ship door models: compiler meshdir, a mesh asset (path
// relative to the file), default classes, contact settings, a <worldbody>.
TEST(WorldFile, ExternalDoorFileWithAssetsDefaultsAndContact) {
  std::filesystem::create_directories(::testing::TempDir() + "ext_meshes");
  std::ofstream(::testing::TempDir() + "ext_meshes/lever.obj")
      << "v -0.01 -0.01 -0.01\nv 0.01 -0.01 -0.01\nv 0.01 0.01 -0.01\nv -0.01 0.01 -0.01\n"
         "v -0.01 -0.01 0.11\nv 0.01 -0.01 0.11\nv 0.01 0.01 0.11\nv -0.01 0.01 0.11\n"
         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
  write_temp("ext_full.xml", R"(<mujoco model="doorgym_like">
  <compiler angle="radian" meshdir="ext_meshes"/>
  <option timestep="0.002"/>
  <asset><mesh name="lever_mesh" file="lever.obj"/></asset>
  <default>
    <geom contype="1" conaffinity="2" friction="0.9 0.005 0.0001"/>
    <default class="door_leaf"><geom rgba="0.5 0.3 0.2 1"/></default>
  </default>
  <worldbody>
    <body name="my_door" pos="0 -0.8 0">
      <joint name="my_hinge" type="hinge" axis="0 0 1" range="0 1.5" damping="1"/>
      <geom class="door_leaf" type="box" pos="0.02 0.4 1" size="0.02 0.4 1" mass="15"/>
      <body name="my_handle" pos="-0.06 0.8 1">
        <joint name="my_latch" type="hinge" axis="1 0 0" range="-1 1" stiffness="1"/>
        <geom type="mesh" mesh="lever_mesh" mass="0.2"/>
      </body>
    </body>
  </worldbody>
  <contact><exclude body1="my_door" body2="my_handle"/></contact>
</mujoco>
)");
  const auto path = write_temp("ext_full.pbtxt", "robot: \"" + source_dir() + "/deployments/robots/iiwa14.pbtxt\"\n"
                                                 "external { mjcf: \"ext_full.xml\" hinge_joint: \"my_hinge\" latch_joint: \"my_latch\" handle_body: \"my_handle\" }\n");
  auto w = World::load(path, {});
  ASSERT_NE(w, nullptr);
  EXPECT_TRUE(w->truth().latched);
  w->set_arm_state({0, 0, 0, 0, 0, 0, 0});
  w->set_latch_effort(-2.0);
  w->set_fixture_effort(5.0);
  for (int s = 0; s < 1000; ++s) {
    w->set_arm_torque(w->gravity_compensation());
    w->step();
  }
  EXPECT_FALSE(w->truth().latched);
  EXPECT_GT(w->truth().fixture_position, 0.05);
  // Degrees would be read as radians: refused with the reason.
  write_temp("ext_deg.xml", "<mujoco><compiler angle=\"degree\"/><worldbody><body name=\"my_door\"/></worldbody></mujoco>\n");
  const auto deg = write_temp("ext_deg.pbtxt", "robot: \"" + source_dir() + "/deployments/robots/iiwa14.pbtxt\"\n"
                                                  "external { mjcf: \"ext_deg.xml\" hinge_joint: \"my_hinge\" }\n");
  try {
    World::load(deg, {});
    ADD_FAILURE() << "a degree file was accepted";
  } catch (const WorldError& e) {
    EXPECT_NE(std::string(e.what()).find("radians"), std::string::npos) << e.what();
  }
}

TEST(RandomWorld, SameSeedSameWorldAndEveryOneLoads) {
  int doors = 0, drawers = 0;
  for (uint64_t seed = 1; seed <= 60; ++seed) {
    const auto a = random_world(seed, "../../deployments/robots/iiwa14.pbtxt");
    const auto b = random_world(seed, "../../deployments/robots/iiwa14.pbtxt");
    EXPECT_EQ(a.SerializeAsString(), b.SerializeAsString()) << "seed " << seed;
    EXPECT_NO_THROW(validate(a, "seed " + std::to_string(seed)));
    if (a.has_door()) {
      ++doors;
      EXPECT_GE(a.door().width(), 0.75);
      EXPECT_LE(a.door().width(), 1.2);
      EXPECT_GE(a.door().handle().height(), 0.85);
      EXPECT_LE(a.door().handle().height(), 1.15);
      EXPECT_GE(a.door().damping(), 1.0);
      EXPECT_LE(a.door().damping(), 1.9);
      EXPECT_LE(opening_force_at_handle(a, 1.5708), 22.0) << "seed " << seed;
    } else {
      ++drawers;
    }
  }
  EXPECT_GT(doors, 30);
  EXPECT_GT(drawers, 0);
  EXPECT_NE(random_world(1, "r").SerializeAsString(), random_world(2, "r").SerializeAsString());
}

// What the draw covers (random_world.hpp): every handle type of doors and drawers, both
// directions and hinge sides, turning both ways, starts and yaws in range, about 15 % locked and
// 10 % blocked, knobs of 2.4-3.5 cm, handles at 0.85-1.15 m.
TEST(RandomWorld, CoversWhatABuildingHas) {
  std::set<std::string> seen;
  int locked = 0, blocked = 0;
  const int n = 400;
  for (uint64_t seed = 1; seed <= n; ++seed) {
    const auto w = random_world(seed, "r");
    const auto& s = w.robot_start();
    EXPECT_GE(-s.x(), 0.75);
    EXPECT_LE(-s.x(), 1.5);
    EXPECT_LE(std::abs(s.y()), 0.35);
    EXPECT_LE(std::abs(s.yaw()), 0.15);
    const bool door = w.has_door();
    const auto& h = door ? w.door().handle() : w.drawer().handle();
    const double height = door ? h.height() : w.drawer().front_height();
    EXPECT_GE(height, 0.85);
    EXPECT_LE(height, 1.15);
    if (h.kind() == ajar::config::KNOB) {
      EXPECT_GE(h.radius(), 0.024);
      EXPECT_LE(h.radius(), 0.035);
    }
    std::string key = std::string(door ? "door/" : "drawer/") + ajar::config::HandleKind_Name(h.kind());
    seen.insert(key);
    if (door) {
      seen.insert(std::string("door/") + ajar::config::OpenDirection_Name(w.door().opens()));
      seen.insert(std::string("door/") + ajar::config::HingeSide_Name(w.door().hinge()));
      if (w.door().closer().enabled()) seen.insert("door/closer");
      if (h.kind() == ajar::config::LEVER) seen.insert("lever/" + ajar::config::TurnDirection_Name(h.turn()));
      locked += w.door().locked();
      blocked += w.door().blocked_at() > 0;
      if (w.door().blocked_at() > 0) {
        EXPECT_LT(w.door().blocked_at(), 0.61);  // below "opened"
      }
    } else {
      locked += w.drawer().locked();
      blocked += w.drawer().blocked_at() > 0;
      if (w.drawer().blocked_at() > 0) {
        EXPECT_LT(w.drawer().blocked_at(), 0.25);
      }
    }
  }
  for (const char* k : {"door/LEVER", "door/KNOB", "door/PULL_HANDLE", "drawer/CABINET_BAR", "drawer/PULL_HANDLE",
                        "drawer/KNOB", "door/PUSH", "door/PULL", "door/HINGE_LEFT", "door/HINGE_RIGHT", "door/closer",
                        "lever/TURN_DOWN", "lever/TURN_UP"}) {
    EXPECT_TRUE(seen.count(k)) << k << " never drawn";
  }
  EXPECT_NEAR(locked / double(n), 0.15, 0.05);
  EXPECT_NEAR(blocked / double(n), 0.10, 0.05);
}

TEST(RandomWorld, ARandomWorldBuildsAndSteps) {
  const std::string robot = source_dir() + "/deployments/robots/iiwa14.pbtxt";
  for (uint64_t seed : {3u, 7u, 11u}) {
    auto cfg = random_world(seed, robot);
    World w(cfg, load_robot(robot), world_path("random"), {});
    for (int s = 0; s < 50; ++s) {
      w.set_arm_torque(w.gravity_compensation());
      w.step();
    }
    EXPECT_NEAR(w.truth().fixture_position, 0.0, 0.01) << "seed " << seed;
  }
}

}  // namespace
}  // namespace ajar::sim
