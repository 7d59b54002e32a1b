#!/usr/bin/python3
"""Evacuation: snapshots of the building and the number of people inside against time.

Usage: /usr/bin/python3 plot.py [OUT_DIR] [PNG] [PRINTED_DIR]
  (defaults: evacuation_out, evacuation.png, evacuation_printed_out)
Prints the number of people inside every 5 s and the time at which the last person left the
building (y <= 0). When PRINTED_DIR exists (a run of the paper's printed form,
`./evacuation --set as_printed=1 --out evacuation_printed_out`), its count is drawn too.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import nautout  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out_dir = sys.argv[1] if len(sys.argv) > 1 else "evacuation_out"
png = sys.argv[2] if len(sys.argv) > 2 else "evacuation.png"
printed_dir = sys.argv[3] if len(sys.argv) > 3 else "evacuation_printed_out"


def people_inside(paths):
    """(times, people inside), recomputed from the positions of every output."""
    t, inside = [], []
    for p in paths:
        s = nautout.read(p)
        people = s.gid == 1
        t.append(s.time)
        inside.append(int(np.sum(s.points[people, 1] > 0)))
    return np.array(t), np.array(inside)


def report(label, t, inside):
    out_time = t[np.argmax(inside == 0)] if np.any(inside == 0) else None
    print(f"{label}: {len(t)} outputs; people inside at t = 0: {inside[0]}")
    print("  t [s]   " + " ".join(f"{x:4d}" for x in range(0, 65, 5)))
    print("  inside  " + " ".join(f"{inside[int(np.argmin(np.abs(t - x)))]:4d}" for x in range(0, 65, 5)))
    print("  complete evacuation at t =",
          f"{out_time:.1f} s" if out_time is not None else "— (not complete)")


paths = nautout.files(out_dir)
t, inside = people_inside(paths)
report("a = sfm(…)", t, inside)
printed = None
if os.path.isdir(printed_dir):
    printed = people_inside(nautout.files(printed_dir))
    report("as printed, v = sfm(…)", *printed)

fig = plt.figure(figsize=(14, 8))
shots = [0, 6, 12, 18]
for k, x in enumerate(shots):
    s = nautout.read(paths[int(np.argmin(np.abs(t - x)))])
    ax = fig.add_subplot(2, 3, k + 1 if k < 2 else k + 2)
    w = s.gid == 2
    ax.plot(s.points[w, 0], s.points[w, 1], "k.", ms=1)
    ax.scatter(s.points[~w, 0], s.points[~w, 1], s=8, c="tab:red")
    ax.set_xlim(-20, 20)
    ax.set_ylim(-12, 20)
    ax.set_aspect("equal")
    ax.set_title(f"t = {s.time:.0f} s")
ax = fig.add_subplot(1, 3, 3)
ax.step(t, inside, where="post", label="a = sfm(…) (this case)")
if printed is not None:
    ax.step(printed[0], printed[1], where="post", label="v = sfm(…) (as printed)")
ax.axvline(40, color="k", ls=":", label="the paper: slightly over 40 s")
ax.legend()
ax.set_xlabel("t [s]")
ax.set_ylabel("people inside")
ax.grid(alpha=0.3)
ax.set_title("People in the building")
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote", png)
