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


VTK = """# vtk DataFile Version 4.2
nauticle case t
ASCII
DATASET POLYDATA
FIELD FieldData 1
time 1 1 double
0
POINTS 3 double
0 0 0
1 0.5 0
2 1 0
VERTICES 3 6
1 0
1 1
1 2
POINT_DATA 3
FIELD FieldData 3
id 1 3 vtktypeint64
7
8
9
rho 1 3 double
1000
1001
1002
v 3 3 double
1 -1 0
2 -2 0
4 -4 0
"""


@check
def vtk_columns_parse_points_scalars_and_vectors():
    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "step_000000.vtk")
        open(path, "w").write(VTK)
        cols = bl.read_vtk_columns(path)
        assert cols["id"] == [7, 8, 9] and cols["rho"] == [1000, 1001, 1002], cols
        assert cols["r.y"] == [0, 0.5, 1] and cols["v.x"] == [1, 2, 4] and cols["v.y"] == [-1, -2, -4], cols
        assert bl.last_vtk(d)[0] == path


@check
def state_comparison_matches_by_id_and_is_relative_to_the_column():
    ours = {"id": [7, 8, 9], "r.x": [0.0, 1.0, 2.0], "v.x": [1.0, 2.0, 4.0]}
    same = {"id": [9, 7, 8], "r.x": [2.0, 0.0, 1.0], "v.x": [4.0, 1.0, 2.0]}  # another order
    assert bl.compare_states(ours, same) == (0.0, "r.x", 3)
    off = {"id": [9, 7, 8], "r.x": [2.0, 0.0, 1.0], "v.x": [4.0, 1.0, 2.4]}   # 0.4 off in a column of max 4
    err, col, n = bl.compare_states(ours, off)
    assert abs(err - 0.1) < 1e-12 and col == "v.x" and n == 3, (err, col)
    for bad in ({"id": [7, 8], "r.x": [0.0, 1.0]}, {"id": [7, 8, 10], "r.x": [0.0, 1.0, 2.0]},
                {"id": [7, 8, 9], "u.x": [0.0, 0.0, 0.0]}):
        try:
            bl.compare_states(ours, bad)
        except bl.Failure:
            continue
        raise AssertionError("must fail: %r" % bad)


@check
def hand_loop_line_parses():
    m = bl.HAND_LOOP.search("loop 1.250000 s for 300 steps with 3393 particles\n")
    assert m and float(m.group(1)) == 1.25 and m.group(2) == "300" and m.group(3) == "3393"


@check
def every_hand_row_has_its_ours_in_the_same_block_and_its_source():
    for quick in (False, True):
        for block in bench.plan(quick, True):
            names = {c.name for c in block}
            for c in block:
                if c.kind == "hand":
                    assert any(o.hand == c.name for o in block), c.name
                    assert os.path.exists(os.path.join(bl.HERE, "hand", c.spec["scheme"] + ".cpp")), c.name
                assert c.hand is None or c.hand in names, c.name
    schemes = {c.spec["scheme"] for b in bench.plan(False, True) for c in b if c.kind == "hand"}
    assert schemes == {"sph", "dem", "gravity", "md", "dvm", "sfm"}, schemes
    assert "-ffast-math" not in bl.HAND_FLAGS and "-march=native" in bl.HAND_FLAGS


@check
def table_ratio_ours_over_hand():
    ours = bench.Case("ours_x_t1", "hand", "ntl", 1, 10, hand="hand_x_t1")
    hand = bench.Case("hand_x_t1", "hand", "hand", 1, 10, scheme="x")
    ours.runs = [bl.Run(s, 100, 10, s, 2**20, s) for s in (3.0, 4.0, 5.0)]
    hand.runs = [bl.Run(s, 100, 10, 2 * s, 2**20, s) for s in (1.0, 2.0, 9.0)]
    rows = {r[0]: dict(zip(bench.HEAD, r)) for r in bench.table_rows([ours, hand])}
    assert rows["ours_x_t1"]["ours/hand"] == "2.00" and rows["ours_x_t1"]["CPU ours/hand"] == "1.00", rows
    assert rows["hand_x_t1"]["ours/hand"] == "—"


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
