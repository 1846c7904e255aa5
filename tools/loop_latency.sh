#!/usr/bin/env bash
# DDS loop latency (sim -> HAL -> controller -> HAL -> sim) in realtime mode at 200 Hz and 1 kHz,
# >= 1e4 cycles each; prints the simulator's report (median, p99, max, missed cycles).
set -euo pipefail
cd "$(dirname "$0")/.."
launch=${SNAKE_LAUNCH:-install/bin/snake_launch}
out=$(mktemp -d)
for spec in "200 0.005 60" "1000 0.001 12"; do
  set -- $spec
  report="$out/latency_$1.txt"
  "$launch" config/launch/loop_latency.yaml --duration "$3" --output "$out" --no-plots \
    -p "sim:control_period:=$2" -p "sim:latency_report:=$report" -p "controller:control_period:=$2" > "$out/launch_$1.log" 2>&1
  echo "$1 Hz: $(cat "$report")"
done
rm -rf "$out"
