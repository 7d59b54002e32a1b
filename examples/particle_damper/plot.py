#!/usr/bin/python3
"""Particle damper: tank and particle elevation against time (the paper's Figure 5).

Usage: /usr/bin/python3 plot.py [OUT_DIR] [PNG]   (defaults: particle_damper_out, particle_damper.png)
Prints the tank's oscillation amplitude in every period of the 10 Hz spring.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import nautout  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out_dir = sys.argv[1] if len(sys.argv) > 1 else "particle_damper_out"
png = sys.argv[2] if len(sys.argv) > 2 else "particle_damper.png"
period = 0.1  # 1/freq

t, Z, zp, zmin = [], [], [], []
for path in nautout.files(out_dir):
    s = nautout.read(path)
    t.append(s.time)
    Z.append(s.globals["Z"])
    zp.append(s.points[:, 2].mean())
    zmin.append(s.points[:, 2].min())
t, Z, zp = map(np.asarray, (t, Z, zp))

print(f"{len(t)} outputs, t = {t[0]:.3f} … {t[-1]:.3f} s")
print("period   t_start  tank amplitude [mm]  mean particle height in the tank [mm]")
k = 0
while (k + 1) * period <= t[-1] + 1e-9:
    w = (t >= k * period - 1e-9) & (t < (k + 1) * period - 1e-9)
    if w.sum() >= 2:
        amp = 0.5 * (Z[w].max() - Z[w].min())
        print(f"{k + 1:6d}  {k * period:7.2f}  {1e3 * amp:19.3f}  {1e3 * (zp[w].mean() + 0.05):12.2f}")
    k += 1

fig, ax = plt.subplots(figsize=(8, 4.5))
ax.plot(t, 1e3 * Z, label="tank elevation Z")
ax.plot(t, 1e3 * (Z + zp), label="mean particle elevation (Z + mean z)", lw=0.9)
ax.set_xlabel("t [s]")
ax.set_ylabel("elevation [mm]")
ax.set_title("Particle damper: 567 spheres in a tank on a 10 Hz spring")
ax.grid(alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(png, dpi=150)
print("wrote", png)
