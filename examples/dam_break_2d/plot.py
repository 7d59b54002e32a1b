#!/usr/bin/python3
"""Dam break: snapshots coloured by pressure and the surge front against time.

Usage: /usr/bin/python3 plot.py [OUT_DIR] [PNG]   (defaults: dam_break_2d_out, dam_break_2d.png)
The front is the largest x of a fluid particle (touching the floor), scaled as PySPH's example:
Z/L against T = t √(2g/L), L = 1 m the column width, with the measurements of Koshizuka and
Oka (1996, Nucl. Sci. Eng. 123) for comparison.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import nautout  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out_dir = sys.argv[1] if len(sys.argv) > 1 else "dam_break_2d_out"
png = sys.argv[2] if len(sys.argv) > 2 else "dam_break_2d.png"
L, g = 1.0, 9.81
# Koshizuka & Oka (1996): T = t sqrt(2g/L), Z/L
ko = np.array([[0.0, 1.000], [0.381, 1.111], [0.769, 1.252], [1.153, 1.505], [1.537, 1.892],
               [1.935, 2.241], [2.323, 2.615], [2.719, 3.003], [3.096, 3.624]])

paths = nautout.files(out_dir)
t, front = [], []
for p in paths:
    s = nautout.read(p)
    fluid = s.gid == 0
    low = fluid & (s.points[:, 1] < 0.2)
    t.append(s.time)
    front.append(s.points[low, 0].max() if low.any() else np.nan)
t, front = np.array(t), np.array(front)
T = t * np.sqrt(2 * g / L)
print(" T=t*sqrt(2g/L)   front Z/L")
for x in (0.5, 1.0, 1.5, 2.0, 2.5, 3.0):
    k = int(np.argmin(np.abs(T - x)))
    print(f"  {T[k]:6.3f}          {front[k] / L:6.3f}")

fig = plt.figure(figsize=(14, 8))
for k, x in enumerate((0.0, 0.4, 0.8, 1.6)):
    s = nautout.read(paths[int(np.argmin(np.abs(t - x)))])
    ax = fig.add_subplot(2, 3, k + 1 if k < 2 else k + 2)
    fl = s.gid == 0
    ax.plot(s.points[~fl, 0], s.points[~fl, 1], "k.", ms=0.5)
    sc = ax.scatter(s.points[fl, 0], s.points[fl, 1], c=s.fields["p"][fl] / 1e3, s=1, cmap="viridis",
                    vmin=0, vmax=25)
    ax.set_aspect("equal")
    ax.set_xlim(-0.1, 4.15)
    ax.set_ylim(-0.1, 3.0)
    ax.set_title(f"t = {s.time:.2f} s")
fig.colorbar(sc, ax=fig.axes[:4], shrink=0.6, label="p [kPa]")
ax = fig.add_subplot(1, 3, 3)
ax.plot(T, front / L, label="this case")
ax.plot(ko[:, 0], ko[:, 1], "o", label="Koshizuka & Oka (1996)")
ax.set_xlim(0, 0.7 * np.sqrt(2 * g / L))
ax.set_ylim(0, 4.5)
ax.set_xlabel("T = t √(2g/L)")
ax.set_ylabel("Z/L (surge front)")
ax.grid(alpha=0.3)
ax.legend(loc="upper left")
fig.savefig(png, dpi=120)
print("wrote", png)
