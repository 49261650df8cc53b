# components/tactile: tactile matrix driver (issue 3; seed 000 section IV, seed 002 section IV).
#   ajar_tactile_core  calibration, moments, pairs, parameters; no DDS (unit-tested)
#   ajar_tactile_node  the node binding the core to hw/tactile/raw, tactile/frame, tactile/features
#   ajar_tactile       binary build/bin/ajar_tactile --deployment FILE --component NAME
add_library(ajar_tactile_core STATIC
  src/calibration.cpp
  src/moments.cpp
  src/features.cpp
  src/config.cpp)
target_include_directories(ajar_tactile_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ajar_tactile_core PUBLIC ajar_config)
