"""Checks an MPI run's VTK output with VTK itself, the way ParaView reads it: CASE.pvd parses as a
collection, every time lists parts 0..P-1, every part is a legacy POLYDATA file that VTK's reader
accepts, and the parts of one time together hold each particle id 0..N-1 exactly once, with the
time of the entry in their field data.

usage: check_pvd.py CASE.pvd N_PARTICLES N_PARTS   (exit 0 ok, 1 failure, 77 no vtk module)
"""
import os
import sys
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkFiltersCore import vtkAppendPolyData
    from vtkmodules.vtkIOLegacy import vtkPolyDataReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
except ImportError:
    print("no vtk module: skipped")
    sys.exit(77)


def fail(message):
    print("check_pvd: " + message)
    sys.exit(1)


def main():
    pvd, n, parts = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
    root = ET.parse(pvd).getroot()
    if root.get("type") != "Collection":
        fail("not a collection")
    by_time = {}
    for ds in root.iter("DataSet"):
        by_time.setdefault(float(ds.get("timestep")), []).append((int(ds.get("part")), ds.get("file")))
    if not by_time:
        fail("no DataSet entries")
    for time, entries in sorted(by_time.items()):
        if sorted(p for p, _ in entries) != list(range(parts)):
            fail(f"t = {time}: parts {sorted(p for p, _ in entries)}, expected 0..{parts - 1}")
        append = vtkAppendPolyData()
        for _, name in entries:
            reader = vtkPolyDataReader()
            reader.SetFileName(os.path.join(os.path.dirname(pvd), name))
            reader.ReadAllFieldsOn()
            reader.Update()
            if not reader.IsFilePolyData():
                fail(f"{name}: not legacy POLYDATA")
            piece = reader.GetOutput()
            t = piece.GetFieldData().GetArray("time")
            if t is None or t.GetValue(0) != time:
                fail(f"{name}: field data time differs from the collection's {time}")
            append.AddInputData(piece)
        append.Update()
        whole = append.GetOutput()
        if whole.GetNumberOfPoints() != n:
            fail(f"t = {time}: {whole.GetNumberOfPoints()} points, expected {n}")
        ids = sorted(vtk_to_numpy(whole.GetPointData().GetArray("id")).tolist())
        if ids != list(range(n)):
            fail(f"t = {time}: the ids are not 0..{n - 1} once each")
    print(f"ok: {len(by_time)} times x {parts} parts, {n} particles each")


main()
