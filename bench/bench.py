"""bench.py — builds the benchmark cases with nautc, runs them beside their peers, prints the table.

Called by bench/run.sh (which builds nautc and installs the peers); run with /usr/bin/python3.
  bench.py --nautc PATH [--quick] [--cases a,b,...] [--runs N] [--work DIR] [--out FILE.md]
           [--no-peers] [--list]
--cases takes case names, group names (dem, sph, gravity, paper, sweep, hand, build) or fnmatch patterns.
Each comparison block (our case and its peer) is run round-robin, so a peer and our code are always
timed in the same invocation, interleaved; ratios are peer median / our median (> 1: we are faster).
"""

import argparse
import datetime
import fnmatch
import os
import shutil
import subprocess
import sys
import time

import benchlib as bl

EX = os.path.join(bl.ROOT, "examples")
CASES = os.path.join(bl.HERE, "cases")

DEM_SIZES = {"1k": (12, 12, 7), "10k": (25, 25, 16), "100k": (50, 50, 40), "1M": (125, 125, 64)}
SPH_DX = {"1k": 0.065, "10k": 0.016, "100k": 0.00465, "1M": 0.00143}
GRAV_SIZES = {"1k": (10, 10, 10), "4k": (20, 20, 10), "16k": (40, 20, 20)}
PAPER = ["particle_damper", "cahn_hilliard_sphere", "evacuation"]


class Case:
    """One row of the table: what to build, how to run it, which row is its peer."""

    def __init__(self, name, group, kind, threads, steps, peer=None, hand=None, **spec):
        self.name, self.group, self.kind = name, group, kind
        self.threads, self.steps, self.peer, self.hand = threads, steps, peer, hand
        self.spec = spec
        self.runs = []
        self.error = None


def dem_variant(size):
    nx, ny, nz = DEM_SIZES[size]
    return dict(template=os.path.join(CASES, "dem_bed.ntl"), variant="dem_bed_%s" % size,
                consts={"NX": nx, "NY": ny, "NZ": nz})


def sph_variant(dx, label):
    n_w = round(4.0 / dx) + 1
    return dict(template=os.path.join(CASES, "sph_dam_break.ntl"), variant="sph_dam_break_%s" % label,
                consts={"dx": repr(dx), "W": "%d * dx" % n_w})


def grav_variant(size):
    nx, ny, nz = GRAV_SIZES[size]
    return dict(template=os.path.join(CASES, "gravity.ntl"), variant="gravity_%s" % size,
                consts={"NX": nx, "NY": ny, "NZ": nz})


def dem_block(size, steps, threads, peers):
    block = []
    for t in threads:
        peer = "liggghts_bed_%s_p%d" % (size, t) if peers else None
        block.append(Case("dem_bed_%s_t%d" % (size, t), "dem", "ntl", t, steps, peer, **dem_variant(size)))
        if peers:
            block.append(Case(peer, "dem", "liggghts", t, steps, dims=DEM_SIZES[size]))
    return block


def sph_block(dx, label, steps, threads, peers):
    block = []
    for t in threads:
        peer = "pysph_dam_break_%s_t%d" % (label, t) if peers else None
        block.append(Case("sph_dam_break_%s_t%d" % (label, t), "sph", "ntl", t, steps, peer,
                          **sph_variant(dx, label)))
        if peers:
            block.append(Case(peer, "sph", "pysph", t, steps, dx=dx))
    return block


def grav_block(size, steps, threads):
    block = []
    for t in threads:
        peer = "gravity_ref_%s_t%d" % (size, t)
        block.append(Case("gravity_%s_t%d" % (size, t), "gravity", "ntl", t, steps, peer, **grav_variant(size)))
        block.append(Case(peer, "gravity", "gravref", t, steps, dims=GRAV_SIZES[size]))
    return block


def paper_block(name, steps, threads):
    src = os.path.join(EX, name, name + ".ntl")
    return [Case("%s_t%d" % (name, t), "paper", "ntl", t, steps, template=src, variant=name, consts=None)
            for t in threads]


# The hand-written baselines (bench/hand/<scheme>.cpp): per scheme, our case's variant, the steps
# timed (full run, --quick), the steps of the state check and its tolerance (the largest
# |ours - hand| of any checked column over that column's largest |value|, after CHECK steps).
HAND = {
    "sph": (sph_variant(0.03, "3k"), "3k", 300, 20, 20, 1e-9),
    "dem": (dem_variant("10k"), "10k", 2000, 50, 200, 1e-8),
    "gravity": (grav_variant("4k"), "4k", 10, 2, 5, 1e-12),
    "md": (dict(template=os.path.join(EX, "lj_fluid", "lj_fluid.ntl"), variant="lj_fluid", consts=None),
           "864", 1000, 50, 20, 1e-9),
    "dvm": (dict(template=os.path.join(EX, "vortex_pair", "vortex_pair.ntl"), variant="vortex_pair",
                 consts=None), "1152", 20, 2, 15, 1e-10),
    "sfm": (dict(template=os.path.join(EX, "evacuation", "evacuation.ntl"), variant="evacuation",
                 consts=None), "1165", 2000, 50, 50, 1e-10),
}


def hand_blocks(quick, threads=(1,)):
    """Per scheme: our generated case and the hand-written loop on the same start, round-robin."""
    blocks = []
    for scheme, (variant, size, steps, quick_steps, check, tol) in HAND.items():
        block = []
        for t in threads:
            ours, hand = "ours_%s_%s_t%d" % (scheme, size, t), "hand_%s_%s_t%d" % (scheme, size, t)
            n = quick_steps if quick else steps
            block.append(Case(ours, "hand", "ntl", t, n, hand=hand, **variant))
            block.append(Case(hand, "hand", "hand", t, n, scheme=scheme, check=check, tol=tol, **variant))
        blocks.append(block)
    return blocks


def sweep_blocks(sizes, steps, threads):
    blocks = []
    for size in sizes:
        blocks.append([Case("sweep_dem_%s_t%d" % (size, t), "sweep", "ntl", t, steps, **dem_variant(size))
                       for t in threads])
        blocks.append([Case("sweep_sph_%s_t%d" % (size, t), "sweep", "ntl", t, steps,
                            **sph_variant(SPH_DX[size], size)) for t in threads])
    return blocks


def plan(quick, peers):
    """The comparison blocks, in the order they run."""
    if quick:
        return [dem_block("1k", 50, (1, 2), peers), sph_block(0.03, "3k", 50, (1, 2), False),
                grav_block("1k", 10, (1,))] + [paper_block(p, 50, (1,)) for p in PAPER] + \
            sweep_blocks(["1k", "10k"], 20, (1, 2)) + hand_blocks(True)
    return [dem_block("10k", 2000, (1, 2), peers), dem_block("100k", 2000, (1, 2), peers),
            sph_block(0.03, "3k", 1000, (1, 2), peers), sph_block(0.01, "24k", 300, (1, 2), peers),
            grav_block("1k", 100, (1, 2)), grav_block("4k", 20, (1,)), grav_block("16k", 3, (1,))] + \
        [paper_block(p, 2000, (1, 2)) for p in PAPER] + sweep_blocks(["1k", "10k", "100k", "1M"], 20, (1, 2)) + \
        hand_blocks(False)


def selected(case, patterns):
    if not patterns:
        return True
    return any(fnmatch.fnmatch(case.name, p) or fnmatch.fnmatch(case.group, p) or case.name.startswith(p + "_")
               for p in patterns)


# ---------------------------------------------------------------- building

def build_all(cases, nautc, work, log):
    """Builds every distinct variant once; returns {variant: exe}."""
    exes = {}
    for c in cases:
        if c.kind not in ("ntl", "hand") or c.spec["variant"] in exes:
            continue
        v = c.spec["variant"]
        d = os.path.join(work, v)
        os.makedirs(d, exist_ok=True)
        src = c.spec["template"]
        if c.spec["consts"] is not None:
            src = os.path.join(d, v + ".ntl")
            bl.write_variant(c.spec["template"], src, c.spec["consts"])
        try:
            secs = bl.build_ours(nautc, src, os.path.join(d, v), d)
            log("built %s in %.1f s" % (v, secs))
            exes[v] = os.path.join(d, v)
        except bl.Failure as e:
            log("BUILD FAILED %s: %s" % (v, e))
            exes[v] = None
    return exes


def build_time_bench(nautc, work, runs, log):
    """First build with an empty cache and an unchanged rebuild, per paper case → rows."""
    rows = []
    for name in PAPER:
        src = os.path.join(EX, name, name + ".ntl")
        d = os.path.join(work, "buildtime_" + name)
        os.makedirs(d, exist_ok=True)
        first, again = [], []
        for k in range(runs):
            cache = bl.fresh_cache()
            env = dict(os.environ, XDG_CACHE_HOME=cache)
            try:
                first.append(bl.build_ours(nautc, src, os.path.join(d, name), d, env, "first%d" % k))
                again.append(bl.build_ours(nautc, src, os.path.join(d, name), d, env, "again%d" % k))
            except bl.Failure as e:
                log("BUILD-TIME FAILED %s: %s" % (name, e))
            finally:
                shutil.rmtree(cache, ignore_errors=True)
        if first:
            rows.append((name, first, again))
            log("build time %s: first %s s, rebuild %s s" % (name, ["%.2f" % x for x in first],
                                                            ["%.3f" % x for x in again]))
    return rows


def prepare_hand(cases, exes, work, log):
    """Per hand-written row: builds bench/hand/SCHEME.cpp, writes the start (our executable,
    --max-steps 0, VTK), runs both CHECK steps from it and compares the states; a mismatch
    beyond the tolerance marks the row failed (its timing would mean nothing)."""
    for c in cases:
        if c.kind != "hand" or c.error:
            continue
        v, scheme = c.spec["variant"], c.spec["scheme"]
        d = os.path.join(work, "hand", v)
        os.makedirs(d, exist_ok=True)
        try:
            if exes.get(v) is None:
                raise bl.Failure("our %s did not build" % v)
            key = "__hand_" + scheme
            if key not in exes:
                exes[key] = bl.build_hand(scheme, os.path.join(work, "hand"))
            c.spec["init"] = bl.write_state(exes[v], d, 0, "start", "start")
            ours = bl.write_state(exes[v], d, c.spec["check"], "ours_check", "ours_check")
            dump = os.path.join(d, "hand_check.csv")
            bl.run_hand(exes[key], c.spec["init"], d, c.spec["check"], 1, "hand_check", dump)
            err, col, n = bl.compare_states(bl.read_vtk_columns(ours), bl.read_csv_columns(dump))
            c.check_note = "matches ours after %d steps: max rel. diff %.1e (%s; tol %.0e; %d particles)" % (
                c.spec["check"], err, col, c.spec["tol"], n)
            log("%s: %s" % (c.name, c.check_note))
            if not err <= c.spec["tol"]:
                raise bl.Failure("state after %d steps differs from ours: %.2e in %s > tol %.0e (%s)" % (
                    c.spec["check"], err, col, c.spec["tol"], d))
        except bl.Failure as e:
            c.error = str(e).splitlines()[0]
            log("FAILED %s: %s" % (c.name, e))


# ---------------------------------------------------------------- running

def run_case(c, exes, work, k):
    d = os.path.join(work, "runs")
    os.makedirs(d, exist_ok=True)
    tag = "%s_r%d" % (c.name, k)
    if c.kind == "ntl":
        exe = exes.get(c.spec["variant"])
        if exe is None:
            raise bl.Failure("not built")
        # paper cases read their point files relative to the case file: run beside a copy of nothing,
        # the executable has the data it needs (file() is read at set-up from the path nautc saw).
        return bl.run_ours(exe, d, c.threads, c.steps, tag)
    if c.kind == "liggghts":
        nx, ny, nz = c.spec["dims"]
        data = os.path.join(d, "bed_%dx%dx%d.data" % (nx, ny, nz))
        if not os.path.exists(data):
            c.spec["box"] = bl.write_bed_data(data, nx, ny, nz)
        elif "box" not in c.spec:
            s = 2.1 * 0.004
            c.spec["box"] = (nx * s, ny * s, max(nx, ny) * s)
        return bl.run_liggghts(d, data, c.spec["box"], c.steps, c.threads, tag)
    if c.kind == "pysph":
        return bl.run_pysph(d, c.spec["dx"], c.steps, c.threads, tag)
    if c.kind == "gravref":
        return bl.run_gravity_ref(exes["__gravity_ref"], d, c.spec["dims"], c.steps, c.threads, tag)
    if c.kind == "hand":
        return bl.run_hand(exes["__hand_" + c.spec["scheme"]], c.spec["init"], d, c.steps, c.threads, tag)
    raise AssertionError(c.kind)


def run_blocks(blocks, exes, work, runs, log):
    for block in blocks:
        for k in range(runs):
            for c in block:
                if c.error:
                    continue
                try:
                    r = run_case(c, exes, work, k)
                    c.runs.append(r)
                    log("%-28s run %d: %8s ns/p-step, loop %.3f s, %d particles, %d steps, %.0f MiB" % (
                        c.name, k + 1, bl.fmt_ns(r.ns_per_ps()), r.loop_s, r.particles, r.steps,
                        r.rss_bytes / 2**20))
                except bl.Failure as e:
                    c.error = str(e).splitlines()[0]
                    log("FAILED %s: %s" % (c.name, e))


# ---------------------------------------------------------------- the tables

def notes(c, by_name, stats):
    s = stats.get(c.name)
    out = []
    if c.group == "gravity" and s:
        n = s["particles"]
        inter = n * (n - 1) * s["steps"]
        out.append("%.2e interactions/s (best %.2e)" % (inter / s["loop_median"], inter / s["loop_best"]))
    if c.group == "sweep" and s and "_10k_" not in c.name:
        base = stats.get(c.name.replace("_1k_", "_10k_").replace("_100k_", "_10k_").replace("_1M_", "_10k_"))
        if base:
            out.append("%.2f× the 10⁴ figure" % (s["median"] / base["median"]))
    if c.kind == "liggghts" and c.threads > 1:
        out.append("%d MPI ranks; RSS of the largest" % c.threads)
    if c.kind == "pysph" and c.threads > 1:
        out.append("OpenMP, %d threads" % c.threads)
    if c.kind == "gravref":
        out.append("hand-written C loop (peers/gravity_ref.c)")
    if c.kind == "hand":
        out.append("bench/hand/%s.cpp; %s" % (c.spec["scheme"], getattr(c, "check_note", "not checked")))
    if c.error:
        out.append("FAILED: " + c.error)
    return "; ".join(out)


def table_rows(cases):
    stats = {c.name: bl.summarise(c.runs) for c in cases if c.runs}
    by_name = {c.name: c for c in cases}
    rows = []
    for c in cases:
        s = stats.get(c.name)
        ratio = cpu_ratio = hand = cpu_hand = "—"
        if c.peer and s and c.peer in stats:
            ratio = "%.2f" % (stats[c.peer]["median"] / s["median"])
            cpu_ratio = "%.2f" % (stats[c.peer]["cpu"] / s["cpu"])
        elif c.peer and c.peer not in stats:
            ratio = "no peer run"
        if c.hand and s and c.hand in stats:
            hand = "%.2f" % (s["median"] / stats[c.hand]["median"])
            cpu_hand = "%.2f" % (s["cpu"] / stats[c.hand]["cpu"])
        elif c.hand:
            hand = "no hand run"
        if s:
            rows.append([c.name, str(s["particles"]), str(s["steps"]), str(c.threads), bl.fmt_ns(s["median"]),
                         bl.fmt_ns(s["best"]), bl.fmt_ns(s["cpu"]), "%.1f" % (s["rss"] / 2**20),
                         "%.0f" % (s["rss"] / max(s["particles"], 1)), "%d" % len(c.runs), ratio, cpu_ratio,
                         hand, cpu_hand, notes(c, by_name, stats)])
        else:
            rows.append([c.name, "—", str(c.steps), str(c.threads)] + ["—"] * 6 +
                        [ratio, cpu_ratio, hand, cpu_hand, notes(c, by_name, stats)])
    return rows


HEAD = ["case", "particles", "steps", "threads", "ns/p-step median", "best", "CPU ns/p-step", "peak MiB",
        "B/particle", "runs", "peer/ours", "CPU peer/ours", "ours/hand", "CPU ours/hand", "notes"]


def markdown(head, rows):
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def plain(head, rows):
    w = [max(len(str(x)) for x in col) for col in zip(head, *rows)]
    fmt = lambda r: "  ".join(str(x).ljust(w[k]) if k in (0, len(w) - 1) else str(x).rjust(w[k])
                              for k, x in enumerate(r))
    return "\n".join([fmt(head), "  ".join("-" * x for x in w)] + [fmt(r) for r in rows])


def build_rows(rows):
    import statistics as st
    out = []
    for name, first, again in rows:
        out.append([name, "%.2f" % st.median(first), "%.2f" % min(first), "%.3f" % st.median(again),
                    "%.3f" % min(again), str(len(first)),
                    "yes" if min(first) <= 2.5 and min(again) <= 0.1 else "no"])
    return out


BUILD_HEAD = ["paper case", "first build s median", "best", "rebuild s median", "best", "runs",
              "goals (≤ 2.5 s, ≤ 0.1 s) met by best"]


def machine_info():
    model = "?"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    try:
        commit = subprocess.run(["git", "-C", bl.ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", bl.ROOT, "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        commit += " (with uncommitted changes)" if dirty else ""
    except OSError:
        commit = "?"
    omp = ", ".join("%s=%s" % (k, v) for k, v in sorted(os.environ.items()) if k.startswith(("OMP_", "GOMP_")))
    return "%d CPUs (%s), load average %s; tree %s; %s" % (
        os.cpu_count(), model, " ".join("%.2f" % x for x in os.getloadavg()), commit,
        omp or "no OMP_* variables set")


# ---------------------------------------------------------------- main

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--nautc", required=True)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--cases", default="")
    ap.add_argument("--runs", type=int)
    ap.add_argument("--work")
    ap.add_argument("--out")
    ap.add_argument("--no-peers", action="store_true")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--peer-note", action="append", default=[], help="a line for the report (from run.sh)")
    a = ap.parse_args()

    t_start = time.monotonic()
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    runs = a.runs or (1 if a.quick else 3)
    patterns = [p for p in a.cases.split(",") if p]
    have_liggghts = shutil.which("liggghts") is not None
    have_pysph = os.path.exists("/usr/lib/python3/dist-packages/pysph")
    peer_notes = list(a.peer_note)
    blocks = plan(a.quick, not a.no_peers)
    chosen = {c.name for b in blocks for c in b if selected(c, patterns)}
    chosen |= {c.peer for b in blocks for c in b if c.name in chosen and c.peer}  # a ratio needs its peer
    chosen |= {c.hand for b in blocks for c in b if c.name in chosen and c.hand}
    chosen |= {c.name for b in blocks for c in b if c.hand in chosen}  # and a hand-written row its ours
    keep = lambda c: c.name in chosen and not (c.kind == "liggghts" and not have_liggghts) and \
        not (c.kind == "pysph" and not have_pysph)
    if not a.no_peers and not have_liggghts:
        peer_notes.append("LIGGGHTS not installed: its rows are left out")
    if not a.no_peers and not have_pysph:
        peer_notes.append("PySPH not installed: its rows are left out")
    if a.quick:
        peer_notes.append("--quick: PySPH is not run (its first run compiles its kernels for minutes)")
    blocks = [[c for c in b if keep(c)] for b in blocks]
    blocks = [b for b in blocks if b]
    cases = [c for b in blocks for c in b]
    want_build = selected(Case("build", "build", "", 0, 0), patterns)
    if a.list:
        for c in cases:
            print("%-30s %-8s %-9s threads %d, %d steps" % (c.name, c.group, c.kind, c.threads, c.steps))
        print("build-time benchmark: %s" % ("yes" if want_build else "no"))
        return 0

    work = os.path.abspath(a.work or os.path.join(bl.ROOT, "build", "bench", "work"))
    os.makedirs(work, exist_ok=True)
    out = a.out or os.path.join(os.path.dirname(work), "results-%s%s.md" % (
        datetime.datetime.now().strftime("%Y%m%d-%H%M%S"), "-quick" if a.quick else ""))
    log = lambda msg: print("[%6.1f s] %s" % (time.monotonic() - t_start, msg), flush=True)
    info_start = machine_info()
    log("machine: " + info_start)

    exes = build_all(cases, a.nautc, work, log)
    if any(c.kind == "gravref" for c in cases):
        try:
            exes["__gravity_ref"] = bl.build_gravity_ref(work)
        except bl.Failure as e:
            log("gravity_ref build failed: %s" % e)
            for c in cases:
                if c.kind == "gravref":
                    c.error = "gravity_ref did not build"
    prepare_hand(cases, exes, work, log)
    run_blocks(blocks, exes, work, runs, log)
    build = build_time_bench(a.nautc, work, runs, log) if want_build else []

    total = time.monotonic() - t_start
    rows = table_rows(cases)
    text = ["# Nauticle benchmarks, %s%s" % (stamp, " (--quick smoke run)" if a.quick else ""), "",
            "Machine at the start: " + info_start + ".", "Machine at the end: " + machine_info() + ".",
            "Whole run: %.0f s. ns/p-step = the code's own loop time / (particles × steps); peer/ours = the "
            "peer's median / ours (> 1: ours is faster), both from this invocation. CPU ns/p-step: user + "
            "system time of the whole process (set-up included, all threads added) per particle-step; CPU peer/ours "
            "compares those (steadier on a loaded machine, but it counts set-up: PySPH's Python start-up "
            "weighs on short runs)." % total,
            ""]
    text += ["- " + n for n in peer_notes] + ([""] if peer_notes else [])
    text += [markdown(HEAD, rows), ""]
    if build:
        text += ["Build time (nautc, wall seconds; first = empty cache in a fresh XDG_CACHE_HOME):", "",
                 markdown(BUILD_HEAD, build_rows(build)), ""]
    with open(out, "w") as f:
        f.write("\n".join(text))
    print()
    print(plain(HEAD, rows))
    if build:
        print()
        print(plain(BUILD_HEAD, build_rows(build)))
    for n in peer_notes:
        print("note: " + n)
    print("\nwhole run %.0f s; table written to %s" % (total, out))
    failed = [c.name for c in cases if c.error]
    if failed:
        print("failed: " + ", ".join(failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
