#!/usr/bin/env python3
"""Shape metrics of fat-grafting run directories (planner-cli run fat-grafting --out DIR):
  scripts/graft-shape-metrics.py DIR...        (needs python3-numpy only)
From DIR/region-before.ply, region-after.ply (the closed model, in result.*'s unit: report.json
mesh_files; metres in older exports; converted to metres here), region.json, report.json:
  newton, seconds      the solver's (report.json)
  slope3mm_deg         median angle between the rest and displaced normals of the skin triangles
                       whose rest centroid is within 3 mm of a fixed skin vertex (the unmoved skin)
  max_inward_mm        max over free skin vertices of -n.(x - X), n the rest area-weighted normal
  disp_over_cap        max displacement / (2 |dV| / skin area), the height of a uniform cap
  overhang_vertices    free vertices whose projection onto the plane of the rim (normal: mean skin
                       normal) lies outside the rim polygon although it lay inside at rest
  overhang_max_mm      how far the farthest of them lies outside the rim polygon (in that plane)
  folds                skin triangles that face the other way in that projection than at rest: the
                       surface folds over itself seen along the normal (a balloon's undercut)
Skin = closed-model triangles not touching the fan centre (a fixed vertex with only fixed
neighbours); for the double layer, triangles with a free vertex."""
import json, struct, sys
import numpy as np

def readply(p):
    b = open(p, 'rb').read()
    h = b[:b.index(b'end_header\n') + 11]
    nv = int(h.split(b'element vertex ')[1].split(b'\n')[0]); nf = int(h.split(b'element face ')[1].split(b'\n')[0])
    o = len(h)
    V = np.frombuffer(b, '<f8', nv * 3, o).reshape(nv, 3); o += nv * 24
    F = np.zeros((nf, 3), int)
    for t in range(nf):
        assert b[o] == 3; F[t] = struct.unpack_from('<3i', b, o + 1); o += 13
    return V, F

def metrics(d):
    rep = json.load(open(d + '/report.json')); reg = json.load(open(d + '/region.json'))
    X, F = readply(d + '/region-before.ply'); x, _ = readply(d + '/region-after.ply')
    files = rep.get('mesh_files')  # the region files' unit; metres in exports without it
    to_m = {'mm': 1e-3, 'cm': 1e-2, 'dm': 1e-1, 'm': 1.0}[files['unit']] * files['scale'] if files else 1.0
    X, x = X * to_m, x * to_m
    fixed = np.zeros(len(X), bool); fixed[reg['fixed']] = True
    nb = [set() for _ in X]
    for a, b, c in F: nb[a] |= {b, c}; nb[b] |= {a, c}; nb[c] |= {a, b}
    centre = np.array([fixed[i] and len(nb[i]) > 0 and all(fixed[j] for j in nb[i]) for i in range(len(X))])
    skin = F[~centre[F].any(1) & ~fixed[F].all(1) | (~centre[F].any(1) & (reg['closing'] == 'fan'))]
    if reg['closing'] != 'fan':  # double layer: the copy is all fixed; skin = triangles with a free vertex or not all fixed
        skin = F[~fixed[F].all(1)]
    def normals(P, T):
        n = np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]); return n
    n0 = normals(X, skin); n1 = normals(x, skin)
    cosang = (n0 * n1).sum(1) / np.linalg.norm(n0, axis=1) / np.linalg.norm(n1, axis=1)
    ang = np.degrees(np.arccos(np.clip(cosang, -1, 1)))
    # rim: fixed vertices of skin triangles
    rimv = np.unique(skin[fixed[skin]])
    cen = X[skin].mean(1)
    dist = np.array([np.sqrt(((X[rimv] - c) ** 2).sum(1)).min() for c in cen])
    near = dist <= 3e-3
    slope = float(np.median(ang[near])) if near.any() else float('nan')
    # vertex normals at rest (area weighted, skin)
    vn = np.zeros_like(X)
    for c in range(3): np.add.at(vn, skin[:, c], n0)
    vn /= np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-30)
    free = np.unique(skin[~fixed[skin]])
    u = x - X
    inward = -(u[free] * vn[free]).sum(1)
    area = 0.5 * np.linalg.norm(n0, axis=1).sum()
    dV = rep.get('requested_cm3', rep['parameters']['volume_cm3']) * 1e-6
    cap = 2 * abs(dV) / area
    maxdisp = np.linalg.norm(u[free], axis=1).max()
    # overhang: free vertices whose projection on the rim's plane falls outside the rim polygon
    # (ordered by the skin's border edges)
    from collections import defaultdict
    cnt = defaultdict(int); dirn = {}
    for t in skin:
        for k in range(3):
            a, b = t[k], t[(k + 1) % 3]; cnt[(min(a, b), max(a, b))] += 1; dirn[(min(a, b), max(a, b))] = (a, b)
    nxt = {dirn[e][0]: dirn[e][1] for e, c in cnt.items() if c == 1}
    loop = [next(iter(nxt))]
    while nxt[loop[-1]] != loop[0] and len(loop) <= len(nxt): loop.append(nxt[loop[-1]])
    R = X[loop]; c0 = R.mean(0); nrm = vn[free].mean(0); nrm /= np.linalg.norm(nrm)
    e1 = np.cross(nrm, [1, 0, 0] if abs(nrm[0]) < 0.9 else [0, 1, 0]); e1 /= np.linalg.norm(e1); e2 = np.cross(nrm, e1)
    P2 = lambda P: np.c_[(P - c0) @ e1, (P - c0) @ e2]
    def contains(poly, pts):  # even-odd rule
        inside = np.zeros(len(pts), bool)
        for k in range(len(poly)):
            (x1, y1), (x2, y2) = poly[k], poly[(k + 1) % len(poly)]
            cross = ((y1 > pts[:, 1]) != (y2 > pts[:, 1]))
            xs = x1 + (pts[:, 1] - y1) * (x2 - x1) / np.where(y2 != y1, y2 - y1, 1e-300)
            inside ^= cross & (pts[:, 0] < xs)
        return inside
    poly = P2(R)
    inside = contains(poly, P2(x[free]))
    rim_ok = contains(poly, P2(X[free]))
    over = ~inside & rim_ok
    overhang = int(over.sum())
    def projected_area(P):
        Q = P2(P)
        a, b, c = Q[skin[:, 0]], Q[skin[:, 1]], Q[skin[:, 2]]
        return (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0])
    rest_area, now_area = projected_area(X), projected_area(x)
    folds = int(((np.sign(rest_area) != np.sign(now_area)) & (np.abs(rest_area) > 1e-18)).sum())
    def outside_by(pts):  # distance to the rim polygon's edges
        best = np.full(len(pts), np.inf)
        for k in range(len(poly)):
            a, b = poly[k], poly[(k + 1) % len(poly)]
            t = np.clip(((pts - a) @ (b - a)) / max((b - a) @ (b - a), 1e-300), 0, 1)
            best = np.minimum(best, np.linalg.norm(pts - (a + np.outer(t, b - a)), axis=1))
        return best
    overhang_mm = float(1e3 * outside_by(P2(x[free][over])).max()) if overhang else 0.0
    return dict(status=rep['status'], newton=rep['iterations'], seconds=round(rep['seconds'], 3),
                slope3mm_deg=round(slope, 1), max_inward_mm=round(1e3 * inward.max(), 3),
                inward_count=int((inward > 1e-4).sum()),
                max_disp_mm=round(1e3 * maxdisp, 2), cap_mm=round(1e3 * cap, 2), disp_over_cap=round(maxdisp / cap, 2),
                overhang_vertices=overhang, overhang_max_mm=round(overhang_mm, 3), folds=folds, free=len(free))

if __name__ == '__main__':
    for d in sys.argv[1:]:
        try: print(d.rstrip('/').split('/')[-1], json.dumps(metrics(d)))
        except Exception as e: print(d, 'ERROR', e)
