#!/bin/bash
# Regenerates the shipped golden traces from the synthetic device emulators (ajar_trace_synth,
# hw_emulators/trace/synth): raw device data of a door opening, a drawer, a slip and a locked door.
# Deterministic (fixed seeds): the golden test (tests/unit/trace/test_golden_traces.cpp) regenerates
# them into a temporary folder and compares with these files. Run after changing the emulators:
#   hw_emulators/traces/regenerate.sh [BUILD_DIR]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-build}"
for s in door drawer slip locked; do
  "$build/bin/ajar_trace_synth" -o "$here/$s.mcap" --scenario "$s" --duration 6 --kinect-hz 1 --seed 1
done
