"""benchlib.py — measuring, building and parsing for bench/bench.py (run with /usr/bin/python3).

Every run is a child process under GNU time (/usr/bin/time), which reports its peak resident set
size (ru_maxrss: the largest of the process and the descendants it waited for) and CPU time. The
loop time always comes from the code's own timer: our executable's summary line, LIGGGHTS's
"Loop time of …", PySPH's "Run took: …", gravity_ref's "loop … s".
"""

import os
import random
import re
import shutil
import statistics
import subprocess
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
RUN_LIMIT_S = int(os.environ.get("NAUT_BENCH_LIMIT", "1800"))  # one build or run, wall seconds


class Run:
    """One measured run: loop seconds by the code's own timer, particles, steps, rusage."""

    def __init__(self, loop_s, particles, steps, cpu_s, rss_bytes, wall_s):
        self.loop_s = loop_s
        self.particles = particles
        self.steps = steps
        self.cpu_s = cpu_s
        self.rss_bytes = rss_bytes
        self.wall_s = wall_s

    def ns_per_ps(self):
        return 1e9 * self.loop_s / max(self.particles * self.steps, 1)


class Failure(Exception):
    """A build or a run that did not work; the message says what and where the log is."""


class Usage:
    """What GNU time reports of a finished child: CPU seconds and peak RSS in KiB."""

    def __init__(self, ru_utime, ru_stime, ru_maxrss):
        self.ru_utime, self.ru_stime, self.ru_maxrss = ru_utime, ru_stime, ru_maxrss


def run_measured(cmd, cwd, env=None, log_name="run"):
    """Runs cmd in cwd under /usr/bin/time; returns (rc, stdout, stderr, wall seconds, Usage).

    GNU time rather than our own os.wait4: a child forked from this Python process starts with
    Python's resident pages, and Linux keeps that high-water mark across exec, so wait4's ru_maxrss
    would never be below Python's ~12 MiB. GNU time's own image is a few hundred KiB.
    """
    out_path = os.path.join(cwd, log_name + ".stdout")
    err_path = os.path.join(cwd, log_name + ".stderr")
    use_path = os.path.join(cwd, log_name + ".usage")
    limited = ["timeout", "--kill-after=10", str(RUN_LIMIT_S)] + cmd if shutil.which("timeout") else cmd
    timed = ["/usr/bin/time", "-q", "-f", "%M %U %S", "-o", use_path] + limited if os.path.exists(
        "/usr/bin/time") else limited
    with open(out_path, "w") as out, open(err_path, "w") as err:
        t0 = time.monotonic()
        try:
            p = subprocess.Popen(timed, cwd=cwd, env=env, stdout=out, stderr=err, stdin=subprocess.DEVNULL)
        except OSError as e:
            raise Failure("cannot run %s: %s" % (cmd[0], e))
        _, status, usage = os.wait4(p.pid, 0)
        wall = time.monotonic() - t0
        p.returncode = os.waitstatus_to_exitcode(status)
    if timed is not cmd:
        try:
            with open(use_path) as f:
                m, u, s = f.read().split()[-3:]
            usage = Usage(float(u), float(s), int(m))
        except (OSError, ValueError):
            pass
    with open(out_path) as f:
        stdout = f.read()
    with open(err_path) as f:
        stderr = f.read()
    if p.returncode == 124:
        raise Failure("%s took longer than %d s (killed; NAUT_BENCH_LIMIT sets the limit)" % (cmd[0], RUN_LIMIT_S))
    if p.returncode == 127 and not stdout and "No such file" in stderr:
        raise Failure("cannot run %s: %s" % (cmd[0], stderr.strip()))
    return p.returncode, stdout, stderr, wall, usage


def rusage_run(loop_s, particles, steps, usage, wall):
    return Run(loop_s, particles, steps, usage.ru_utime + usage.ru_stime, usage.ru_maxrss * 1024, wall)


def check_rc(rc, cmd, cwd, log_name, stderr):
    if rc != 0:
        tail = "\n".join(stderr.strip().splitlines()[-5:])
        raise Failure("exit %d from %s (logs: %s/%s.std*)\n%s" % (rc, " ".join(cmd), cwd, log_name, tail))


# ---------------------------------------------------------------- our executables

SUMMARY = re.compile(r"^(\d+) particles, (\d+) steps, \S+ s simulated in (\S+) s wall: (\S+) particle-steps/s",
                     re.M)


def parse_summary(stdout):
    """The executable's summary line → (particles, steps, loop seconds).

    The line prints wall time to 3 significant digits and the rate to 3; the loop time is taken from
    the rate (particle-steps / rate), which keeps the 3 digits even for sub-second runs. The particle
    count is the final one (cut-off boundaries may remove particles), so particle-steps / steps is
    used as the mean count.
    """
    m = SUMMARY.search(stdout)
    if not m:
        return None
    n_final, steps, wall, rate = int(m.group(1)), int(m.group(2)), float(m.group(3)), float(m.group(4))
    if rate <= 0:
        return n_final, steps, wall
    return n_final, steps, n_final * steps / rate


def run_ours(exe, cwd, threads, steps, log_name):
    cmd = [exe, "--format", "none", "--quiet", "--threads", str(threads), "--max-steps", str(steps)]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    rc, out, err, wall, usage = run_measured(cmd, cwd, env, log_name)
    check_rc(rc, cmd, cwd, log_name, err)
    parsed = parse_summary(out)
    if parsed is None:
        raise Failure("no summary line in the output of %s (%s/%s.stdout)" % (exe, cwd, log_name))
    n, s, loop = parsed
    return rusage_run(loop, n, s, usage, wall)


def build_ours(nautc, source, exe, cwd, env=None, log_name="build"):
    """nautc SOURCE -o EXE; returns the wall seconds it took."""
    cmd = [nautc, source, "-o", exe]
    rc, _, err, wall, _ = run_measured(cmd, cwd, env, log_name)
    check_rc(rc, cmd, cwd, log_name, err)
    return wall


def write_variant(template, dest, consts):
    """Copies a case, replacing its `const NAME = …` lines with the given values."""
    with open(template) as f:
        text = f.read()
    for name, value in consts.items():
        text, k = re.subn(r"^const %s\s*=.*$" % name, "const %s = %s" % (name, value), text, flags=re.M)
        if k != 1:
            raise Failure("%s has no single `const %s` line" % (template, name))
    with open(dest, "w") as f:
        f.write(text)


# ---------------------------------------------------------------- LIGGGHTS

LOOP_TIME = re.compile(r"Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def write_bed_data(path, nx, ny, nz, seed=1):
    """The settling bed's start for LIGGGHTS (atom_style granular read_data); returns the box."""
    r = 0.004
    s = 2.1 * r
    box = (nx * s, ny * s, max(nx, ny) * s)
    rng = random.Random(seed)
    atoms, vels = [], []
    k = 0
    for iz in range(nz):
        for iy in range(ny):
            for ix in range(nx):
                k += 1
                atoms.append("%d 1 %g 7850 %.9g %.9g %.9g" % (k, 2 * r, (ix + 0.5) * s, (iy + 0.5) * s,
                                                             (iz + 0.5) * s))
                v = [rng.uniform(-0.1, 0.1) for _ in range(3)]
                vels.append("%d %.6f %.6f %.6f 0 0 0" % (k, v[0], v[1], v[2]))
    with open(path, "w") as f:
        f.write("LIGGGHTS settling bed (bench/benchlib.py)\n\n%d atoms\n1 atom types\n\n" % k)
        f.write("0 %.9g xlo xhi\n0 %.9g ylo yhi\n0 %.9g zlo zhi\n\n" % box)
        f.write("Atoms\n\n" + "\n".join(atoms) + "\n\nVelocities\n\n" + "\n".join(vels) + "\n")
    return box


def run_liggghts(cwd, data, box, steps, procs, log_name):
    cmd = ["liggghts", "-in", os.path.join(HERE, "peers", "liggghts_bed.in"), "-log", "none", "-echo", "none",
           "-var", "DATA", data, "-var", "LX", "%.9g" % box[0], "-var", "LY", "%.9g" % box[1],
           "-var", "LZ", "%.9g" % box[2], "-var", "STEPS", str(steps)]
    if procs > 1:
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(procs)] + cmd
    env = dict(os.environ, OMP_NUM_THREADS="1")
    rc, out, err, wall, usage = run_measured(cmd, cwd, env, log_name)
    check_rc(rc, cmd, cwd, log_name, err + out)
    m = LOOP_TIME.search(out)
    if not m:
        raise Failure("no 'Loop time' line from LIGGGHTS (%s/%s.stdout)" % (cwd, log_name))
    return rusage_run(float(m.group(1)), int(m.group(4)), int(m.group(3)), usage, wall)


# ---------------------------------------------------------------- PySPH

RUN_TOOK = re.compile(r"Run took: (\S+) secs")
PYSPH_COUNT = re.compile(r"bench: (\d+) particles, (\d+) steps")


def run_pysph(cwd, dx, steps, threads, log_name):
    out_dir = os.path.join(cwd, log_name + "_out")
    cmd = ["/usr/bin/python3", os.path.join(HERE, "peers", "pysph_dam_break.py"), "--dx", repr(dx),
           "--max-steps", str(steps), "--disable-output", "-d", out_dir, "--threads", str(threads)]
    rc, out, err, wall, usage = run_measured(cmd, cwd, None, log_name)
    check_rc(rc, cmd, cwd, log_name, err)
    m, c = RUN_TOOK.search(out + err), PYSPH_COUNT.search(out)
    if not m or not c:
        raise Failure("no 'Run took' or count line from PySPH (%s/%s.std*)" % (cwd, log_name))
    return rusage_run(float(m.group(1)), int(c.group(1)), int(c.group(2)), usage, wall)


# ---------------------------------------------------------------- the hand-written gravity loop

GRAV_LOOP = re.compile(r"loop (\S+) s for (\d+) steps with (\d+) bodies")


def build_gravity_ref(work):
    exe = os.path.join(work, "gravity_ref")
    cmd = ["cc", "-O3", "-march=native", "-ffast-math", "-fopenmp", os.path.join(HERE, "peers", "gravity_ref.c"),
           "-o", exe, "-lm"]
    rc, _, err, _, _ = run_measured(cmd, work, None, "gravity_ref_build")
    check_rc(rc, cmd, work, "gravity_ref_build", err)
    return exe


def run_gravity_ref(exe, cwd, dims, steps, threads, log_name):
    cmd = [exe] + [str(d) for d in dims] + [str(steps), str(threads)]
    rc, out, err, wall, usage = run_measured(cmd, cwd, None, log_name)
    check_rc(rc, cmd, cwd, log_name, err)
    m = GRAV_LOOP.search(out)
    if not m:
        raise Failure("no loop line from gravity_ref (%s/%s.stdout)" % (cwd, log_name))
    return rusage_run(float(m.group(1)), int(m.group(3)), int(m.group(2)), usage, wall)


# ---------------------------------------------------------------- statistics and formatting

def summarise(runs):
    """Median and best ns per particle-step, the largest peak RSS, the median CPU ns per particle-step."""
    ns = [r.ns_per_ps() for r in runs]
    cpu = [1e9 * r.cpu_s / max(r.particles * r.steps, 1) for r in runs]
    return {
        "median": statistics.median(ns),
        "best": min(ns),
        "cpu": statistics.median(cpu),
        "rss": max(r.rss_bytes for r in runs),
        "particles": runs[-1].particles,
        "steps": runs[-1].steps,
        "loop_median": statistics.median(r.loop_s for r in runs),
        "loop_best": min(r.loop_s for r in runs),
    }


def fmt_ns(x):
    if x is None:
        return "—"
    if x >= 1e5:
        return "%.3g" % x
    return "%.0f" % x if x >= 100 else "%.1f" % x


def fresh_cache():
    return tempfile.mkdtemp(prefix="nautc-cache-")


# ---------------------------------------------------------------- the hand-written baselines (bench/hand)

HAND_LOOP = re.compile(r"loop (\S+) s for (\d+) steps with (\d+) particles")
HAND_FLAGS = ["-std=c++20", "-O3", "-march=native", "-fopenmp", "-fno-math-errno"]  # nautc/driver/build.cpp


def build_hand(scheme, work):
    """c++ with our generated cases' flags (no -ffast-math: ours has none) → the executable."""
    exe = os.path.join(work, "hand_" + scheme)
    cxx = os.environ.get("CXX") or "c++"
    cmd = cxx.split() + HAND_FLAGS + [os.path.join(HERE, "hand", scheme + ".cpp"), "-o", exe]
    rc, _, err, _, _ = run_measured(cmd, work, None, "hand_%s_build" % scheme)
    check_rc(rc, cmd, work, "hand_%s_build" % scheme, err)
    return exe


def run_hand(exe, init, cwd, steps, threads, log_name, dump=None):
    cmd = [exe, init, str(steps), str(threads)] + ([dump] if dump else [])
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    rc, out, err, wall, usage = run_measured(cmd, cwd, env, log_name)
    check_rc(rc, cmd, cwd, log_name, err)
    m = HAND_LOOP.search(out)
    if not m:
        raise Failure("no loop line from %s (%s/%s.stdout)" % (exe, cwd, log_name))
    return rusage_run(float(m.group(1)), int(m.group(3)), int(m.group(2)), usage, wall)


def read_vtk_columns(path):
    """A legacy ASCII VTK file our executables write → {"r.x": [...], "v.y": [...], "id": [...]}."""
    with open(path) as f:
        tok = f.read().split()
    k = tok.index("POINTS")
    n = int(tok[k + 1])
    vals = tok[k + 3:k + 3 + 3 * n]
    cols = {"r." + c: [float(vals[3 * i + a]) for i in range(n)] for a, c in enumerate("xyz")}
    k = tok.index("POINT_DATA")
    count, k = int(tok[k + 4]), k + 5
    for _ in range(count):
        name, comps, tuples = tok[k], int(tok[k + 1]), int(tok[k + 2])
        vals = tok[k + 4:k + 4 + comps * tuples]
        k += 4 + comps * tuples
        if comps == 1:
            cols[name] = [float(x) for x in vals]
        else:
            for a in range(comps):
                cols[name + "." + "xyz"[a]] = [float(vals[comps * i + a]) for i in range(tuples)]
    return cols


def read_csv_columns(path):
    with open(path) as f:
        head = f.readline().strip().split(",")
        rows = [line.split(",") for line in f if line.strip()]
    return {h: [float(r[k]) for r in rows] for k, h in enumerate(head)}


def compare_states(ours, hand):
    """Matches particles by id; for every column of `hand` (but id): the largest |ours - hand| over
    the largest |ours| of that column (a relative error of the field). → (worst, column, n)."""
    pos = {int(round(x)): k for k, x in enumerate(ours["id"])}
    if len(pos) != len(hand["id"]):
        raise Failure("%d particles in ours, %d in the hand-written run" % (len(pos), len(hand["id"])))
    order = []
    for x in hand["id"]:
        if int(round(x)) not in pos:
            raise Failure("particle id %d of the hand-written run is not in ours" % int(round(x)))
        order.append(pos[int(round(x))])
    worst, where = 0.0, ""
    for name, col in hand.items():
        if name == "id":
            continue
        if name not in ours:
            raise Failure("our output has no column %s" % name)
        ref = ours[name]
        scale = max(abs(v) for v in ref) or 1.0
        err = max(abs(ref[o] - h) for o, h in zip(order, col)) / scale
        if err > worst or not where:
            worst, where = err, name
    return worst, where, len(order)


def last_vtk(folder):
    files = sorted(f for f in os.listdir(folder) if f.startswith("step_") and f.endswith(".vtk"))
    if not files:
        raise Failure("no step_*.vtk in " + folder)
    return os.path.join(folder, files[-1]), os.path.join(folder, files[0])


def write_state(exe, cwd, steps, out_name, log_name):
    """Our executable from its start for STEPS steps (0: only the start), 1 thread, as VTK into
    cwd/OUT_NAME (emptied first); → the last file written."""
    out = os.path.join(cwd, out_name)
    shutil.rmtree(out, ignore_errors=True)
    cmd = [exe, "--format", "vtk", "--quiet", "--threads", "1", "--max-steps", str(steps), "--out", out]
    rc, _, err, _, _ = run_measured(cmd, cwd, dict(os.environ, OMP_NUM_THREADS="1"), log_name)
    check_rc(rc, cmd, cwd, log_name, err)
    return last_vtk(out)[0]
