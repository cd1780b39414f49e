"""Can the facing of an open scan be told from its shape? (issue 12, "open scans facing inward")

For each head (phantom, shared head) and each open variant of open_heads.py, and for patches of
radius 15/30/50 mm around every site of sites.py, prints two size-free cues, both positive for a
surface facing outward when the surface bulges outward:
  flux    sum of area vectors . (centroid - area centroid), / A^1.5  (geometry/orientation.h's hint)
  fanvol  signed volume with every open loop closed by a fan at its centroid, / A^1.5
A scan turned inside out gives the same numbers negated.

  python3 tests/broad/open_scan_facing.py | sort -k6 -g
"""
import os
import sys

import numpy as np
import trimesh

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from open_heads import VARIANTS, open_variant  # noqa: E402
from sites import SITES  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
HEADS = [("phantom", os.path.join(HERE, "../../resources/models/phantom-head.ply"), 1.0),
         ("shared", "/work/shared/models/lee-perry-smith-head.ply", 50.0)]


def boundary_loops(m):
    F = m.faces
    e = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    _, inv, count = np.unique(np.sort(e, axis=1), axis=0, return_inverse=True, return_counts=True)
    nxt = {a: b for a, b in e[count[inv.ravel()] == 1]}
    seen, loops = set(), []
    for s in list(nxt):
        if s in seen:
            continue
        loop, v = [s], nxt[s]
        seen.add(s)
        while v != s and v not in seen and v in nxt:
            loop.append(v)
            seen.add(v)
            v = nxt[v]
        loops.append(loop)
    return loops


def cues(m):
    V, F = m.vertices, m.faces
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    cross = np.cross(b - a, c - a)
    w = 0.5 * np.linalg.norm(cross, axis=1)
    area = w.sum()
    centre = (a + b + c) / 3
    g = (centre * w[:, None]).sum(0) / area
    flux = (0.5 * cross * (centre - g)).sum()
    volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6
    loops = boundary_loops(m)
    for loop in loops:
        o = V[loop].mean(0)
        for i in range(len(loop)):
            p, q = V[loop[i]], V[loop[(i + 1) % len(loop)]]
            volume += np.dot(q, np.cross(p, o)) / 6
    return flux / area ** 1.5, volume / area ** 1.5, len(loops)


def patch(m, centre, radius):
    keep = np.linalg.norm(m.triangles_center - centre, axis=1) < radius
    F = m.faces[keep]
    used = np.unique(F)
    remap = np.full(len(m.vertices), -1)
    remap[used] = np.arange(len(used))
    return trimesh.Trimesh(m.vertices[used], remap[F], process=False)


def main():
    for head, path, mm_per_unit in HEADS:
        if not os.path.exists(path):
            continue
        m = trimesh.load(path, process=False)
        cases = [(v, open_variant(m, head, v, mm_per_unit)) for v in VARIANTS]
        for (kind, side), centre in SITES[head].items():
            for r in (15, 30, 50):
                cases.append((f"{kind}-{side}-r{r}", patch(m, np.array(centre), r / mm_per_unit)))
        for name, mesh in cases:
            f, v, n = cues(mesh)
            print(f"{head:8s} {name:28s} loops {n:3d}  flux {f:+.4f}  fanvol {v:+.4f}")


if __name__ == "__main__":
    main()
