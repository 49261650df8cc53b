ajar_add_gtest(runtime_unit_test SOURCES runtime_config_test.cpp runtime_clock_test.cpp
  LIBS ajar_runtime LABELS unit)
