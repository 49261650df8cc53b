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
ctest --test-dir build --output-on-failure -j"$jobs" --timeout 900 "$@"
