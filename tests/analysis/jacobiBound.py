#!/usr/bin/python3
"""Largest relaxation for which the implicit solvers' Jacobi iteration
converges, on a full periodic lattice (rho0 = m = dx = 1, Wendland C2).

The density solve maps a pressure p to the predicted density change
dt^2 sum_j m_j (a_i - a_j).gradW_ij, with a_i = -sum_j m_j (p_i + p_j) gradW_ij
(the symmetric pressure gradient); call it -A p. Each iteration adds
omega alpha_i e_i with alpha_i = 1/(|sum_j m_j gradW_ij|^2 + sum_j |m_j gradW_ij|^2),
DFSPH's factor (the diagonal of A). Jacobi converges for omega < 2/lambda_max(alpha A).
Assembled here with numpy from the kernel formula, independently of the C++.

Usage: jacobiBound.py [hByDx ...]   (default 1.3 1.5)
"""
import itertools
import sys

import numpy as np


def dwdr(r, h, dim):
    """Wendland C2 (support 2h): W = s (1 - q/2)^4 (2q + 1), q = r/h."""
    s = 7/(4*np.pi*h**2) if dim == 2 else 21/(16*np.pi*h**3)
    q = r/h
    return np.where(q < 2, -5*s*q*(1 - q/2)**3/h, 0.0)


def largest_eigenvalue(dim, n, h):
    L = float(n)
    x = np.array(list(itertools.product(range(n), repeat=dim)), float)
    N = len(x)
    d = x[:, None, :] - x[None, :, :]
    d -= L*np.round(d/L)                       # periodic images
    r = np.linalg.norm(d, axis=2)
    with np.errstate(invalid="ignore", divide="ignore"):
        G = np.where(r > 0, dwdr(r, h, dim)/r, 0.0)[:, :, None]*d   # gradW_ij
    S = G.sum(axis=1)                          # sum_j gradW_ij
    # a (N x dim) per unit p_k: a_i = -S_i p_i - sum_j G_ij p_j
    Aa = -np.einsum("ik,id->idk", np.eye(N), S) - G.transpose(0, 2, 1)
    drho = np.einsum("idk,id->ik", Aa, S) - np.einsum("ijd,jdk->ik", G, Aa)
    A = -drho
    alpha = 1/((S**2).sum(axis=1) + (G**2).sum(axis=(1, 2)))
    assert np.allclose(alpha*np.diag(A), 1), "alpha is not A's inverse diagonal"
    return np.linalg.eigvals(alpha[:, None]*A).real.max()


def main(hs):
    print(" dim  h/dx  lattice  lambda_max(alpha A)  omega bound 2/lambda")
    for h in hs:
        for dim, n in ((2, 16), (3, 8)):
            lam = largest_eigenvalue(dim, n, h)
            print(f"  {dim}D  {h:4.2f}  {n}^{dim:<5d}  {lam:19.3f}  {2/lam:20.3f}")


if __name__ == "__main__":
    main([float(a) for a in sys.argv[1:]] or [1.3, 1.5])
