#!/bin/bash
# CPU of `ajar bridge` while it forwards ft/wrench (1 kHz) to one Foxglove client: the F/T driver
# on the shipped door trace (tests/integration/data/bridge_live.pbtxt, domain 213 here), a client
# (bridge_npm/count.cjs) subscribed to /ft/wrench for SECONDS; the bridge process's user + system
# CPU over that window from /proc. Run from the source root after a build:
#   tests/bench/bridge_forwarding.sh [BUILD_DIR] [SECONDS]
set -euo pipefail
build="${1:-build}"
seconds="${2:-10}"
src="$(cd "$(dirname "$0")/../.." && pwd)"
npm_dir="$src/tests/integration/bridge_npm"
[ -d "$npm_dir/node_modules/@foxglove/ws-protocol" ] || (cd "$npm_dir" && npm ci --no-audit --no-fund --loglevel=error)
"$build/bin/ajar" launch "$src/tests/integration/data/bridge_live.pbtxt" --domain 213 > /tmp/ajar_bridge_bench.log 2>&1 &
launch=$!
trap 'kill -INT $launch 2>/dev/null; wait $launch 2>/dev/null || true' EXIT
for _ in $(seq 200); do
  pid="$(pgrep -n -f "ajar_bridge --deployment $src/tests/integration/data/bridge_live.pbtxt" || true)"
  [ -n "$pid" ] && (exec 3<>/dev/tcp/127.0.0.1/18765) 2>/dev/null && break
  sleep 0.1
done
[ -n "${pid:-}" ] || { echo "the bridge did not start (see /tmp/ajar_bridge_bench.log)" >&2; exit 1; }
ticks() { awk '{print $14 + $15}' "/proc/$1/stat"; }
hz="$(getconf CLK_TCK)"
# The window is the client's whole connection (connect, subscribe, SECONDS of samples, close).
before="$(ticks "$pid")"
t0="$(date +%s.%N)"
result="$(node "$npm_dir/count.cjs" ws://127.0.0.1:18765 /ft/wrench "$seconds")"
t1="$(date +%s.%N)"
after="$(ticks "$pid")"
echo "$result"
awk -v b="$before" -v a="$after" -v hz="$hz" -v t0="$t0" -v t1="$t1" \
  'BEGIN { w = t1 - t0; printf "bridge CPU: %.2f s in %.1f s of wall = %.1f %% of one core\n", (a - b) / hz, w, 100 * (a - b) / hz / w }'
