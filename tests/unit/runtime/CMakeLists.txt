ajar_add_gtest(runtime_unit_test SOURCES runtime_config_test.cpp runtime_network_test.cpp runtime_clock_test.cpp runtime_sample_hold_test.cpp
  runtime_stream_guard_test.cpp
  LIBS ajar_runtime LABELS unit)
# tests/support/domains.hpp against tests/integration/data/*.pbtxt and the scripts, and its Claim.
ajar_add_gtest(domains_registry_test SOURCES domains_registry_test.cpp LABELS unit)
# Where an installed binary finds its files (components/runtime/include/ajar/runtime/data_files.hpp).
ajar_add_gtest(data_files_test SOURCES data_files_test.cpp LIBS ajar_data_files LABELS unit)
