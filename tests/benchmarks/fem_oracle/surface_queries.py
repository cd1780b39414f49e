"""Vectorised surface queries on a triangle mesh (V #V x 3, F #F x 3): normals, ray hits,
point-to-surface distances, 2D polygon tests. Brute force over candidate triangles in chunks:
the patches here have a few thousand triangles, so no tree is needed."""
import numpy as np


def face_normals(V, F):
    """#F x 3 unnormalised (twice the area)."""
    return np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])


def vertex_normals(V, F):
    """#V x 3 unit, area-weighted."""
    N = np.zeros_like(V)
    fn = face_normals(V, F)
    for k in range(3):
        np.add.at(N, F[:, k], fn)
    return N / np.maximum(np.linalg.norm(N, axis=1, keepdims=True), 1e-300)


def triangles_near(V, F, centre, radius):
    """Indices of triangles whose bounding sphere (about the centroid) comes within radius of centre."""
    C = V[F].mean(axis=1)
    r = np.linalg.norm(V[F] - C[:, None], axis=2).max(axis=1)
    return np.nonzero(np.linalg.norm(C - centre, axis=1) - r < radius)[0]


def ray_hits(V, F, origins, direction, front_normal=None, chunk=64):
    """Ray parameter t of each ray origin + t * direction against the mesh: the hit with the
    smallest |t| (the surface nearest to the origin, on either side), only on triangles facing
    front_normal when it is given. #origins, nan where nothing is hit."""
    A, B, C = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    if front_normal is not None:
        keep = face_normals(V, F) @ front_normal > 0
        A, B, C = A[keep], B[keep], C[keep]
    e1, e2 = B - A, C - A
    d = np.asarray(direction, float)
    pvec = np.cross(d, e2)
    det = np.einsum("ij,ij->i", e1, pvec)
    ok = np.abs(det) > 1e-14
    A, e1, e2, pvec, det = A[ok], e1[ok], e2[ok], pvec[ok], det[ok]
    inv = 1.0 / det
    # cull per chunk by the bounding boxes seen along the ray direction
    u0 = np.cross(d, [1.0, 0, 0]) if abs(d[0]) < 0.9 else np.cross(d, [0, 1.0, 0])
    u0 /= np.linalg.norm(u0)
    axes = np.array([u0, np.cross(d, u0)])
    Bk, Ck = A + e1, A + e2
    pa, pb, pc = A @ axes.T, Bk @ axes.T, Ck @ axes.T
    tlo, thi = np.minimum(np.minimum(pa, pb), pc), np.maximum(np.maximum(pa, pb), pc)
    out = np.full(len(origins), np.nan)
    for s in range(0, len(origins), chunk):
        O = origins[s:s + chunk]
        po = O @ axes.T
        sel = np.nonzero(((tlo <= po.max(0) + 1e-9) & (thi >= po.min(0) - 1e-9)).all(axis=1))[0]
        if len(sel) == 0:
            continue
        tvec = O[:, None, :] - A[sel][None]
        u = np.einsum("rtj,tj->rt", tvec, pvec[sel]) * inv[sel]
        q = np.cross(tvec, e1[sel][None])
        v = (q @ d) * inv[sel]
        t = np.einsum("rtj,tj->rt", q, e2[sel]) * inv[sel]
        eps = 1e-9
        hit = (u >= -eps) & (v >= -eps) & (u + v <= 1 + eps)
        t = np.where(hit, t, np.nan)
        absmin = np.argmin(np.where(np.isnan(t), np.inf, np.abs(t)), axis=1)
        out[s:s + chunk] = t[np.arange(len(O)), absmin]
    return out


def point_triangle_distance(P, A, B, C):
    """Distance from each point P (#P x 3) to each triangle (A, B, C each #T x 3): #P x #T.
    Ericson's closest-point regions, vectorised."""
    P = P[:, None, :]
    ab, ac, ap = B - A, C - A, P - A
    d1 = np.einsum("tj,ptj->pt", ab, ap); d2 = np.einsum("tj,ptj->pt", ac, ap)
    bp = P - B
    d3 = np.einsum("tj,ptj->pt", ab, bp); d4 = np.einsum("tj,ptj->pt", ac, bp)
    cp = P - C
    d5 = np.einsum("tj,ptj->pt", ab, cp); d6 = np.einsum("tj,ptj->pt", ac, cp)
    va = d3 * d6 - d5 * d4; vb = d5 * d2 - d1 * d6; vc = d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = va + vb + vc
        v = np.where(denom != 0, vb / denom, 0.0); w = np.where(denom != 0, vc / denom, 0.0)
        # edge and vertex regions
        v_ab = d1 / (d1 - d3); w_ac = d2 / (d2 - d6); w_bc = (d4 - d3) / ((d4 - d3) + (d5 - d6))
    X = A + v[..., None] * ab + w[..., None] * ac
    reg_a = (d1 <= 0) & (d2 <= 0)
    reg_b = (d3 >= 0) & (d4 <= d3)
    reg_c = (d6 >= 0) & (d5 <= d6)
    reg_ab = (vc <= 0) & (d1 >= 0) & (d3 <= 0)
    reg_ac = (vb <= 0) & (d2 >= 0) & (d6 <= 0)
    reg_bc = (va <= 0) & ((d4 - d3) >= 0) & ((d5 - d6) >= 0)
    Bb = np.broadcast_to(B, X.shape); Cb = np.broadcast_to(C, X.shape); Ab = np.broadcast_to(A, X.shape)
    X = np.where(reg_bc[..., None], Bb + np.nan_to_num(w_bc)[..., None] * (C - B), X)
    X = np.where(reg_ac[..., None], Ab + np.nan_to_num(w_ac)[..., None] * ac, X)
    X = np.where(reg_ab[..., None], Ab + np.nan_to_num(v_ab)[..., None] * ab, X)
    X = np.where(reg_c[..., None], Cb, X)
    X = np.where(reg_b[..., None], Bb, X)
    X = np.where(reg_a[..., None], Ab, X)
    return np.linalg.norm(P - X, axis=2)


def distance_to_surface(P, V, F, chunk=64):
    """Unsigned distance from each point (#P x 3) to the mesh (V, F): #P."""
    A, B, C = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    out = np.empty(len(P))
    for s in range(0, len(P), chunk):
        out[s:s + chunk] = point_triangle_distance(P[s:s + chunk], A, B, C).min(axis=1)
    return out


def inside_polygon(Q, poly):
    """Even-odd test of 2D points Q (#Q x 2) against the closed polygon poly (#P x 2)."""
    x, y = Q[:, 0:1], Q[:, 1:2]
    x0, y0 = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x0, -1), np.roll(y0, -1)
    crosses = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xi = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return (crosses & (x < xi)).sum(axis=1) % 2 == 1


def distance_to_polygon(Q, poly):
    """Distance of 2D points Q (#Q x 2) to the polygon's boundary: #Q."""
    a, b = poly, np.roll(poly, -1, axis=0)
    ab = b - a
    t = np.clip(np.einsum("qsj,sj->qs", Q[:, None] - a[None], ab) / np.einsum("sj,sj->s", ab, ab), 0, 1)
    X = a[None] + t[..., None] * ab[None]
    return np.linalg.norm(Q[:, None] - X, axis=2).min(axis=1)
