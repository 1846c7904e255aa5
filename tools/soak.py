#!/usr/bin/env python3
"""Soak: a long lockstep run through DDS (snake_launch, one process per component) with the
resident memory, open file descriptors and threads of every process sampled from /proc.

  tools/soak.py [--duration 3600] [--period 2] [--launch FILE] [--snake-launch EXE] [--output DIR]

Prints, per process, the values after the warm-up (the first 10 % of the wall time: discovery,
first allocations) and at the end, and the largest growth after the warm-up; writes every sample
to DIR/soak.csv. Exit 1 when a bound is exceeded: resident memory may grow by at most
--rss-bound MiB after the warm-up (default 8), descriptors and threads by at most 2.
A benchmark-style tool, not a test: an hour of sim time takes ~7 min of wall time here.
"""
import argparse
import csv
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def sample(pid):
    """(rss_kib, threads, fds) of a live process, or None."""
    try:
        rss = threads = None
        with open(f"/proc/{pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    rss = int(line.split()[1])
                elif line.startswith("Threads:"):
                    threads = int(line.split()[1])
        fds = len(os.listdir(f"/proc/{pid}/fd"))
        return rss, threads, fds
    except (FileNotFoundError, ProcessLookupError, PermissionError):
        return None


def children(pid):
    """Direct children of `pid`: {pid: executable name}."""
    out = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open(f"/proc/{entry}/stat") as f:
                text = f.read()
            fields = text[text.rfind(")") + 2:].split()
            if int(fields[1]) == pid:
                out[int(entry)] = text[text.find("(") + 1:text.rfind(")")]
        except (FileNotFoundError, ProcessLookupError):
            pass
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--duration", type=float, default=3600.0, help="s of sim time")
    parser.add_argument("--period", type=float, default=2.0, help="s of wall time between samples")
    parser.add_argument("--launch", default=os.path.join(HERE, "..", "config", "launch", "peg_array_demo.yaml"))
    parser.add_argument("--snake-launch", default=os.path.join(HERE, "..", "build", "snake_dc", "bin", "snake_launch"))
    parser.add_argument("--output", default=os.path.join(HERE, "..", "runs", "soak"))
    parser.add_argument("--rss-bound", type=float, default=8.0, help="MiB of growth allowed after the warm-up")
    args = parser.parse_args()

    os.makedirs(args.output, exist_ok=True)
    launch = subprocess.Popen([args.snake_launch, args.launch, "--duration", str(args.duration), "--no-plots",
                               "--output", args.output], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    start = time.monotonic()
    rows = []  # (t, name, rss_kib, threads, fds)
    names = {}
    while launch.poll() is None:
        now = time.monotonic() - start
        procs = {launch.pid: "snake_launch", **children(launch.pid)}
        for pid, name in procs.items():
            s = sample(pid)
            if s and s[0] is not None:
                names[pid] = name
                rows.append((now, f"{name}[{pid}]", *s))
        time.sleep(args.period)
    wall = time.monotonic() - start
    err = launch.stderr.read()
    if launch.returncode != 0:
        print(f"soak: snake_launch exited {launch.returncode}:\n{err}", file=sys.stderr)
        return 1

    with open(os.path.join(args.output, "soak.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["wall_s", "process", "rss_kib", "threads", "fds"])
        w.writerows(rows)

    warm = 0.1 * wall
    ok = True
    print(f"soak: {args.duration:.0f} s of sim time in {wall:.0f} s of wall time, {len(rows)} samples "
          f"every {args.period} s; after the warm-up ({warm:.0f} s):")
    print(f"  {'process':28} {'RSS MiB warm->end (max growth)':34} {'threads':12} {'fds':12}")
    for proc in sorted({r[1] for r in rows}):
        mine = [r for r in rows if r[1] == proc and r[0] >= warm]
        if len(mine) < 2:
            continue
        base = mine[0]
        rss_growth = (max(r[2] for r in mine) - base[2]) / 1024.0
        thr = (min(r[3] for r in mine), max(r[3] for r in mine))
        fds = (min(r[4] for r in mine), max(r[4] for r in mine))
        bad = rss_growth > args.rss_bound or thr[1] - base[3] > 2 or fds[1] - base[4] > 2
        ok &= not bad
        print(f"  {proc:28} {base[2] / 1024:7.1f} -> {mine[-1][2] / 1024:7.1f} ({rss_growth:+6.2f})          "
              f"{thr[0]:4d}..{thr[1]:<4d}   {fds[0]:4d}..{fds[1]:<4d} {'OVER BOUND' if bad else ''}")
    print(f"soak: {'within' if ok else 'OUTSIDE'} the bounds (RSS +{args.rss_bound} MiB, threads and fds +2); "
          f"samples in {os.path.join(args.output, 'soak.csv')}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
