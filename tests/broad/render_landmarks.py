"""Draws a head's site outlines and landmarks over a shaded front view (and a left side view) to
PNG, to check by eye that the site data sit where the anatomy is.
  python3 tests/broad/render_landmarks.py phantom|shared OUT.png [WORK_FOLDER_WITH_MARKERS]"""
import glob
import os
import sys

import matplotlib
import numpy as np

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(__file__))
import heads as heads_mod  # noqa: E402
from markups import read_points_mm  # noqa: E402
from sites import LANDMARKS  # noqa: E402
from surface import load_mm  # noqa: E402


def shaded(mesh, axis, extent, res=0.5):
    """Lambert-shaded orthographic view along -axis (2 = front, 0 = patient's left side)."""
    a, b = (0, 1) if axis == 2 else (2, 1)   # horizontal, vertical
    xs = np.arange(extent[0], extent[1], res)
    ys = np.arange(extent[2], extent[3], res)
    X, Y = np.meshgrid(xs, ys)
    O = np.zeros((X.size, 3))
    O[:, a], O[:, b], O[:, axis] = X.ravel(), Y.ravel(), 1e4
    D = np.zeros_like(O)
    D[:, axis] = -1
    _, ir, it = mesh.ray.intersects_location(O, D, multiple_hits=False)
    S = np.zeros(X.size)
    light = np.zeros(3)
    light[axis], light[1] = 1.0, 0.5
    S[ir] = np.clip(mesh.face_normals[it] @ (light / np.linalg.norm(light)), 0, 1)
    return S.reshape(X.shape), (a, b)


def main():
    name, out = sys.argv[1], sys.argv[2]
    work = sys.argv[3] if len(sys.argv) > 3 else None
    head = {"phantom": heads_mod.PHANTOM, "shared": heads_mod.SHARED_HEAD}[name]
    mesh = load_mm(head.path, head.mm_per_file_unit)
    s = head.mm_per_file_unit
    marks = {k: np.array(p) * s for k, p in LANDMARKS[name].items()}
    cx = marks["nose_tip"][0]
    ey = marks["eye_L"][1]
    extent = [cx - 100, cx + 100, ey - 130, ey + 90]
    fig, axes = plt.subplots(1, 2, figsize=(16, 9))
    for ax, axis, ext in ((axes[0], 2, extent), (axes[1], 0, [mesh.bounds[0, 2], mesh.bounds[1, 2]] + extent[2:])):
        img, (a, b) = shaded(mesh, axis, ext)
        ax.imshow(img, origin="lower", extent=ext, cmap="gray")
        for k, p in marks.items():
            ax.plot(p[a], p[b], "r+", ms=10)
            ax.annotate(k, (p[a], p[b]), color="r", fontsize=6)
        if work:
            for f in sorted(glob.glob(os.path.join(work, "markers", f"{name}-*.mrk.json"))):
                case = os.path.basename(f)[:-9]
                if "-random-" in case or any(v in case for v in ("neck-cut", "face")):
                    continue
                P = read_points_mm(f)
                if axis == 0 and P[:, 0].mean() < cx:   # the side view shows the left side only
                    continue
                P = np.vstack([P, P[:1]])
                ax.plot(P[:, a], P[:, b], "-o", ms=2, lw=0.8)
                ax.annotate(case.split("-", 1)[1], P[0, [a, b]], fontsize=6, color="y")
        ax.set_title(f"{name}: {'front' if axis == 2 else 'left side'} (mm)")
    plt.savefig(out, dpi=100, bbox_inches="tight")


if __name__ == "__main__":
    main()
