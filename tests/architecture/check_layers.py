#!/usr/bin/env python3
"""The layering of docs/architecture.md, read from the targets' link dependencies: configures the
project into a scratch folder with `cmake --graphviz` (CMake's own dependency graph) and checks
that the HAL and the simulator sit side by side above the modules' contract with no edge between
them, that each component (controller, HAL, simulator) stands on its core and not the reverse,
that the runtime knows no component, and that the pure layers link nothing of the middleware.
  check_layers.py SOURCE_DIR SCRATCH_DIR"""
import re
import shutil
import subprocess
import sys

src, scratch = sys.argv[1], sys.argv[2]
shutil.rmtree(scratch, ignore_errors=True)
dot = f"{scratch}/targets.dot"
subprocess.run(["cmake", "-S", src, "-B", scratch, f"--graphviz={dot}", "-DBUILD_TESTING=OFF",
                "-DSNAKE_DC_BUILD_BENCHMARKS=OFF"], check=True, stdout=subprocess.DEVNULL)

names, edges = {}, {}
for line in open(dot):
    if m := re.match(r'\s*"(node\d+)" \[ label = "([^"]+)"', line):
        names[m[1]] = m[2].split("\\n")[0]  # "snake_dc_hal\n(snake_dc::hal)"
    elif m := re.match(r'\s*"(node\d+)" -> "(node\d+)"', line):
        edges.setdefault(m[1], set()).add(m[2])
graph = {names[a]: {names[b] for b in bs} for a, bs in edges.items()}


def reaches(target):
    seen, todo = set(), [target]
    while todo:
        for d in graph.get(todo.pop(), ()):
            if d not in seen:
                seen.add(d)
                todo.append(d)
    return seen


hal = {"snake_dc_hal_core", "snake_dc_hal_hebi", "snake_dc_hal", "snake_hal"}
sim = {"snake_dc_sim_core", "snake_dc_sim", "snake_sim"}
middleware = {"fastrtps", "fastcdr", "snake_dc_interfaces", "snake_dc_runtime"}
problems = []
for a in sorted(hal):
    problems += [f"{a} depends on {b} (the HAL must not link the simulator)" for b in sorted(reaches(a) & sim)]
for a in sorted(sim):
    problems += [f"{a} depends on {b} (the simulator must not link the HAL)" for b in sorted(reaches(a) & hal)]
for a in ("snake_dc_hal_core", "snake_dc_sim_core"):
    if "snake_dc_modules" not in reaches(a):
        problems.append(f"{a} does not stand on snake_dc_modules")
for a in ("snake_dc_modules", "snake_dc_controller_core", "snake_dc_hal_core", "snake_dc_sim_core", "snake_dc_yaml", "snake_dc_security",
          "snake_dc_geometry", "snake_dc_robot_model"):
    if a not in graph and a not in names.values():
        problems.append(f"{a} is not a target")
    problems += [f"{a} (a pure layer) depends on {b}" for b in sorted(reaches(a) & middleware)]
# Each component stands on its pure core (controller, hal, sim: <dir>/core and <dir>/component),
# never the other way; the runtime, the framework every component stands on, knows none of them.
components = {"snake_dc_controller": "snake_dc_controller_core", "snake_dc_hal": "snake_dc_hal_core",
              "snake_dc_sim": "snake_dc_sim_core"}
for component, core in components.items():
    if core not in reaches(component):
        problems.append(f"{component} does not stand on {core}")
    for c in components:
        if c in reaches(core):
            problems.append(f"{core} (a core) depends on the component {c}")
    if component in reaches("snake_dc_runtime") or core in reaches("snake_dc_runtime"):
        problems.append(f"snake_dc_runtime depends on {component} or {core}")
for p in problems:
    print("layering:", p)
print(f"layering: {len(graph)} targets read, {len(problems)} problems")
sys.exit(1 if problems else 0)
