"""Compressible neo-Hookean P1 tets, own assembly with numpy / scipy.sparse.

psi(F) = mu/2 (tr(F^T F) - 3) - mu ln J + lam/2 (ln J)^2   (Bonet & Wood, Nonlinear Continuum
Mechanics for FE Analysis, 2nd ed., eq. 6.28), units: mm, kPa -> forces in mN, energy in uJ.

Tets lock as nu -> 0.5 (P1 badly, P2 less), so the defaults keep nu = 0.45 (compressible; the reported
skin-lift volume shows what the fat's compression costs) instead of a mixed or F-bar formulation.
"""
import numpy as np
import scipy.sparse as sp


def lame(E, nu):
    return E / (2 * (1 + nu)), E * nu / ((1 + nu) * (1 - 2 * nu))


# 4-point rule, exact for quadratics (Keast 1986): barycentric (a, b, b, b) and permutations.
_A, _B = 0.5854101966249685, 0.1381966011250105
QUAD4 = np.array([[_A, _B, _B, _B], [_B, _A, _B, _B], [_B, _B, _A, _B], [_B, _B, _B, _A]])
EDGES = [(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)]


def shape_gradients(tets, X):
    """Per quadrature point q: G[q] M x nodes x 3 rest-frame shape gradients; weights (sum 1);
    the rest volume M. 4-node tets: one point; 10-node tets: QUAD4 (faces straight)."""
    corner = tets[:, :4]
    Dm = np.stack([X[corner[:, k]] - X[corner[:, 0]] for k in (1, 2, 3)], axis=2)  # M x 3 x 3, columns
    vol = np.linalg.det(Dm) / 6
    Dinv = np.linalg.inv(Dm)
    L = np.empty((len(tets), 4, 3))  # gradients of the barycentric coordinates
    L[:, 1:, :] = Dinv
    L[:, 0, :] = -Dinv.sum(axis=1)
    if tets.shape[1] == 4:
        return [L], np.array([1.0]), vol
    Gs = []
    for lam in QUAD4:
        G = np.empty((len(tets), 10, 3))
        for i in range(4):
            G[:, i] = (4 * lam[i] - 1) * L[:, i]
        for e, (i, j) in enumerate(EDGES):
            G[:, 4 + e] = 4 * (lam[i] * L[:, j] + lam[j] * L[:, i])
        Gs.append(G)
    return Gs, np.full(4, 0.25), vol


class NeoHookean:
    def __init__(self, X, tets, E, nu):
        """X #N x 3 rest nodes, tets #M x 4 (P1) or #M x 10 (P2, see quadratic_layer), E #M (kPa), nu #M."""
        self.tets = tets
        self.Gs, self.weights, self.vol = shape_gradients(tets, X)
        assert (self.vol > 0).all()
        self.mu, self.lam = lame(np.asarray(E, float), np.asarray(nu, float))
        k = tets.shape[1]
        dofs = (3 * tets[:, :, None] + np.arange(3)).reshape(len(tets), 3 * k)
        self.rows = np.repeat(dofs, 3 * k, axis=1).ravel()
        self.cols = np.tile(dofs, (1, 3 * k)).ravel()
        self.dofs = dofs
        self.n = 3 * len(X)
        # B: M x 9 x 3k maps the element's nodal dofs (a, k) to vec(F) (i, j): dF_ij = dx_ai G_aj
        self.Bs, self.Bts = [], []
        for G in self.Gs:
            B = np.zeros((len(tets), 3, 3, k, 3))
            for i in range(3):
                B[:, i, :, :, i] = np.transpose(G, (0, 2, 1))
            B = B.reshape(-1, 9, 3 * k)
            self.Bs.append(B)
            self.Bts.append(np.transpose(B, (0, 2, 1)).copy())

    def deformations(self, x):
        xe = x[self.tets]
        return [np.einsum("mai,maj->mij", xe, G) for G in self.Gs]  # F_ij = sum_a x_ai G_aj

    def valid(self, x):
        return all((np.linalg.det(F) > 0).all() for F in self.deformations(x))

    def energy(self, x):
        total = 0.0
        for F, w in zip(self.deformations(x), self.weights):
            J = np.linalg.det(F)
            if (J <= 0).any():
                return np.inf
            lnJ = np.log(J)
            psi = 0.5 * self.mu * (np.einsum("mij,mij->m", F, F) - 3) - self.mu * lnJ + 0.5 * self.lam * lnJ ** 2
            total += w * float((psi * self.vol).sum())
        return total

    def force_and_stiffness(self, x, stiffness=True):
        """Internal force dW/dx (#N*3) and its Jacobian (sparse 3#N x 3#N)."""
        fe = 0.0
        Ke = 0.0
        for F, G, B, Bt, w in zip(self.deformations(x), self.Gs, self.Bs, self.Bts, self.weights):
            J = np.linalg.det(F)
            Finv = np.linalg.inv(F)
            FinvT = np.transpose(Finv, (0, 2, 1))
            lnJ = np.log(J)
            mu, lam = self.mu[:, None, None], self.lam[:, None, None]
            P = mu * (F - FinvT) + lam * lnJ[:, None, None] * FinvT
            wv = (w * self.vol)[:, None, None]
            fe = fe + np.einsum("mij,maj->mai", P, G) * wv  # M x k x 3
            if stiffness:
                # A_ijkl = mu d_ik d_jl + (mu - lam lnJ) Finv_li Finv_jk + lam Finv_ji Finv_lk, as M x 9 x 9
                c = (self.mu - self.lam * lnJ)[:, None, None, None, None]
                A = c * (FinvT[:, :, None, None, :] * Finv[:, None, :, :, None]) + \
                    self.lam[:, None, None, None, None] * (FinvT[:, :, :, None, None] * FinvT[:, None, None, :, :])
                A = A.reshape(-1, 9, 9) + self.mu[:, None, None] * np.eye(9)[None]
                Ke = Ke + np.matmul(np.matmul(Bt, A), B) * wv  # M x 3k x 3k, dof order (a, i)
        f = np.bincount(self.dofs.ravel(), fe.reshape(-1), minlength=self.n)
        if not stiffness:
            return f, None
        K = sp.csr_matrix((Ke.reshape(-1), (self.rows, self.cols)), shape=(self.n, self.n))
        return f, K
