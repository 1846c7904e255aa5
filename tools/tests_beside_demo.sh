#!/usr/bin/env bash
# The DDS test suites while the demo runs on the same host in domain 0 with its default names
# (as a developer's robot or ROS 2 system would) and one core kept busy: RUNS runs in a row of
# `ctest -L LABELS`, each reported, the exit code non-zero if any run failed.
#   tools/tests_beside_demo.sh [RUNS (3)] [LABELS ('dds|interop|runtime|e2e|security|faults|launch')]
# Uses the build tree (build/snake_dc) and the installed demo (install/); run ./run build first.
# Each run's ctest output and the demo's log are kept in log/tests_beside_demo/ (the last call's).
# A test process still running after 100 s (the longest test takes about 60 s here; the shortest
# timeout is 120 s) has every thread's stack, and its descendants', written there by gdb (if
# installed) before ctest kills it: a hang that comes once in forty runs is read from those.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-3}
labels=${2:-'dds|interop|runtime|e2e|security|faults|launch'}
work=$(mktemp -d)
logs=log/tests_beside_demo
rm -rf "$logs" && mkdir -p "$logs"
demo_pid='' busy_pid='' watch_pid=''
cleanup() {
  [ -z "$watch_pid" ] || kill "$watch_pid" 2>/dev/null || true
  [ -z "$busy_pid" ] || kill "$busy_pid" 2>/dev/null || true
  [ -z "$demo_pid" ] || { kill -INT "$demo_pid" 2>/dev/null || true; wait "$demo_pid" 2>/dev/null || true; }
  cp "$work"/*.log "$logs"/ 2>/dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
# The demo, realtime, until stopped, in domain 0 under /snake.
ROS_DOMAIN_ID=0 install/bin/snake_launch install/share/snake_dc/config/launch/peg_array_demo.yaml --duration 0 \
  --no-plots --no-bag --no-video --output "$work/demo" -p sim:mode:=realtime > "$work/demo.log" 2>&1 &
demo_pid=$!
for _ in $(seq 120); do grep -q "all active" "$work/demo.log" && break; sleep 1; done
grep -q "all active" "$work/demo.log" || { cat "$work/demo.log"; echo "the demo did not come up" >&2; exit 1; }
echo "demo running in domain 0 (pid $demo_pid); one core busy"
( while :; do :; done ) &
busy_pid=$!
if command -v gdb > /dev/null; then
  (
    set +e
    declare -A dumped
    descendants() { for c in $(pgrep -P "$1"); do echo "$c"; descendants "$c"; done; }
    while sleep 5; do
      for pid in $(pgrep -f "^$PWD/build/snake_dc/bin/test_"); do
        [ -z "${dumped[$pid]:-}" ] && [ "$(ps -o etimes= -p "$pid" 2> /dev/null || echo 0)" -ge 100 ] || continue
        dumped[$pid]=1
        for p in "$pid" $(descendants "$pid"); do
          { tr '\0' ' ' < "/proc/$p/cmdline"; echo; timeout 60 gdb -p "$p" -batch -ex 'thread apply all bt'; } \
            > "$work/stacks_$(date +%H%M%S)_$p.txt" 2>&1
        done
      done
    done
  ) &
  watch_pid=$!
fi
failed=0
for run in $(seq "$runs"); do
  if ctest --test-dir build/snake_dc -L "$labels" -j "$(nproc)" --timeout 300 --output-on-failure \
      > "$work/run_$run.log" 2>&1; then
    echo "run $run: $(grep -E '^[0-9]+% tests passed' "$work/run_$run.log")"
  else
    failed=1
    echo "run $run: $(grep -E '^[0-9]+% tests passed' "$work/run_$run.log" || echo 'ctest failed')"
    sed -n '/The following tests FAILED/,$p' "$work/run_$run.log"
  fi
done
grep -q "all active" "$work/demo.log" && kill -0 "$demo_pid" 2>/dev/null && echo "the demo ran throughout"
exit "$failed"
