#!/usr/bin/env python3
"""The gait library's signature motions and teleop's speed and turning, measured in the 3D
simulator (experiments/gaits_flat.yaml: open ground with the outdoor skin, NC, both planes, 10 s;
the peg rows on the skin peg field, worlds/experiment_peg_array_3d.yaml, 3 poses x 20 s).
Prints the tables of docs/gaits.md.

usage: tools/studies/gait_signatures.py [gaits|speed|turning|all]
Reads install/ (./run build first). About 1 min on 2 cores.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
EXE = os.path.join(ROOT, "install", "bin", "snake_experiment")
SHARE = os.path.join(ROOT, "install", "share", "snake_dc", "config")
PEGS = "sim:world_file:=worlds/experiment_peg_array_3d.yaml"


def run(params, extra=()):
    """Trials of experiments/gaits_flat.yaml with `params` overrides: (trial rows, trajectories)."""
    out = tempfile.mkdtemp(prefix="gait_signatures_")
    argv = [EXE, "experiments/gaits_flat.yaml", "--no-plots", "--dir", out, *extra]
    for p in params:
        argv += ["-p", p]
    subprocess.run(argv, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=SHARE)
    rows = list(csv.DictReader(open(os.path.join(out, "trials.csv"))))
    tracks = []
    for r in rows:
        name = "nc_p%s_t%s.csv" % (r["pose"], r["trial"])
        tracks.append(list(csv.DictReader(open(os.path.join(out, "trajectories", name)))))
    return rows, tracks


def along_across(row, track):
    h = float(row["start_heading"])
    dx = float(track[-1]["cx"]) - float(track[0]["cx"])
    dy = float(track[-1]["cy"]) - float(track[0]["cy"])
    return dx * math.cos(h) + dy * math.sin(h), -dx * math.sin(h) + dy * math.cos(h)


def gaits():
    library = yaml.safe_load(open(os.path.join(ROOT, "config", "gaits", "sea_snake.yaml")))["gaits"]
    print("| gait | along [m] | across [m] | heading [rad] | roll travel [rad] | peak roll [rad] | lifted [s] |")
    print("|---|---|---|---|---|---|---|")
    for name in library:
        rows, tracks = run(["controller:gait:=" + name])
        a, c = along_across(rows[0], tracks[0])
        r = rows[0]
        print("| %s | %+.3f | %+.3f | %+.2f | %+.2f | %.2f | %.1f |" % (
            name, a, c, float(r["heading_change"]), float(r["roll_travel"]), float(r["roll_peak"]),
            float(r["lift_time"])))


def speed():
    print("| linear.x [m/s] | omega [rad/s] | open ground [cm/s] | peg field [cm/s, 3 poses] |")
    print("|---|---|---|---|")
    for fraction in (0.25, 0.5, 0.75, 1.0):
        omega = 1.5 * fraction
        p = ["controller:gait:=''", "controller:lateral.temporal_frequency:=%g" % omega]
        flat, _ = run(p)
        pegs, _ = run(p + [PEGS], ["--poses", "3", "--duration", "20"])
        print("| %.4f | %.3f | %.2f | %s |" % (0.05 * fraction, omega, 100 * float(flat[0]["mean_velocity"]),
                                              ", ".join("%.2f" % (100 * float(r["mean_velocity"])) for r in pegs)))


def turning():
    print("| angular.z [rad/s] | offset [rad] | open ground: turn rate [rad/s], radius [m] | peg field: turn rate, radius (3 poses) |")
    print("|---|---|---|---|")
    for offset in (0.05, 0.1, 0.15, 0.2, 0.25, 0.3):
        p = ["controller:gait:=''", "controller:lateral.offset:=%g" % offset]
        cells = []
        for extra, params, seconds in (((), p, 10.0), (("--poses", "3", "--duration", "20"), p + [PEGS], 20.0)):
            rows, _ = run(params, extra)
            cells.append(", ".join("%+.3f, %.2f" % (float(r["heading_change"]) / seconds,
                                                    float(r["path_length"]) / max(1e-9, abs(float(r["heading_change"]))))
                                   for r in rows))
        print("| %+.3f | %.2f | %s | %s |" % (-0.5 * offset / 0.3, offset, cells[0], cells[1]))


if __name__ == "__main__":
    what = sys.argv[1] if len(sys.argv) > 1 else "all"
    for name, f in (("gaits", gaits), ("speed", speed), ("turning", turning)):
        if what in (name, "all"):
            f()
            print()
