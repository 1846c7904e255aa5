#!/usr/bin/env python3
"""The paper's Fig. 6 from a snake_experiment folder: per strategy, one black bar per initial pose
(mean velocity over its trials) and a red bar for the mean over all trials with the standard
deviation as error bar. Writes fig6.png into the folder.
    plot_experiment.py RUN_DIR"""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as f:
        summary = json.load(f)
    strategies = summary["strategies"]
    fig, ax = plt.subplots(figsize=(8, 4))
    width = 0.8 / (summary["poses"] + 1)
    for i, s in enumerate(strategies):
        poses = [100 * v if v is not None else 0 for v in s["pose_mean_velocity"]]
        for k, v in enumerate(poses):
            ax.bar(i + (k - summary["poses"] / 2) * width, v, width * 0.9, color="black",
                   label="per-pose mean" if i == 0 and k == 0 else None)
        ax.bar(i + (summary["poses"] / 2) * width, 100 * s["mean_velocity"], width * 0.9,
               yerr=100 * s["std_velocity"], color="red", capsize=3,
               label="mean of all trials (± std)" if i == 0 else None)
    ax.set_xticks(range(len(strategies)))
    ax.set_xticklabels([s["strategy"].upper() for s in strategies])
    ax.set_ylabel("mean velocity [cm/s]")
    ax.set_title("%s: %d poses x %d trials x %.0f s" % (summary["name"], summary["poses"],
                                                        summary["trials_per_pose"], summary["duration"]))
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "fig6.png"), dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
