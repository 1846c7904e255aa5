#!/usr/bin/env bash
# What watching and recording cost the lockstep run: the peg-array demo (120 s of sim time,
# lockstep) with neither (--no-bag), with run.mcap (the recorder), and with the Foxglove bridge and
# two clients subscribed to every channel, one of which stops reading; REPS rounds, the cases
# interleaved; prints each run's real-time factor and each case's median.
#   tools/viewer_overhead.sh [REPS (3)]
# Uses the installed tree (./run build) and tests/foxglove_bridge's client (./run setup).
set -euo pipefail
cd "$(dirname "$0")/.."
reps=${1:-3}
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT
client=tests/foxglove_bridge/foxglove_client.mjs
rtf() { python3 -c "import json,glob,sys; print(json.load(open(sorted(glob.glob(sys.argv[1] + '/*/summary.json'))[-1]))['real_time_factor'])" "$1"; }
declare -A results
for rep in $(seq "$reps"); do
  for case in neither mcap viewer; do
    out="$work/$case-$rep"
    args=(install/share/snake_dc/config/launch/peg_array_demo.yaml --no-plots --no-video --output "$out")
    case $case in
      neither) args+=(--no-bag) ;;
      viewer) args+=(--no-bag --viewer 8799) ;;
    esac
    export ROS_DOMAIN_ID=$((150 + rep))
    install/bin/snake_launch "${args[@]}" > "$work/$case-$rep.log" 2>&1 &
    launch=$!
    if [ "$case" = viewer ]; then
      for _ in $(seq 200); do grep -q "live view" "$work/$case-$rep.log" && break; sleep 0.05; done
      node "$client" ws://127.0.0.1:8799 --all > "$work/reader.json" &
      reader=$!
      node "$client" ws://127.0.0.1:8799 --all --stall > /dev/null &
      staller=$!
    fi
    wait "$launch"
    if [ "$case" = viewer ]; then
      kill "$reader" "$staller" 2>/dev/null || true
      wait "$reader" "$staller" 2>/dev/null || true
    fi
    r=$(rtf "$out")
    results[$case]+="$r "
    echo "round $rep, $case: RTF $r"
  done
done
for case in neither mcap viewer; do
  echo "$case: median RTF $(python3 -c 'import statistics,sys; print(round(statistics.median(map(float, sys.argv[1:])), 2))' ${results[$case]})"
done
