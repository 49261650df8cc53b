#!/usr/bin/env bash
# From a fresh clone: installs what is missing, builds, and runs the default deployment, the
# emulated door opening (deployments/sim.pbtxt), printing its outcome.
#   deployments/run.sh [DEPLOYMENT.pbtxt] [ajar launch options...]
set -euo pipefail
cd "$(dirname "$0")/.."
deployments/install-deps.sh
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAJAR_PARTS=""
cmake --build build -j"$(nproc)"
deployment="${1:-deployments/sim.pbtxt}"
[ -f "$deployment" ] || deployment=deployments/demo.pbtxt
shift || true
exec build/bin/ajar launch "$deployment" "$@"
