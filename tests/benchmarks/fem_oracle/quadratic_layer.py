"""P2 (10-node) version of the tissue layer: a node at the middle of every tet edge.

Why: the skin is a stiff plate (150 kPa) on a soft foundation (2 kPa), and its bending decides the
shape of the graft. Linear tets lock in bending (a 1-element-thick P1 skin bends far too stiffly;
the flat check's max height moved by 0.2 mm when the skin got a second layer), quadratic tets
represent it with one element layer. Faces are kept straight (the mid-edge nodes start at the
edge midpoints), so the isoparametric map is affine and the quadrature simple.

Edge order in a tet row: vertices 0-3, then edges 01, 12, 02, 03, 13, 23 (the VTK/Gmsh order).
Surfaces (skin, pocket) become 4 linear sub-triangles per 6-node triangle: the pocket's volume and
load are those of the piecewise-linear surface through its nodes.
"""
import dataclasses

import numpy as np

TET_EDGES = [(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)]


def split_triangles(T, midpoint):
    """T #T x 3 -> #4T x 3 sub-triangles through the mid-edge nodes (same orientation)."""
    a, b, c = T[:, 0], T[:, 1], T[:, 2]
    ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
    return np.concatenate([np.stack(s, 1) for s in ((a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca))])


def to_quadratic(layer):
    X, tets = layer.X, layer.tets
    n = len(X)
    pairs = np.concatenate([np.sort(tets[:, list(e)], axis=1) for e in TET_EDGES])
    edges, inverse = np.unique(pairs, axis=0, return_inverse=True)
    inverse = inverse.reshape(len(TET_EDGES), len(tets)).T
    X2 = np.concatenate([X, 0.5 * (X[edges[:, 0]] + X[edges[:, 1]])])
    tets10 = np.concatenate([tets, n + inverse], axis=1)
    key = edges[:, 0].astype(np.int64) * n + edges[:, 1]

    def midpoint(u, v):
        k = np.minimum(u, v).astype(np.int64) * n + np.maximum(u, v)
        i = np.searchsorted(key, k)
        assert (key[i] == k).all()
        return n + i

    fixed_v = np.zeros(n, bool)
    fixed_v[layer.fixed] = True
    # a mid-edge node is held when both ends are (on the lateral cut and the attached deep surface)
    fixed = np.concatenate([np.nonzero(fixed_v)[0], n + np.nonzero(fixed_v[edges].all(axis=1))[0]])
    pocket = split_triangles(layer.pocket_faces, midpoint)
    # ... except on the pocket, where only its rim (shared with the attached deep surface) is held
    fixed_mask = np.zeros(len(X2), bool)
    fixed_mask[fixed] = True
    deep_all = split_triangles(layer.deep_faces, midpoint)
    pocket_nodes = np.unique(pocket)
    inside = np.zeros(len(layer.deep_faces), bool)
    inside[layer.pocket_index] = True
    attached = np.unique(deep_all[~np.tile(inside, 4)])
    fixed_mask[pocket_nodes] = False
    fixed_mask[np.intersect1d(pocket_nodes, attached)] = True
    return dataclasses.replace(layer, X=X2, tets=tets10, fixed=np.nonzero(fixed_mask)[0], pocket_faces=pocket,
                               skin_faces=split_triangles(layer.skin_faces, midpoint),
                               deep_faces=deep_all, pocket_index=np.nonzero(np.tile(inside, 4))[0])
