# ajar: one build for every schema, component, emulator and test.
#   cmake -S . -B build -G Ninja && cmake --build build && ctest --test-dir build
# Binaries land in build/bin, libraries in build/lib. Nothing generated is committed: IDL and
# protobuf code is made at build time by ajar_generate_idl() and ajar_generate_proto() (idl/).
cmake_minimum_required(VERSION 3.22)
project(ajar VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# -g1 keeps backtraces useful while making objects (and the link) much smaller than -g.
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

# Warning flags: the ajar_warnings target, applied to ajar's own code below (cmake/AjarWarnings.cmake).
include(cmake/AjarWarnings.cmake)

# AJAR_SANITIZE=ON: every target with AddressSanitizer and UndefinedBehaviorSanitizer (GCC's), in
# a build tree of its own (issue 16), e.g.
#   cmake -S . -B build-asan -G Ninja -DAJAR_TESTS=ON -DAJAR_SANITIZE=ON && cmake --build build-asan
#   ctest --test-dir build-asan -L unit
# Undefined behaviour stops the process (-fno-sanitize-recover), so a test fails on it. Fast DDS,
# protobuf and the other Debian libraries are not instrumented; leaks they hold at exit are not
# ajar's: run with ASAN_OPTIONS=detect_leaks=0 when LeakSanitizer reports only those.
option(AJAR_SANITIZE "build with -fsanitize=address,undefined" OFF)
if(AJAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

find_package(fastcdr REQUIRED)
find_package(fastrtps REQUIRED)
find_package(Protobuf REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

enable_testing()
include(GoogleTest)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

# AJAR_PARTS: build only these folders (e.g. "runtime;demo;cli"), empty = everything. Lets one
# engineer build their part while another's is half-written.
set(AJAR_PARTS "" CACHE STRING "Folders under components/ and hw_emulators/ to build; empty = all")
macro(ajar_add_part dir)
  if(NOT AJAR_PARTS OR "${dir}" IN_LIST AJAR_PARTS)
    add_subdirectory(${dir})
  endif()
endmacro()

add_subdirectory(idl)
add_subdirectory(components)
add_subdirectory(hw_emulators)
# The evaluation uses the world's truth and the trace recorder: after hw_emulators.
if(TARGET ajar_sim_core AND TARGET ajar_trace_dds AND (NOT AJAR_PARTS OR "eval" IN_LIST AJAR_PARTS))
  add_subdirectory(components/eval)
endif()
# The `ajar` command last: it links the CLI verbs of every part built above.
add_subdirectory(components/cli)
option(AJAR_TESTS "Build the tests and benchmarks" ON)
if(AJAR_TESTS)
  add_subdirectory(tests)
endif()
# ajar's own code gets ajar_warnings (every folder but idl/: generated).
ajar_apply_warnings(${PROJECT_SOURCE_DIR})
# Install rules, the ajar:: targets and the CMake package (after every part: cmake/AjarPackage.cmake).
include(cmake/AjarPackage.cmake)
