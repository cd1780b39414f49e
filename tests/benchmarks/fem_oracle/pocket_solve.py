"""Equilibrium of the tissue layer around a fluid pocket of prescribed volume.

Stationary point of L(x, p) = W(x) - p (V(x) - dV): W the neo-Hookean energy, V the pocket
volume, p the fluid pressure (the Lagrange multiplier). Newton on the KKT system
    [K - p H   -g] [dx]   [-(f - p g)]
    [  -g^T     0] [dp] = [  V - dV  ]
solved through its Schur complement (one sparse factorisation of K - p H, two solves),
continued in dV from rest with a secant predictor; each Newton step backtracks to keep every
tet's J > 0, and a load step that does not converge in max_newton steps is halved (the soft fat
around the pocket's fixed rim strains by ~100 % at clinical volumes: the path needs small steps
there).
"""
from dataclasses import dataclass

import numpy as np

import sparse_solver


@dataclass
class Solution:
    x: np.ndarray       # #N x 3 deformed nodes
    pressure: float     # kPa
    volume: float       # mm^3, the pocket's
    newton_steps: int
    load_steps: int
    residual: float     # max |f - p g| over free dofs, relative to max |p g|


class NoConvergence(RuntimeError):
    pass


def newton(material, pocket, free, x, p, dV, tol, max_newton, verbose=False):
    """Returns (x, p, steps, residual) at load dV; raises NoConvergence."""
    for it in range(max_newton + 1):
        f, K = material.force_and_stiffness(x)
        g = pocket.gradient(x)
        r = (f - p * g)[free]
        c = pocket.volume(x) - dV
        scale = np.abs(p * g[free]).max()
        res = np.abs(r).max() / scale if scale > 0 else np.inf
        if verbose:
            print(f"    it {it} res {res:.2e} dV-miss {c:.2e} p {p:.4f}")
        if res < tol and abs(c) < tol * max(abs(dV), 1e-30):
            return x, p, it, res
        if it == max_newton:
            break
        A = (K - p * pocket.hessian(x))[free][:, free].tocsc()
        solve = sparse_solver.factor(A)
        a = solve(-r)
        b = solve(g[free])
        dp = (-c - g[free] @ a) / (g[free] @ b)
        dx = a + b * dp
        alpha = 1.0
        while True:
            xt = x.ravel().copy()
            xt[free] += alpha * dx
            xt = xt.reshape(-1, 3)
            if material.valid(xt):
                break
            alpha *= 0.5
            if alpha < 1e-3:
                raise NoConvergence("the Newton step inverts tets even when short")
        x, p = xt, p + alpha * dp
    raise NoConvergence(f"residual {res:.2e} after {max_newton} steps")


def solve_pocket(material, pocket, X, fixed_nodes, target_volume, load_steps=4, tol=1e-6, max_newton=12,
                 verbose=False):
    free = np.ones(3 * len(X), bool)
    free[(3 * fixed_nodes[:, None] + np.arange(3)).ravel()] = False
    x, p, done, total, steps = X.copy(), 0.0, 0.0, 0, 0
    history = [(0.0, X.copy(), 0.0)]  # converged (dV, x, p)
    inc = target_volume / load_steps
    while done < target_volume * (1 - 1e-12):
        inc = min(inc, target_volume - done)
        dV = done + inc
        x0, p0 = history[-1][1], history[-1][2]
        if len(history) >= 2:  # secant predictor along the load path
            (v1, x1, p1), (v2, x2, p2) = history[-2], history[-1]
            s = (dV - v2) / (v2 - v1)
            xp = x2 + s * (x2 - x1)
            if material.valid(xp):
                x0, p0 = xp, p2 + s * (p2 - p1)
        try:
            if verbose:
                print(f"  load {dV:.1f} mm3")
            x, p, its, res = newton(material, pocket, free, x0, p0, dV, tol, max_newton, verbose)
        except NoConvergence:
            total += max_newton
            inc *= 0.5
            if inc < target_volume * 1e-3:
                raise
            continue
        total += its
        steps += 1
        done = dV
        history.append((dV, x.copy(), p))
        if its <= 4:
            inc *= 1.5
    return Solution(x, p, pocket.volume(x), total, steps, res)
