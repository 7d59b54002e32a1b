#!/usr/bin/python3
"""Weak and strong scaling of `nautc --mpi` executables on 1 and 2 ranks (issue #10).

    /usr/bin/python3 bench/mpi/scaling.py --nautc BUILD/bin/nautc [--runs 3] [--steps 200]
                                          [--cases dem,sph] [--out FILE.md] [--quick]

BUILD must be a -DNAUT_WITH_MPI=ON build (nautc finds lib/mpi/ beside it). For each case of
bench/cases/ (DEM bed, SPH dam break) it writes a base size N and a doubled size 2N, builds both
with `nautc --mpi` and runs, round-robin, `--runs` times each:
  strong: N on 1 rank and N on 2 ranks          efficiency = T1(N) / (2 T2(N))
  weak:   N on 1 rank and 2N on 2 ranks         efficiency = T1(N) / T2(2N) x (2N / N) / 2
          (the last factor corrects for a doubled size that is not exactly twice N)
T is the executable's own loop time (the summary line's "in W s wall", rank 0; set-up, MPI start-up
and output are not in it): one row with the best of the runs and one with their median. Every rank runs one OpenMP thread
(OMP_NUM_THREADS=1, mpiexec -x), mapped one per core (--bind-to core: this machine has 2), and a
waiting rank yields its core (OMPI_MCA_mpi_yield_when_idle=1). The
table goes to stdout and, as Markdown, to --out (default build/bench/mpi-scaling.md).
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CASES = os.path.join(ROOT, "bench", "cases")

# name: (source, {constant: (base, doubled)}); the doubled size has twice the particles.
#   DEM bed: 20 x 20 x 10 = 4,000 spheres -> 20 x 40 x 10 = 8,000 (the box grows in y).
#   SPH dam break: dx 0.03 (2,211 fluid + walls) -> dx 0.03/sqrt(2) (twice the particles
#   everywhere); fixed step count, so the work per particle-step is comparable.
VARIANTS = {
    "dem": ("dem_bed.ntl", {"NX": ("25", "25"), "NY": ("25", "50"), "NZ": ("16", "16")}),
    "sph": ("sph_dam_break.ntl", {"dx": ("0.03", "0.0212132034355964")}),
}
QUICK = {
    "dem": {"NX": ("10", "10"), "NY": ("10", "20"), "NZ": ("8", "8")},
    "sph": {"dx": ("0.06", "0.0424264068711928")},
}

ENV = {
    "OMPI_ALLOW_RUN_AS_ROOT": "1",
    "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
    "OMPI_MCA_btl": "self,vader",
    "OMPI_MCA_pml": "ob1",
    "OMPI_MCA_btl_vader_single_copy_mechanism": "none",
    "OMP_NUM_THREADS": "1",
    # A rank waiting for a message yields its core instead of spinning: on a machine shared with
    # other processes the spinning rank takes the time slice its peer needs (DEM N on 2 ranks,
    # load 5: 1.21 s spinning, 0.52 s yielding).
    "OMPI_MCA_mpi_yield_when_idle": "1",
}
SUMMARY = re.compile(r"(\d+) particles, (\d+) steps, .* in ([0-9.e+-]+) s wall")


def write_variant(work, name, which, consts):
    src_name, _ = VARIANTS[name]
    text = open(os.path.join(CASES, src_name)).read()
    for const, sizes in consts.items():
        pat = re.compile(r"^(const %s\s*=\s*)[0-9.e+-]+" % re.escape(const), re.M)
        text, k = pat.subn(lambda m: m.group(1) + sizes[which], text, count=1)
        if k != 1:
            sys.exit("bench/mpi: no 'const %s' in %s" % (const, src_name))
    path = os.path.join(work, "%s_%s.ntl" % (name, "N" if which == 0 else "2N"))
    with open(path, "w") as f:
        f.write(text)
    return path


def build(nautc, ntl):
    exe = ntl[:-4]
    r = subprocess.run([nautc, ntl, "-o", exe, "--mpi"], capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("bench/mpi: nautc --mpi %s failed:\n%s" % (ntl, r.stderr))
    return exe


def run(exe, ranks, steps, work):
    env = dict(os.environ, **ENV)
    cmd = ["mpiexec", "-n", str(ranks), "--bind-to", "core", "-x", "OMP_NUM_THREADS", exe,
           "--quiet", "--format", "none", "--max-steps", str(steps), "--out",
           os.path.join(work, "out")]
    t0 = time.time()
    r = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=work)
    elapsed = time.time() - t0
    m = SUMMARY.search(r.stdout)
    if r.returncode != 0 or not m:
        sys.exit("bench/mpi: %s failed (%d):\n%s%s" % (" ".join(cmd), r.returncode, r.stdout,
                                                        r.stderr))
    return int(m.group(1)), float(m.group(3)), elapsed


def loadavg():
    try:
        return open("/proc/loadavg").read().split()[0]
    except OSError:
        return "?"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--nautc", required=True)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--steps", type=int, default=200)
    ap.add_argument("--cases", default="dem,sph")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "bench", "mpi-scaling.md"))
    ap.add_argument("--quick", action="store_true", help="small sizes, 1 run, 50 steps")
    a = ap.parse_args()
    if a.quick:
        a.runs, a.steps = 1, 50
    work = os.path.join(os.path.dirname(os.path.abspath(a.out)), "mpi-work")
    os.makedirs(work, exist_ok=True)
    load_before = loadavg()
    rows = []
    for name in a.cases.split(","):
        consts = QUICK[name] if a.quick else VARIANTS[name][1]
        exe_n = build(a.nautc, write_variant(work, name, 0, consts))
        exe_2n = build(a.nautc, write_variant(work, name, 1, consts))
        walls = {}
        counts = {}
        for _ in range(a.runs):  # round-robin: the load changes the same way for all three
            for key, exe, ranks in (("1xN", exe_n, 1), ("2xN", exe_n, 2), ("2x2N", exe_2n, 2)):
                n, wall, _ = run(exe, ranks, a.steps, work)
                walls.setdefault(key, []).append(wall)
                counts[key] = n
        n1, n2 = counts["1xN"], counts["2x2N"]
        for stat, pick in (("best", min), ("median", statistics.median)):
            t1, t2, t2w = (pick(walls[k]) for k in ("1xN", "2xN", "2x2N"))
            rows.append((name, stat, n1, n2, t1, t2, t2w, t1 / (2 * t2),
                         t1 * n2 / (2.0 * n1 * t2w)))
    head = ("| case | of the runs | N | 2N | T 1 rank, N [s] | T 2 ranks, N [s] | "
            "T 2 ranks, 2N [s] | strong eff. | weak eff. |")
    lines = [head, "|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        lines.append("| %s | %s | %d | %d | %.3f | %.3f | %.3f | %.0f%% | %.0f%% |"
                     % (r[0], r[1], r[2], r[3], r[4], r[5], r[6], 100 * r[7], 100 * r[8]))
    note = ("%d steps, %d runs of each (best and median rows: a vCPU's speed drifts between runs), 1 OpenMP thread per rank, --bind-to core; load average "
            "%s before, %s after (2 cores)." % (a.steps, a.runs, load_before, loadavg()))
    text = "\n".join(lines) + "\n\n" + note + "\n"
    print(text, end="")
    with open(a.out, "w") as f:
        f.write(text)


if __name__ == "__main__":
    main()
