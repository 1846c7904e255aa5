#!/usr/bin/env python3
"""The odometry's drift against ground truth, per gait on open ground and per terrain and strategy
(docs/performance.md "Odometry"). Runs snake_experiment in-process (each trial's odom_* columns:
the controller's BodyOdometry from what the HAL reports, against the true virtual chassis) and
prints one table row per gait or terrain: travel, position error (m, % of travel, m per minute),
heading error (deg, deg per minute), median and worst over the trials, and the pose filter's
covariance: the share of once-a-second samples whose true position lay inside the estimate's
2-sigma ellipse (all trials pooled) and the position sigma at the end (median).
--compare runs every field twice, the second time with the overrides given to --compare;
--compare-fixes PERIOD SIGMA gives that second run position fixes of the true chassis (a sensor
the robot does not have: snake_experiment --position-fixes).

usage: tools/odometry_drift.py [--bin DIR] [--seconds S] [--poses N] [--pose-seed K] [--fields LIST]
                               [-p NODE:key:=v ...] [--compare NODE:key:=v ...] [--compare-fixes PERIOD SIGMA]
"""
import argparse
import csv
import math
import os
import statistics
import subprocess
import sys
import tempfile

GAITS = ["paper_undulation", "lateral_undulation", "linear_progression", "sidewinding", "differential_turning",
         "rolling"]
TERRAINS = [("peg board 3D", "experiments/peg_array.yaml"), ("peg board 3D, skin", "experiments/peg_array_skin.yaml"),
            ("rock pile", "experiments/rock_pile.yaml")]


def run(binary, experiment, args, out):
    cmd = [binary, experiment, "--no-plots", "--dir", out] + args
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        sys.exit("failed: %s\n%s" % (" ".join(cmd), done.stdout[-2000:]))
    return list(csv.DictReader(open(os.path.join(out, "trials.csv"))))


def row(label, trials, seconds):
    travel = [float(t["odom_travel"]) for t in trials]
    position = [float(t["odom_position_error"]) for t in trials]
    heading = [abs(math.degrees(float(t["odom_heading_error"]))) for t in trials]
    share = [p / max(d, 1e-9) * 100 for p, d in zip(position, travel)]
    coverage = [float(t["odom_coverage"]) for t in trials]
    sigma = [float(t["odom_sigma"]) for t in trials]
    minutes = seconds / 60.0
    med = statistics.median
    print("| %s | %d | %.2f | %.3f (%.3f) | %.0f %% (%.0f %%) | %.3f | %.2f (%.2f) | %.2f | %.0f %% | %.2f |" % (
        label, len(trials), med(travel), med(position), max(position), med(share), max(share), med(position) / minutes,
        med(heading), max(heading), med(heading) / minutes, 100 * statistics.mean(coverage), med(sigma)))


def main():
    a = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    a.add_argument("--bin", default="build/snake_dc/bin")
    a.add_argument("--seconds", type=float, default=60.0)
    a.add_argument("--poses", type=int, default=3)
    a.add_argument("--pose-seed", default="911")
    a.add_argument("--strategies", default="nc,pdc,ds")
    a.add_argument("--fields", default="gaits,terrains", help="gaits, terrains or both")
    a.add_argument("-p", action="append", default=[], help="an override for every run (NODE:key:=value)")
    a.add_argument("--compare", nargs="*", default=None, help="overrides of a second run of every field, beside")
    a.add_argument("--compare-fixes", nargs=2, metavar=("PERIOD", "SIGMA"), default=None,
                   help="position fixes every PERIOD s with SIGMA m of noise in the second run")
    o = a.parse_args()
    binary = os.path.join(o.bin, "snake_experiment")
    extra = sum((["-p", p] for p in o.p), [])
    variants = [("", extra)]
    if o.compare is not None or o.compare_fixes is not None:
        compare = o.compare or []
        label = compare + (["fixes every %s s, sigma %s m" % tuple(o.compare_fixes)] if o.compare_fixes else [])
        args = extra + sum((["-p", p] for p in compare), [])
        if o.compare_fixes:
            args += ["--position-fixes"] + o.compare_fixes
        variants.append((" [" + " ".join(label) + "]", args))
    work = tempfile.mkdtemp(prefix="odometry_drift_")
    print("| ground, gait or strategy | trials | travel [m] | position error [m] median (worst) | of travel | "
          "[m/min] | heading error [deg] median (worst) | [deg/min] | inside 2 sigma | sigma at end [m] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    fields = o.fields.split(",")
    if "gaits" in fields:
        for gait in GAITS:
            for k, (suffix, args) in enumerate(variants):
                trials = run(binary, "experiments/gaits_flat.yaml",
                             ["--duration", str(o.seconds), "--poses", str(o.poses), "--pose-seed", o.pose_seed,
                              "-p", "controller:gait:=" + gait] + args, os.path.join(work, "%s_%d" % (gait, k)))
                row("open ground 3D, " + gait + suffix, trials, o.seconds)
    if "terrains" in fields:
        for name, experiment in TERRAINS:
            runs = []
            for k, (suffix, args) in enumerate(variants):
                runs.append(run(binary, experiment,
                                ["--duration", str(o.seconds), "--poses", str(o.poses), "--trials", "1", "--pose-seed",
                                 o.pose_seed, "--strategies", o.strategies, "--calibration-drift", "2"] + args,
                                os.path.join(work, "%s_%d" % (name.replace(" ", "_").replace(",", ""), k))))
            for strategy in o.strategies.split(","):
                for (suffix, _), trials in zip(variants, runs):
                    row("%s, %s%s" % (name, strategy, suffix), [t for t in trials if t["strategy"] == strategy],
                        o.seconds)
    print("\n(folders: %s)" % work)


if __name__ == "__main__":
    main()
