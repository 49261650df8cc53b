# --- traces (issue 5) ------------------------------------------------------------------------
# Included from tests/integration/CMakeLists.txt.
if(TARGET ajar_trace_cli)
  add_executable(ajar_trace_cli_bin trace_cli_main.cpp)
  target_link_libraries(ajar_trace_cli_bin PRIVATE ajar_trace_cli)
  set_target_properties(ajar_trace_cli_bin PROPERTIES OUTPUT_NAME ajar_trace_cli RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

  # Record-then-replay round trip (kTraceRoundTrip): samples, order, QoS, --rate 1 timing.
  ajar_add_gtest(trace_round_trip_test SOURCES trace_round_trip_test.cpp
    LIBS ajar_trace_dds ajar_trace_synth_lib LABELS integration trace)
  add_dependencies(trace_round_trip_test ajar_trace_cli_bin ajar_play)

  # An independent reader (npm @mcap/core) finds every channel, schema and message.
  add_test(NAME trace_npm_mcap_core_test
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/trace_npm/run.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(trace_npm_mcap_core_test PROPERTIES LABELS "integration;trace" TIMEOUT 600)
endif()

# Golden traces (kTraceGoldenFirst, one per case): the real tactile and F/T driver processes fed with a shipped
# trace's recorded inputs; outputs compared with those recorded (AJAR_REGENERATE_GOLDEN=1 rewrites).
if(TARGET ajar_trace_dds AND TARGET ajar_tactile AND TARGET ajar_ft_sensor)
  ajar_add_gtest(trace_golden_driver_test SOURCES trace_golden_driver_test.cpp
    LIBS ajar_trace_dds ajar_msgs LABELS integration trace golden)
  add_dependencies(trace_golden_driver_test ajar_tactile ajar_ft_sensor)
endif()
