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
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAJAR_TESTS=ON -DAJAR_PARTS=""
cmake --build build -j"$jobs"
if [ "$#" -gt 0 ]; then
  exec ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900 "$@"
fi
# Everything but the emulated-world door openings, in parallel; then those, two at a time: every
# component is in the world's lockstep, so an opening is the same on a loaded machine (the
# determinism test, RUN_SERIAL, shows it under stress-ng), and one run keeps about one core busy.
status=0
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900 -LE e2e || status=$?
ctest --test-dir build --output-on-failure -j2 --timeout 1500 -L e2e || status=$?
exit "$status"
