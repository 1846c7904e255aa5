#!/usr/bin/env bash
# A snake_experiment study as a Slurm job array: task K of N runs shard K/N of the plan into
# STUDY/shard-K (resuming it when it is there), and a job that depends on the whole array merges
# the shards into STUDY/merged (trials.csv, summary.json, fig6.png: equal to a one-machine run).
#   tools/slurm/submit_study.sh --tasks N --dir STUDY [--cpus-per-task C] [--partition P]
#                               [--time T] [--wait] -- EXPERIMENT.yaml [snake_experiment options]
# Submit again with the same arguments after a cancelled or failed task: finished shards have
# nothing left to run, the others resume. --wait blocks until the merge ends (its exit code).
# SNAKE_EXPERIMENT names the executable (default: install/bin/snake_experiment of this checkout).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
exe=$(readlink -f "${SNAKE_EXPERIMENT:-$here/../../install/bin/snake_experiment}")
tasks="" study="" cpus=1 wait=() sbatch_opts=()
usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
while [ $# -gt 0 ]; do
  case "$1" in
    --tasks) tasks=$2; shift 2 ;;
    --dir) study=$2; shift 2 ;;
    --cpus-per-task) cpus=$2; shift 2 ;;
    --partition) sbatch_opts+=(--partition "$2"); shift 2 ;;
    --time) sbatch_opts+=(--time "$2"); shift 2 ;;
    --wait) wait=(--wait); shift ;;
    --) shift; break ;;
    *) echo "submit_study.sh: unknown option '$1'" >&2; usage ;;
  esac
done
[[ "$tasks" =~ ^[1-9][0-9]*$ ]] || { echo "submit_study.sh: --tasks: expected a positive number, got '$tasks'" >&2; usage; }
[ -n "$study" ] || { echo "submit_study.sh: --dir STUDY is required" >&2; usage; }
[ $# -ge 1 ] || { echo "submit_study.sh: the experiment file (after --) is required" >&2; usage; }
[ -x "$exe" ] || { echo "submit_study.sh: no snake_experiment at $exe (build first, or set SNAKE_EXPERIMENT)" >&2; exit 2; }
# The experiment file as the tasks will see it (they run in STUDY): a path that exists here is made
# absolute; others are looked up by snake_experiment in its config folders (experiments/x.yaml).
if [ -e "$1" ]; then set -- "$(readlink -f "$1")" "${@:2}"; fi
mkdir -p "$study"
study=$(readlink -f "$study")
array=$(sbatch --parsable "${sbatch_opts[@]}" --job-name snake_study --array "1-$tasks" --cpus-per-task "$cpus" \
  --output "$study/slurm-%A_%a.log" --chdir "$study" "$here/study_task.sbatch" "$exe" "$study" "$tasks" "$@")
echo "submit_study.sh: array job $array: $tasks tasks -> $study/shard-K"
merge=$(sbatch --parsable "${wait[@]}" "${sbatch_opts[@]}" --job-name snake_study_merge --dependency "afterok:${array%%;*}" \
  --kill-on-invalid-dep=yes --output "$study/slurm-merge-%j.log" --chdir "$study" \
  "$here/merge_study.sbatch" "$exe" "$study" "$tasks")
echo "submit_study.sh: merge job $merge -> $study/merged"
