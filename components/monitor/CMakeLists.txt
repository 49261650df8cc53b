# monitor: semantic state and exceptions of a door-opening task (issue 7). Core without DDS (one
# detector per event under src/detectors/), thin node, main.
add_library(ajar_monitor_core STATIC
  src/types.cpp
  src/settings.cpp
  src/detectors/slip.cpp
  src/detectors/wrong_direction.cpp
  src/detectors/locked.cpp
  src/detectors/blocked.cpp
  src/detectors/sensor_watchdog.cpp
  src/detectors/component_watchdog.cpp
  src/detectors/verdict.cpp
  src/monitor.cpp)
target_include_directories(ajar_monitor_core PUBLIC include)
target_link_libraries(ajar_monitor_core PUBLIC ajar_config ajar_task_vocabulary)

# The node: the core bound to DDS (node/monitor_node.hpp states topics and QoS).
if(TARGET ajar_runtime)
  add_library(ajar_monitor_node STATIC node/convert.cpp node/monitor_node.cpp)
  target_include_directories(ajar_monitor_node PUBLIC node)
  target_link_libraries(ajar_monitor_node PUBLIC ajar_monitor_core ajar_runtime ajar_msgs)
  add_executable(ajar_monitor node/main.cpp)
  target_link_libraries(ajar_monitor PRIVATE ajar_monitor_node)
endif()
