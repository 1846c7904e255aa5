#!/usr/bin/env bash
# The merge job of tools/slurm/submit_study.sh: STUDY/shard-1..N -> STUDY/merged.
#   merge_study.sbatch SNAKE_EXPERIMENT STUDY N
set -euo pipefail
exe=$1 study=$2 tasks=$3
shards=()
for k in $(seq 1 "$tasks"); do shards+=("$study/shard-$k"); done
rm -rf "$study/merged"
exec "$exe" merge "${shards[@]}" --dir "$study/merged"
