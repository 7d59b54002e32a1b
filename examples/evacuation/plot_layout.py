#!/usr/bin/python3
"""Draw the building (walls.xyz), the people (people.xyz) and the paper's waypoints: layout.png."""
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

walls = np.loadtxt("walls.xyz")[:, :2]
people = np.loadtxt("people.xyz")[:, :2]
waypoints = [(-13.5, 10), (-6, 10), (9, 14.5), (13.5, 10), (-6, 8), (0, 8), (6, 8), (-9, 9), (9, 9),
             (-12, 0), (12, 0), (0, -10)]
fig, ax = plt.subplots(figsize=(9, 6))
ax.plot(walls[:, 0], walls[:, 1], "k.", ms=2, label="walls")
ax.plot(people[:, 0], people[:, 1], "o", ms=4, color="tab:red", label="people")
for k, (x, y) in enumerate(waypoints):
    ax.plot(x, y, "x", color="tab:blue")
    ax.annotate(f"d{k + 1}", (x, y), textcoords="offset points", xytext=(3, 3), fontsize=8, color="tab:blue")
ax.set_aspect("equal")
ax.set_xlim(-20, 20)
ax.set_ylim(-12, 21)
ax.legend(loc="lower left")
ax.set_title("Evacuation case: building, 120 people and waypoints d1..d12")
fig.tight_layout()
fig.savefig("layout.png", dpi=120)
print("wrote layout.png")
