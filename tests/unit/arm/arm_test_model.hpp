// Loads the shipped robot model (deployments/robots/iiwa14.pbtxt) for the arm unit tests.
#pragma once

#include <cstdlib>
#include <string>

#include "ajar/arm/arm_config.hpp"

namespace ajar::arm::test {

inline std::string source_dir() {
  const char* s = std::getenv("AJAR_SOURCE_DIR");
  return s ? s : ".";
}

inline ajar::config::RobotModel iiwa14() {
  return load_robot_model(source_dir() + "/deployments/robots/iiwa14.pbtxt");
}

}  // namespace ajar::arm::test
