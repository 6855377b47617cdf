#!/usr/bin/env python3
"""Check LiquidSim's particle and mesh exports with the readers real users have.

Not run by CI (it needs `pip install vtk bpy`, several hundred MB). Run it by hand after changing
anything in crates/scene/src/io/:

    python3 -m venv /tmp/venv && /tmp/venv/bin/pip install vtk bpy
    /tmp/venv/bin/python tools/check_exports.py            # check
    /tmp/venv/bin/python tools/check_exports.py --fixtures tests/data/vtk9   # also (re)write fixtures

What it does:
1. `cargo run -p liquidsim-scene --example formats_check -- write DIR` writes a known 1000-particle
   lattice frame (particle i at (i%10, i//10%10, i//100) * 0.1 m, velocity (i, -i, 2i) mm/s,
   fluid id i%3, frame 42, time 1.75 s) as .lsf/.vtk/.ply, and a unit cube mesh as .ply/.obj.
2. VTK (the library under ParaView): vtkUnstructuredGridReader and vtkGenericDataObjectReader read
   particles.vtk (points, VTK_VERTEX cells, velocity vectors, fluid_id scalars, TIME/CYCLE field
   data); vtkPLYReader reads particles.ply and mesh.ply; vtkOBJReader reads mesh.obj.
3. VTK writes files of its own (legacy 5.1 ASCII and BINARY, 4.2 BINARY, PLY) that our reader
   must read back (`formats_check read FILE`); with --fixtures they are kept as test data.
4. Blender (bpy): bpy.ops.wm.ply_import of particles.ply and mesh.ply, bpy.ops.wm.obj_import of
   mesh.obj: vertex counts, coordinates and axes, the vx/vy/vz/fluid_id attributes, faces and
   custom normals.
Prints one line per check and exits non-zero if any failed.
"""

import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
FAILED = []


def check(name, ok, detail=""):
    print(("PASS " if ok else "FAIL ") + name + (f": {detail}" if detail else ""))
    if not ok:
        FAILED.append(name)


def close(a, b, tol=1e-6):
    return all(math.isclose(x, y, rel_tol=tol, abs_tol=tol) for x, y in zip(a, b))


def cargo_example(*args):
    cmd = ["cargo", "run", "-q", "--release", "-p", "liquidsim-scene", "--example", "formats_check", "--", *args]
    return subprocess.run(cmd, cwd=ROOT, check=True, capture_output=True, text=True).stdout


def our_read(path):
    out = {}
    for line in cargo_example("read", str(path)).splitlines():
        key, _, value = line.partition(" ")
        out[key] = value
    return out


def expected_position(i):
    return (i % 10 * 0.1, i // 10 % 10 * 0.1, i // 100 * 0.1)


def expected_velocity(i):
    return (i * 1e-3, -i * 1e-3, 2 * i * 1e-3)


def check_vtk(out, fixtures):
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    print(f"-- VTK {vtk.vtkVersion.GetVTKVersion()}")
    for reader_class in (vtk.vtkUnstructuredGridReader, vtk.vtkGenericDataObjectReader):
        name = reader_class.__name__
        r = reader_class()
        r.SetFileName(str(out / "particles.vtk"))
        r.Update()
        g = r.GetOutput()
        check(f"{name}: output is an unstructured grid", g.GetClassName() == "vtkUnstructuredGrid", g.GetClassName())
        check(f"{name}: 1000 points", g.GetNumberOfPoints() == 1000, str(g.GetNumberOfPoints()))
        check(f"{name}: 1000 VTK_VERTEX cells", g.GetNumberOfCells() == 1000 and all(
            g.GetCellType(i) == vtk.VTK_VERTEX for i in range(g.GetNumberOfCells())))
        pts = vtk_to_numpy(g.GetPoints().GetData())
        check(f"{name}: point 123 at {expected_position(123)}", close(pts[123], expected_position(123)), str(pts[123]))
        pd = g.GetPointData()
        vel = pd.GetVectors()
        check(f"{name}: velocity is the point vectors", vel is not None and vel.GetName() == "velocity")
        if vel is not None:
            v = vtk_to_numpy(vel)
            check(f"{name}: velocity of point 999", close(v[999], expected_velocity(999)), str(v[999]))
        ids = pd.GetArray("fluid_id")
        check(f"{name}: fluid_id unsigned short", ids is not None and ids.GetDataTypeAsString() == "unsigned short")
        if ids is not None:
            check(f"{name}: fluid_id values", list(vtk_to_numpy(ids)[:4]) == [0, 1, 2, 0])
        fd = g.GetFieldData()
        t, c = fd.GetArray("TIME"), fd.GetArray("CYCLE")
        check(f"{name}: TIME and CYCLE field data", t is not None and c is not None
              and t.GetValue(0) == 1.75 and c.GetValue(0) == 42)

    r = vtk.vtkPLYReader()
    r.SetFileName(str(out / "particles.ply"))
    r.Update()
    p = r.GetOutput()
    check("vtkPLYReader: particles.ply has 1000 points", p.GetNumberOfPoints() == 1000, str(p.GetNumberOfPoints()))
    check("vtkPLYReader: particle 123 position", close(p.GetPoint(123), expected_position(123)), str(p.GetPoint(123)))
    r = vtk.vtkPLYReader()
    r.SetFileName(str(out / "mesh.ply"))
    r.Update()
    m = r.GetOutput()
    check("vtkPLYReader: mesh.ply has 8 points, 12 triangles", (m.GetNumberOfPoints(), m.GetNumberOfPolys()) == (8, 12),
          f"{m.GetNumberOfPoints()} points, {m.GetNumberOfPolys()} polys")
    normals = m.GetPointData().GetNormals()
    check("vtkPLYReader: mesh.ply normals", normals is not None and close(
        normals.GetTuple3(7), [1 / math.sqrt(3)] * 3))
    r = vtk.vtkOBJReader()
    r.SetFileName(str(out / "mesh.obj"))
    r.Update()
    o = r.GetOutput()
    check("vtkOBJReader: mesh.obj has 12 triangles", o.GetNumberOfPolys() == 12, str(o.GetNumberOfPolys()))

    # Files written by VTK itself, read back by us.
    made = Path(tempfile.mkdtemp(prefix="vtkmade-"))
    n = 20
    points = vtk.vtkPoints()
    vel = vtk.vtkFloatArray()
    vel.SetName("velocity")
    vel.SetNumberOfComponents(3)
    dens = vtk.vtkFloatArray()
    dens.SetName("density")
    grid = vtk.vtkUnstructuredGrid()
    for i in range(n):
        points.InsertNextPoint(0.05 * i, 1.0 - 0.025 * i, 0.5)
        vel.InsertNextTuple3(i, 0.5 * i, -1.0)
        dens.InsertNextValue(1000.0 + i)
    grid.SetPoints(points)
    for i in range(n):
        grid.InsertNextCell(vtk.VTK_VERTEX, 1, [i])
    grid.GetPointData().AddArray(dens)
    grid.GetPointData().AddArray(vel)
    variants = {
        "ugrid_ascii_5.1.vtk": (False, None),
        "ugrid_binary_5.1.vtk": (True, None),
        "ugrid_binary_4.2.vtk": (True, 42),
        "ugrid_ascii_4.2.vtk": (False, 42),
    }
    for file, (binary, version) in variants.items():
        w = vtk.vtkUnstructuredGridWriter()
        w.SetFileName(str(made / file))
        w.SetInputData(grid)
        if binary:
            w.SetFileTypeToBinary()
        if version:
            w.SetFileVersion(version)
        w.Write()
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    verts = vtk.vtkCellArray()
    for i in range(n):
        verts.InsertNextCell(1, [i])
    poly.SetVerts(verts)
    poly.GetPointData().SetVectors(vel)
    w = vtk.vtkPolyDataWriter()
    w.SetFileName(str(made / "polydata_binary_5.1.vtk"))
    w.SetInputData(poly)
    w.SetFileTypeToBinary()
    w.Write()
    w = vtk.vtkPLYWriter()
    w.SetFileName(str(made / "vtk_binary_be.ply"))
    w.SetInputData(poly)
    w.SetFileTypeToBinary()
    w.SetDataByteOrderToBigEndian()
    w.Write()
    for file in sorted(os.listdir(made)):
        got = our_read(made / file)
        last = [float(x) for x in got["last_position"].split()]
        ok = got["count"] == str(n) and close(last, (0.05 * 19, 1.0 - 0.025 * 19, 0.5))
        if file.endswith(".vtk"):
            lv = [float(x) for x in got["last_velocity"].split()]
            ok = ok and close(lv, (19.0, 9.5, -1.0))
        check(f"our reader reads VTK's {file}", ok, str(got))
    if fixtures:
        fixtures.mkdir(parents=True, exist_ok=True)
        for file in os.listdir(made):
            shutil.copy(made / file, fixtures / file)
        print(f"wrote fixtures to {fixtures}")


def check_blender(out):
    try:
        import bpy
    except ImportError:
        check("bpy importable (pip install bpy)", False)
        return
    print(f"-- Blender {bpy.app.version_string}")
    bpy.ops.wm.read_factory_settings(use_empty=True)
    res = bpy.ops.wm.ply_import(filepath=str(out / "particles.ply"))
    check("ply_import particles.ply finished", res == {"FINISHED"}, str(res))
    obj = bpy.data.objects.get("particles")
    if obj is None:
        check("particles object exists", False)
        return
    me = obj.data
    check("particles: 1000 vertices, no faces", (len(me.vertices), len(me.polygons)) == (1000, 0))
    # Axes: particle 1 is +x, 10 is +y, 100 is +z; Blender's importer keeps PLY's axes by default.
    for i in (1, 10, 100, 123):
        check(f"particles: vertex {i} at {expected_position(i)}", close(me.vertices[i].co, expected_position(i)),
              str(tuple(me.vertices[i].co)))
    attrs = {a.name: a for a in me.attributes}
    for name in ("vx", "vy", "vz", "fluid_id"):
        check(f"particles: attribute {name} imported", name in attrs)
    if all(n in attrs for n in ("vx", "vy", "vz", "fluid_id")):
        v = [attrs[n].data[999].value for n in ("vx", "vy", "vz")]
        check("particles: velocity of vertex 999", close(v, expected_velocity(999)), str(v))
        check("particles: fluid_id of vertices 0..4", [attrs["fluid_id"].data[i].value for i in range(4)] == [0, 1, 2, 0])

    res = bpy.ops.wm.ply_import(filepath=str(out / "mesh.ply"))
    check("ply_import mesh.ply finished", res == {"FINISHED"}, str(res))
    obj = bpy.data.objects.get("mesh")
    if obj is not None:
        me = obj.data
        check("mesh.ply: 8 vertices, 12 triangles", (len(me.vertices), len(me.polygons)) == (8, 12),
              f"{len(me.vertices)} / {len(me.polygons)}")
        check("mesh.ply: vertex 6 at (0, 1, 1)", close(me.vertices[6].co, (0, 1, 1)))
        check("mesh.ply: first face is (0, 2, 3) as written", tuple(me.polygons[0].vertices) == (0, 2, 3))
        check("mesh.ply: has the custom normals", me.has_custom_normals)
        corner = me.corner_normals[me.polygons[0].loop_start] if hasattr(me, "corner_normals") else None
        if corner is not None:
            check("mesh.ply: normal of vertex 0 is (-1,-1,-1)/sqrt3", close(corner.vector, [-1 / math.sqrt(3)] * 3, 1e-3),
                  str(tuple(corner.vector)))
        fattrs = [a.name for a in me.attributes if a.domain == "FACE"]
        print(f"note mesh.ply: face attributes in Blender: {fattrs} (Blender imports vertex properties only; "
              "front/back are for our renderer)")
    res = bpy.ops.wm.obj_import(filepath=str(out / "mesh.obj"))
    check("obj_import mesh.obj finished", res == {"FINISHED"}, str(res))
    objs = [o for o in bpy.data.objects if o.name.startswith("mesh") and o.name != "mesh"]
    if objs:
        me = objs[0].data
        check("mesh.obj: 8 vertices, 12 faces", (len(me.vertices), len(me.polygons)) == (8, 12),
              f"{len(me.vertices)} / {len(me.polygons)}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--fixtures", type=Path, help="also keep VTK-written files here (tests/data/vtk9)")
    ap.add_argument("--no-blender", action="store_true")
    args = ap.parse_args()
    out = Path(tempfile.mkdtemp(prefix="liquidsim-exports-"))
    cargo_example("write", str(out))
    check("our own reader reads particles.lsf", our_read(out / "particles.lsf")["count"] == "1000")
    check_vtk(out, args.fixtures.resolve() if args.fixtures else None)
    if not args.no_blender:
        check_blender(out)
    print(f"{len(FAILED)} failed" if FAILED else "all checks passed")
    sys.exit(1 if FAILED else 0)


if __name__ == "__main__":
    main()
