"""Read the output of a Nauticle case executable (legacy VTK files) into numpy arrays.

Used by the examples' plotting scripts (run them with /usr/bin/python3, which has Debian's
python3-vtk9, numpy, matplotlib and h5py). A case writes CASE_out/step_NNNNNN.vtk: POINTS, point
data `id`, `gid` and every field, and field data `time`, `step` and every global variable.

    import nautout
    for snap in nautout.series("particle_damper_out"):
        snap.time, snap.globals["Z"], snap.points[:, 2], snap.fields["v"]
"""
import glob
import os
import re

import numpy as np


class Snapshot:
    """One output step: time, step, globals (name -> float or array), points (n x 3),
    fields (name -> array of shape (n,) or (n, components))."""

    def __init__(self, time, step, globals_, points, fields):
        self.time = time
        self.step = step
        self.globals = globals_
        self.points = points
        self.fields = fields

    @property
    def gid(self):
        return self.fields["gid"].astype(int)


def files(out_dir):
    """The step_*.vtk files of an output directory in step order."""
    paths = glob.glob(os.path.join(out_dir, "step_*.vtk"))
    if not paths:
        raise SystemExit(f"no step_*.vtk files in {out_dir!r}: run the case first")
    return sorted(paths, key=lambda p: int(re.findall(r"(\d+)", os.path.basename(p))[-1]))


def _to_numpy(array):
    from vtk.util.numpy_support import vtk_to_numpy
    a = vtk_to_numpy(array).astype(float)
    return a


def _read_vtk_module(path):
    import vtk
    reader = vtk.vtkPolyDataReader()
    reader.SetFileName(path)
    reader.ReadAllScalarsOn()
    reader.ReadAllVectorsOn()
    reader.ReadAllTensorsOn()
    reader.ReadAllFieldsOn()
    reader.Update()
    data = reader.GetOutput()
    globals_ = {}
    fd = data.GetFieldData()
    for k in range(fd.GetNumberOfArrays()):
        arr = fd.GetAbstractArray(k)
        if arr is None or not hasattr(arr, "GetNumberOfComponents"):
            continue
        v = _to_numpy(arr).ravel()
        globals_[arr.GetName()] = v[0] if v.size == 1 else v
    pts = data.GetPoints()
    points = _to_numpy(pts.GetData()) if pts is not None else np.zeros((0, 3))
    fields = {}
    pd = data.GetPointData()
    for k in range(pd.GetNumberOfArrays()):
        arr = pd.GetArray(k)
        if arr is not None:
            fields[arr.GetName()] = _to_numpy(arr)
    return globals_, points, fields


def _read_ascii(path):
    """A small parser for the ASCII legacy files we write (fallback without the vtk module)."""
    tokens = open(path).read().split()
    pos = 0
    globals_, fields, points = {}, {}, np.zeros((0, 3))

    def take(n):
        nonlocal pos
        out = np.array(tokens[pos:pos + n], dtype=float)
        pos += n
        return out

    section = None
    while pos < len(tokens):
        t = tokens[pos]
        if t == "POINTS":
            n = int(tokens[pos + 1]); pos += 3
            points = take(3 * n).reshape(n, 3)
        elif t in ("VERTICES", "CELLS"):
            m = int(tokens[pos + 2]); pos += 3 + m
        elif t == "POINT_DATA":
            section = "point"; pos += 2
        elif t == "FIELD":
            k = int(tokens[pos + 2]); pos += 3
            for _ in range(k):
                name, comps, tuples = tokens[pos], int(tokens[pos + 1]), int(tokens[pos + 2])
                pos += 4
                v = take(comps * tuples)
                if section == "point":
                    fields[name] = v if comps == 1 else v.reshape(tuples, comps)
                else:
                    globals_[name] = v[0] if v.size == 1 else v
        else:
            pos += 1
    return globals_, points, fields


def read(path):
    """One output file as a Snapshot."""
    try:
        globals_, points, fields = _read_vtk_module(path)
    except ImportError:
        globals_, points, fields = _read_ascii(path)
    time = float(globals_.pop("time", np.nan))
    step = int(globals_.pop("step", -1))
    globals_ = {k: v for k, v in globals_.items() if not k.startswith("__")}
    return Snapshot(time, step, globals_, points, fields)


def series(out_dir, every=1):
    """Every `every`-th snapshot of an output directory, in order."""
    return [read(p) for p in files(out_dir)[::every]]


def globals_table(out_dir):
    """time -> globals for every output (reads each file; fine for a few thousand outputs)."""
    snaps = series(out_dir)
    t = np.array([s.time for s in snaps])
    names = sorted(set().union(*[s.globals.keys() for s in snaps]))
    table = {n: np.array([s.globals.get(n, np.nan) for s in snaps]) for n in names}
    return t, table
