# unit tests of trace (components/trace): MCAP writer/reader, recovery, hostile input, IDL/CDR, QoS.
if(NOT TARGET ajar_mcap)  # AJAR_PARTS leaves trace out
  return()
endif()
ajar_add_gtest(test_trace_mcap
  SOURCES crc32_test.cpp mcap_roundtrip_test.cpp mcap_recovery_test.cpp
  LIBS ajar_mcap
  LABELS unit trace)

ajar_add_gtest(test_trace_idl_cdr
  SOURCES idl_cdr_test.cpp
  LIBS ajar_trace_idl ajar_trace_schemas ajar_msgs
  LABELS unit trace)

ajar_add_gtest(test_trace_qos_yaml SOURCES qos_yaml_test.cpp LIBS ajar_trace_qos LABELS unit trace)

if(TARGET ajar_trace_synth_lib)
  ajar_add_gtest(test_trace_golden SOURCES golden_traces_test.cpp
    LIBS ajar_trace_synth_lib ajar_trace_idl LABELS unit trace golden)
endif()
