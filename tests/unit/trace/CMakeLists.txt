# unit tests of trace (hw_emulators/trace): MCAP writer/reader, recovery, hostile input.
ajar_add_gtest(test_trace_mcap
  SOURCES test_crc32.cpp test_mcap_roundtrip.cpp test_mcap_recovery.cpp
  LIBS ajar_mcap
  LABELS unit trace)

# The trace reader's fuzz target lives in tests/fuzz; add it here too until tests/CMakeLists.txt
# adds that folder (its CMakeLists guards against being added twice).
add_subdirectory(${PROJECT_SOURCE_DIR}/tests/fuzz ${CMAKE_BINARY_DIR}/tests/fuzz)
