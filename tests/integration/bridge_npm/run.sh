#!/bin/bash
# The Foxglove client (client.cjs: @foxglove/ws-protocol, @foxglove/omgidl-serialization) against a
# running `ajar bridge`. Installs the pinned packages (package-lock.json) into node_modules/ here
# (git-ignored) when missing; bridge_foxglove_test runs it during a deployment.
#   tests/integration/bridge_npm/run.sh ws://127.0.0.1:PORT TASK_ID [TIMEOUT_S]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  echo "node and npm are needed (Debian: apt-get install -y nodejs npm)" >&2
  exit 1
fi
# CTest runs the bridge cases in parallel: one installs, the other waits for it (flock).
(
  flock 9
  for m in @foxglove/ws-protocol @foxglove/omgidl-serialization @foxglove/omgidl-parser ws; do
    if [ ! -d "$here/node_modules/$m" ]; then
      (cd "$here" && npm ci --no-audit --no-fund --loglevel=error)
      break
    fi
  done
) 9>/tmp/ajar_bridge_npm.lock
exec node "$here/client.cjs" "$@"
