#!/usr/bin/python3
"""Checks of the Cahn–Hilliard case against the paper's formulas, independent of nautc.

The scheme of cahn_hilliard_sphere.xml written out in numpy from the formulas of the original
format (sph_L0 = 2 Σ V_j (A_i - A_j) W'/d, the 2-D cubic spline Wp32220 with h = R/2 and
C = 10/(7π h²), R = csize = 2.1 dx, V = m/rho0 = dx²; Euler steps;
dt = CFL·min(1/max|ċ|, dt_g)).

  operators          the discrete Laplacian of spherical harmonics on points.xyz against the exact
                     surface Laplacian -l(l+1) f (R = 1): its scale and scatter
  compare OUT_DIR    reruns the scheme from the initial c of a nautc run (OUT_DIR/step_000000.vtk),
                     with the run's own output times, and prints both mean |c| at every output
                     [--fmax: the paper's signed fmax(c_dot) in dt; --float32: single precision,
                     as the original computed]
  seeds N [FIRST]    mean |c| and interface length at 100…200 s for N random initial fields
  refine K           the same PDE (same D and γ) on K² times as many points (dx/K), seed 0
  relaxed SEED       random points pushed apart instead of the Fibonacci sphere, c seed 0 and 1
  scaled F           the Laplacian multiplied by F (a wrong scale's effect), seed 0

Usage: /usr/bin/python3 check_model.py operators | compare OUT_DIR [--fmax] [--float32] |
       seeds N [FIRST] | refine K | relaxed SEED | scaled F
"""
import os
import sys

import numpy as np
import scipy.sparse as sp
from scipy.spatial import cKDTree

HERE = os.path.dirname(os.path.abspath(__file__))
DX = 0.0675
D, CFL = 0.003, 0.1
GAMMA = (2.1 * DX / 3) ** 2          # the paper's γ = (csize/3)², kept when refining


def fibonacci(n):
    """The points of make_points.py for n points on the unit sphere."""
    k = np.arange(n) + 0.5
    z = 1 - 2 * k / n
    phi = np.pi * (3 - np.sqrt(5)) * k
    rho = np.sqrt(1 - z * z)
    return np.c_[rho * np.cos(phi), rho * np.sin(phi), z]


def laplacian(points, dx, dtype=np.float64):
    """The matrix L with L @ A = sph_L0(A, dx²·rho0, rho0, Wp32220, 2.1 dx); and R."""
    R = 2.1 * dx
    h = R / 2
    pairs = cKDTree(points).query_pairs(R, output_type="ndarray")
    i, j = pairs[:, 0], pairs[:, 1]
    d = np.linalg.norm(points[i] - points[j], axis=1)
    q = d / h
    dw = 10 / (7 * np.pi) / h**3 * np.where(q < 1, -3 * q + 2.25 * q * q, -0.75 * (2 - q) ** 2)
    w = 2 * dx * dx * dw / d
    n = len(points)
    offdiag = sp.coo_matrix((np.r_[w, w], (np.r_[i, j], np.r_[j, i])), shape=(n, n)).tocsr()
    L = sp.diags(np.asarray(offdiag.sum(axis=1)).ravel()) - offdiag
    return L.tocsr().astype(dtype), R


def run(L, R, c, times, fmax=False, dt_cap=None):
    """Euler steps of the case from c, dt clipped to hit each of `times`; mean |c| and c there."""
    dt_g = GAMMA / R**2 if dt_cap is None else dt_cap / CFL
    t, user_dt, out, steps = 0.0, 0.003, [], 0
    for target in times:
        while True:
            dt = user_dt
            last = t + dt >= target - 1e-9 * dt
            if last:
                dt = target - t
            mu = c**3 - c - GAMMA * (L @ c)
            c_dot = D * (L @ mu)
            c = c + c_dot * dt
            fastest = np.max(c_dot) if fmax else np.max(np.abs(c_dot))
            user_dt = CFL * min(1 / fastest, dt_g)
            steps += 1
            t = target if last else t + dt
            if last:
                break
        out.append((target, float(np.abs(c).mean()), c.copy()))
    return out, steps


def interface_length(points, c, dx):
    """As plot.py: pairs closer than 2 dx with opposite signs of c, over n² (2/3) (2 dx)³."""
    rho = 2 * dx
    pairs = cKDTree(points).query_pairs(rho, output_type="ndarray")
    crossing = np.count_nonzero(np.sign(c[pairs[:, 0]]) != np.sign(c[pairs[:, 1]]))
    return crossing / ((1 / dx**2) ** 2 * (2 / 3) * rho**3)


def operators():
    points = np.loadtxt(os.path.join(HERE, "points.xyz"))
    L, _ = laplacian(points, DX)
    x, y, z = points.T
    for name, f, l in [("z", z, 1), ("x y", x * y, 2), ("x² - y²", x * x - y * y, 2),
                       ("5z³ - 3z", 5 * z**3 - 3 * z, 3)]:
        lf, exact = L @ f, -l * (l + 1) * f
        scale = lf @ exact / (exact @ exact)
        scatter = np.linalg.norm(lf - scale * exact) / np.linalg.norm(exact)
        print(f"f = {name:9s} l = {l}: L0 f / (-l(l+1) f) = {scale:.4f}, scatter {scatter:.3f}")


def compare(out_dir, fmax, float32):
    sys.path.insert(0, os.path.join(HERE, "..", "tools"))
    import nautout
    snaps = nautout.series(out_dir)
    dtype = np.float32 if float32 else np.float64
    points = snaps[0].points.astype(np.float64)
    L, R = laplacian(points, DX, dtype)
    c0 = snaps[0].fields["c"].astype(dtype)
    ids0 = snaps[0].fields["id"].astype(int)
    out, steps = run(L, R, c0, [s.time for s in snaps[1:]], fmax=fmax)
    print(f"{steps} steps")
    worst = 0.0
    for (t, m, c), s in zip(out, snaps[1:]):
        ours = float(np.abs(s.fields["c"]).mean())
        theirs = np.empty(len(c))                # the outputs are in cell order: match by id
        theirs[s.fields["id"].astype(int)] = s.fields["c"]
        worst = max(worst, float(np.max(np.abs(c - theirs[ids0]))))
        print(f"t = {t:8.3f} s   mean |c|: numpy {m:.4f}   nautc {ours:.4f}")
    print(f"largest |c_numpy - c_nautc| over all outputs: {worst:.2e}")


def seeds(n, first):
    points = fibonacci(int(round(4 * np.pi / DX**2)))
    L, R = laplacian(points, DX)
    for seed in range(first, first + n):
        c = np.random.default_rng(seed).uniform(-1, 1, len(points))
        out, _ = run(L, R, c, [100, 125, 150, 175, 200])
        print(f"seed {seed}: " + "  ".join(
            f"{t} s {m:.4f} / {interface_length(points, c, DX):.1f} m" for t, m, c in out),
            flush=True)


def refine(k):
    dx = DX / k
    points = fibonacci(int(round(4 * np.pi / dx**2)))
    L, R = laplacian(points, dx)
    c = np.random.default_rng(0).uniform(-1, 1, len(points))
    # Explicit Euler on the biharmonic term needs dt ~ dx⁴: the limit is 0.012 s at dx/2 and
    # about 0.0025 s at dx/3 (0.14 s at dx, where CFL·dt_g = 0.0111 s is far below it).
    cap = 0.004 if k == 2 else 0.0018 * (3 / k) ** 4
    out, steps = run(L, R, c, [20, 50, 100, 150, 200, 240], dt_cap=cap)
    print(f"dx/{k}: {len(points)} points, {steps} steps")
    for t, m, c in out:
        ell = interface_length(points, c, dx)
        print(f"t = {t:5.0f} s   mean |c| = {m:.4f}   interface {ell:.1f} m")


def relaxed(seed):
    rng = np.random.default_rng(seed)
    n = int(round(4 * np.pi / DX**2))
    points = rng.normal(size=(n, 3))
    points /= np.linalg.norm(points, axis=1)[:, None]
    reach = 1.6 * DX
    for _ in range(400):  # soft repulsion between near points, then back onto the sphere
        pairs = cKDTree(points).query_pairs(reach, output_type="ndarray")
        i, j = pairs[:, 0], pairs[:, 1]
        r = points[i] - points[j]
        d = np.linalg.norm(r, axis=1)
        push = (0.02 * DX * (1 - d / reach) / d)[:, None] * r
        force = np.zeros_like(points)
        np.add.at(force, i, push)
        np.add.at(force, j, -push)
        points += force
        points /= np.linalg.norm(points, axis=1)[:, None]
    near = cKDTree(points).query(points, k=2)[0][:, 1]
    L, R = laplacian(points, DX)
    for c_seed in (0, 1):
        c = np.random.default_rng(c_seed).uniform(-1, 1, n)
        out, _ = run(L, R, c, [150])
        print(f"points seed {seed} (nearest neighbour {near.min():.3f}-{near.max():.3f}), "
              f"c seed {c_seed}: mean |c| at 150 s = {out[0][1]:.4f}")


def scaled(factor):
    points = fibonacci(int(round(4 * np.pi / DX**2)))
    L, R = laplacian(points, DX)
    c = np.random.default_rng(0).uniform(-1, 1, len(points))
    out, _ = run(factor * L, R, c, [150])
    print(f"L0 x {factor}: mean |c| at 150 s = {out[0][1]:.4f}")


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[:1] == ["operators"]:
        operators()
    elif args[:1] == ["compare"] and len(args) >= 2:
        compare(args[1], "--fmax" in args, "--float32" in args)
    elif args[:1] == ["seeds"] and len(args) >= 2:
        seeds(int(args[1]), int(args[2]) if len(args) > 2 else 0)
    elif args[:1] == ["refine"] and len(args) == 2:
        refine(int(args[1]))
    elif args[:1] == ["relaxed"] and len(args) == 2:
        relaxed(int(args[1]))
    elif args[:1] == ["scaled"] and len(args) == 2:
        scaled(float(args[1]))
    else:
        sys.exit(__doc__)
