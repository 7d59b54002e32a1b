#!/usr/bin/python3
"""Evacuation: snapshots of the building and the number of people inside against time.

Usage: /usr/bin/python3 plot.py [OUT_DIR] [PNG]   (defaults: evacuation_out, evacuation.png)
Prints the time at which the last person left the building (y < 0).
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

paths = nautout.files(out_dir)
t, inside = [], []
for p in paths:
    s = nautout.read(p)
    people = s.gid == 1
    t.append(s.time)
    inside.append(int(np.sum(s.points[people, 1] > 0)))   # recomputed from positions
t, inside = np.array(t), np.array(inside)
out_time = t[np.argmax(inside == 0)] if np.any(inside == 0) else None
print(f"{len(t)} outputs; people inside at t = 0: {inside[0]}")
for x in (10, 20, 30, 40, 50, 60):
    k = int(np.argmin(np.abs(t - x)))
    print(f"  t = {t[k]:5.1f} s: {inside[k]:3d} inside")
print("complete evacuation at t =", f"{out_time:.1f} s" if out_time is not None else "— (not complete)")

fig = plt.figure(figsize=(14, 8))
shots = [0, 10, 20, 30]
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
ax.step(t, inside, where="post")
ax.set_xlabel("t [s]")
ax.set_ylabel("people inside")
ax.grid(alpha=0.3)
ax.set_title("People in the building")
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote", png)
