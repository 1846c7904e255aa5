#!/usr/bin/python3
"""The paper's Fig. 6 comparison on a few seeds, from Python: each strategy's mean velocity
through the peg array, the trials run in-process by snake_experiment's own harness (the
open-ground friction calibration first, as snake_experiment does), plotted with matplotlib.

    source install/setup.bash
    python3 examples/python/fig6_from_python.py --poses 3 --duration 30 --output fig6_python.png
"""
import argparse
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import snake_dc  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--experiment", default="experiments/peg_array.yaml")
    parser.add_argument("--strategies", default="nc,pdc,ndc,ds")
    parser.add_argument("--poses", type=int, default=3)
    parser.add_argument("--duration", type=float, default=30.0, help="s of sim time per trial")
    parser.add_argument("--output", default="fig6_python.png")
    args = parser.parse_args()
    options = {"poses": args.poses, "trials": 1, "strategies": args.strategies, "duration": args.duration}
    with tempfile.TemporaryDirectory() as calibration:
        experiment = snake_dc.Experiment(args.experiment, calibration_dir=calibration, options=options)
        velocities = {}
        for trial in experiment.plan():
            result = experiment.run_trial(trial["index"])  # the GIL is released while it runs
            velocities.setdefault(trial["strategy"], []).append(100.0 * result["mean_velocity"])
            print(f'{trial["strategy"]:>6} pose {trial["pose"]}: {velocities[trial["strategy"]][-1]:.2f} cm/s')
    names = list(velocities)
    means = [np.mean(velocities[n]) for n in names]
    spread = [np.std(velocities[n]) for n in names]
    plt.figure(figsize=(5, 3.5))
    plt.bar(names, means, yerr=spread, capsize=4, color=["#3c5aaa", "#28a03c", "#d23228", "#888888"][: len(names)])
    plt.ylabel("mean velocity [cm/s]")
    plt.title(f"{args.experiment}: {args.poses} poses x {args.duration:.0f} s")
    plt.tight_layout()
    plt.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
