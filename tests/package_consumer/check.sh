#!/usr/bin/env bash
# Installs this build into a temporary prefix and builds + runs a consumer project against it.
set -euo pipefail
build=$1; src=$2
prefix=$(mktemp -d); work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT
cmake --install "$build" --prefix "$prefix" > /dev/null
cmake -S "$src" -B "$work" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build "$work" -j2 > /dev/null
out=$("$work/consumer")
echo "$out"
[ "$out" = "sensor_msgs::msg::dds_::JointState_ rt/snake/joint_states 16" ]
# The Python module from the installed tree alone, in a clean environment (no build tree on any path).
site=$(ls -d "$prefix"/lib/python3*/site-packages)
py=$(cd "$work" && env -i PATH=/usr/bin:/bin PYTHONPATH="$site" /usr/bin/python3 -c \
  'import snake_dc; c = snake_dc.Controller(parameters={"friction_calibration": "none"}); print(c.module_count, snake_dc.__file__.startswith("'"$prefix"'"))')
echo "python: $py"
[ "$py" = "16 True" ]
