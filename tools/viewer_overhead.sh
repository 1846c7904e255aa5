#!/usr/bin/env bash
# What watching and recording cost the lockstep run: the peg-array demo (120 s of sim time,
# lockstep) in five cases, REPS rounds with the cases interleaved; prints each run's real-time
# factor and each case's median and its change against "neither".
#   neither     --no-bag (the run's CSV files only, as every case)
#   mcap        run.mcap (the recorder)
#   bridge_1    the Foxglove bridge (--viewer, no bag) and one client subscribed to every channel
#   bridge_1s   as bridge_1 and a second client that stops reading after 0.5 s (the stalled one)
#   bridge_2    the bridge and two clients, both reading every channel (the issue's target case)
#   tools/viewer_overhead.sh [REPS (3)] [CASES ("neither mcap bridge_1 bridge_1s bridge_2")]
# Uses the installed tree (./run build) and tests/foxglove_bridge's client (./run setup).
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-3}
read -r -a cases <<<"${2:-neither mcap bridge_1 bridge_1s bridge_2}"
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
client=tests/foxglove_bridge/foxglove_client.mjs
rtf() { python3 -c "import json,glob,sys; print(json.load(open(sorted(glob.glob(sys.argv[1] + '/*/summary.json'))[-1]))['real_time_factor'])" "$1"; }
declare -A results
for rep in $(seq "$reps"); do
  for case in "${cases[@]}"; do
    out="$work/$case-$rep"
    args=(install/share/snake_dc/config/launch/peg_array_demo.yaml --no-plots --no-video --output "$out")
    clients=()
    case $case in
      neither) args+=(--no-bag) ;;
      mcap) ;;
      bridge_1) args+=(--no-bag --viewer 8799); clients=(--all) ;;
      bridge_1s) args+=(--no-bag --viewer 8799); clients=(--all --stall) ;;
      bridge_2) args+=(--no-bag --viewer 8799); clients=(--all --all) ;;
      *) echo "unknown case '$case'" >&2; exit 2 ;;
    esac
    export ROS_DOMAIN_ID=$((150 + rep))
    install/bin/snake_launch "${args[@]}" > "$work/$case-$rep.log" 2>&1 &
    launch=$!
    pids=()
    if [ ${#clients[@]} -gt 0 ]; then
      for _ in $(seq 200); do grep -q "live view" "$work/$case-$rep.log" && break; sleep 0.05; done
      for c in "${clients[@]}"; do
        extra=(--all)
        [ "$c" = --stall ] && extra+=(--stall)
        node "$client" ws://127.0.0.1:8799 "${extra[@]}" > /dev/null &
        pids+=($!)
      done
    fi
    wait "$launch"
    for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; wait "$p" 2>/dev/null || true; done
    r=$(rtf "$out")
    results[$case]+="$r "
    echo "round $rep, $case: RTF $r"
  done
done
base=''
for case in "${cases[@]}"; do
  m=$(python3 -c 'import statistics,sys; print(round(statistics.median(map(float, sys.argv[1:])), 2))' ${results[$case]})
  [ "$case" = neither ] && base=$m
  change=''
  [ -n "$base" ] && change=$(python3 -c "print(f'{100 * ($m / $base - 1):+.0f} %')")
  echo "$case: median RTF $m ${change:+($change vs neither)} (rounds: ${results[$case]})"
done
