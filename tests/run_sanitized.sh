#!/usr/bin/env bash
# The sanitizer stage of the test command (issue 16; tests/run.sh runs it after the other tests):
# a second build tree, build-asan/, with -DAJAR_SANITIZE=ON (GCC's AddressSanitizer and
# UndefinedBehaviorSanitizer on every target built there; undefined behaviour stops the process),
# holding only the test executables below, and CTest on what they discover.
#   tests/run_sanitized.sh             build the selection, run its tests
#   tests/run_sanitized.sh -R planner  arguments go to ctest
# Which tests: the unit tests but perception's, the simulator's and the evaluation's (they link
# PCL or MuJoCo and the world: their objects are most of a full build's cost), and the
# integration tests that run inside their own process (the runtime's reader, lockstep and data
# sharing, the planner-monitor contract, the soak count). The integration tests that start
# component binaries would need every binary sanitized too: a full second build, which does not
# fit CI's time on two cores (README "Soak", "The sanitizer build": the measured costs).
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
jobs=$(nproc)
targets=(
  runtime_unit_test domains_registry_test data_files_test task_vocabulary_test
  planner_core_test planner_grasp_op_test planner_hook_op_test planner_pull_op_test planner_pull_op_turn_test
  planner_push_op_test planner_retreat_op_test planner_rotate_op_test planner_twist_op_test planner_sample_checks_test
  monitor_core_test monitor_settings_test monitor_slip_detector_test monitor_wrong_direction_detector_test
  monitor_blocked_detector_test monitor_locked_detector_test monitor_sensor_watchdog_test
  monitor_component_watchdog_test monitor_verdict_detector_test monitor_compose_test
  arm_core_test test_tactile_core test_ft_sensor_core test_netft_rdt test_netft_loopback
  test_trace_mcap test_trace_idl_cdr test_trace_qos_yaml test_trace_golden test_bridge_protocol test_bridge_views
  test_sim_lockstep_barrier
  runtime_reader_test runtime_lockstep_test runtime_data_sharing_test soak_count_test task_contract_test
)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAJAR_TESTS=ON -DAJAR_PARTS="" -DAJAR_WERROR=ON \
  -DAJAR_SANITIZE=ON
cmake --build build-asan -j"$jobs" --target "${targets[@]}"
# halt_on_error: the first finding fails the test; leaks are checked at exit.
# new_delete_type_mismatch=0: Fast DDS 2.9.1 itself (not instrumented) deletes a statistics
# object of its RTPSReader / RTPSWriter through a pointer to a smaller type (~RTPSReader,
# ~RTPSWriter: 64 or 88 bytes allocated, 56 deleted), at every endpoint's deletion; seen in every
# DDS test here (2026-12-24). Not ajar's code; the check is off so the tests reach ajar's.
export ASAN_OPTIONS="${ASAN_OPTIONS:-halt_on_error=1:detect_leaks=1:strict_string_checks=1:new_delete_type_mismatch=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# gtest_discover_tests lists only the executables built above; the tests added by add_test (the
# package test, the npm trace reader, the distributed launches) name binaries not built here.
exec ctest --test-dir build-asan --output-on-failure -j"$jobs" --timeout 600 -L "unit|integration" \
  -E "^(package_outside_project|trace_npm_mcap_core_test|Distributed\..*)$" "$@"
