# unit tests of trace (components/trace): MCAP writer/reader, recovery, hostile input, IDL/CDR, QoS.
if(NOT TARGET ajar_mcap)  # AJAR_PARTS leaves trace out
  return()
endif()
ajar_add_gtest(test_trace_mcap
  SOURCES test_crc32.cpp test_mcap_roundtrip.cpp test_mcap_recovery.cpp
  LIBS ajar_mcap
  LABELS unit trace)

ajar_add_gtest(test_trace_idl_cdr
  SOURCES test_idl_cdr.cpp
  LIBS ajar_trace_idl ajar_trace_schemas ajar_msgs
  LABELS unit trace)

ajar_add_gtest(test_trace_qos_yaml SOURCES test_qos_yaml.cpp LIBS ajar_trace_qos LABELS unit trace)

if(TARGET ajar_trace_synth_lib)
  ajar_add_gtest(test_trace_golden SOURCES test_golden_traces.cpp
    LIBS ajar_trace_synth_lib ajar_trace_idl LABELS unit trace golden)
endif()
