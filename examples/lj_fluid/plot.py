#!/usr/bin/python3
"""Lennard-Jones liquid: energies and temperature against time, and the pair distribution g(r).

Usage: /usr/bin/python3 plot.py [OUT_DIR] [PNG]   (defaults: lj_fluid_out, lj_fluid.png)
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "tools"))
import nautout  # noqa: E402

import matplotlib  # noqa: E402
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

out_dir = sys.argv[1] if len(sys.argv) > 1 else "lj_fluid_out"
png = sys.argv[2] if len(sys.argv) > 2 else "lj_fluid.png"
dens, n = 0.8442, 6
L = n * (4 / dens) ** (1 / 3)

snaps = nautout.series(out_dir)
t = np.array([s.time for s in snaps])
K, U, E, T = (np.array([s.globals[k] for s in snaps]) for k in ("K", "U", "Etot", "Temp"))
print(f"T: {T[1]:.3f} after the first step → {T[-10:].mean():.3f} (mean of the last 10 outputs)")
print(f"E: {E[1]:.4f} → {E[-1]:.4f}, largest deviation {np.max(np.abs(E[1:] - E[1])) / abs(E[1]):.2e} (relative)")

# g(r) of the last output, minimum image
x = snaps[-1].points
N = len(x)
d = x[:, None, :] - x[None, :, :]
d -= L * np.round(d / L)
r = np.sqrt((d ** 2).sum(-1))[np.triu_indices(N, 1)]
edges = np.linspace(0, L / 2, 121)
hist, _ = np.histogram(r, edges)
shell = 4 / 3 * np.pi * (edges[1:] ** 3 - edges[:-1] ** 3)
g = hist / (shell * N * (N - 1) / 2 / L ** 3)
rc = 0.5 * (edges[1:] + edges[:-1])
print(f"g(r): first peak {g.max():.2f} at r = {rc[np.argmax(g)]:.3f}")

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5))
ax1.plot(t[1:], K[1:] / N, label="kinetic / N")
ax1.plot(t[1:], U[1:] / N, label="potential / N")
ax1.plot(t[1:], E[1:] / N, label="total / N")
ax1.plot(t[1:], T[1:], "--", label="temperature")
ax1.set_xlabel("t [τ]")
ax1.legend()
ax1.grid(alpha=0.3)
ax1.set_title("864 LJ atoms, NVE")
ax2.plot(rc, g)
ax2.axhline(1, color="gray", lw=0.5)
ax2.set_xlabel("r [σ]")
ax2.set_ylabel("g(r)")
ax2.set_title(f"pair distribution at t = {t[-1]:.1f}")
fig.tight_layout()
fig.savefig(png, dpi=130)
print("wrote", png)
