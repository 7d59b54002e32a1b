#!/usr/bin/python3
"""The building of the evacuation case: wall particles (walls.xyz) and 120 people (people.xyz).

The layout follows the 12 waypoint rules of the paper's case (see
/work/shared/reference/paper-cases/README.md): the building spans x ∈ [-18, 18], y ∈ [0, 19];
a corridor x ∈ (-9, 9), y ∈ (8, 10), open at both ends into two wings (x < -9 and x > 9,
y < 10) that hold the two exits (centred at x = ±12 on the wall y = 0, 2 m wide); three rooms
below the corridor with doors at (-6, 8), (0, 8), (6, 8); four rooms above it: x < -9 (door
(-13.5, 10) into the west wing), x ∈ (-9, -3) (door (-6, 10) into the corridor), x ∈ (-3, 9)
(door (9, 14.5) into the east room) and x > 9 (door (13.5, 10) into the east wing). Doors are
1.2 m wide. Walls are rows of fixed particles of radius 0.1 m, 0.2 m apart (touching).
People are placed at random in the seven rooms (in proportion to their areas), at least 0.5 m
from walls and 0.8 m from each other. Both files have three columns (x y 0), as the original
program's point reader expects; the first two are used.
Usage: /usr/bin/python3 make_points.py [SEED]
"""
import sys

import numpy as np

spacing = 0.2
door, exit_width = 1.2, 2.0


def segment(x0, y0, x1, y1, gaps=()):
    """Wall particles from (x0, y0) to (x1, y1), leaving out the openings (centre, width)
    measured along the segment's varying coordinate."""
    length = np.hypot(x1 - x0, y1 - y0)
    n = int(round(length / spacing))
    s = np.linspace(0, 1, n + 1)
    x, y = x0 + s * (x1 - x0), y0 + s * (y1 - y0)
    along = x if y0 == y1 else y
    keep = np.ones_like(s, dtype=bool)
    for centre, width in gaps:
        keep &= np.abs(along - centre) >= width / 2
    return np.c_[x[keep], y[keep]]


walls = np.vstack([
    segment(-18, 0, 18, 0, gaps=[(-12, exit_width), (12, exit_width)]),   # front, two exits
    segment(-18, 19, 18, 19),                                             # back
    segment(-18, 0, -18, 19), segment(18, 0, 18, 19),                     # sides
    *[segment(x, 0, x, 8) for x in (-9, -3, 3, 9)],                       # lower rooms
    segment(-9, 8, 9, 8, gaps=[(-6, door), (0, door), (6, door)]),        # corridor, lower side
    segment(-9, 10, 9, 10, gaps=[(-6, door)]),                            # corridor, upper side
    segment(-9, 10, -9, 19), segment(-3, 10, -3, 19),                     # upper rooms
    segment(9, 10, 9, 19, gaps=[(14.5, door)]),
    segment(-18, 10, -9, 10, gaps=[(-13.5, door)]),                       # west room / wing
    segment(9, 10, 18, 10, gaps=[(13.5, door)]),                          # east room / wing
])
walls = np.unique(np.round(walls, 6), axis=0)

rooms = [(-9, -3, 0, 8), (-3, 3, 0, 8), (3, 9, 0, 8),
         (-18, -9, 10, 19), (-9, -3, 10, 19), (-3, 9, 10, 19), (9, 18, 10, 19)]
areas = np.array([(x1 - x0) * (y1 - y0) for x0, x1, y0, y1 in rooms], dtype=float)
total = 120
counts = np.floor(total * areas / areas.sum()).astype(int)
counts[np.argsort(-(total * areas / areas.sum() - counts))[: total - counts.sum()]] += 1

rng = np.random.default_rng(int(sys.argv[1]) if len(sys.argv) > 1 else 2017)
people = []
for (x0, x1, y0, y1), n in zip(rooms, counts):
    placed = 0
    while placed < n:
        p = np.array([rng.uniform(x0 + 0.5, x1 - 0.5), rng.uniform(y0 + 0.5, y1 - 0.5)])
        if all(np.hypot(*(p - q)) >= 0.8 for q in people):
            people.append(p)
            placed += 1
people = np.array(people)

for name, pts in (("walls.xyz", walls), ("people.xyz", people)):
    np.savetxt(name, np.c_[pts, np.zeros(len(pts))], fmt="%.4f")
print(f"wrote walls.xyz ({len(walls)} wall particles) and people.xyz ({len(people)} people; "
      f"per room {counts.tolist()})")
