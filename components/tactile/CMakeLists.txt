# components/tactile: tactile matrix driver (issue 3; seed 000 section IV, seed 002 section IV).
#   ajar_tactile_core  calibration, moments, pairs, parameters, hardware device interface; no DDS
#   ajar_tactile_node  TactileNode binding the core to hw/tactile/raw, tactile/frame, tactile/features
#   ajar_tactile       binary build/bin/ajar_tactile --deployment FILE --component NAME
# Folders: src/ and include/ the core, node/ the node and its main.cpp.
add_library(ajar_tactile_core STATIC
  src/calibration.cpp
  src/moments.cpp
  src/features.cpp
  src/config.cpp
  src/device.cpp)
target_include_directories(ajar_tactile_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ajar_tactile_core PUBLIC ajar_config)

add_library(ajar_tactile_node STATIC node/tactile_node.cpp)
target_include_directories(ajar_tactile_node PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/node)
target_link_libraries(ajar_tactile_node PUBLIC ajar_tactile_core ajar_runtime ajar_msgs)
add_executable(ajar_tactile node/main.cpp)
target_link_libraries(ajar_tactile PRIVATE ajar_tactile_node)
