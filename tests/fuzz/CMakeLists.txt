# Fuzz targets. fuzz_trace_reader (libFuzzer) is built when the compiler takes -fsanitize=fuzzer
# (clang): run it as  build/tests/fuzz_trace_reader -max_total_time=60 CORPUS_DIR
# (seed the corpus with  build/tests/fuzz_trace_reader_corpus --write-seeds CORPUS_DIR).
# The same entry point, built with the normal compiler, runs over deterministic corruptions as a
# CTest (fuzz_trace_reader_corpus), so CI checks it without libFuzzer.
get_property(_ajar_fuzz_added GLOBAL PROPERTY AJAR_FUZZ_DIR_ADDED)
if(_ajar_fuzz_added)
  return()  # added from tests/unit/trace and from tests/: once is enough
endif()
set_property(GLOBAL PROPERTY AJAR_FUZZ_DIR_ADDED TRUE)

add_executable(fuzz_trace_reader_corpus fuzz_trace_reader.cpp fuzz_corpus_main.cpp)
target_link_libraries(fuzz_trace_reader_corpus PRIVATE ajar_mcap)
set_target_properties(fuzz_trace_reader_corpus PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
add_test(NAME fuzz_trace_reader_corpus COMMAND fuzz_trace_reader_corpus --generated 4000)
set_tests_properties(fuzz_trace_reader_corpus PROPERTIES LABELS "fuzz;trace" TIMEOUT 300)

# The libFuzzer binary: with the project's compiler when it takes -fsanitize=fuzzer, otherwise with
# clang++ when installed (target fuzz_trace_reader, not built by default:
#   cmake --build build --target fuzz_trace_reader).
include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer")
check_cxx_source_compiles(
  "#include <cstdint>\n#include <cstddef>\nextern \"C\" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }"
  AJAR_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
get_target_property(_mcap_sources ajar_mcap SOURCES)
get_target_property(_mcap_dir ajar_mcap SOURCE_DIR)
list(TRANSFORM _mcap_sources PREPEND ${_mcap_dir}/)
set(_fuzz_flags -fsanitize=fuzzer,address,undefined -O1 -g -std=c++17)
if(AJAR_HAVE_LIBFUZZER)
  # The reader's sources are compiled again with the fuzzer's coverage instrumentation.
  add_executable(fuzz_trace_reader EXCLUDE_FROM_ALL fuzz_trace_reader.cpp ${_mcap_sources})
  target_include_directories(fuzz_trace_reader PRIVATE ${_mcap_dir}/include ${_mcap_dir}/src)
  target_compile_options(fuzz_trace_reader PRIVATE ${_fuzz_flags})
  target_link_options(fuzz_trace_reader PRIVATE ${_fuzz_flags})
  target_link_libraries(fuzz_trace_reader PRIVATE PkgConfig::ZSTD PkgConfig::LZ4 ZLIB::ZLIB)
  set_target_properties(fuzz_trace_reader PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
else()
  find_program(AJAR_CLANGXX NAMES clang++ clang++-14)
  if(AJAR_CLANGXX)
    set(_out ${CMAKE_BINARY_DIR}/tests/fuzz_trace_reader)
    add_custom_command(OUTPUT ${_out}
      COMMAND ${AJAR_CLANGXX} ${_fuzz_flags} -I${_mcap_dir}/include -I${_mcap_dir}/src
              ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_trace_reader.cpp ${_mcap_sources} -lzstd -llz4 -lz -o ${_out}
      DEPENDS fuzz_trace_reader.cpp ${_mcap_sources}
      COMMENT "clang++ -fsanitize=fuzzer: fuzz_trace_reader"
      VERBATIM)
    add_custom_target(fuzz_trace_reader DEPENDS ${_out})
  else()
    message(STATUS "fuzz_trace_reader: no compiler with -fsanitize=fuzzer (apt-get install clang); skipped")
  endif()
endif()
