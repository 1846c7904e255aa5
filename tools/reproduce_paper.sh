#!/usr/bin/env bash
# The paper's comparison (Fig. 6) in simulation: both environments, 5 strategies (the paper's four
# and ds_pdc) x 5 poses x
# 4 trials x 120 s each (200 trials), in-process on every core. Prints each summary and the wall
# time of the whole; results in runs/experiments/. Extra arguments go to every snake_experiment
# (e.g. --jobs 1, or --duration 30 for a quick look).
#   tools/reproduce_paper.sh [snake_experiment options]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${SNAKE_EXPERIMENT:-install/bin/snake_experiment}
start=$(date +%s)
for experiment in peg_array rock_pile; do
  "$exe" "config/experiments/$experiment.yaml" "$@"
done
echo "reproduce_paper: both environments in $(( $(date +%s) - start )) s wall"
