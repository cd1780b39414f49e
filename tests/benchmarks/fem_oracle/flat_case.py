"""The oracle's own check: a flat square layer (200 mm square surface, z = 0, normal +z) with a
circular outline, where the answer depends on nothing but the mesh, so refinement must converge
and the pocket must hold exactly the requested volume."""
import numpy as np

import reference_model


def flat_surface(size=200.0):
    V = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], float) * size / 2
    F = np.array([[0, 1, 2], [0, 2, 3]])
    return V, F


def circle_markers(radius=15.0, count=16):
    a = np.linspace(0, 2 * np.pi, count, endpoint=False)
    return np.stack([radius * np.cos(a), radius * np.sin(a), np.zeros(count)], 1)


def run_flat(h, volume_cm3=2.0, radius=15.0, prm=None):
    prm = prm or reference_model.ReferenceParams()
    prm = reference_model.ReferenceParams(**{**prm.__dict__, "h": h})
    V, F = flat_surface()
    ref = reference_model.solve_reference(V, F, circle_markers(radius), volume_cm3 * 1000, prm)
    height = float(ref.skin_V[np.unique(ref.skin_F), 2].max())
    return ref, height
