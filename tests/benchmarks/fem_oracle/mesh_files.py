"""Reads the two inputs the CLI takes: a PLY triangle mesh and a 3D Slicer markups outline.

Everything the oracle computes is in millimetres: a model file's coordinates times its unit
(mm, cm, dm, m) times --scale, exactly as planner-cli imports it; markers are in the model's
frame (coordinateUnits, default mm; RAS flips x and y to the file's LPS frame, as the C++ reader).
"""
import json

import numpy as np

MM_PER_UNIT = {"mm": 1.0, "cm": 10.0, "dm": 100.0, "m": 1000.0}

_PLY_TYPES = {"char": "i1", "uchar": "u1", "int8": "i1", "uint8": "u1", "short": "i2", "ushort": "u2",
              "int16": "i2", "uint16": "u2", "int": "i4", "uint": "u4", "int32": "i4", "uint32": "u4",
              "float": "f4", "float32": "f4", "double": "f8", "float64": "f8"}


def read_ply(path):
    """V #V x 3 (file units), F #F x 3 (int). Binary little-endian or ASCII, triangles only."""
    data = open(path, "rb").read()
    end = data.index(b"end_header") + len(b"end_header")
    end = data.index(b"\n", end) + 1
    header = data[:end].decode("ascii", "replace").splitlines()
    fmt = next(l.split()[1] for l in header if l.startswith("format"))
    elements = []  # (name, count, [(prop name, dtype) | ("list", count dtype, item dtype)])
    for line in header:
        w = line.split()
        if not w:
            continue
        if w[0] == "element":
            elements.append((w[1], int(w[2]), []))
        elif w[0] == "property":
            if w[1] == "list":
                elements[-1][2].append(("list", _PLY_TYPES[w[2]], _PLY_TYPES[w[3]], w[4]))
            else:
                elements[-1][2].append((w[2], _PLY_TYPES[w[1]]))
    V = F = None
    if fmt == "ascii":
        tokens = data[end:].split()
        pos = 0
        for name, count, props in elements:
            rows = []
            for _ in range(count):
                row = []
                for p in props:
                    if p[0] == "list":
                        n = int(tokens[pos]); pos += 1
                        row.append([int(t) for t in tokens[pos:pos + n]]); pos += n
                    else:
                        row.append(float(tokens[pos])); pos += 1
                rows.append(row)
            if name == "vertex":
                V = np.array([[r[i] for i, p in enumerate(props) if p[0] in "xyz"] for r in rows], float)
            elif name == "face":
                F = np.array([r[0] for r in rows], int)
    else:
        assert fmt == "binary_little_endian", fmt
        pos = end
        for name, count, props in elements:
            if all(p[0] != "list" for p in props):
                dt = np.dtype([(p[0], "<" + p[1]) for p in props])
                arr = np.frombuffer(data, dt, count, pos)
                pos += dt.itemsize * count
                if name == "vertex":
                    V = np.stack([arr["x"], arr["y"], arr["z"]], 1).astype(float)
            else:
                # faces: fast path for "list uchar int" triangles with no other property
                assert len(props) == 1 and name == "face", "unsupported PLY layout"
                _, ct, it, _ = props[0]
                dt = np.dtype([("n", "<" + ct), ("i", "<" + it, 3)])
                arr = np.frombuffer(data, dt, count, pos)
                assert np.all(arr["n"] == 3), "only triangle meshes"
                F = arr["i"].astype(int)
                pos += dt.itemsize * count
    return V, F


def read_model_mm(path, units="dm", scale=1.0):
    V, F = read_ply(path)
    return V * (MM_PER_UNIT[units] * scale), F


def read_markers_mm(path):
    """P #P x 3 marker positions in mm, in the model's frame, in outline order."""
    markup = json.load(open(path))["markups"][0]
    to_mm = MM_PER_UNIT[markup.get("coordinateUnits", "mm")]
    P = np.array([cp["position"] for cp in markup["controlPoints"]], float) * to_mm
    if markup.get("coordinateSystem", "LPS") == "RAS":
        P[:, :2] *= -1
    return P


def write_markers(path, P_mm):
    """A ClosedCurve markups file (mm, LPS), as planner-cli reads it."""
    points = [{"id": str(i + 1), "label": f"m-{i + 1}", "position": [float(c) for c in p]}
              for i, p in enumerate(P_mm)]
    doc = {"markups": [{"type": "ClosedCurve", "coordinateSystem": "LPS", "coordinateUnits": "mm",
                        "controlPoints": points}]}
    json.dump(doc, open(path, "w"), indent=1)
