# monitor: semantic state and exceptions of a door-opening task (issue 7). Core without DDS,
# thin node, main.
add_library(ajar_monitor_core STATIC src/monitor.cpp)
target_include_directories(ajar_monitor_core PUBLIC include)
target_link_libraries(ajar_monitor_core PUBLIC ajar_config)
