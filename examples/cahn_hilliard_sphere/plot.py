#!/usr/bin/python3
"""Cahn–Hilliard on a sphere: phase snapshots and the mean |c| against time.

Usage: /usr/bin/python3 plot.py [OUT_DIR] [PNG]  (defaults: cahn_hilliard_sphere_out, cahn_hilliard_sphere.png)
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import nautout  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out_dir = sys.argv[1] if len(sys.argv) > 1 else "cahn_hilliard_sphere_out"
png = sys.argv[2] if len(sys.argv) > 2 else "cahn_hilliard_sphere.png"

snaps = nautout.series(out_dir)
t = np.array([s.time for s in snaps])
mean_abs = np.array([np.abs(s.fields["c"]).mean() for s in snaps])
for s, m in zip(snaps, mean_abs):
    print(f"t = {s.time:8.3f} s   mean |c| = {m:.4f}   c in [{s.fields['c'].min():+.3f}, {s.fields['c'].max():+.3f}]")

targets = [0, 5, 30, t[-1]]
picks = [int(np.argmin(np.abs(t - x))) for x in targets]
fig = plt.figure(figsize=(14, 7.5))
for k, p in enumerate(picks):
    ax = fig.add_subplot(2, 4, k + 1)
    s = snaps[p]
    front = s.points[:, 0] > 0                   # the hemisphere facing a viewer on the +x axis
    order = np.argsort(s.points[front, 0])       # nearer points drawn last
    y, z, c = s.points[front, 1][order], s.points[front, 2][order], s.fields["c"][front][order]
    sc = ax.scatter(y, z, c=c, cmap="RdBu_r", vmin=-1, vmax=1, s=7)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title(f"t = {s.time:.1f} s")
fig.colorbar(sc, ax=fig.axes, shrink=0.45, location="right", label="c")
ax = fig.add_subplot(2, 1, 2)
ax.plot(t, mean_abs, "o-", ms=3)
ax.set_xlabel("t [s]")
ax.set_ylabel("mean |c|")
ax.set_title("Separation: mean |c| → 1 as the phases form")
ax.grid(alpha=0.3)
fig.savefig(png, dpi=130)
print("wrote", png)
