#!/usr/bin/env bash
# Runs every benchmark under tests/bench/ one after the other (never two at once: they would
# measure each other), writes build/bench.json (per path p50 / p99 / max, rates, ratios, goals,
# the core count and load average) and prints one table. Not part of tests/run.sh's pass or fail:
# a benchmark's own exit status (some exit 1 on a missed target) is recorded in the JSON
# (exit_status), and this script exits 0 once the JSON is written.
#   tests/bench/run.sh            every benchmark at its full size (about 10-15 min on 2 cores)
#   tests/bench/run.sh --quick    shorter runs (about 3 min): fewer samples, a 10 s trace, no
#                                 perception recognition table, bench_sim without Kinect figures,
#                                 10 s of the wall-time control loop, the opening's first 60 s
#   tests/bench/run.sh --only NAME[,NAME]   only those (e.g. bench_wrench_latency,bench_wrench_latency_rt)
# bench_wrench_latency, bench_camera_frame_latency and bench_control_loop run twice: with the default scheduler (what
# a deployment gets on this machine) and SCHED_FIFO 20 (each path's own cost, without the wait for
# a core): the *_rt names.
# Builds build/ first when a benchmark is missing (the same configuration as tests/run.sh).
set -euo pipefail
cd "$(dirname "$0")/../.."
quick=0
only=""
while [ "$#" -gt 0 ]; do
  case "$1" in
    --quick) quick=1 ;;
    --only) only="${2:?--only needs a list of benchmark names}"; shift ;;
    *) echo "usage: tests/bench/run.sh [--quick] [--only NAME[,NAME]]" >&2; exit 2 ;;
  esac
  shift
done

all=(bench_wrench_latency bench_wrench_latency_rt bench_camera_frame_latency bench_camera_frame_latency_rt bench_ft_filters bench_tactile_features bench_arm_control
     bench_perception_pipeline bench_perception_recognition bench_trace bench_sim bench_control_loop bench_control_loop_rt
     bench_deployment_resources)
if [ -n "$only" ]; then IFS=, read -r -a benches <<<"$only"; else benches=("${all[@]}"); fi

missing=0
# bench_wrench_latency_rt: the same binary with --rt; bench_deployment_resources (a script) needs
# the deployment's binaries, which bench_control_loop's target builds.
binary() { case "$1" in bench_deployment_resources) echo bench_control_loop ;; *) echo "${1%_rt}" ;; esac; }
command_of() {
  case "$1" in bench_deployment_resources) echo "python3 tests/bench/bench_deployment_resources.py" ;;
               *) echo "build/bin/$(binary "$1")" ;; esac
}
for b in "${benches[@]}"; do [ -x "build/bin/$(binary "$b")" ] || missing=1; done
if [ "$missing" = 1 ]; then
  export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAJAR_TESTS=ON -DAJAR_PARTS=""
  targets=()
  for b in "${benches[@]}"; do targets+=("$(binary "$b")"); done
  cmake --build build -j"$(nproc)" --target "${targets[@]}"
fi

out=build/bench
mkdir -p "$out"
json_of() {
  case "$1" in bench_wrench_latency) echo wrench.json ;; bench_wrench_latency_rt) echo wrench_rt.json ;;
               bench_control_loop) echo control_loop.json ;; bench_control_loop_rt) echo control_loop_rt.json ;;
               bench_deployment_resources) echo resources.json ;; esac
}
# Only what this run replaces: figures of benchmarks left out (--only) stay in the table.
for b in "${benches[@]}"; do
  rm -f "$out/$b.txt" "$out/$b.err" "$out/$b.status"
  [ -z "$(json_of "$b")" ] || rm -f "$out/$(json_of "$b")"
done
args_for() {
  case "$1" in
    bench_wrench_latency)
      if [ "$quick" = 1 ]; then echo "--samples 2000 --rounds 2 --json $out/wrench.json"
      else echo "--samples 6000 --rounds 12 --json $out/wrench.json"; fi ;;
    bench_wrench_latency_rt)  # every thread SCHED_FIFO: the paths without the run queue's wait
      if [ "$quick" = 1 ]; then echo "--samples 2000 --rounds 2 --rt 20 --json $out/wrench_rt.json"
      else echo "--samples 6000 --rounds 12 --rt 20 --json $out/wrench_rt.json"; fi ;;
    bench_camera_frame_latency|bench_camera_frame_latency_rt) [ "$quick" = 1 ] && echo "--frames 150" || echo "--frames 600" ;;
    bench_trace) [ "$quick" = 1 ] && echo "--seconds 10" || echo "--seconds 60" ;;
    bench_sim) [ "$quick" = 1 ] && echo "--seconds 3 --no-kinect" || echo "--seconds 10" ;;
    bench_perception_pipeline) [ "$quick" = 1 ] && echo "--frames 10" || echo "" ;;
    # sim.pbtxt on wall time: the control loop and the arm's EPC loop, --seconds of recording
    bench_control_loop) [ "$quick" = 1 ] && echo "--seconds 10 --json $out/control_loop.json" ||
                          echo "--seconds 60 --json $out/control_loop.json" ;;
    bench_control_loop_rt) [ "$quick" = 1 ] && echo "--seconds 10 --rt 20 --json $out/control_loop_rt.json" ||
                             echo "--seconds 60 --rt 20 --json $out/control_loop_rt.json" ;;
    # sim.pbtxt as it is, to its verdict (--quick: its first 60 s of wall time)
    bench_deployment_resources) [ "$quick" = 1 ] && echo "--seconds 60 --json $out/resources.json" ||
                                  echo "--json $out/resources.json" ;;
    *) echo "" ;;
  esac
}
for b in "${benches[@]}"; do
  if [ ! -x "build/bin/$(binary "$b")" ]; then
    echo "$b: not built (its part is left out of AJAR_PARTS?), skipped" >&2
    continue
  fi
  if [ "$quick" = 1 ] && [ "$b" = bench_perception_recognition ]; then continue; fi
  # shellcheck disable=SC2046  # the arguments are words on purpose
  echo "== $b $(args_for "$b")"
  start=$(date +%s)
  status=0
  # bench_camera_frame_latency has no --rt of its own: chrt runs it, its reader process and every
  # thread SCHED_FIFO (fork and exec keep the policy).
  prefix=()
  [ "$b" = bench_camera_frame_latency_rt ] && prefix=(chrt -f 20)
  # shellcheck disable=SC2046
  "${prefix[@]}" $(command_of "$b") $(args_for "$b") >"$out/$b.txt" 2>"$out/$b.err" || status=$?
  echo "$status" >"$out/$b.status"
  echo "   exit $status, $(( $(date +%s) - start )) s (output: $out/$b.txt)"
done
python3 tests/bench/collect.py "$out" build/bench.json
