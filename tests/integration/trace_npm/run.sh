#!/bin/bash
# An independent MCAP reader (npm @mcap/core) reads traces written by ajar and finds every channel,
# schema and message. Installs @mcap/core into node_modules/ here (git-ignored) when missing.
#   tests/integration/trace_npm/run.sh BUILD_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
build="${1:-build}"
synth="$build/bin/ajar_trace_synth"
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "node and npm are needed (Debian: apt-get install -y nodejs npm)" >&2
  exit 1
fi
if [ ! -d "$here/node_modules/@mcap/core" ] || [ ! -d "$here/node_modules/@mcap/support" ]; then
  (cd "$here" && npm install --no-audit --no-fund --loglevel=error)
fi
work="$(mktemp -d /tmp/ajar_trace_npm_XXXXXX)"
trap 'rm -rf "$work"' EXIT
# 3 s of door opening: F/T and arm at 1 kHz, tactile at 100 Hz, Kinect at 1 Hz; each compression.
for c in zstd lz4 none; do
  "$synth" -o "$work/door_$c.mcap" --scenario door --duration 3 --kinect-hz 1 --compression "$c" >/dev/null
done
cat > "$work/expected.json" <<'JSON'
{"channels": {
  "/hw/ft/raw": {"messages": 3000, "schema": "device::msg::RawWrench"},
  "/hw/arm/state": {"messages": 3000, "schema": "device::msg::ArmState"},
  "/hw/tactile/raw": {"messages": 300, "schema": "device::msg::TactileRaw"},
  "/hw/kinect/frame": {"messages": 3, "schema": "device::msg::KinectFrame"}
}}
JSON
cd "$here" && node check.mjs "$work/expected.json" "$work"/door_*.mcap
