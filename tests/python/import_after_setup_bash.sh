#!/usr/bin/env bash
# `source install/setup.bash` (colcon's, made by ./run build) is all a new shell needs for
# `import snake_dc`: a clean environment, another working directory. 77 (skipped) when the
# build has no colcon install beside it.
set -euo pipefail
setup="$1/install/setup.bash"
[ -f "$setup" ] || exit 77
cd /tmp
env -i HOME=/tmp PATH=/usr/bin:/bin bash -c "source '$setup' && python3 -c '
import snake_dc
c = snake_dc.Controller(parameters={\"friction_calibration\": \"none\"})
print(c.module_count, snake_dc.__file__)
assert c.module_count == 16 and snake_dc.__file__.startswith(\"$1/install/\")
'"
