#!/usr/bin/env bash
# The loop latency of tools/loop_latency.sh (three processes, 200 Hz and 1 kHz) for the governance
# choices, in one session: unsecured; secured with every topic's data encrypted (SROS2's
# default); secured with the high-rate feedback (joint_states, module_feedback) only signed and
# the commands encrypted. Each secured case runs under the shipped least-privilege policy.
#   tools/loop_latency_secured.sh
set -euo pipefail
cd "$(dirname "$0")/.."
snakectl=${SNAKECTL:-install/bin/snakectl}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
keystore() {  # keystore DIR [create_keystore options...]
  local dir=$1
  shift
  "$snakectl" security create_keystore "$dir" "$@" > /dev/null
  for e in /snake/sim /snake/hal /snake/controller /snake/snake_launch; do
    "$snakectl" security create_enclave "$dir" "$e" > /dev/null
  done
}
keystore "$work/encrypt"
keystore "$work/sign_feedback" --sign-only '*/joint_states' '*/module_feedback'
echo "== unsecured"
tools/loop_latency.sh processes
for case in encrypt sign_feedback; do
  echo "== secured, $case"
  ROS_SECURITY_ENABLE=true ROS_SECURITY_STRATEGY=Enforce ROS_SECURITY_KEYSTORE="$work/$case" \
    tools/loop_latency.sh processes
done
