#!/usr/bin/env bash
# Prints what each component kind publishes and reads, from its node's sources: every
# make_writer<...>("topic" and make_reader<...>("topic" in components/<kind>/node/*.cpp
# (hw_emulators/sim/node for the world). Every CLOCK_SIM component also publishes sim/lockstep
# and reads clock (components/runtime node.cpp), which make_keys.sh adds to every identity.
#   deployments/secure/topics_from_code.sh [SOURCE_ROOT] > deployments/secure/topics.txt
# The CTest security_topics_match_code runs it and compares with the committed topics.txt, so a
# topic added to a node without its permission fails a test, not a secure launch.
set -euo pipefail
root="${1:-$(cd "$(dirname "$0")/../.." && pwd)}"
echo "# kind publish|subscribe topics (default names, no rt/ prefix), from deployments/secure/topics_from_code.sh"
for kind in sim arm camera ft_sensor monitor perception planner tactile; do
  dir="$root/components/$kind/node"
  [ "$kind" = sim ] && dir="$root/hw_emulators/sim/node"
  [ -d "$dir" ] || { echo "topics_from_code.sh: no $dir" >&2; exit 2; }
  found=$(cat "$dir"/*.cpp | perl -0ne 'while (/make_(writer|reader)<[^>]*>\(\s*(?:[A-Za-z_:.>-]*\()?\s*"([^"]+)"/g) { print "$1 $2\n" }' | sort -u)
  pub=$(awk '$1 == "writer" { print $2 }' <<<"$found" | tr '\n' ' ' | sed 's/ $//')
  sub=$(awk '$1 == "reader" { print $2 }' <<<"$found" | tr '\n' ' ' | sed 's/ $//')
  echo "$kind publish $pub"
  echo "$kind subscribe $sub"
done
