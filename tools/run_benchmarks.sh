#!/usr/bin/env bash
# Runs the benchmarks recorded in docs/performance.md (after ./run build).
set -euo pipefail
cd "$(dirname "$0")/.."
b=build/snake_dc/bin
echo "== control core step"; "$b/control_step" --benchmark_min_time=2
echo "== simulator real-time factor (1 ms physics step, open-loop serpenoid, median of 5 runs of 20 s)"
"$b/sim_rtf" --seconds 20 --runs 5 config/worlds/flat.yaml config/worlds/peg_array.yaml config/worlds/peg_grid.yaml \
  config/worlds/rock_pile.yaml config/worlds/experiment_rock_pile.yaml
echo "== simulator against MuJoCo on the same scenes (alternating runs, one core)"
"$b/sim_vs_mujoco" --seconds 20 --runs 5 config/worlds/peg_array.yaml config/worlds/experiment_rock_pile.yaml \
  config/worlds/experiment_peg_board_3d.yaml
echo "== DDS loop latency (realtime)"; tools/loop_latency.sh
