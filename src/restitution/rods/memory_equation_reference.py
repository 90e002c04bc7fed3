"""Slow, obviously-correct plain-numpy version of the memory-equation solver.

It evaluates eq. (2.18) literally on the grid of :mod:`.memory_equation`:
q(τ) is built from the same standard normals, the start of contact is the
first passage of the level max(F) − (p+s) + u (p+s) by the free approach
F(τ) = τ + q(τ), and w is the maximum of the
bracket of (2.18) over all earlier grid times, with every memory term summed
explicitly. It exists only to test the fast kernel sample by sample.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import numpy as np

from .bridges import bridge_step_sd, periodic_bridge_reference
from .memory_equation import grid_spec

__all__ = ["solve_reference"]


def solve_reference(gamma, beta, z_short, z_long, u, *, resolution, beta_long=None):
    """ε for one collision, from the same noise as :func:`~.memory_equation.solve_from_noise`."""
    grid = grid_spec(gamma, resolution)
    beta_long = beta if beta_long is None else beta_long
    p, s = grid.ratio
    period = p + s
    n = grid.n_window
    q_short = periodic_bridge_reference(z_short, bridge_step_sd(grid.step, beta))
    q_long = periodic_bridge_reference(z_long, bridge_step_sd(grid.step, beta_long))

    # Free approach over one period; F_{j+n} = F_j + period.
    j = np.arange(n)
    free = j * grid.step + q_short[j % grid.n_short] + q_long[j % grid.n_long]
    # Contact starts at the first passage of a level L uniform modulo the period.
    # Everything before this period lies below max(F) − period, so with
    # L = max(F) − period + u·period the first grid point at or above L is in it.
    level = (free.max() - period) + u * period
    start = int(np.flatnonzero(free >= level)[0])

    # g(t_k) = F(τ* + t_k) − F(τ*), k = 0 … n, using F_{j+n} = F_j + period.
    k = np.arange(n + 1)
    idx = start + k
    g = (free[idx % n] - free[start]) + period * (idx // n)

    w = np.zeros(n + 1)
    bracket = np.zeros(n + 1)
    for kk in range(n + 1):
        memory = 0.0
        for delay in (grid.n_short, grid.n_long):
            nu = 1
            while nu * delay <= kk:
                memory += w[kk - nu * delay]
                nu += 1
        bracket[kk] = g[kk] - memory
        w[kk] = max(0.0, bracket[: kk + 1].max())
    return w[n] - 1.0
