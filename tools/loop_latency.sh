#!/usr/bin/env bash
# DDS loop latency (sim -> HAL -> controller -> HAL -> sim) in realtime mode at 200 Hz and 1 kHz,
# >= 1e4 cycles each after 1 s of warm-up, for the three components as processes (4 inter-process
# hops) and composed in one process (snake_launch --single-process: Fast DDS intra-process
# delivery). Prints the simulator's report (median, p99, max, missed cycles) per case.
#   tools/loop_latency.sh [processes|composed]...   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
launch=${SNAKE_LAUNCH:-install/bin/snake_launch}
modes=("$@")
[ ${#modes[@]} -gt 0 ] || modes=(processes composed)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for mode in "${modes[@]}"; do
  case "$mode" in
    processes) extra=() ;;
    composed) extra=(--single-process) ;;
    *) echo "loop_latency.sh: unknown mode '$mode' (processes or composed)" >&2; exit 2 ;;
  esac
  for spec in "200 0.005 61" "1000 0.001 13"; do
    set -- $spec
    report="$out/latency_${mode}_$1.txt"
    "$launch" config/launch/loop_latency.yaml --duration "$3" --output "$out" --no-plots "${extra[@]}" \
      -p "sim:control_period:=$2" -p "sim:latency_report:=$report" -p "controller:control_period:=$2" \
      > "$out/launch_${mode}_$1.log" 2>&1
    echo "$mode, $1 Hz: $(cat "$report")"
  done
done
