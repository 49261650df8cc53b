# components/arm: arm + gripper + base driver (issue 7, seed 001 section VI-A).
#   ajar_arm_core  model -> KDL chain, FK, gravity, EPC law with limits, IK with joint limits,
#                  hold / deadline logic, gripper and base command limits; no DDS (unit-tested)
#   ajar_arm_node  the node binding the core to hw/arm/*, arm/*, gripper/*, base/* topics
#   ajar_arm       binary build/bin/ajar_arm --deployment FILE --component NAME
# Folders: src/ and include/ the core, node/ the node and its main.cpp.
find_package(orocos_kdl REQUIRED)

add_library(ajar_arm_core STATIC
  src/robot_chain.cpp
  src/epc_law.cpp
  src/ik_solver.cpp
  src/equilibrium_tracker.cpp
  src/arm_controller.cpp
  src/command_limits.cpp
  src/arm_config.cpp)
target_include_directories(ajar_arm_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(ajar_arm_core PUBLIC ajar_config ${orocos_kdl_LIBRARIES} Eigen3::Eigen)

if(TARGET ajar_runtime)
  add_library(ajar_arm_node STATIC node/arm_messages.cpp node/arm_node.cpp)
  target_include_directories(ajar_arm_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/node)
  target_link_libraries(ajar_arm_node PUBLIC ajar_arm_core ajar_runtime ajar_msgs)
  add_executable(ajar_arm node/main.cpp)
  target_link_libraries(ajar_arm PRIVATE ajar_arm_node)
endif()
