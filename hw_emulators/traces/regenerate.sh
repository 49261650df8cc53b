#!/bin/bash
# Regenerates the shipped golden traces (door, drawer, slip, locked) from the emulated world:
# ajar_trace_world runs `ajar launch` of the MuJoCo world in lockstep (seed 1) with the arm,
# tactile and F/T drivers, the planner and the monitor, plays perception from the world geometry,
# and records the device data (hw/*) and the drivers' outputs (see components/trace/tools/
# world_golden.cpp for the topic list). The world is deterministic for the same commands; the
# planner reads its inputs as they arrive, so a new run agrees closely with the last, not bitwise:
# after regenerating, the golden driver tests compare against the new outputs.
#   hw_emulators/traces/regenerate.sh [BUILD_DIR]              from the emulated world
#   hw_emulators/traces/regenerate.sh [BUILD_DIR] --synthetic  fallback: synthetic device emulators
#                                                               (ajar_trace_synth, raw data only)
# Needs the binaries: ajar ajar_sim ajar_arm ajar_tactile ajar_ft_sensor ajar_planner ajar_monitor
# ajar_trace_world. Uses DDS domain 39 (kTraceWorldGolden in tests/support/domains.hpp; domains_registry_test checks it). Runs one case after the other (about a minute each).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-build}"
mode="${2:-world}"
for s in door drawer slip locked; do
  if [ "$mode" = "--synthetic" ]; then
    "$build/bin/ajar_trace_synth" -o "$here/$s.mcap" --scenario "$s" --duration 6 --kinect-hz 1 --seed 1
  else
    "$build/bin/ajar_trace_world" --case "$s" -o "$here/$s.mcap" --bin "$build/bin" --source "$here/../.." \
      --domain 39 2> "$here/.$s.log" | tail -1
    grep -h "OUTCOME" "$here/.$s.log" | sed 's/^.*OUTCOME/  OUTCOME/' || true
    rm -f "$here/.$s.log"
  fi
done
