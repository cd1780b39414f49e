#!/usr/bin/env python3
"""Every model planner-cli writes is read by another program's reader (issue 15, formats):
trimesh for PLY, STL and OBJ; legacy VTK (meshio reads no POLYDATA) and VTP (XML) parsed here
from their specifications, with numpy and the standard library. Also: a model stated in RAS (as 3D Slicer writes "# SPACE=RAS") with the
markups in LPS gives the same result as the LPS model, written back in RAS.

usage: outputs_read_elsewhere.py PLANNER_CLI SOURCE_DIR WORK_DIR
"""
import base64
import json
import re
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import trimesh

cli, src, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
model = src / "resources/models/phantom-head.ply"
markers = src / "resources/models/phantom-left-cheek.mrk.json"
failures = []
checks = 0


def check(ok, what):
    global checks
    checks += 1
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


def run(model_path, out, *extra):
    cmd = [cli, "run", "fat-grafting", "--model", str(model_path), "--units", "mm", "--markers", str(markers),
           "--volume-cm3", "10", "--out", str(out), "--force", *extra]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"planner-cli failed ({done.returncode}): {done.stderr}")
    json.loads(done.stdout)  # stdout is JSON only
    return json.loads((out / "report.json").read_text())


def vtp_arrays(path):
    """{name: array} of a binary (base64, UInt32 header, uncompressed) VTP's point data and points."""
    root = ET.parse(path).getroot()
    if root.get("header_type") != "UInt32" or root.get("compressor"):
        sys.exit("unexpected VTP encoding")
    out = {}
    types = {"Float64": "<f8", "Float32": "<f4", "Int64": "<i8", "Int32": "<i4", "UInt8": "u1"}
    for arr in root.iter("DataArray"):
        raw = base64.b64decode("".join(arr.text.split()))
        n = int(np.frombuffer(raw[:4], "<u4")[0])
        values = np.frombuffer(raw[4:4 + n], types[arr.get("type")])
        comps = int(arr.get("NumberOfComponents", "1"))
        out[arr.get("Name") or "Points"] = values.reshape(-1, comps) if comps > 1 else values
    return out


def legacy_vtk(path):
    """{Points, triangles, point-data arrays} of a binary legacy VTK 4.2 POLYDATA (big-endian)."""
    data = path.read_bytes()
    pos = 0
    out = {}
    npoints = 0

    def line():
        nonlocal pos
        end = data.index(b"\n", pos)
        text = data[pos:end].decode()
        pos = end + 1
        return text

    def block(dtype, count):
        nonlocal pos
        size = np.dtype(dtype).itemsize * count
        values = np.frombuffer(data[pos:pos + size], dtype)
        pos += size
        return values

    kinds = {"double": ">f8", "float": ">f4", "int": ">i4", "vtktypeint64": ">i8"}
    header = [line() for _ in range(4)]
    out["header"] = header[1]
    while pos < len(data):
        words = line().split()
        if not words:
            continue
        if words[0] == "POINTS":
            npoints = int(words[1])
            out["Points"] = block(kinds[words[2]], 3 * npoints).reshape(-1, 3)
        elif words[0] == "POLYGONS":
            n, size = int(words[1]), int(words[2])
            cells = block(">i4", size).reshape(n, 4)
            out["triangles"] = cells[:, 1:]
        elif words[0] == "SCALARS":
            line()  # LOOKUP_TABLE default
            out[words[1]] = block(kinds[words[2]], npoints)
        elif words[0] == "NORMALS":
            out[words[1]] = block(kinds[words[2]], 3 * npoints).reshape(-1, 3)
        elif words[0] in ("POINT_DATA", "CELL_DATA", "FIELD", "METADATA", "INFORMATION", "NAME", "DATA"):
            pass
    return out


results = {}
for fmt in ["ply", "stl", "obj", "vtk", "vtp"]:
    out = work / f"out-{fmt}"
    report = run(model, out, "--out-format", fmt)
    path = out / f"result.{fmt}"
    nv, nf = report["result_vertices"], report["result_triangles"]
    maxd = report["max_displacement_mm"]
    if fmt in ("ply", "stl", "obj"):
        mesh = trimesh.load(path, process=False, force="mesh")
        v, f = np.asarray(mesh.vertices), np.asarray(mesh.faces)
        check(len(f) == nf, f"trimesh reads result.{fmt}: {len(f)} triangles (report {nf})")
        if fmt == "ply":  # (OBJ and STL readers drop the vertices no triangle uses)
            check(len(v) == nv, f"trimesh reads result.{fmt}: {len(v)} vertices (report {nv})")
        results[fmt] = v[f]  # the triangles' corners, #F x 3 x 3
        if fmt == "ply":
            q = np.asarray(mesh.metadata["_ply_raw"]["vertex"]["data"]["quality"])
            check(abs(np.abs(q).max() - maxd) < 1e-4, f"PLY quality = displacement: max |q| {np.abs(q).max():.6f} mm (report {maxd:.6f})")
            n = np.stack([mesh.metadata["_ply_raw"]["vertex"]["data"][k] for k in ("nx", "ny", "nz")], axis=1)
            used = np.unique(f)
            check(np.allclose(np.linalg.norm(n[used], axis=1), 1, atol=1e-5), "PLY normals: unit length on every used vertex")
    elif fmt == "vtk":
        a = legacy_vtk(path)
        check(len(a["Points"]) == nv and len(a["triangles"]) == nf,
              f"legacy VTK: {len(a['Points'])} points, {len(a['triangles'])} triangles")
        d = a.get("displacement_mm")
        check(d is not None and abs(np.abs(d).max() - maxd) < 1e-9, "VTK point data displacement_mm = the displacement")
        check(a.get("Normals") is not None and a["Normals"].shape == (nv, 3), "VTK point data has Normals")
        results[fmt] = a["Points"][a["triangles"]]
    else:
        a = vtp_arrays(path)
        check(len(a["Points"]) == nv, f"VTP XML: {len(a['Points'])} points (report {nv})")
        check(abs(np.abs(a["displacement_mm"]).max() - maxd) < 1e-9, "VTP point data displacement_mm = the displacement")
        check(a["Normals"].shape == (nv, 3), "VTP point data has Normals")
        results[fmt] = a["Points"][a["connectivity"].reshape(-1, 3)]

ref = results["ply"]
for fmt, tolerance in (("obj", 1e-9), ("vtk", 1e-9), ("vtp", 1e-9), ("stl", 1e-4)):  # STL: 32-bit floats
    err = np.abs(results[fmt] - ref).max()
    check(err < tolerance, f"result.{fmt} has the PLY's triangles, corner by corner ({err:.1e} mm)")

# RAS: the phantom as 3D Slicer would save it in RAS (x and y negated, "# SPACE=RAS"), markups in LPS.
lps = trimesh.load(model, process=False, force="mesh")
ras_path = work / "phantom-ras.obj"
with open(ras_path, "w") as obj:
    obj.write("# 3D Slicer output. SPACE=RAS\n")
    for x, y, z in np.asarray(lps.vertices):
        obj.write(f"v {-float(x)!r} {-float(y)!r} {float(z)!r}\n")
    for a, b, c in np.asarray(lps.faces):
        obj.write(f"f {a + 1} {b + 1} {c + 1}\n")
report = run(ras_path, work / "out-ras")
text = (work / "out-ras" / "result.obj").read_text()
check(re.search(r"^# SPACE=RAS$", text, re.M) is not None, "result.obj of a RAS model says SPACE=RAS")
back = trimesh.load(work / "out-ras" / "result.obj", process=False, force="mesh")
corners = np.asarray(back.vertices)[np.asarray(back.faces)]
err = np.abs(corners * [-1, -1, 1] - results["obj"]).max()
check(err < 1e-9, f"the RAS model's result, back in LPS, is the LPS model's result ({err:.1e} mm)")
check(report["inputs"]["model"].get("frame") == "RAS", "report.json inputs.model.frame = RAS")

# compare on the RAS pair: compared.ply is in A's frame (RAS) too, and says so.
done = subprocess.run([cli, "run", "compare", "--a", str(ras_path), "--b", str(work / "out-ras" / "result.obj"), "--units", "mm",
                       "--markers", str(markers), "--out", str(work / "out-ras-compare"), "--force"], capture_output=True, text=True)
check(done.returncode == 0, f"compare runs on the RAS pair {done.stderr[-200:]}")
compared = trimesh.load(work / "out-ras-compare" / "compared.ply", process=False, force="mesh")
check(b"comment SPACE=RAS" in (work / "out-ras-compare" / "compared.ply").read_bytes()[:400], "compared.ply says SPACE=RAS")
err = np.abs(np.asarray(compared.vertices)[np.asarray(compared.faces)] - corners).max()
check(err < 1e-3, f"compared.ply is B in A's RAS frame ({err:.1e} mm from the RAS result)")

print(f"{checks - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
