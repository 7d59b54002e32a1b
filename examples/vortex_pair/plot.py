#!/usr/bin/python3
"""Vortex pair: snapshots of the vortex particles and the pair's travel against theory.

Usage: /usr/bin/python3 plot.py [OUT_DIR] [PNG]   (defaults: vortex_pair_out, vortex_pair.png)
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import nautout  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out_dir = sys.argv[1] if len(sys.argv) > 1 else "vortex_pair_out"
png = sys.argv[2] if len(sys.argv) > 2 else "vortex_pair.png"
U = 1 / (2 * np.pi)

snaps = nautout.series(out_dir)
t = np.array([s.time for s in snaps])
yc = np.array([s.globals["yc"] for s in snaps])
xc = np.array([s.globals["xc"] for s in snaps])
fit = np.polyfit(t[1:], yc[1:], 1)[0]
print(f"speed of the pair: {fit:.5f} m/s (point vortices: {U:.5f} m/s, ratio {fit / U:.4f})")
print(f"separation at the end: {2 * abs(xc[-1]):.4f} m (start 1.0000 m)")

fig = plt.figure(figsize=(13, 5))
for k, x in enumerate((0, 3, 6)):
    s = snaps[int(np.argmin(np.abs(t - x)))]
    ax = fig.add_subplot(1, 4, k + 1)
    w = s.fields["omega"]
    big = np.abs(w) > 1e-3 * np.abs(w).max()
    ax.scatter(s.points[big, 0], s.points[big, 1], c=w[big], cmap="RdBu_r", s=2,
               vmin=-np.abs(w).max(), vmax=np.abs(w).max())
    ax.set_xlim(-1, 1)
    ax.set_ylim(-0.5, 1.5)
    ax.set_aspect("equal")
    ax.set_title(f"t = {s.time:.1f} s")
ax = fig.add_subplot(1, 4, 4)
ax.plot(t, yc, label="centroid of the left vortex")
ax.plot(t, U * t, "--", label="U t, U = Γ/(2πb)")
ax.set_xlabel("t [s]")
ax.set_ylabel("y [m]")
ax.legend()
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote", png)
