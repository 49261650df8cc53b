# A project outside ajar's tree that builds on an installed ajar (issue 11): it finds the package,
# links ajar::runtime and ajar::planner_core, and runs against the install's files and DDS.
# tests/package/run_package_test.cmake configures it against a fresh install (CTest case
# package_outside_project); by hand:
#   cmake --install build --prefix /tmp/ajar-prefix
#   cmake -S tests/package -B /tmp/outside -DCMAKE_PREFIX_PATH=/tmp/ajar-prefix \
#         -DAJAR_TEST_SUPPORT_DIR=$PWD/tests/support && cmake --build /tmp/outside
#   /tmp/outside/ajar_package_check
cmake_minimum_required(VERSION 3.22)
project(ajar_outside LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

find_package(ajar 0.1 REQUIRED)

# tests/support/domains.hpp: the test's DDS domain and its claim (never a literal domain).
set(AJAR_TEST_SUPPORT_DIR "" CACHE PATH "ajar's tests/support (domains.hpp)")
if(NOT EXISTS "${AJAR_TEST_SUPPORT_DIR}/domains.hpp")
  message(FATAL_ERROR "AJAR_TEST_SUPPORT_DIR='${AJAR_TEST_SUPPORT_DIR}' has no domains.hpp: pass "
                      "-DAJAR_TEST_SUPPORT_DIR=<ajar source>/tests/support")
endif()

add_executable(ajar_package_check package_check.cpp)
target_include_directories(ajar_package_check PRIVATE ${AJAR_TEST_SUPPORT_DIR})
target_link_libraries(ajar_package_check PRIVATE ajar::runtime ajar::planner_core)
# ajarConfig.cmake's ajar_DATA_DIR: the installed deployments, QoS profiles and worlds.
target_compile_definitions(ajar_package_check PRIVATE AJAR_DATA_DIR="${ajar_DATA_DIR}")
