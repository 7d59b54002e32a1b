#!/usr/bin/python3
"""Granular column collapse: side views and the runout against time.

Usage: /usr/bin/python3 plot.py [OUT_DIR] [PNG]   (defaults: granular_column_out, granular_column.png)
The runout is the 99th percentile of x + R (a few spheres rolling away from the deposit are
ignored), the height the 99th percentile of z + R.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import nautout  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out_dir = sys.argv[1] if len(sys.argv) > 1 else "granular_column_out"
png = sys.argv[2] if len(sys.argv) > 2 else "granular_column.png"
R = 0.004
L0, H0 = 10 * 2.1 * R, 20 * 2.1 * R

snaps = nautout.series(out_dir)
t = np.array([s.time for s in snaps])
front = np.array([np.percentile(s.points[:, 0], 99) + R for s in snaps])
top = np.array([np.percentile(s.points[:, 2], 99) + R for s in snaps])
Ek = np.array([s.globals["Ek"] for s in snaps])
Er = np.array([s.globals["Er"] for s in snaps])
print(f"{len(snaps[-1].points)} spheres at the end (of {len(snaps[0].points)})")
a = H0 / L0
print(f"aspect ratio a = {a:.2f}; final runout ΔL/L0 = {(front[-1] - L0) / L0:.2f} "
      f"(Lube et al. 2005: ≈ 1.2 a = {1.2 * a:.2f}); final height H/L0 = {top[-1] / L0:.2f}")
print(f"kinetic energy at the end: {Ek[-1]:.3e} J translation, {Er[-1]:.3e} J rotation "
      f"(largest {Ek.max():.3e} J)")
for x in (0.1, 0.2, 0.3, 0.5, t[-1]):
    k = int(np.argmin(np.abs(t - x)))
    print(f"  t = {t[k]:.2f} s: runout (x_front - L0)/L0 = {(front[k] - L0) / L0:.2f}, height/L0 = {top[k] / L0:.2f}")

fig = plt.figure(figsize=(14, 7))
for k, x in enumerate((0.0, 0.15, 0.3, t[-1])):
    s = snaps[int(np.argmin(np.abs(t - x)))]
    ax = fig.add_subplot(2, 4, k + 1)
    speed = np.linalg.norm(s.fields["v"], axis=1)
    ax.scatter(s.points[:, 0], s.points[:, 2], c=speed, s=4, cmap="plasma", vmin=0, vmax=1)
    ax.set_xlim(0, 0.45)
    ax.set_xlabel("x [m]")
    ax.set_ylim(0, 0.2)
    ax.set_aspect("equal")
    ax.set_title(f"t = {s.time:.2f} s")
ax = fig.add_subplot(2, 2, 3)
ax.plot(t, front / L0, label="front x/L0")
ax.plot(t, top / L0, label="top z/L0")
ax.set_xlabel("t [s]")
ax.legend()
ax.grid(alpha=0.3)
ax = fig.add_subplot(2, 2, 4)
ax.semilogy(t, Ek + 1e-12, label="translation")
ax.semilogy(t, Er + 1e-12, label="rotation")
ax.legend()
ax.set_xlabel("t [s]")
ax.set_ylabel("kinetic energy [J]")
ax.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote", png)
