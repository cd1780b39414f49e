"""Compares two deformed skin surfaces over a patch: point-to-surface distances both ways, and for
each surface its height field over the outline's plane (the rise above the original skin), from
which the max height, the lifted volume and the rim slope follow, measured the same way for both.

Rim slope: the median, over the lattice triangles within 3 mm (in the plane) of the outline, of
the angle between the displaced surface and the original one, atan |grad height| — the issue's
"median slope within 3 mm of unmoved skin" for a surface that is unmoved outside the outline.
"""
import numpy as np

import surface_queries as sq


def heights(patch, V, F):
    """Rise (mm, outward) of the surface (V, F) above the original skin at each lattice point."""
    n = patch.frame[2]
    starts = patch.origin + patch.Q @ patch.frame[:2]
    t_orig = (starts - patch.X) @ n
    t_def = sq.ray_hits(V, F, starts, -n, front_normal=n)
    return t_orig - t_def


def rim_slope_deg(patch, h, band=3.0):
    Q, T = patch.Q, patch.T
    a, b, c = Q[T[:, 0]], Q[T[:, 1]], Q[T[:, 2]]
    ok = ~np.isnan(h[T]).any(axis=1)
    # gradient of the linear interpolant of h on each triangle
    M = np.stack([b - a, c - a], axis=1)  # T x 2 x 2
    dh = np.stack([h[T[:, 1]] - h[T[:, 0]], h[T[:, 2]] - h[T[:, 0]]], axis=1)
    grad = np.linalg.solve(M, np.nan_to_num(dh)[..., None])[..., 0]
    slope = np.degrees(np.arctan(np.linalg.norm(grad, axis=1)))
    near = sq.distance_to_polygon((a + b + c) / 3, patch.outline2d) <= band
    return float(np.median(slope[near & ok]))


def feathering(patch, h, fraction=0.1):
    """(median rise at the outline, how far beyond the outline the rise stays above `fraction` of
    its max), mm: what a feathering band outside the outline must reproduce."""
    d = sq.distance_to_polygon(patch.Q, patch.outline2d)
    outside = ~sq.inside_polygon(patch.Q, patch.outline2d)
    at = d <= 0.5 * patch.h
    far = outside & (np.nan_to_num(h) > fraction * np.nanmax(h))
    return float(np.nanmedian(h[at])), float(d[far].max(initial=0.0))


def lifted_volume(patch, h):
    """Integral of the height over the plane (mm^3): the volume the skin rose by."""
    Q, T = patch.Q, patch.T
    area = 0.5 * np.abs(np.cross(Q[T[:, 1]] - Q[T[:, 0]], Q[T[:, 2]] - Q[T[:, 0]]))
    return float((np.nan_to_num(h[T]).mean(axis=1) * area).sum())


def compare(patch, V_ref, F_ref, V_fast, F_fast):
    """(V_ref, F_ref) the reference's deformed skin; (V_fast, F_fast) the fast model's whole result (mm)."""
    x_ref = V_ref[np.unique(F_ref)]
    radius = np.linalg.norm(patch.X - patch.origin, axis=1).max() + 5 * patch.h
    cand = sq.triangles_near(V_fast, F_fast, patch.origin, radius)
    Fc = F_fast[cand]
    d_ref = sq.distance_to_surface(x_ref, V_fast, Fc)
    h_ref = heights(patch, V_ref, F_ref)
    h_fast = heights(patch, V_fast, Fc)
    # the fast model's skin as sampled above each lattice point (the sheet the heights were taken
    # on), so that no other part of the head behind the patch is counted
    P = (patch.X + h_fast[:, None] * patch.frame[2])[~np.isnan(h_fast)]
    d_fast = sq.distance_to_surface(P, V_ref, F_ref)
    return {
        "max_mm": float(max(d_ref.max(), d_fast.max())),
        "mean_mm": float(0.5 * (d_ref.mean() + d_fast.mean())),
        "ref_max_height_mm": float(np.nanmax(h_ref)),
        "fast_max_height_mm": float(np.nanmax(h_fast)),
        "ref_lift_cm3": lifted_volume(patch, h_ref) / 1000,
        "fast_lift_cm3": lifted_volume(patch, h_fast) / 1000,
        "ref_rim_slope_deg": rim_slope_deg(patch, h_ref),
        "fast_rim_slope_deg": rim_slope_deg(patch, h_fast),
        "fast_min_height_mm": float(np.nanmin(h_fast)),
        "ref_rise_at_outline_mm": feathering(patch, h_ref)[0],
        "ref_feather_mm": feathering(patch, h_ref)[1],
        "ref_min_height_mm": float(np.nanmin(h_ref)),
    }
