"""The graft as a fluid pocket: the volume between the pocket's deformed faces and their rest
position, its gradient (the pressure load per unit pressure: a follower load, normal to the
deformed faces) and Hessian (the load's stiffness). The pocket's rim is fixed, so the pressure
load is conservative and the volume is the closed-surface sum sum det(xa, xb, xc) / 6.

faces #P x 3 node ids oriented so that the volume grows as they move along their normal.
"""
import numpy as np
import scipy.sparse as sp


def skew(v):
    """#K x 3 -> #K x 3 x 3 cross-product matrices [v]x."""
    z = np.zeros(len(v))
    return np.stack([np.stack([z, -v[:, 2], v[:, 1]], 1),
                     np.stack([v[:, 2], z, -v[:, 0]], 1),
                     np.stack([-v[:, 1], v[:, 0], z], 1)], 1)


def raw_volume(x, faces):
    a, b, c = x[faces[:, 0]], x[faces[:, 1]], x[faces[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6)


class Pocket:
    def __init__(self, X, faces):
        self.faces = faces
        self.rest = raw_volume(X, faces)
        self.n = 3 * len(X)

    def volume(self, x):
        return raw_volume(x, self.faces) - self.rest

    def gradient(self, x):
        f = self.faces
        a, b, c = x[f[:, 0]], x[f[:, 1]], x[f[:, 2]]
        g = np.zeros_like(x)
        np.add.at(g, f[:, 0], np.cross(b, c) / 6)
        np.add.at(g, f[:, 1], np.cross(c, a) / 6)
        np.add.at(g, f[:, 2], np.cross(a, b) / 6)
        return g.ravel()

    def hessian(self, x):
        # d2 det(a,b,c) / da db = -[c]x, and its transpose for (b, a), for each cyclic (a, b, c)
        f = self.faces
        rows, cols, vals = [], [], []
        for p, q, r in ((0, 1, 2), (1, 2, 0), (2, 0, 1)):
            H = -skew(x[f[:, r]]) / 6
            for (u, v, M) in ((f[:, p], f[:, q], H), (f[:, q], f[:, p], np.transpose(H, (0, 2, 1)))):
                rr = (3 * u[:, None, None] + np.arange(3)[None, :, None]).repeat(3, 2)
                cc = (3 * v[:, None, None] + np.arange(3)[None, None, :]).repeat(3, 1)
                rows.append(rr.ravel()); cols.append(cc.ravel()); vals.append(M.ravel())
        return sp.csr_matrix((np.concatenate(vals), (np.concatenate(rows), np.concatenate(cols))),
                             shape=(self.n, self.n))
