#!/usr/bin/python3
"""Cahn–Hilliard on a sphere: phase snapshots, and the mean |c| and the interface length against
time.

The interface length is measured by counting the pairs of points closer than rho = 2 dx whose c
have opposite signs: a line of length l on a surface with n points per unit area is crossed by
n² l (2/3) rho³ such pairs (the mean area of the circular caps beyond it), so
l = pairs / (n² (2/3) rho³), n = 1/dx².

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

dx = 0.0675
rho = 2 * dx
pts = snaps[0].points
order0 = np.argsort(snaps[0].fields["id"])
d2 = ((pts[:, None, :] - pts[None, :, :]) ** 2).sum(axis=2)
near_i, near_j = np.nonzero(np.triu(d2 < rho * rho, k=1))   # the points do not move
ids_i, ids_j = snaps[0].fields["id"][near_i], snaps[0].fields["id"][near_j]


def interface_length(s):
    c_by_id = np.empty(len(s.fields["c"]))
    c_by_id[s.fields["id"].astype(int)] = s.fields["c"]
    crossing = np.count_nonzero(np.sign(c_by_id[ids_i.astype(int)]) != np.sign(c_by_id[ids_j.astype(int)]))
    return crossing / ((1 / dx**2) ** 2 * (2 / 3) * rho**3)


length = np.array([interface_length(s) for s in snaps])
for s, m, ell in zip(snaps, mean_abs, length):
    print(f"t = {s.time:8.3f} s   mean |c| = {m:.4f}   interface {ell:6.1f} m   "
          f"c in [{s.fields['c'].min():+.3f}, {s.fields['c'].max():+.3f}]")

targets = [0, 5, 30, t[-1]]
picks = [int(np.argmin(np.abs(t - x))) for x in targets]
fig = plt.figure(figsize=(14, 7.5))
for k, p in enumerate(picks):
    ax = fig.add_subplot(2, 4, k + 1)
    s = snaps[p]
    front = s.points[:, 0] > 0                   # the hemisphere facing a viewer on the +x axis
    order = np.argsort(s.points[front, 0])       # nearer points drawn last
    y, z, c = s.points[front, 1][order], s.points[front, 2][order], s.fields["c"][front][order]
    sc = ax.scatter(y, z, c=c, cmap="RdBu_r", vmin=-1, vmax=1, s=5, linewidths=0)
    ax.set_aspect("equal")
    ax.set_axis_off()
    ax.set_title(f"t = {s.time:.1f} s")
fig.colorbar(sc, ax=fig.axes, shrink=0.45, location="right", label="c")
ax = fig.add_subplot(2, 1, 2)
ax.plot(t, mean_abs, "o-", ms=3, color="tab:blue")
ax.set_xlabel("t [s]")
ax.set_ylabel("mean |c|", color="tab:blue")
ax.set_title("Separation (mean |c| → 1) and coarsening (interface length falls)")
ax.grid(alpha=0.3)
ax2 = ax.twinx()
ax2.plot(t[1:], length[1:], "s-", ms=3, color="tab:red")
ax2.set_ylabel("interface length [m]", color="tab:red")
fig.savefig(png, dpi=90, bbox_inches="tight")
try:  # a 256-colour palette keeps the many coloured dots under ~200 KB
    from PIL import Image
    Image.open(png).convert("RGB").quantize(colors=256).save(png, optimize=True)
except ImportError:
    pass
print("wrote", png)
