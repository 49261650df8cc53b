// The door/observation a perfect perception would publish for a world's door, computed from the
// geometry the caller knows of it. The e2e door test and the golden-trace recorder
// (ajar_trace_world) play perception with it, so camera and perception need not run there.
// Frame of the geometry: the world file's (door face at x = 0, handle mount at y = 0); the robot
// base W stands at (robot_x, robot_y) with yaw 0, so W is the world shifted by -robot.
#pragma once

#include <string>

#include "ajar/DoorObservation.h"

namespace ajar::sim {

struct DoorGeometry {
  double robot_x = -0.8, robot_y = 0.25;  // [m] robot base in the world file's frame
  std::string type = "lever";             // lever, knob, bar
  bool hinge_right = true;                // seen from the robot
  double height = 1.0;                    // [m] handle axis above the floor
  double standoff = 0.06;                 // [m] handle axis in front of the door face
  double length = 0.12;                   // [m] lever or bar length
  std::string fixture = "unknown";        // door/observation's fixture: "door", "drawer", "unknown"
};

// FOUND, confidence 1; a lever's grasp point at alpha = 0.3 of its length from the free end
// (seed 002 type 2); a knob's or bar's at its centre. `strategy` names who played perception.
ajar::msg::DoorObservation observed_door(const DoorGeometry& g, const std::string& task_id,
                                         const std::string& strategy);

}  // namespace ajar::sim
