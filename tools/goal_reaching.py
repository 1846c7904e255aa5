#!/usr/bin/env python3
"""The goal-reaching study's table and figure (docs/goal_reaching.md) from snake_experiment study
folders of experiments with a `goal:` (config/experiments/goal_*.yaml): per terrain and strategy,
how often the Traverse goal ended within the tolerance of the target by the true chassis
("success"), how often the true chassis passed within it at some time ("passed within"), how
often the odometry said reached, the true distance left, the time to goal and
the path's length over the straight distance, for the successes.

usage: tools/goal_reaching.py [--tolerance M] [--figure FILE.png] LABEL=STUDY_DIR ...
"""
import argparse
import csv
import os
import statistics
import sys

ORDER = ["nc", "pdc", "ndc", "ds", "ds_pdc"]


def load(folder):
    rows = list(csv.DictReader(open(os.path.join(folder, "trials.csv"))))
    bad = [r for r in rows if r["error"] not in ("", '""')]
    if bad:
        sys.exit("%s: %d trials failed, e.g. %s" % (folder, len(bad), bad[0]["error"]))
    return rows


def summarize(rows, tolerance):
    out = {}
    for strategy in ORDER:
        trials = [r for r in rows if r["strategy"] == strategy]
        if not trials:
            continue
        f = lambda r, k: float(r[k])
        success = [r for r in trials if f(r, "goal_true_remaining") <= tolerance]
        med = lambda xs: statistics.median(xs) if xs else float("nan")
        out[strategy] = {
            "n": len(trials),
            "success": len(success),
            "passed": sum(f(r, "goal_true_closest") <= tolerance for r in trials),
            "odometry_reached": sum(r["goal_outcome"] == "reached" for r in trials),
            "jammed": sum(r["goal_outcome"] == "jammed" for r in trials),
            "timed_out": sum(r["goal_outcome"] == "timed_out" for r in trials),
            "remaining": med([f(r, "goal_true_remaining") for r in trials]),
            "closest": med([f(r, "goal_true_closest") for r in trials]),
            "time": med([f(r, "goal_time") for r in success]),
            "path_ratio": med([f(r, "goal_true_path") / max(f(r, "goal_distance") - tolerance, 1e-9) for r in success]),
        }
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--tolerance", type=float, default=0.15, help="m: the goals' tolerance (the experiment file's)")
    ap.add_argument("--figure", help="write a bar figure of the success rates and times")
    ap.add_argument("studies", nargs="+", metavar="LABEL=DIR")
    a = ap.parse_args()
    tables = []
    print("| terrain | strategy | trials | success (true) | passed within (true) | reached (odometry) | jammed | timed out | "
          "true distance left, median [m] | closest, median [m] | time to goal, median [s] | path / straight |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for item in a.studies:
        label, _, folder = item.partition("=")
        s = summarize(load(folder), a.tolerance)
        tables.append((label, s))
        for strategy, v in s.items():
            print("| %s | %s | %d | %d (%.0f %%) | %d | %d | %d | %d | %.2f | %.2f | %.1f | %.2f |" % (
                label, strategy, v["n"], v["success"], 100.0 * v["success"] / v["n"], v["passed"], v["odometry_reached"],
                v["jammed"], v["timed_out"], v["remaining"], v["closest"], v["time"], v["path_ratio"]))
    if a.figure:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
        present = [n for n in ORDER if any(n in t for _, t in tables)]
        width = 0.8 / max(1, len(tables))
        for k, (label, s) in enumerate(tables):
            names = [n for n in present if n in s]
            xs = [present.index(n) + k * width for n in names]
            axes[0].bar(xs, [100.0 * s[n]["success"] / s[n]["n"] for n in names], width, label=label)
            axes[1].bar(xs, [100.0 * s[n]["passed"] / s[n]["n"] for n in names], width, label=label)
        for ax, title in zip(axes, ["ended within tolerance of the goal (true chassis) [%]",
                                    "passed within tolerance at some time (true chassis) [%]"]):
            ax.set_xticks([i + 0.4 - width / 2 for i in range(len(present))])
            ax.set_xticklabels(present)
            ax.set_ylim(0, 100)
            ax.set_title(title, fontsize=10)
        axes[0].legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.figure, dpi=120)
        print("wrote", a.figure)


if __name__ == "__main__":
    main()
