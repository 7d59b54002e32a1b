"""selftest.py — checks bench/benchlib.py's parsers and generators without running any case.

Run: /usr/bin/python3 bench/selftest.py   (a second; prints "N passed, N failed").
"""

import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench  # noqa: E402
import benchlib as bl  # noqa: E402

CHECKS = []


def check(fn):
    CHECKS.append(fn)
    return fn


@check
def summary_line_gives_loop_time_from_the_rate():
    out = "progress\n10000 particles, 2000 steps, 0.1 s simulated in 28.9 s wall: 6.92e5 particle-steps/s\n"
    n, s, loop = bl.parse_summary(out)
    assert (n, s) == (10000, 2000)
    assert abs(loop - 10000 * 2000 / 6.92e5) < 1e-9
    assert bl.parse_summary("no summary here") is None


@check
def liggghts_loop_line_parses():
    m = bl.LOOP_TIME.search("Loop time of 11.371 on 1 procs for 2000 steps with 10000 atoms, finish time")
    assert m and float(m.group(1)) == 11.371 and m.group(3) == "2000" and m.group(4) == "10000"


@check
def pysph_lines_parse():
    text = "Setup took: 1.2 secs\nRun took: 5.81700 secs\nbench: 3938 particles, 1000 steps\n"
    assert float(bl.RUN_TOOK.search(text).group(1)) == 5.817
    assert bl.PYSPH_COUNT.search(text).groups() == ("3938", "1000")


@check
def variant_replaces_exactly_the_named_constants():
    with tempfile.TemporaryDirectory() as d:
        dest = os.path.join(d, "v.ntl")
        spec = bench.sph_variant(0.01, "24k")
        bl.write_variant(spec["template"], dest, spec["consts"])
        text = open(dest).read()
        assert "const dx = 0.01\n" in text and "const W = 401 * dx\n" in text
        assert "const Wc    = 1" in text  # a longer name starting with W is left alone
        try:
            bl.write_variant(spec["template"], dest, {"NO_SUCH": 1})
        except bl.Failure:
            pass
        else:
            raise AssertionError("a missing constant must fail")


@check
def bed_data_has_the_lattice_and_velocity_bounds():
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "bed.data")
        box = bl.write_bed_data(path, 4, 3, 2)
        lines = open(path).read().split("\n")
        assert "24 atoms" in lines
        assert abs(box[2] - 4 * 2.1 * 0.004) < 1e-12
        vel = lines[lines.index("Velocities") + 2:]
        v = [float(x) for line in vel if line for x in line.split()[1:4]]
        assert len(v) == 72 and max(abs(x) for x in v) <= 0.1


@check
def every_ratio_has_its_peer_in_the_plan():
    for quick in (False, True):
        cases = [c for b in bench.plan(quick, True) for c in b]
        names = {c.name for c in cases}
        assert len(names) == len(cases), "case names must be unique"
        for c in cases:
            assert c.peer is None or c.peer in names, c.name


@check
def sph_sweep_sizes_are_near_their_targets():
    # particles of the dam break at dx (see sph_dam_break.ntl: column, bottom, two side walls)
    import math
    for label, target in (("1k", 1e3), ("10k", 1e4), ("100k", 1e5), ("1M", 1e6)):
        dx = bench.SPH_DX[label]
        n = math.floor(1 / dx) * math.floor(2 / dx) + 3 * (round(4 / dx) + 6) + 6 * math.floor(4 / dx)
        assert 0.85 * target < n < 1.15 * target, (label, n)


@check
def table_ratio_is_peer_median_over_ours():
    ours = bench.Case("x_t1", "dem", "ntl", 1, 10, peer="p_p1")
    peer = bench.Case("p_p1", "dem", "liggghts", 1, 10)
    ours.runs = [bl.Run(s, 100, 10, 2 * s, 2**20, s) for s in (1.0, 2.0, 3.0)]  # 1, 2, 3 ms per p-step
    peer.runs = [bl.Run(s, 100, 10, s, 2**21, s) for s in (4.0, 5.0, 6.0)]
    rows = {r[0]: r for r in bench.table_rows([ours, peer])}
    head = bench.HEAD
    row = dict(zip(head, rows["x_t1"]))
    assert row["ns/p-step median"] == "2.00e+06" or float(row["ns/p-step median"]) == 2e6, row
    assert row["peer/ours"] == "2.50" and row["CPU peer/ours"] == "1.25", row
    assert row["B/particle"] == "10486" and row["runs"] == "3", row
    assert dict(zip(head, rows["p_p1"]))["peer/ours"] == "—"


def main():
    passed = failed = 0
    for fn in CHECKS:
        try:
            fn()
            passed += 1
        except Exception as e:  # report every check, not only the first failure
            failed += 1
            print("FAILED %s: %r" % (fn.__name__, e))
    print("%d passed, %d failed" % (passed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
