"""The soft-tissue layer under the skin patch: the patch extruded inward along its smoothed
vertex normals into prisms (skin layers over fat layers), each prism split into three tets.

Node numbering: layer k (0 = skin surface, n_layers = deep surface) holds nodes
k * #V .. (k + 1) * #V - 1, in the patch's vertex order.
The prisms are split by the rule "each side face's diagonal leaves the lower-numbered vertex at
the bottom", which depends only on the face's own two patch vertices, so neighbouring prisms
agree and the tet mesh is conforming (the standard prism split; no mesher needed).
"""
from dataclasses import dataclass

import numpy as np

import surface_queries as sq


@dataclass
class Layer:
    X: np.ndarray         # #N x 3 nodes (mm)
    tets: np.ndarray      # #M x 4, positive volume
    is_skin: np.ndarray   # #M bool: tet in the skin (else fat)
    n_surf: int           # #V patch vertices per node layer
    n_layers: int
    skin_nodes: np.ndarray  # #V node ids of the skin surface (= patch vertex ids)
    deep_nodes: np.ndarray  # #V node ids of the deep surface
    fixed: np.ndarray     # node ids held in place (deep surface outside the pocket, lateral cut)
    pocket_faces: np.ndarray  # #P x 3 deep-surface triangles of the pocket, normal into the tissue
    skin_faces: np.ndarray    # #S x 3 skin-surface triangles (outward)
    deep_faces: np.ndarray    # #D x 3 deep-surface triangles (oriented like the skin)
    pocket_index: np.ndarray  # rows of deep_faces that are the pocket's


def smoothed_normals(X, T, iterations=10):
    """Vertex normals of the patch averaged over neighbours: offsets along raw normals of a
    scan fold at creases; a few Jacobi passes keep the prisms valid."""
    n = sq.vertex_normals(X, T)
    nb = [[] for _ in range(len(X))]
    for a, b, c in T:
        nb[a] += [b, c]; nb[b] += [a, c]; nb[c] += [a, b]
    rows = np.repeat(np.arange(len(X)), [len(x) for x in nb])
    cols = np.concatenate([np.array(x, int) for x in nb])
    deg = np.bincount(rows, minlength=len(X)).astype(float)
    for _ in range(iterations):
        m = np.zeros_like(n)
        np.add.at(m, rows, n[cols])
        n = 0.5 * n + 0.5 * m / deg[:, None]
        n /= np.linalg.norm(n, axis=1, keepdims=True)
    return n


def boundary_vertices(T, n_vertices):
    edges = np.sort(np.concatenate([T[:, [0, 1]], T[:, [1, 2]], T[:, [2, 0]]]), axis=1)
    uniq, count = np.unique(edges, axis=0, return_counts=True)
    mask = np.zeros(n_vertices, bool)
    mask[uniq[count == 1].ravel()] = True
    return mask


def extrude(patch, thickness=10.0, skin=2.0, skin_layers=1, fat_layers=4):
    """Layer of `thickness` mm: `skin` mm of skin in skin_layers element layers over the fat."""
    X0, T = patch.X, patch.T
    nv = len(X0)
    normals = smoothed_normals(X0, T)
    depths = np.concatenate([np.linspace(0, skin, skin_layers + 1),
                             np.linspace(skin, thickness, fat_layers + 1)[1:]])
    L = len(depths) - 1
    X = np.concatenate([X0 - d * normals for d in depths])
    tets, skin_flags = [], []
    order = np.sort(T, axis=1)  # i < j < k
    i, j, k = order[:, 0], order[:, 1], order[:, 2]
    for layer in range(L):
        top, bot = layer * nv, (layer + 1) * nv  # top = nearer the skin
        # prism bottom (a) = top layer, a' = next layer; diagonals leave the lower index at `top`
        t1 = np.stack([i + top, j + top, k + top, k + bot], 1)
        t2 = np.stack([i + top, j + top, j + bot, k + bot], 1)
        t3 = np.stack([i + top, i + bot, j + bot, k + bot], 1)
        tets.append(np.concatenate([t1, t2, t3]))
        skin_flags.append(np.full(3 * len(T), layer < skin_layers))
    tets = np.concatenate(tets)
    is_skin = np.concatenate(skin_flags)
    vol = np.einsum("ij,ij->i", X[tets[:, 1]] - X[tets[:, 0]],
                    np.cross(X[tets[:, 2]] - X[tets[:, 0]], X[tets[:, 3]] - X[tets[:, 0]]))
    flip = vol < 0
    tets[flip] = tets[flip][:, [0, 2, 1, 3]]
    if (np.abs(vol) < 1e-12 * patch.h ** 3).any():
        raise RuntimeError("degenerate tets: the layer folds (thickness too large for the curvature?)")

    deep = np.arange(nv) + L * nv
    lateral = boundary_vertices(T, nv)
    pocket = T[patch.inside]
    pocket_vertices = np.zeros(nv, bool)
    pocket_vertices[pocket.ravel()] = True
    outside_vertices = np.zeros(nv, bool)
    outside_vertices[T[~patch.inside].ravel()] = True
    deep_fixed = ~pocket_vertices | outside_vertices  # the pocket's rim stays attached
    fixed = np.unique(np.concatenate([deep[deep_fixed],
                                      (np.arange(L + 1)[:, None] * nv + np.nonzero(lateral)[0][None]).ravel()]))
    # pocket faces on the deep surface, oriented with the outward (skin-ward) normal: the
    # pocket's volume grows as they move toward the skin.
    return Layer(X, tets, is_skin, nv, L, np.arange(nv), deep, fixed, pocket + L * nv, T.copy(), T + L * nv,
                 np.nonzero(patch.inside)[0])
