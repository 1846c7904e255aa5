#!/usr/bin/env bash
# One array task of tools/slurm/submit_study.sh: shard SLURM_ARRAY_TASK_ID of N.
#   study_task.sbatch SNAKE_EXPERIMENT STUDY N EXPERIMENT.yaml [snake_experiment options]
set -euo pipefail
exe=$1 study=$2 tasks=$3
shift 3
k=${SLURM_ARRAY_TASK_ID:?not run as an array task}
shard="$study/shard-$k"
if [ -f "$shard/study.json" ]; then where=(--resume "$shard"); else where=(--dir "$shard"); fi
exec "$exe" "$@" --shard "$k/$tasks" --jobs "${SLURM_CPUS_PER_TASK:-1}" "${where[@]}"
