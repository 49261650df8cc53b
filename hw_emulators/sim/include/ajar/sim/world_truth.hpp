// Where a world's handle and door truly are, in W (the robot base at start), from the world file
// alone: what an evaluation compares perception with, and where a person would point ("the handle
// is there"). Built from the same numbers as the MJCF fixture (mjcf_fixture.cpp), for the closed
// door / drawer. Frames: D is the door frame of world.proto (x through the door away from the
// robot, y left, z up, origin on the floor below the handle mount); W = X_WD_of(world) D.
#pragma once

#include <array>
#include <string>

#include "config/world.pb.h"

namespace ajar::sim {

using Vec3 = std::array<double, 3>;

struct HandleTruth {
  bool known = false;        // false for an external MJCF door (no geometry in the world file)
  std::string fixture;       // "door", "drawer", "external"
  std::string handle_type;   // "lever", "knob", "pull_handle", "bar", "external"
  // The grip: the segment a gripper may close on (a lever from its pivot to its free end, a bar
  // or pull handle end to end, a knob along its axis), in W [m].
  Vec3 segment_a_W{}, segment_b_W{};
  // The grip point a person would designate: a lever 0.7 of its length from the pivot (seed 002's
  // grasp at 0.3 from the free end), the middle of anything else, in W [m].
  Vec3 grip_point_W{};
  // Unit normal of the closed door or drawer front, pointing from it towards the robot, in W.
  Vec3 door_normal_W{};
};

/// The truth of a world with its defaults applied (apply_defaults / load_world).
HandleTruth handle_truth(const ajar::config::World& world);

/// Distance [m] from point p to the segment a-b.
double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b);

}  // namespace ajar::sim
