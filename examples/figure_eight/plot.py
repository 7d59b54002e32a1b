#!/usr/bin/python3
"""Figure-eight three-body orbit: trajectories and the energy error.

Usage: /usr/bin/python3 plot.py [OUT_DIR] [PNG]   (defaults: figure_eight_out, figure_eight.png)
Prints how far each body is from its starting point after one period T0 = 6.32591398.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import nautout  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out_dir = sys.argv[1] if len(sys.argv) > 1 else "figure_eight_out"
png = sys.argv[2] if len(sys.argv) > 2 else "figure_eight.png"
T0 = 6.32591398

snaps = nautout.series(out_dir)
t = np.array([s.time for s in snaps])
pos = np.array([s.points[np.argsort(s.fields["id"]), :2] for s in snaps])   # (time, body, xy)
E = np.array([s.globals["E"] for s in snaps])
k = int(np.argmin(np.abs(t - T0)))
print(f"after one period (t = {t[k]:.6f}): distance from the start per body:",
      " ".join(f"{d:.2e}" for d in np.linalg.norm(pos[k] - pos[0], axis=1)))
print(f"energy: {E[1]:.8f} at the first step, relative drift max {np.max(np.abs(E[1:] / E[1] - 1)):.2e}")

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
for b in range(3):
    ax1.plot(pos[:, b, 0], pos[:, b, 1], lw=1)
    ax1.plot(pos[0, b, 0], pos[0, b, 1], "o")
ax1.set_aspect("equal")
ax1.set_title("Figure-eight choreography (three equal masses)")
ax2.semilogy(t[1:], np.abs(E[1:] / E[1] - 1) + 1e-17)
ax2.set_xlabel("t")
ax2.set_ylabel("|E/E(dt) - 1|")
ax2.set_title("Energy error (leapfrog, dt = 1e-3)")
ax2.grid(alpha=0.3)
fig.tight_layout()
fig.savefig(png, dpi=130)
print("wrote", png)
