"""The smooth outline the module is to follow: a closed centripetal Catmull-Rom spline through the
markers (what 3D Slicer draws for a ClosedCurve), densely sampled and pulled onto the surface."""
import numpy as np

from surface import closest


def catmull_rom_closed(P, samples_per_segment=40, alpha=0.5):
    """P #P x 3 control points of a closed loop -> #P*samples x 3 points on the centripetal spline."""
    P = np.asarray(P, float)
    n = len(P)
    out = []
    for i in range(n):
        p0, p1, p2, p3 = P[(i - 1) % n], P[i], P[(i + 1) % n], P[(i + 2) % n]
        t0 = 0.0
        t1 = t0 + max(np.linalg.norm(p1 - p0), 1e-9) ** alpha
        t2 = t1 + max(np.linalg.norm(p2 - p1), 1e-9) ** alpha
        t3 = t2 + max(np.linalg.norm(p3 - p2), 1e-9) ** alpha
        for t in np.linspace(t1, t2, samples_per_segment, endpoint=False):
            a1 = (t1 - t) / (t1 - t0) * p0 + (t - t0) / (t1 - t0) * p1
            a2 = (t2 - t) / (t2 - t1) * p1 + (t - t1) / (t2 - t1) * p2
            a3 = (t3 - t) / (t3 - t2) * p2 + (t - t2) / (t3 - t2) * p3
            b1 = (t2 - t) / (t2 - t0) * a1 + (t - t0) / (t2 - t0) * a2
            b2 = (t3 - t) / (t3 - t1) * a2 + (t - t1) / (t3 - t1) * a3
            out.append((t2 - t) / (t2 - t1) * b1 + (t - t1) / (t2 - t1) * b2)
    return np.array(out)


def surface_curve(mesh, markers_mm, spacing_mm=0.25):
    """The spline through the snapped markers, on the surface, with points <= spacing apart."""
    snapped, _, _ = closest(mesh, markers_mm)
    coarse = catmull_rom_closed(snapped, 20)
    length = np.linalg.norm(np.diff(np.vstack([coarse, coarse[:1]]), axis=0), axis=1).sum()
    per = max(8, int(np.ceil(length / spacing_mm / len(snapped))))
    curve, _, _ = closest(mesh, catmull_rom_closed(snapped, per))
    # The closest point jumps across creases of a coarse scan (gaps up to a few mm): fill them with
    # straight steps, so that the curve is a gap-free polyline (a wall the area test cannot leak
    # through) lying on or just beside the surface.
    nxt = np.roll(curve, -1, axis=0)
    gaps = np.linalg.norm(nxt - curve, axis=1)
    out = []
    for p, q, g in zip(curve, nxt, gaps):
        k = max(1, int(np.ceil(g / spacing_mm)))
        out.append(p + np.outer(np.arange(k) / k, q - p))
    return np.vstack(out), snapped
