#!/usr/bin/python3
"""Mean |c| of the built case over many random initial fields (--seed 0 … N-1).

Runs the case executable once per seed to 150 s and, restarted from there, on to --end-time T
(default 240 s), with binary VTK output in a scratch folder. Prints for each seed mean |c| at 150 s
(the paper's end) and when it passes 0.8 (interpolated between outputs); then, at 150 s and at
the end, the mean, standard deviation, standard error and range over the seeds, and how many are
above 0.8.

Usage: /usr/bin/python3 seeds.py EXE N [--first F] [--end-time T] [--jobs J]
(EXE is the executable built by `nautc cahn_hilliard_sphere.ntl -o EXE`; run it from this folder,
which holds points.xyz.)
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import nautout  # noqa: E402


def run_seed(exe, seed, end_time, scratch):
    """Runs to the paper's end, 150 s, then restarts from there on to end_time (in the same
    folder), so that 150 s is an output time. Returns the folder."""
    out = os.path.join(scratch, f"seed{seed}")
    common = ["--out", out, "--format", "vtk-binary", "--threads", "1", "--quiet"]
    subprocess.run([exe, "--seed", str(seed), *common], check=True, stdout=subprocess.DEVNULL)
    if end_time > 150.0:
        last = nautout.files(out)[-1]
        subprocess.run([exe, "--restart", last, "--end-time", str(end_time), *common],
                       check=True, stdout=subprocess.DEVNULL)
    return out


def measure(out):
    """[(time, mean |c|)] over the outputs in the folder, from 150 s on."""
    rows = []
    for path in nautout.files(out):
        snap = nautout.read(path)
        if snap.time >= 150.0 - 1e-6:
            rows.append((snap.time, float(np.mean(np.abs(snap.fields["c"])))))
    shutil.rmtree(out)
    return rows


def crossing(rows, level=0.8):
    """The time at which mean |c| first exceeds level, interpolated linearly between outputs."""
    for (t0, m0), (t1, m1) in zip(rows, rows[1:]):
        if m0 <= level < m1:
            return t0 + (t1 - t0) * (level - m0) / (m1 - m0)
    return 150.0 if rows and rows[0][1] > level else float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("exe")
    parser.add_argument("n", type=int)
    parser.add_argument("--first", type=int, default=0)
    parser.add_argument("--end-time", type=float, default=240.0)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    args = parser.parse_args()
    exe = os.path.abspath(args.exe)
    with tempfile.TemporaryDirectory() as scratch, ThreadPoolExecutor(args.jobs) as pool:
        seeds = list(range(args.first, args.first + args.n))
        outs = pool.map(lambda s: run_seed(exe, s, args.end_time, scratch), seeds)
        series = [measure(out) for out in outs]  # after the runs: vtk's import is not thread-safe
    for seed, rows in zip(seeds, series):
        t = crossing(rows)
        when = "already at 150 s" if t == 150.0 else f"from t = {t:.0f} s"
        print(f"seed {seed:4d}: mean |c| at 150 s {rows[0][1]:.4f}, above 0.8 {when}")
    print(f"over {len(seeds)} seeds (mean ± standard deviation, standard error):")
    for label, pick in (("150 s", 0), (f"{args.end_time:g} s", -1)):  # the output times between
        m = np.array([rows[pick][1] for rows in series])             # differ from seed to seed
        print(f"  at {label}: mean |c| = {m.mean():.4f} ± {m.std(ddof=1):.4f} "
              f"({m.std(ddof=1) / np.sqrt(len(m)):.4f}), range {m.min():.4f}–{m.max():.4f}, "
              f"above 0.8 for {int((m > 0.8).sum())}")
    t = np.array([crossing(rows) for rows in series])
    done = t[~np.isnan(t)]
    if len(done):
        print(f"  mean |c| passes 0.8 at t = {np.median(done):.0f} s (median; range "
              f"{done.min():.0f}–{done.max():.0f} s); {len(t) - len(done)} seeds not by "
              f"{args.end_time:g} s")


if __name__ == "__main__":
    main()
