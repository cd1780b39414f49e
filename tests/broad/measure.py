"""Independent measurements of one finished case, from the files alone (input model, markers,
DIR/result.ply, DIR/region-before.ply, DIR/region-after.ply, report.json): none of the module's
code. Everything in mm, mm^2 (reported cm^2), mm^3 (reported cm^3), degrees.

result.ply holds the input's vertices first (same indices), new vertices appended; it is in the
input file's unit. region-before/after.ply are the region's closed model (skin patch + closing) in
the same unit (report.json mesh_files; metres in older exports), same vertex order and faces in both."""
import json

import numpy as np
import trimesh
from matplotlib.path import Path
from scipy.spatial import cKDTree

from spline import surface_curve
from surface import local_normal


def signed_volume(V, F, ref):
    """Sum of the signed tetra volumes (ref, a, b, c). The difference of two meshes that agree
    outside a patch with a fixed rim is the volume between the patches, whatever ref is, so it is
    exact on open meshes too, as long as ref is the same for both."""
    a, b, c = V[F[:, 0]] - ref, V[F[:, 1]] - ref, V[F[:, 2]] - ref
    return np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0


def min_angles_deg(V, F):
    """#F minimum interior angle of each triangle."""
    P = V[F]
    out = np.full(len(F), 180.0)
    for i in range(3):
        e1 = P[:, (i + 1) % 3] - P[:, i]
        e2 = P[:, (i + 2) % 3] - P[:, i]
        n = np.linalg.norm(e1, axis=1) * np.linalg.norm(e2, axis=1)
        cos = np.einsum("ij,ij->i", e1, e2) / np.where(n > 0, n, 1)
        ang = np.degrees(np.arccos(np.clip(cos, -1, 1)))
        ang[n == 0] = 0.0
        out = np.minimum(out, ang)
    return out


def face_normals(V, F):
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])
    ln = np.linalg.norm(n, axis=1, keepdims=True)
    return n / np.where(ln > 0, ln, 1)


def densify_closed(P, spacing_mm=0.25):
    """A closed polyline #P x 3 with points <= spacing_mm apart (the wall must have no gap)."""
    nxt = np.roll(P, -1, axis=0)
    out = []
    for p, q in zip(P, nxt):
        k = max(1, int(np.ceil(np.linalg.norm(q - p) / spacing_mm)))
        out.append(p + np.outer(np.arange(k) / k, q - p))
    return np.vstack(out)


def max_turn_deg(P, step_mm=1.0):
    """Largest turn (degrees) between successive chords of a closed polyline resampled every
    step_mm of arc length: a corner shows whatever the sampling, a smooth curve of radius R
    turns by about step/R rad."""
    seg = np.linalg.norm(np.roll(P, -1, axis=0) - P, axis=1)
    s = np.concatenate([[0.0], np.cumsum(seg)])
    total = s[-1]
    n = max(8, int(total / step_mm))
    t = np.linspace(0.0, total, n, endpoint=False)
    Q = np.vstack([P, P[:1]])
    R = np.c_[[np.interp(t, s, Q[:, k]) for k in range(3)]].T
    d = np.roll(R, -1, axis=0) - R
    d /= np.maximum(np.linalg.norm(d, axis=1, keepdims=True), 1e-12)
    cos = np.einsum("ij,ij->i", d, np.roll(d, -1, axis=0))
    return float(np.degrees(np.arccos(np.clip(cos, -1, 1))).max())


# Half-width of the wall along the curve: wider than the fine faces (<= 1 mm, centre within 0.67 mm
# of any of its points) and than the curve's straight steps across the coarse scan's creases.
WALL_MM = 1.5


class Outline:
    """The smooth surface curve through the markers and what it encloses on the input surface, on
    a finely subdivided crop (edges <= 1 mm) of the input around the curve.

    Enclosed, topologically: the faces within WALL_MM of the curve form a wall (every face the curve
    crosses is in it); the pieces of the rest that do not reach the crop's outer cut are the enclosed
    side (a hole of the scan or a slit inside the outline does not make a piece outside), plus half
    the wall. Where no piece is enclosed (the curve does not separate the crop) the fallback is a
    projection: faces
    whose centres project into the curve on its mean plane, in pieces that reach the curve.
    `method` says which was used."""

    def __init__(self, mesh_mm, markers_mm, curve=None):
        if curve is None:
            self.curve, self.snapped = surface_curve(mesh_mm, markers_mm)
        else:  # a given closed polyline (the module's outline), densified to the same spacing
            self.curve, self.snapped = densify_closed(np.asarray(curve, float)), None
        self.curve_tree = cKDTree(self.curve)
        c0 = self.curve.mean(0)
        r = np.linalg.norm(self.curve - c0, axis=1).max()
        self.centre, self.radius = c0, r
        n = local_normal(mesh_mm, c0, radius_mm=r)
        self.normal = n
        reach = 1.5 * r + 5
        near = (np.linalg.norm(mesh_mm.vertices[mesh_mm.faces] - c0, axis=2) < reach).any(1)
        crop = mesh_mm.submesh([np.flatnonzero(near)], append=True)
        Vs, Fs = trimesh.remesh.subdivide_to_size(crop.vertices, crop.faces, max_edge=1.0, max_iter=12)
        fine = trimesh.Trimesh(Vs, Fs, process=False)
        cen = fine.triangles_center
        area = fine.area_faces
        adj = fine.face_adjacency
        wall = self.curve_tree.query(cen, distance_upper_bound=WALL_MM)[0] < WALL_MM
        border_edges = trimesh.grouping.group_rows(fine.edges_sorted, require_count=1)
        border_v = np.zeros(len(Vs), bool)
        border_v[fine.edges_sorted[border_edges].ravel()] = True
        # only the crop's own cut counts (its vertices are all beyond `reach`): a border nearer the
        # curve is a hole of the scan or a surface entering a slit (eyelids, lips), not the outside
        border_v &= np.linalg.norm(Vs - c0, axis=1) > reach - 1e-6
        free = ~wall
        both = free[adj[:, 0]] & free[adj[:, 1]]
        labels = trimesh.graph.connected_component_labels(adj[both], node_count=len(Fs))
        touches = np.zeros(labels.max() + 1, bool)
        touches[labels[border_v[Fs].any(1)]] = True
        enclosed = free & ~touches[labels]
        if enclosed.any():
            self.method = "topology"
            keep = enclosed
            self.area_mm2 = float(area[enclosed].sum() + 0.5 * area[wall].sum())
            keep = keep | wall   # for the inside test, the wall counts as inside
        else:
            self.method = "projection"
            u = np.cross(n, [0, 0, 1.0]) if abs(n[2]) < 0.9 else np.cross(n, [1.0, 0, 0])
            u /= np.linalg.norm(u)
            v = np.cross(n, u)
            to2d = lambda P: np.c_[(P - c0) @ u, (P - c0) @ v]  # noqa: E731
            inside = Path(to2d(self.curve)).contains_points(to2d(cen))
            inside &= fine.face_normals @ n > -0.5
            keep = np.zeros(len(Fs), bool)
            if inside.any():
                idx = np.flatnonzero(inside)
                both = inside[adj[:, 0]] & inside[adj[:, 1]]
                lab = trimesh.graph.connected_component_labels(adj[both], node_count=len(Fs))
                near_curve = self.curve_tree.query(cen[idx])[0] < 1.5
                keep = inside & np.isin(lab, np.unique(lab[idx[near_curve]]))
            self.area_mm2 = float(area[keep].sum())
        self.fine_tree = cKDTree(cen)
        self.fine_inside = keep

    def inside(self, P):
        """#P bool: on the enclosed side (nearest fine face within 1.5 mm is enclosed)."""
        P = np.atleast_2d(P)
        out = np.zeros(len(P), bool)
        near = np.flatnonzero(np.linalg.norm(P - self.centre, axis=1) < 1.5 * self.radius + 5)
        if len(near):
            d, i = self.fine_tree.query(P[near], distance_upper_bound=1.5)
            ok = np.isfinite(d)
            out[near[ok]] = self.fine_inside[i[ok]]
        return out

    def distance(self, P, cap_mm=50.0):
        """Distance to the curve's samples (<= 0.13 mm above the true one), capped at cap_mm."""
        d = self.curve_tree.query(np.atleast_2d(P), distance_upper_bound=cap_mm)[0]
        return np.minimum(d, cap_mm)


def _canonical(F):
    """Each triangle as a tuple starting at its smallest index, its turning sense kept."""
    k = np.argmin(F, axis=1)
    idx = (k[:, None] + np.arange(3)[None, :]) % 3
    return np.take_along_axis(F, idx, axis=1)


def as_oriented_as(Fin, Fr):
    """The input's triangles turned the way the result turns them: a scan read inside out is
    turned outward by the module, and its volume change is measured against the turned input."""
    have = set(map(tuple, _canonical(Fr)))
    same = sum(tuple(t) in have for t in _canonical(Fin))
    reversed_ = sum(tuple(t) in have for t in _canonical(Fin[:, ::-1]))
    return Fin[:, ::-1] if reversed_ > same else Fin


def measure(case, inp_mm, outline, out_dir):
    """Measurements of a successful case (the export exists)."""
    s = case["mm_per_unit"]
    res = trimesh.load(f"{out_dir}/result.ply", process=False, force="mesh")
    Vr = np.asarray(res.vertices, float) * s
    Fr = np.asarray(res.faces, np.int64)
    Vin, Fin = np.asarray(inp_mm.vertices), np.asarray(inp_mm.faces)
    Fin = as_oriented_as(Fin, Fr)
    nV = len(Vin)
    m = {}
    ref = Vin.min(0)  # any fixed point, the same for both
    dv = (signed_volume(Vr, Fr, ref) - signed_volume(Vin, Fin, ref)) / 1000.0
    m["injected_cm3"] = dv
    m["vol_err_pct"] = 100.0 * (dv - case["volume_cm3"]) / case["volume_cm3"]
    m["area_indep_cm2"] = outline.area_mm2 / 100.0
    m["area_method"] = outline.method

    # before positions of every result vertex: the input's, or the region's closed model's
    rb = trimesh.load(f"{out_dir}/region-before.ply", process=False, force="mesh")
    ra = trimesh.load(f"{out_dir}/region-after.ply", process=False, force="mesh")
    # The region files are in result.ply's unit (report.json mesh_files); older exports: metres.
    files = json.load(open(f"{out_dir}/report.json")).get("mesh_files")
    to_mm = ({"mm": 1.0, "cm": 10.0, "dm": 100.0, "m": 1000.0}[files["unit"]] * files["scale"]) if files else 1000.0
    Rb, Ra = np.asarray(rb.vertices) * to_mm, np.asarray(ra.vertices) * to_mm
    d, j = cKDTree(Ra).query(Vr)
    matched = d < 1e-6 * max(1.0, np.abs(Vr).max())
    # Before = the simulated patch's rest (region-before.ply) where the result vertex is in the
    # patch, else the result itself (it did not move in the run; a remeshed rim may have slid a
    # scan vertex along the surface before the run, which `off` below measures).
    Pb = Vr.copy()
    Pb[matched] = Rb[j[matched]]
    # the region's skin faces: the closed model's faces whose vertices are all result vertices
    in_result = np.zeros(len(Ra), bool)
    in_result[j[matched]] = True
    skin = in_result[ra.faces].all(1)
    skinF = np.asarray(ra.faces)[skin]
    report = json.load(open(f"{out_dir}/report.json"))
    loop_mm = report.get("region", {}).get("outline_loop_mm")
    if loop_mm:
        # The closed model is the patch (region + feathering band): the outline is inside it,
        # and the module states where (its loop, mm, in the model's frame, as Vr here).
        m["area_module_cm2"] = float(report.get("area_cm2", np.nan))
        L = np.asarray(loop_mm, float)
        bp = np.vstack([L, 0.5 * (L + np.roll(L, -1, axis=0))])
        bnd = [1]
    else:
        m["area_module_cm2"] = float(trimesh.triangles.area(Rb[skinF]).sum()) / 100.0
        edges = np.sort(np.vstack([skinF[:, [0, 1]], skinF[:, [1, 2]], skinF[:, [2, 0]]]), axis=1)
        uniq, cnt = np.unique(edges, axis=0, return_counts=True)
        bnd = uniq[cnt == 1]
        if len(bnd):
            bp = np.vstack([Rb[bnd[:, 0]], 0.5 * (Rb[bnd[:, 0]] + Rb[bnd[:, 1]])])
    # The smooth curve the module says its outline follows (report: region.outline_curve_mm): it
    # must lie on the input surface, pass through the markers and be smooth; the region boundary
    # must follow it. Its distance from the harness's own spline is a second reading.
    curve_mm = report.get("region", {}).get("outline_curve_mm")
    target = outline.curve
    if curve_mm:
        raw = np.asarray(curve_mm, float)
        C = densify_closed(raw)
        target = C
        # the samples themselves (the chords between them cut under a curved surface)
        m["curve_off_surface_mm"] = float(trimesh.proximity.closest_point(inp_mm, raw)[1].max())
        m["curve_to_markers_mm"] = float(cKDTree(C).query(outline.snapped)[0].max())
        m["curve_turn_max_deg"] = max_turn_deg(C, step_mm=1.0)
        m["curve_vs_spline_mm"] = float(outline.distance(C).max())
    if len(bnd):
        db = cKDTree(target).query(bp)[0]
        m["bnd_to_curve_max_mm"] = float(db.max())
        m["bnd_to_curve_mean_mm"] = float(db.mean())
        m["curve_to_bnd_max_mm"] = float(cKDTree(bp).query(target)[0].max())

    disp = np.linalg.norm(Vr - Pb, axis=1)
    # How far each result vertex is off the input surface: a remeshed rim may slide the scan's
    # vertices along the surface (a move nobody sees), so "moved" means "left the surface".
    off = np.zeros(len(Vr))
    cand = np.flatnonzero(disp > 1e-6)
    if len(cand):
        off[cand] = trimesh.proximity.closest_point(inp_mm, Vr[cand])[1]
    feather = float(report.get("region", {}).get("feather_mm", 0.0))
    # A leak is measured against the outline the module declares (its loop): between markers over
    # an eye, the nose or an ear the harness's spline (closest-point projection) and the module's
    # (laid along the surface paths between the markers) differ by several mm, and either is a
    # fair reading of the markers. How far the module's outline is from the harness's spline, and
    # that it passes through the markers, are measured on their own (the curve_* columns).
    own = Outline(inp_mm, None, curve=np.asarray(loop_mm, float)) if loop_mm else outline
    dist = own.distance(Pb)
    ins = own.inside(Pb)
    moved = off > 0.05
    # the feathering band (skin outside the outline that moves with the graft, report's
    # feather_mm) belongs to the result; a leak is beyond it
    leak = moved & (dist > 3.0 + feather) & ~ins
    varea = np.zeros(len(Vr))
    fa = trimesh.triangles.area(Pb[Fr])
    for k in range(3):
        np.add.at(varea, Fr[:, k], fa / 3.0)
    m["leak_vertices"] = int(leak.sum())
    m["leak_area_cm2"] = float(varea[leak].sum()) / 100.0
    out = ~ins & (dist > 1.0 + feather)
    m["max_disp_outside_mm"] = float(off[out].max()) if out.any() else 0.0

    # region + a 2 mm ring: result faces touching the module's region, enclosed, or near the curve
    cen_b = Pb[Fr].mean(1)
    # (the closed model's vertices: region-*.ply also carry unreferenced fixed vertices, the ring
    # of unmoved skin the tissue model's bending is clamped to)
    used = np.zeros(len(Ra), bool)
    used[np.asarray(ra.faces).ravel()] = True
    region_v = np.zeros(len(Vr), bool)
    region_v[np.flatnonzero(matched)[used[j[matched]]]] = True
    # (the module's own loop says where the region is; without it, the closed model's vertices)
    sel = own.inside(cen_b) | (own.distance(cen_b) < 2.0) if loop_mm else region_v[Fr].any(1)
    m["min_angle_before_deg"] = float(min_angles_deg(Pb, Fr[sel]).min()) if sel.any() else np.nan
    m["min_angle_after_deg"] = float(min_angles_deg(Vr, Fr[sel]).min()) if sel.any() else np.nan

    # the rim: faces that moved, within 3 mm of a vertex that did not
    mv = off > 1e-4
    moved_f = mv[Fr].any(1)
    still = np.flatnonzero(~mv & np.isin(np.arange(len(Vr)), Fr[moved_f]))
    if moved_f.any() and len(still):
        drim = cKDTree(Pb[still]).query(cen_b[moved_f])[0]
        rimF = Fr[moved_f][drim < 3.0]
        ang = np.degrees(np.arccos(np.clip(np.einsum("ij,ij->i", face_normals(Pb, rimF), face_normals(Vr, rimF)),
                                           -1, 1)))
        m["rim_slope_median_deg"] = float(np.median(ang)) if len(ang) else np.nan
    # vertex normals of the before surface, for inward (negative) displacement
    fn = face_normals(Pb, Fr) * fa[:, None]
    vn = np.zeros_like(Pb)
    for k in range(3):
        np.add.at(vn, Fr[:, k], fn)
    vn /= np.maximum(np.linalg.norm(vn, axis=1, keepdims=True), 1e-12)
    normal_disp = np.einsum("ij,ij->i", Vr - Pb, vn)
    m["max_inward_mm"] = float(max(0.0, -normal_disp[mv].min())) if mv.any() else 0.0
    m["max_disp_mm"] = float(disp.max())
    cap = 2.0 * case["volume_cm3"] * 1000.0 / max(outline.area_mm2, 1e-9)
    m["disp_over_cap"] = m["max_disp_mm"] / cap
    m["moved_vertices"] = int(mv.sum())
    return m
