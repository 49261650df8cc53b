#!/usr/bin/env bash
# Installs the Debian 12 packages ajar needs that are not installed yet (nothing else).
# Used by deployments/run.sh and tests/run.sh; safe to run again.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config ccache
  fastddsgen libfastrtps-dev libfastcdr-dev fastdds-tools default-jre-headless
  libprotobuf-dev protobuf-compiler
  libeigen3-dev libopencv-dev libpcl-dev liborocos-kdl-dev libmujoco-dev
  libegl-mesa0 libegl-dev libgl-dev
  libfreenect-dev
  libzstd-dev liblz4-dev libspdlog-dev libcli11-dev libyaml-cpp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  cyclonedds-dev cyclonedds-tools
  stress-ng
  # the distributed tests make hosts as network namespaces (ip netns, veth, bridge)
  iproute2
  # libFuzzer targets (tests/fuzz): clang's -fsanitize=fuzzer needs its runtime libraries, which
  # libclang-common-14-dev only recommends; llvm gives llvm-symbolizer (readable reports).
  clang libclang-rt-14-dev llvm
  # ajar bridge (Foxglove WebSocket): websocketpp on standalone asio, jsoncpp for the JSON
  libwebsocketpp-dev libasio-dev libjsoncpp-dev
  # DDS-Security keys, certificates and signed governance/permissions (deployments/secure/make_keys.sh)
  openssl
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# node and npm (the @mcap/core interop test) often come from outside Debian: only install
# Debian's when there is none at all.
command -v npm >/dev/null 2>&1 || missing+=(nodejs npm)
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
