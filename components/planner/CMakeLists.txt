# planner: the door-opening behaviours (issue 7). Core without DDS + thin node + main.
add_library(ajar_planner_core STATIC
  src/types.cpp
  src/settings.cpp
  src/pattern.cpp
  src/knowledge_patterns.cpp
  src/controllers.cpp
  src/door_path.cpp
  src/planner.cpp
  src/planner_phases.cpp
  src/ops/op_context.cpp
  src/ops/grasp.cpp
  src/ops/hook.cpp
  src/ops/twist.cpp
  src/ops/rotate.cpp
  src/ops/pull.cpp
  src/ops/push.cpp
  src/ops/retreat.cpp)
target_include_directories(ajar_planner_core PUBLIC include)
target_link_libraries(ajar_planner_core PUBLIC ajar_config ajar_task_vocabulary Eigen3::Eigen)

# The node: the core bound to DDS (node/planner_node.hpp states topics and QoS).
if(TARGET ajar_runtime)
  add_library(ajar_planner_node STATIC node/convert.cpp node/planner_node.cpp)
  target_include_directories(ajar_planner_node PUBLIC node)
  target_link_libraries(ajar_planner_node PUBLIC ajar_planner_core ajar_runtime ajar_msgs)
  add_executable(ajar_planner node/main.cpp)
  target_link_libraries(ajar_planner PRIVATE ajar_planner_node)
endif()
