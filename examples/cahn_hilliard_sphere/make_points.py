#!/usr/bin/python3
"""Evenly spaced points on a sphere of diameter 2 (the paper's L) at spacing dx = 0.0675.

A Fibonacci (golden-angle) sphere: N = round(4π r²/dx²) points, each owning an area dx², so
the SPH volume m/rho0 = dx² of the case is the area per point. Writes points.xyz (x y z per
line), read by both cahn_hilliard_sphere.ntl and cahn_hilliard_sphere.xml.
Usage: /usr/bin/python3 make_points.py [OUT]
"""
import sys

import numpy as np

radius, dx = 1.0, 0.0675
n = int(round(4 * np.pi * radius**2 / dx**2))
k = np.arange(n) + 0.5
z = 1 - 2 * k / n                          # uniform in z: equal areas
phi = np.pi * (3 - np.sqrt(5)) * k         # golden angle
rho = np.sqrt(1 - z * z)
pts = radius * np.c_[rho * np.cos(phi), rho * np.sin(phi), z]

out = sys.argv[1] if len(sys.argv) > 1 else "points.xyz"
np.savetxt(out, pts, fmt="%.10f")
# nearest-neighbour distances, for the record
from scipy.spatial import cKDTree  # noqa: E402
d, _ = cKDTree(pts).query(pts, k=2)
print(f"wrote {out}: {n} points, nearest neighbour {d[:, 1].min():.4f} … {d[:, 1].max():.4f} "
      f"(mean {d[:, 1].mean():.4f}), dx = {dx}")
