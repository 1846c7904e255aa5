#!/usr/bin/python3
"""What the Python binding costs (docs/performance.md, "From Python"): in one run, a controller
step and a simulator control period through the module against the same calls in C++
(loop_pieces), each call timed alone (median and p99); and one in-process trial from Python
(Experiment.run_trial, the harness's C++ loop; and snake_dc.closed_loop, the loop written in
Python) against snake_experiment's, medians of --repeats.

    PYTHONPATH=build/snake_dc/python benchmarks/python_binding.py build/snake_dc/bin
"""
import argparse
import csv
import os
import statistics
import subprocess
import tempfile
import time

import numpy as np

import snake_dc


def percentile(values, q):
    values = sorted(values)
    return values[int(q * (len(values) - 1))]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bin", help="the folder of snake_experiment and loop_pieces")
    parser.add_argument("--steps", type=int, default=200000)
    parser.add_argument("--periods", type=int, default=4000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--duration", type=float, default=20.0, help="s of sim time per trial")
    args = parser.parse_args()

    cpp = {}
    out = subprocess.run([os.path.join(args.bin, "loop_pieces"), str(args.steps), str(args.periods)],
                         check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        name, median, p99 = line.split()
        cpp[name] = (float(median), float(p99))

    controller = snake_dc.Controller(parameters={"strategy": "ds", "friction_calibration": "none"})
    q, tau = np.zeros(16), np.zeros(16)
    ns = []
    clock = time.perf_counter_ns
    for k in range(args.steps):
        tau[:] = 0.3 * np.sin(0.01 * k + 0.7 * np.arange(16))
        t0 = clock()
        controller.step(0.005 * k, q, tau)
        ns.append(clock() - t0)
    py = {"controller_step": (statistics.median(ns), percentile(ns, 0.99))}

    simulator = snake_dc.Simulator()
    ns = []
    for k in range(args.periods):
        simulator.joint_state()
        simulator.command(np.full(16, 0.3 * np.sin(0.01 * k)))
        t0 = clock()
        simulator.advance()
        ns.append(clock() - t0)
    py["simulator_advance"] = (statistics.median(ns), percentile(ns, 0.99))

    print(f"{'call':<20} {'C++ median':>11} {'C++ p99':>9} {'Python median':>14} {'Python p99':>11}  [ns]")
    for name in ("controller_step", "simulator_advance"):
        print(f"{name:<20} {cpp[name][0]:>11.0f} {cpp[name][1]:>9.0f} {py[name][0]:>14.0f} {py[name][1]:>11.0f}")

    experiment_file = "experiments/peg_array.yaml"
    options = {"poses": 1, "trials": 1, "strategies": "ds", "duration": args.duration}
    walls = {"snake_experiment": [], "Experiment.run_trial": [], "closed_loop (Python)": []}
    with tempfile.TemporaryDirectory() as tmp:
        experiment = snake_dc.Experiment(experiment_file, calibration_dir=tmp, options=options)
        for r in range(args.repeats):
            folder = os.path.join(tmp, f"study{r}")
            subprocess.run([os.path.join(args.bin, "snake_experiment"), experiment_file, "--poses", "1", "--trials",
                            "1", "--strategies", "ds", "--duration", str(args.duration), "--jobs", "1",
                            "--no-plots", "--dir", folder], check=True, capture_output=True)
            with open(os.path.join(folder, "timing.csv")) as f:
                walls["snake_experiment"].append(float(next(csv.DictReader(f))["wall_seconds"]))
            walls["Experiment.run_trial"].append(experiment.run_trial(0)["wall_seconds"])
            _, sim_files, sim_overrides = experiment.node_parameters(0, "snake_sim")
            _, hal_files, hal_overrides = experiment.node_parameters(0, "snake_hal")
            _, ctl_files, ctl_overrides = experiment.node_parameters(0, "snake_controller")
            t0 = time.perf_counter()
            simulator = snake_dc.Simulator(files=sim_files, overrides=sim_overrides, hal_files=hal_files,
                                           hal_overrides=hal_overrides)
            controller = snake_dc.Controller(files=ctl_files, overrides=ctl_overrides)
            snake_dc.closed_loop(simulator, controller, experiment.duration, experiment.sample_period)
            walls["closed_loop (Python)"].append(time.perf_counter() - t0)
    base = statistics.median(walls["snake_experiment"])
    print(f"\ntrial of {args.duration:.0f} s (peg array, ds), wall s, median of {args.repeats}:")
    for name, values in walls.items():
        m = statistics.median(values)
        print(f"  {name:<22} {m:7.3f}  ({100 * (m / base - 1):+.1f} % against snake_experiment)")


if __name__ == "__main__":
    main()
