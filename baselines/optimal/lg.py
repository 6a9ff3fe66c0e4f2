"""Legendre-Gauss (LG) points, the differentiation matrix, barycentric interpolation and the
mesh of one horizon.

Transcription (Benson et al. 2006; Garg et al. 2010, GPOPS's LG method): on tau in
[-1, 1] the states are a Lagrange polynomial through the initial point tau_0 = -1 and the
M Legendre-Gauss points tau_1..tau_M; the collocation equations are
sum_j D_kj X_j = (h/2) F(X_k, I_k, tau_k), k = 1..M, the cost is (h/2) sum_k w_k f_F, and
the end state is X_0 + (h/2) sum_k w_k F_k.

A :class:`Mesh` cuts the horizon into K equal intervals of M nodes each (the hp form of
GPOPS-II); K = 1 is the paper's single-interval LG method. Each interval's end state
(its quadrature) is the next interval's initial state. Between nodes the current is
piecewise constant on the Gauss-weight cells (cell k of an interval is
[-1 + sum_{j<k} w_j, -1 + sum_{j<=k} w_j], which contains tau_k), and the states are the
interval's collocation polynomial.
"""

from __future__ import annotations

import math

import numpy as np


def lg_points(n: int):
    """Legendre-Gauss points tau_1..tau_N, weights w, the N x (N+1) differentiation
    matrix D on (tau_0 = -1, tau_1..tau_N), and the Gauss-weight cell edges (N+1,)."""
    tau, w = np.polynomial.legendre.leggauss(n)
    pts = np.concatenate(([-1.0], tau))
    bary = barycentric_weights(pts)
    diff = pts[:, None] - pts[None, :]
    np.fill_diagonal(diff, 1.0)
    dfull = (bary[None, :] / bary[:, None]) / diff
    np.fill_diagonal(dfull, 0.0)
    np.fill_diagonal(dfull, -dfull.sum(axis=1))
    edges = np.concatenate(([-1.0], -1.0 + np.cumsum(w)))
    edges[-1] = 1.0
    return tau, w, dfull[1:, :], edges


def barycentric_weights(pts):
    """Barycentric interpolation weights of the nodes pts (scaled; the scale cancels)."""
    diff = pts[:, None] - pts[None, :]
    np.fill_diagonal(diff, 1.0)
    # Scaled against overflow of the products for many nodes.
    logs = np.sum(np.log(np.abs(diff)), axis=1)
    sign = np.prod(np.sign(diff), axis=1)
    return sign * np.exp(-(logs - logs.mean()))


def lagrange_eval(pts, bary, values, t):
    """Barycentric interpolation of values (n+1, k) at scalar t."""
    d = t - pts
    hit = np.flatnonzero(np.abs(d) < 1e-14)
    if hit.size:
        return values[hit[0]].copy()
    c = bary / d
    return c @ values / c.sum()


class Mesh:
    """K equal intervals of M LG nodes over a horizon of argument of latitude [rad].

    Attributes: ``tau``, ``weights``, ``dmat`` (M x (M+1)) and ``local_edges`` (M+1,) of
    one interval; ``points`` (tau_0, tau_1..tau_M) and their barycentric weights ``bary``;
    ``interval_length`` h; ``s_nodes`` (K M,) the nodes in s; ``edges`` (K M + 1,) the
    Gauss-weight cell edges over the whole horizon in tau = 2 s / horizon - 1.
    """

    def __init__(self, n_intervals: int, nodes_per_interval: int, horizon: float):
        self.n_intervals = int(n_intervals)
        self.nodes_per_interval = int(nodes_per_interval)
        self.horizon = float(horizon)
        k, m = self.n_intervals, self.nodes_per_interval
        self.n_nodes = k * m
        self.tau, self.weights, self.dmat, self.local_edges = lg_points(m)
        self.points = np.concatenate(([-1.0], self.tau))
        self.bary = barycentric_weights(self.points)
        self.interval_length = self.horizon / k
        h = self.interval_length
        if k == 1:
            # The single-interval arithmetic exactly as the paper's method was first written
            # (the reference run's numbers depend on it to the last bit).
            self.s_nodes = (self.tau + 1.0) * self.horizon / 2.0
            self.edges = self.local_edges.copy()
        else:
            self.s_nodes = np.concatenate([j * h + (self.tau + 1.0) * h / 2.0
                                           for j in range(k)])
            local_s = (self.local_edges[:-1] + 1.0) * h / 2.0
            s_edges = np.concatenate([j * h + local_s for j in range(k)] + [[self.horizon]])
            self.edges = 2.0 * s_edges / self.horizon - 1.0
            self.edges[0], self.edges[-1] = -1.0, 1.0

    @property
    def shape(self) -> tuple[int, int]:
        return self.n_intervals, self.nodes_per_interval

    def locate(self, s: float):
        """(interval j, local tau in [-1, 1], global cell index) of the clock s."""
        h = self.interval_length
        j = min(max(int(math.floor(s / h)), 0), self.n_intervals - 1)
        t_raw = 2.0 * (s - j * h) / h - 1.0
        tau = min(max(t_raw, -1.0), 1.0)
        cell = int(np.clip(np.searchsorted(self.local_edges, t_raw, side="right") - 1, 0,
                           self.nodes_per_interval - 1))
        return j, tau, j * self.nodes_per_interval + cell

    def __repr__(self) -> str:
        return (f"Mesh(n_intervals={self.n_intervals}, nodes_per_interval="
                f"{self.nodes_per_interval}, horizon={self.horizon!r})")
