# Every test runs through CTest. Unit tests live in tests/unit/<part>/, integration tests (separate
# processes over DDS, fault cases among them) in tests/integration/, benchmarks in tests/bench/
# (run in full by tests/bench/run.sh; in CTest only as short smoke cases, label bench), fuzz
# targets in tests/fuzz/, the project built on an installed ajar in tests/package/. Test files are
# named <unit>_test.cpp (benchmarks bench_<unit>.cpp, fuzz targets fuzz_<target>.cpp).
#
# ajar_add_gtest(<name> SOURCES ... LIBS ... [LABELS ...])
function(ajar_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  # ajar_warnings first (the top-level CMakeLists.txt links it into every target again; CMake keeps
  # one copy): its flags then come before gtest's, the order ccache has cached.
  target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:ajar_warnings> ${ARG_LIBS} GTest::gtest GTest::gtest_main
    Threads::Threads)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  # Where the tree and the build are, for tests that start binaries or read data files
  # (tests/support/process.hpp); the environment variables of the same names override them.
  target_compile_definitions(${name} PRIVATE AJAR_SOURCE_DIR_DEFAULT="${CMAKE_SOURCE_DIR}"
    AJAR_BUILD_DIR_DEFAULT="${CMAKE_BINARY_DIR}")
  # A list inside PROPERTIES must keep its semicolons escaped, or only the first label survives.
  string(REPLACE ";" "\\;" labels "${ARG_LABELS}")
  # NO_PRETTY_VALUES: a named parameter's printed value (" # GetParam() = ...", bytes unless the
  # type has a PrintTo) stays out of the CTest name.
  gtest_discover_tests(${name} NO_PRETTY_VALUES
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
    PROPERTIES LABELS "${labels}"
    DISCOVERY_TIMEOUT 30)
endfunction()

add_subdirectory(unit)
add_subdirectory(fuzz)
add_subdirectory(integration)
add_subdirectory(bench)
add_subdirectory(security)

# ajar as a package (tests/package/): install this build into a prefix, build a project outside
# the tree against it with find_package(ajar), run it. Needs every part (the install holds them).
if(NOT AJAR_PARTS)
  add_test(NAME package_outside_project
    COMMAND ${CMAKE_COMMAND} -DAJAR_BUILD_DIR=${CMAKE_BINARY_DIR} -DAJAR_SOURCE_DIR=${CMAKE_SOURCE_DIR}
            -DWORK_DIR=${CMAKE_BINARY_DIR}/tests/package_work -P ${CMAKE_CURRENT_SOURCE_DIR}/package/run_package_test.cmake)
  set_tests_properties(package_outside_project PROPERTIES LABELS integration TIMEOUT 300)
endif()
