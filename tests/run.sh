#!/usr/bin/env bash
# The test command: installs what is missing, builds everything into build/, runs every test
# through CTest, exits non-zero on any failure.
#   tests/run.sh            all tests
#   tests/run.sh -L unit    only one label (unit, integration, e2e, ...); arguments go to ctest
set -euo pipefail
cd "$(dirname "$0")/.."
deployments/install-deps.sh
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
jobs=$(nproc)
# AJAR_WERROR: a warning in ajar's own code fails the build (cmake/AjarWarnings.cmake).
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAJAR_TESTS=ON -DAJAR_PARTS="" -DAJAR_WERROR=ON
cmake --build build -j"$jobs"
if [ "$#" -gt 0 ]; then
  exec ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900 "$@"
fi
# Everything but the emulated-world door openings, in parallel; then those, each alone on the
# machine (CTest resource lock ajar_e2e): every component is in the world's lockstep, so an
# opening is the same on a loaded machine, but each keeps both cores busy for minutes (two at
# once took twice as long each, measured 2026-12-17). The e2e cases of known issues
# (KnownIssues/..., figures printed, nothing asserted) run with `ctest -R KnownIssues`.
# The first run includes the fuzz targets (tests/fuzz): label fuzz (seeds, committed regression
# inputs, deterministic corruptions) and, when clang's libFuzzer links, label fuzz_live (each
# target fuzzed for AJAR_FUZZ_SECONDS, 15 s).
# Last, the sanitizer stage (tests/run_sanitized.sh, issue 16): a second build tree, build-asan/,
# with ASan and UBSan, of the unit tests and the in-process integration tests (its header says
# which), and those tests run. AJAR_SKIP_SANITIZED=1 leaves it out (a quick local run).
status=0
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900 -LE e2e || status=$?
ctest --test-dir build --output-on-failure --timeout 1500 -L e2e -E KnownIssues || status=$?
if [ "${AJAR_SKIP_SANITIZED:-0}" != 1 ]; then
  tests/run_sanitized.sh || status=$?
fi
exit "$status"
