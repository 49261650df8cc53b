# planner: the door-opening behaviours (issue 7). Core without DDS + thin node + main.
add_library(ajar_planner_core STATIC
  src/types.cpp
  src/settings.cpp
  src/pattern.cpp
  src/controllers.cpp
  src/planner.cpp
  src/planner_ops.cpp)
target_include_directories(ajar_planner_core PUBLIC include)
target_link_libraries(ajar_planner_core PUBLIC ajar_config Eigen3::Eigen)
