#!/usr/bin/env python3
"""The input's vertex colours and texture reach the result (issue 15, formats): a coloured PLY
(red green blue + s t + TextureFile) and a textured OBJ (v x y z r g b, vt, MTL map_Kd, a PNG),
both made here from the phantom with colours and texture coordinates that are linear functions of
the position, go through planner-cli run fat-grafting. Checked from the files alone: the input's
vertices that did not move keep their colours byte for byte; every other vertex's colour and
texture coordinate is the linear function at its place before the run (so the blend is
barycentric), within rounding; trimesh reads result.ply's and result.obj's colours, texture
coordinates and image; the VTP carries Colors and TCoords beside displacement_mm; a textured VTP
in RAS (as 3D Slicer saves one) comes back as a VTP in RAS, at the LPS run's place; the region files
are in result.*'s unit; compare --out-format vtp writes compared.vtp.

usage: attributes_carried.py PLANNER_CLI SOURCE_DIR WORK_DIR
"""
import base64
import json
import shutil
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
import zlib
from pathlib import Path

import numpy as np
import trimesh

cli, src, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
markers = src / "resources/models/phantom-left-cheek.mrk.json"
failures = []
checks = 0


def check(ok, what):
    global checks
    checks += 1
    print(("ok    " if ok else "FAIL  ") + what)
    if not ok:
        failures.append(what)


phantom = trimesh.load(src / "resources/models/phantom-head.ply", process=False, force="mesh")
V0, F0 = np.asarray(phantom.vertices), np.asarray(phantom.faces)
lo, extent = V0.min(0), (V0.max(0) - V0.min(0)).max()


def colour_of(P):
    """RGB as a linear function of the position (mm), 0..255 over the head."""
    return (P - lo) / extent * 255.0


def uv_of(P):
    return (P[:, :2] - lo[:2]) / extent


C0 = np.round(colour_of(V0)).astype(np.uint8)
UV0 = uv_of(V0)


def png(path, size=4):
    """A tiny RGB PNG (zlib and struct only)."""
    raw = b"".join(b"\0" + b"".join(bytes([(60 * x) % 256, (60 * y) % 256, 128]) for x in range(size)) for y in range(size))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", size, size, 8, 2, 0, 0, 0)) +
                     chunk(b"IDAT", zlib.compress(raw)) + chunk(b"IEND", b""))


if work.exists():
    shutil.rmtree(work)
work.mkdir(parents=True)
png(work / "skin.png")

# The coloured PLY: double xyz, uchar rgb, float s t, the image named in a comment.
ply = work / "coloured.ply"
vertex = np.zeros(len(V0), dtype=[("p", "<f8", 3), ("c", "u1", 3), ("uv", "<f4", 2)])
vertex["p"], vertex["c"], vertex["uv"] = V0, C0, UV0
faces = np.zeros(len(F0), dtype=[("n", "u1"), ("f", "<i4", 3)])
faces["n"], faces["f"] = 3, F0
header = ("ply\nformat binary_little_endian 1.0\ncomment TextureFile skin.png\n"
          f"element vertex {len(V0)}\nproperty double x\nproperty double y\nproperty double z\n"
          "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float s\nproperty float t\n"
          f"element face {len(F0)}\nproperty list uchar int vertex_indices\nend_header\n")
ply.write_bytes(header.encode() + vertex.tobytes() + faces.tobytes())

# The textured OBJ: colours on the v lines (0..1), one vt per vertex, a material with the image.
obj = work / "textured.obj"
(work / "textured.mtl").write_text("newmtl skin\nKd 1 1 1\nmap_Kd skin.png\n")
lines = ["mtllib textured.mtl"]
lines += [f"v {x!r} {y!r} {z!r} {r / 255!r} {g / 255!r} {b / 255!r}" for (x, y, z), (r, g, b) in zip(V0.tolist(), C0.tolist())]
lines += [f"vt {u!r} {v!r}" for u, v in UV0.tolist()]
lines += ["usemtl skin"] + [f"f {a + 1}/{a + 1} {b + 1}/{b + 1} {c + 1}/{c + 1}" for a, b, c in F0.tolist()]
obj.write_text("\n".join(lines) + "\n")


def run(model, out, *extra):
    cmd = [cli, "run", "fat-grafting", "--model", str(model), "--units", "mm", "--markers", str(markers),
           "--volume-cm3", "10", "--out", str(out), "--force", *extra]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"planner-cli failed ({done.returncode}): {done.stderr}")
    return json.loads((out / "report.json").read_text())


def before_positions(out, V, frame=np.ones(3)):
    """Each result vertex's place before the run: region-before.ply's where region-after.ply holds
    the vertex (same numbering, same unit and frame as the result), else where it is (it did not
    move). `frame`: the sign flips that take the region files to V's frame (RAS to LPS)."""
    rb = np.asarray(trimesh.load(out / "region-before.ply", process=False, force="mesh").vertices) * frame
    ra = np.asarray(trimesh.load(out / "region-after.ply", process=False, force="mesh").vertices) * frame
    at = {tuple(p): i for i, p in enumerate(ra.tolist())}
    P = V.copy()
    hits = 0
    for k, p in enumerate(V.tolist()):
        i = at.get(tuple(p))
        if i is not None:
            P[k] = rb[i]
            hits += 1
    return P, hits


def check_attributes(name, V, C, UV, out, colour_tol=1.6, uv_tol=1e-5, frame=np.ones(3)):
    n0 = len(V0)
    kept = np.zeros(len(V), bool)
    kept[:n0] = np.abs(V[:n0] - V0).max(1) < 1e-9
    check(kept.sum() > 0.9 * n0, f"{name}: {kept.sum()} of {n0} input vertices did not move")
    if C is not None:
        check(np.array_equal(C[:n0][kept[:n0]], C0[kept[:n0]]),
              f"{name}: colours of the vertices that did not move are the input's, byte for byte")
    P, hits = before_positions(out, V, frame)
    check(hits > 100, f"{name}: {hits} result vertices found in region-after.ply (same unit, same bits)")
    others = ~kept
    check(others.sum() > 100, f"{name}: {others.sum()} vertices added or moved")
    if C is not None:
        err = np.abs(C[others].astype(float) - colour_of(P[others])).max()
        check(err <= colour_tol, f"{name}: their colours are the blend at their place before the run (max error {err:.2f} of 255)")
    if UV is not None:
        err = np.abs(UV[others] - uv_of(P[others])).max()
        check(err <= uv_tol, f"{name}: their texture coordinates too (max error {err:.1e})")


def read_vtp(path):
    """planner-cli's VTP (binary, base64 inline): the XML root and {name: array}, "Points" for the points."""
    root = ET.parse(path).getroot()
    arrays = {}
    for arr in root.iter("DataArray"):
        raw = base64.b64decode("".join(arr.text.split()))
        n = int(np.frombuffer(raw[:4], "<u4")[0])
        kind = {"Float64": "<f8", "Float32": "<f4", "UInt8": "u1", "Int64": "<i8", "Int32": "<i4"}[arr.get("type")]
        values = np.frombuffer(raw[4:4 + n], kind)
        comps = int(arr.get("NumberOfComponents", "1"))
        arrays[arr.get("Name") or "Points"] = values.reshape(-1, comps) if comps > 1 else values
    return root, arrays


def ascii_vtp(path, V, F, C, UV, space, texture):
    """A VTP as 3D Slicer saves a model: the frame and the texture's file in field data strings."""
    def numbers(a):
        return " ".join(repr(x) for x in np.ravel(a).tolist())

    def chars(text):  # VTK's ascii string array: the bytes, each value ended by a 0
        return " ".join(str(b) for b in text.encode()) + " 0"
    path.write_text(f"""<?xml version="1.0"?>
<VTKFile type="PolyData" version="1.0" byte_order="LittleEndian" header_type="UInt64">
<PolyData>
<FieldData>
<Array type="String" Name="SPACE" NumberOfTuples="1" format="ascii">{chars(space)}</Array>
<Array type="String" Name="TextureFile" NumberOfTuples="1" format="ascii">{chars(texture)}</Array>
</FieldData>
<Piece NumberOfPoints="{len(V)}" NumberOfPolys="{len(F)}">
<PointData Scalars="Colors" TCoords="TCoords">
<DataArray type="UInt8" Name="Colors" NumberOfComponents="3" format="ascii">{numbers(C)}</DataArray>
<DataArray type="Float32" Name="TCoords" NumberOfComponents="2" format="ascii">{numbers(UV.astype(float))}</DataArray>
</PointData>
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">{numbers(V.astype(float))}</DataArray></Points>
<Polys>
<DataArray type="Int64" Name="connectivity" format="ascii">{numbers(F)}</DataArray>
<DataArray type="Int64" Name="offsets" format="ascii">{numbers(np.arange(1, len(F) + 1) * 3)}</DataArray>
</Polys>
</Piece>
</PolyData>
</VTKFile>
""")


# 1. PLY in, PLY out.
out = work / "out-ply"
report = run(ply, out)
mesh = trimesh.load(out / "result.ply", process=False, force="mesh")
raw = mesh.metadata["_ply_raw"]["vertex"]["data"]
V = np.stack([raw[k] for k in ("x", "y", "z")], axis=1).astype(float)
C = np.stack([raw[k] for k in ("red", "green", "blue")], axis=1)
UV = np.stack([raw["s"], raw["t"]], axis=1).astype(float)
check(len(V) == report["result_vertices"] and len(mesh.faces) == report["result_triangles"],
      "trimesh reads result.ply's vertices, colours and faces")
uv = getattr(mesh.visual, "uv", None)
check(uv is not None and len(uv) == len(mesh.vertices), f"trimesh sees result.ply's texture coordinates ({None if uv is None else len(uv)})")
check(b"comment TextureFile texture.png" in (out / "result.ply").read_bytes()[:1000] and (out / "texture.png").is_file(),
      "result.ply names texture.png, copied beside it")
check_attributes("result.ply", V, C, UV, out, uv_tol=1e-6)
va = report.get("vertex_attributes", {})
check(va.get("colours") is True and va.get("texture_coordinates") is True and va.get("texture_image") == "texture.png",
      f"report.json vertex_attributes {json.dumps(va)[:120]}")
mf = report.get("mesh_files", {})
check(mf.get("unit") == "mm" and "region-before.ply" in mf.get("files", []), f"report.json mesh_files {mf}")
check(b"comment unit mm" in (out / "region-before.ply").read_bytes()[:300], "region-before.ply says unit mm")

# 2. The same PLY, written as VTP: Colors (RGBA) and TCoords beside the active displacement_mm.
out = work / "out-vtp"
report = run(ply, out, "--out-format", "vtp")
root, arrays = read_vtp(out / "result.vtp")
point_data = root.find(".//PointData")
check(point_data.get("Scalars") == "displacement_mm" and point_data.get("TCoords") == "TCoords",
      f"VTP point data: active scalars displacement_mm, TCoords ({point_data.attrib})")
check("Colors" in arrays and arrays["Colors"].shape == (report["result_vertices"], 4), "VTP has Colors (RGBA)")
check_attributes("result.vtp", arrays["Points"], arrays["Colors"][:, :3], arrays["TCoords"], out, uv_tol=1e-6)

# 2b. A textured VTP in RAS (as 3D Slicer saves a model: x and y negated, SPACE=RAS), the markups
# in LPS: it comes back as result.vtp, in RAS, with the displacement scalar, colours and texture;
# brought back to LPS it is the PLY run's result (not to the bit: the frame's sign flips round the
# markers differently, and the refinement may place a few vertices otherwise).
RAS = np.array([-1.0, -1.0, 1.0])
vtp = work / "slicer-ras.vtp"
ascii_vtp(vtp, V0 * RAS, F0, C0, UV0, "RAS", "skin.png")
out = work / "out-vtp-ras"
report = run(vtp, out)
check(report.get("mesh_files", {}).get("frame") == "RAS" and (out / "result.vtp").is_file(),
      f"a RAS .vtp in gives result.vtp in RAS ({report.get('mesh_files')})")
root, arrays = read_vtp(out / "result.vtp")
point_data = root.find(".//PointData")
check(point_data.get("Scalars") == "displacement_mm" and "TCoords" in arrays and "Colors" in arrays,
      f"result.vtp of the RAS model: displacement_mm, Colors, TCoords ({point_data.attrib})")
check(any(a.get("Name") == "SPACE" for a in root.iter("Array")), "result.vtp says its frame in field data SPACE")
V_lps = arrays["Points"] * RAS
lps_report = json.loads((work / "out-ply" / "report.json").read_text())
lps_result = np.asarray(trimesh.load(work / "out-ply" / "result.ply", process=False, force="mesh").vertices)
box = max(np.abs(V_lps.min(0) - lps_result.min(0)).max(), np.abs(V_lps.max(0) - lps_result.max(0)).max())
check(abs(report["injected_cm3"] - lps_report["injected_cm3"]) < 1e-6 and
      abs(report["max_displacement_mm"] - lps_report["max_displacement_mm"]) < 0.01 and box < 0.01,
      f"result.vtp in RAS, brought to LPS, is the LPS run's result (injected {report['injected_cm3']:.9f} / "
      f"{lps_report['injected_cm3']:.9f} cm³, largest move {report['max_displacement_mm']:.4f} / "
      f"{lps_report['max_displacement_mm']:.4f} mm, bounding boxes {box:.1e} mm apart)")
check_attributes("result.vtp (RAS)", V_lps, arrays["Colors"][:, :3], arrays["TCoords"], out, uv_tol=1e-6, frame=RAS)

# 3. OBJ in, OBJ out: colours on the v lines, vt, result.mtl naming texture.png.
out = work / "out-obj"
report = run(obj, out)
text = (out / "result.obj").read_text()
check("mtllib result.mtl" in text and "map_Kd texture.png" in (out / "result.mtl").read_text(),
      "result.obj names result.mtl, which names texture.png")
V = np.array([[float(w) for w in line.split()[1:4]] for line in text.splitlines() if line.startswith("v ")])
C = np.array([[round(float(w) * 255) for w in line.split()[4:7]] for line in text.splitlines() if line.startswith("v ")])
UV = np.array([[float(w) for w in line.split()[1:3]] for line in text.splitlines() if line.startswith("vt ")])
check(len(UV) == len(V), f"result.obj: one vt per vertex ({len(UV)} for {len(V)})")
check_attributes("result.obj", V, C.astype(np.uint8), UV, out)
textured = trimesh.load(out / "result.obj", process=False, force="mesh")
image = getattr(textured.visual.material, "image", None) if hasattr(textured.visual, "material") else None
check(textured.visual.uv is not None and len(textured.visual.uv) == len(textured.vertices) and image is not None,
      "trimesh reads result.obj with its texture coordinates and image")

# 4. compare --out-format vtp: compared.vtp with the distance as point scalars.
done = subprocess.run([cli, "run", "compare", "--a", str(ply), "--b", str(work / "out-ply" / "result.ply"), "--units", "mm",
                       "--markers", str(markers), "--out", str(work / "out-compare"), "--out-format", "vtp", "--force"],
                      capture_output=True, text=True)
check(done.returncode == 0, f"compare --out-format vtp runs {done.stderr[-200:]}")
compared = work / "out-compare" / "compared.vtp"
check(compared.is_file() and b'Scalars="distance_mm"' in compared.read_bytes(), "compare writes compared.vtp with distance_mm")

print(f"{checks - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
