#!/usr/bin/env python3
# `stripview export` read by real clients: VTK 9.1's XML readers (Debian's python3-vtk9, run
# with /usr/bin/python3) and, under ParaView 5.11's pvpython, also ParaView's own PVD reader as
# a user opens the file. A run with two plate fields, pins and a sheave with a body field is
# exported with --all-frames --quantities strain,twist, and the readers must find:
#   - in every frame's .vtm the blocks plates, pins, sheaves (by name) and nothing else;
#   - the plates' point arrays "stress [MPa]", "tension [N]", "strain [-]", "twist [rad]"
#     (and Normals), cell array "plate"; the bodies' "contact_force [N]", cell array "body":
#     no array in both (only Normals);
#   - over the run, each array's range equal to what `stripview info --json` reports;
#   - the .pvd's times equal to the run's frame times.
# And the demo's .vtm (bodies without a field) with its blocks of the same names, opened by
# VTK's reader and by ParaView as a user opens a file.
#
#   pvpython tests/cli/export_vtk_check.py build/stripview
#   /usr/bin/python3 tests/cli/export_vtk_check.py build/stripview --vtk-only
# Exit 0: passed; 1: a check failed (each printed); 77: no VTK for this python (skipped).
import json
import os
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

try:
    from vtkmodules.vtkIOXML import vtkXMLMultiBlockDataReader
    from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
except ImportError as e:
    print(f"SKIP: no VTK in {sys.executable} ({e}): install python3-vtk9 or paraview")
    sys.exit(77)

from vtkmodules.vtkCommonCore import vtkVersion

pvs = None
if "--vtk-only" not in sys.argv:  # python3-paraview also puts paraview on /usr/bin/python3's path
    try:
        import paraview.simple as pvs  # pvpython
        from paraview import servermanager
    except ImportError:
        pvs = None

CSV = """# field,stress,MPa
# field,tension,N
# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003
# plate_type,inner,0.0081,0.0129,0.006,0.0014,0.0098,0.003
# body_type,pin,pin,0.02,0,0,0.003,0,0.0025,0.002,0.0005,0.002
# body_type,sheave,sheave,0.19,0.03,0.1,0.02,0.03
# body_field,contact_force,N
frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1,stress.f0,stress.g0,stress.f1,stress.g1,tension.f0,tension.g0,tension.f1,tension.g1
0,0,0,-0.00435,0,0,0.00435087,0,0,0,0.0001,1e-4,-1e-4,10,0,12,0,1500,0,1510,0
0,1,1,0.00435,0,0,0.012450405,0,0,0.1,0.1,0,2e-4,5,0,6,0,1400,0,1390,0
0.001,0,0,-0.00435,0.0001,0,0.004350435,0.0001,0,0,0.0002,1e-4,-1e-4,11,0,13,0,1520,0,1530,0
0.001,1,1,0.00435,0.0001,0,0.01244919,0.0001,0,0,-0.0001,0,0,4,0,7,0,1380,0,1370,0
frame_time,body,type,x,y,z,qw,qx,qy,qz,field
0,0,0,-0.00435,0,0,1,0,0,0,800
0,1,0,0.00435,0,0,1,0,0,0,950
0,2,1,0,-0.06,0,1,0,0,0,0
0.001,0,0,-0.00435,0.0001,0,1,0,0,0,820
0.001,1,0,0.00435,0.0001,0,1,0,0,0,1020
0.001,2,1,0,-0.06,0,1,0,0,0,5
"""

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)
        print("FAIL:", what)


def close(a, b):
    return abs(a - b) <= 1e-6 * max(abs(a), abs(b)) + 1e-12


def run(binary, *args):
    r = subprocess.run([binary, *args], capture_output=True, text=True)
    if r.returncode != 0:
        print(f"FAIL: stripview {' '.join(args)}: exit {r.returncode}: {r.stderr}")
        sys.exit(1)
    return r.stdout


def blocks(mb):
    """{name: vtkPolyData} of a multiblock's top level."""
    out = {}
    for i in range(mb.GetNumberOfBlocks()):
        out[mb.GetMetaData(i).Get(vtkCompositeDataSet.NAME())] = mb.GetBlock(i)
    return out


def arrays(data):
    return {data.GetArrayName(i): data.GetArray(i) for i in range(data.GetNumberOfArrays())}


def read_vtm(path):
    r = vtkXMLMultiBlockDataReader()
    r.SetFileName(path)
    r.Update()
    check(r.GetErrorCode() == 0, f"{path}: VTK reader error {r.GetErrorCode()}")
    return r.GetOutput()


def widen(ranges, name, array):
    lo, hi = array.GetRange()
    old = ranges.get(name, (lo, hi))
    ranges[name] = (min(old[0], lo), max(old[1], hi))


def main(binary):
    with tempfile.TemporaryDirectory(prefix="stripview-vtk-") as tmp:
        return checks(binary, tmp)


def checks(binary, tmp):
    start = time.monotonic()
    csv = os.path.join(tmp, "run.csv")
    with open(csv, "w") as f:
        f.write(CSV)
    info = json.loads(run(binary, "info", "--json", csv))
    pvd = os.path.join(tmp, "run.pvd")
    run(binary, "export", csv, "--all-frames", "--quantities", "strain,twist", "--tessellation", "coarse", "-o", pvd)

    plate_arrays = {"Normals", "stress [MPa]", "tension [N]", "strain [-]", "twist [rad]"}
    body_arrays = {"Normals", "contact_force [N]"}
    entries = ET.parse(pvd).getroot().find("Collection").findall("DataSet")
    check([float(e.get("timestep")) for e in entries] == [0.0, 0.001], "the .pvd's times are the frames'")
    ranges = {}
    for e in entries:
        vtm = os.path.join(tmp, e.get("file"))
        b = blocks(read_vtm(vtm))
        check(sorted(b) == ["pins", "plates", "sheaves"], f"{vtm}: blocks {sorted(b)}")
        if sorted(b) != ["pins", "plates", "sheaves"]:
            continue
        p = b["plates"]
        check(set(arrays(p.GetPointData())) == plate_arrays, f"plates' point arrays {sorted(arrays(p.GetPointData()))}")
        check(set(arrays(p.GetCellData())) == {"plate"}, f"plates' cell arrays {sorted(arrays(p.GetCellData()))}")
        check(p.GetPointData().GetScalars().GetName() == "stress [MPa]", "plates coloured by stress first")
        for name, a in arrays(p.GetPointData()).items():
            widen(ranges, name, a)
        widen(ranges, "plate", p.GetCellData().GetArray("plate"))
        for kind in ("pins", "sheaves"):
            d = b[kind]
            check(d.GetNumberOfPoints() > 0, f"{kind}: no points")
            check(set(arrays(d.GetPointData())) == body_arrays, f"{kind}' point arrays {sorted(arrays(d.GetPointData()))}")
            check(set(arrays(d.GetCellData())) == {"body"}, f"{kind}' cell arrays {sorted(arrays(d.GetCellData()))}")
            widen(ranges, "contact_force [N]", d.GetPointData().GetArray("contact_force [N]"))
            widen(ranges, kind + " body", d.GetCellData().GetArray("body"))
    check(set(plate_arrays) & set(body_arrays) == {"Normals"}, "no array of both plates and bodies")
    # The ranges over the run, as `info --json` reports them.
    for fld in info["fields"]:
        name = f"{fld['name']} [{fld['unit']}]"
        got = ranges.get(name, (None, None))
        check(got[0] is not None and close(got[0], fld["min"]) and close(got[1], fld["max"]),
              f"{name}: range {got}, info says {fld['min']} .. {fld['max']}")
    bf = info["body_field"]
    got = ranges.get("contact_force [N]", (None, None))
    check(got[0] is not None and close(got[0], bf["min"]) and close(got[1], bf["max"]),
          f"contact_force [N]: range {got}, info says {bf['min']} .. {bf['max']}")
    got = ranges.get("strain [-]", (None, None))
    check(got[0] is not None and close(got[0], info["strain"]["min"]) and close(got[1], info["strain"]["max"]),
          f"strain [-]: range {got}, info says {info['strain']}")
    check(ranges.get("plate") == (0, 1), f"plate ids {ranges.get('plate')}")
    check(ranges.get("pins body") == (0, 1) and ranges.get("sheaves body") == (2, 2),
          f"body ids: pins {ranges.get('pins body')}, sheaves {ranges.get('sheaves body')}")

    # The demo (its bodies carry no field): the blocks, and no plate array in a body block.
    demo = os.path.join(tmp, "demo.vtm")
    run(binary, "export", "--tessellation", "coarse", "--quantities", "all", "-o", demo)
    b = blocks(read_vtm(demo))
    check(sorted(b) == ["pins", "plates", "sheaves"], f"demo blocks {sorted(b)}")
    if "plates" in b:
        names = set(arrays(b["plates"].GetPointData()))
        check({"stress [MPa]", "strain [-]", "twist_rate [rad/m]", "curvature [1/m]", "slope [-]"} <= names,
              f"demo plates' arrays {sorted(names)}")
    for kind in ("pins", "sheaves"):
        if kind in b:
            check(set(arrays(b[kind].GetPointData())) == {"Normals"}, f"demo {kind}' arrays")

    # ParaView's own reader of the .pvd, as a user opens it (pvpython only).
    if pvs is not None:
        reader = pvs.PVDReader(FileName=pvd)
        check(list(reader.TimestepValues) == [0.0, 0.001], f"ParaView's times {list(reader.TimestepValues)}")
        reader.UpdatePipeline(0.001)
        data = servermanager.Fetch(reader)
        b = blocks(data)
        check(sorted(b) == ["pins", "plates", "sheaves"], f"ParaView's blocks {sorted(b)}")
        if "pins" in b:
            lo, hi = b["pins"].GetPointData().GetArray("contact_force [N]").GetRange()
            check((lo, hi) == (820, 1020), f"ParaView: pins' contact force at t = 0.001: {lo} .. {hi}")
        if "plates" in b:
            check(b["plates"].GetPointData().GetArray("contact_force [N]") is None, "ParaView: no body field on plates")
        # The demo's .vtm as ParaView opens a file by its name.
        demo_reader = pvs.OpenDataFile(demo)
        check(demo_reader is not None, "ParaView cannot open the demo's .vtm")
        if demo_reader is not None:
            b = blocks(servermanager.Fetch(demo_reader))
            check(sorted(b) == ["pins", "plates", "sheaves"], f"ParaView: demo blocks {sorted(b)}")
            if "plates" in b:
                names = set(arrays(b["plates"].GetPointData()))
                check({"stress [MPa]", "stress_minus_z [MPa]", "tension [N]"} <= names, f"ParaView: demo arrays {names}")
    print(f"{'ParaView ' + servermanager.vtkSMProxyManager.GetParaViewSourceVersion() if pvs else 'VTK'}"
          f" (VTK {vtkVersion.GetVTKVersion()}): {len(failures)} failures, {time.monotonic() - start:.1f} s; ranges: {ranges}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
