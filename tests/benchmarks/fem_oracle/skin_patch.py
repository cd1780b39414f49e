"""The skin patch: the model's surface inside the outline plus a margin, remeshed as a regular
triangle lattice of spacing h in the outline's own plane and lifted back onto the surface.

Why a lattice: the reference must converge under refinement independently of the scan's
triangles, and a lattice in the outline's plane makes the patch a height field over that plane,
which every site here (cheek, chin, forehead) is. The outline between two markers is taken as the
straight segment between their projections (planner-cli uses the plane section through both
markers; on a cheek the two lie within a fraction of a millimetre of each other).
"""
from dataclasses import dataclass

import numpy as np

import surface_queries as sq


@dataclass
class Patch:
    X: np.ndarray          # #V x 3 lattice points on the skin (mm)
    T: np.ndarray          # #T x 3 lattice triangles, oriented with the outward normal
    Q: np.ndarray          # #V x 2 lattice points in the outline's plane (mm)
    outline2d: np.ndarray  # #P x 2 the outline polygon in that plane
    inside: np.ndarray     # #T bool: triangle centroid inside the outline
    origin: np.ndarray     # 3: the frame's origin (the markers' centroid)
    frame: np.ndarray      # 3 x 3 rows e1, e2, n (n outward)
    h: float


def outline_frame(V, F, markers):
    """Origin and rows (e1, e2, n): n is the mean outward normal of the surface at the markers."""
    origin = markers.mean(axis=0)
    vn = sq.vertex_normals(V, F)
    nearest = np.argmin(np.linalg.norm(V[None] - markers[:, None], axis=2), axis=1)
    n = vn[nearest].sum(axis=0)
    # plane fit for stability, oriented like the surface normals
    _, _, vt = np.linalg.svd(markers - origin)
    fit = vt[2] if vt[2] @ n > 0 else -vt[2]
    n = fit if np.linalg.norm(n) == 0 else (0.5 * fit + 0.5 * n / np.linalg.norm(n))
    n /= np.linalg.norm(n)
    e1 = markers[0] - origin
    e1 -= (e1 @ n) * n
    e1 /= np.linalg.norm(e1)
    return origin, np.array([e1, np.cross(n, e1), n])


def lattice(lo, hi, h):
    """Equilateral triangle lattice covering the box [lo, hi] (2D): points #V x 2, triangles #T x 3 (ccw)."""
    dy = h * np.sqrt(3) / 2
    nx = int(np.ceil((hi[0] - lo[0]) / h)) + 2
    ny = int(np.ceil((hi[1] - lo[1]) / dy)) + 1
    j, i = np.mgrid[0:ny, 0:nx]
    P = np.stack([lo[0] - h + i * h + (j % 2) * h / 2, lo[1] + j * dy], -1).reshape(-1, 2)
    idx = lambda i, j: j * nx + i
    tris = []
    for jj in range(ny - 1):
        for ii in range(nx - 1):
            a, b, c, d = idx(ii, jj), idx(ii + 1, jj), idx(ii, jj + 1), idx(ii + 1, jj + 1)
            if jj % 2 == 0:
                tris += [(a, b, c), (b, d, c)]
            else:
                tris += [(a, d, c), (a, b, d)]
    return P, np.array(tris)


def cut_patch(V, F, markers, margin=15.0, h=2.0):
    """The patch of (V, F) (mm) inside the markers' outline plus margin (mm), lattice spacing h."""
    origin, frame = outline_frame(V, F, markers)
    poly = (markers - origin) @ frame[:2].T
    lo, hi = poly.min(axis=0) - margin - h, poly.max(axis=0) + margin + h
    P, T = lattice(lo, hi, h)
    keep_pt = sq.inside_polygon(P, poly) | (sq.distance_to_polygon(P, poly) <= margin)
    T = T[keep_pt[T].all(axis=1)]
    used = np.unique(T)
    remap = -np.ones(len(P), int)
    remap[used] = np.arange(len(used))
    P, T = P[used], remap[T]
    # lift: along -n from above the plane onto the outward-facing surface nearest to the plane
    radius = 0.5 * np.linalg.norm(hi - lo) + 2 * h
    cand = sq.triangles_near(V, F, origin, radius)
    n = frame[2]
    starts = origin + P @ frame[:2]
    t = sq.ray_hits(V, F[cand], starts, -n, front_normal=n)
    if np.isnan(t).any():
        raise RuntimeError(f"{np.isnan(t).sum()} lattice points miss the surface: lower the margin")
    X = starts - t[:, None] * n
    cen = P[T].mean(axis=1)
    inside = sq.inside_polygon(cen, poly)
    return Patch(X, T, P, poly, inside, origin, frame, h)
