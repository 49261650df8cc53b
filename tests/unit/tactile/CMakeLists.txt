# Unit tests of ajar_tactile_core (issue 3, seed 000 eq. 1-11): fixed inputs, hand-computed values.
if(NOT TARGET ajar_tactile_core)  # AJAR_PARTS left the component out
  return()
endif()
ajar_add_gtest(test_tactile_core
  SOURCES
    tactile_calibration_test.cpp
    tactile_moments_test.cpp
    tactile_pairs_test.cpp
    tactile_config_test.cpp
  LIBS ajar_tactile_core
  LABELS unit tactile)
