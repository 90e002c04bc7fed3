"""Collision rules of the granular gas: where the coefficient of restitution comes from.

The event loop (:mod:`.ring`) is shared; only this choice differs:

* ``constant`` — a fixed ε (default γ): the deterministic model that runs into
  the inelastic collapse (ch. 3.2.2).
* ``approximate`` — ε drawn from the analytic p_β(ε) (ch. 2.3, 3.2.3) with
  β = E_tr / T̄_B, T̄_B the mean bath temperature of the pair, through the
  tabulated inverse of :mod:`restitution.rods.sampling`.
* ``exact`` — ε from the memory equation (2.18) solved for this collision,
  each rod's bridge with its *own* bath temperature in (2.21), by the
  refined solver of :mod:`restitution.rods.refinement`.

All three rules' data travel in one :class:`CollisionRules` bundle, built by
:func:`collision_rules`; the rules a run does not use get idle values of the
right types. The event loop is compiled once per rule with the rule a constant,
so the other rules' code drops out. (An inlined dispatch function with the
rules' bodies in it measured 3× slower per collision even for the constant rule;
passing the rule as a first-class function defeats numba's cache.)

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import functools
import math
from typing import NamedTuple

import numba
import numpy as np

from ..rods.grid import grid_spec
from ..rods.refinement import RefinedGrid, critical_value, refined_grid, solve_refined
from ..rods.sampling import TableKernel, build_table, idle_table_kernel, table_draw

__all__ = [
    "APPROXIMATE",
    "CONSTANT",
    "EXACT",
    "RULES",
    "CollisionRules",
    "ExactRule",
    "approximate_rule",
    "collision_rules",
    "exact_rule",
    "pbeta_table",
]

RULES = {"constant": 0, "approximate": 1, "exact": 2}
CONSTANT, APPROXIMATE, EXACT = 0, 1, 2


class ExactRule(NamedTuple):
    """The exact rule's data: the refined solver's grid and scratch for its coarse noise."""

    grid: RefinedGrid
    noise_short: np.ndarray
    noise_long: np.ndarray
    #: ε for cold baths (q ≡ 0, sec. 2.2.2).
    gamma: float


class CollisionRules(NamedTuple):
    """Every rule's data, one real and the others idle (see module docstring)."""

    #: The constant rule's ε.
    epsilon: float
    #: The approximate rule's quantile table.
    table: TableKernel
    #: The exact rule's solver.
    exact: ExactRule


@functools.lru_cache(maxsize=8)
def _table(gamma, a, b, form, params):
    return build_table(gamma, a, b, form=form, **dict(params))


def pbeta_table(gamma, pbeta):
    """The (cached) quantile table of a ``pbeta`` spec ``{"form": …, "a": …, "b": …, …}``."""
    if not pbeta or not {"a", "b"} <= set(pbeta):
        raise ValueError("the approximate rule needs pbeta={'form': ..., 'a': ..., 'b': ...}")
    extra = tuple(sorted((k, float(v)) for k, v in pbeta.items() if k not in ("form", "a", "b")))
    return _table(str(gamma), float(pbeta["a"]), float(pbeta["b"]), pbeta.get("form", "thesis"),
                  extra)  # fmt: skip


def _exact_rule(ratio, resolution):
    grid = grid_spec(ratio, resolution)
    # Room for a change of w at every fine point of the window: the event loop cannot
    # solve a collision again after an overflow, and with this it never overflows.
    solver = refined_grid(grid, capacity=grid.n_window + 3)
    n_short, n_long = solver.work.q_short.shape[0], solver.work.q_long.shape[0]
    return ExactRule(solver, np.empty(n_short), np.empty(n_long), ratio.gamma)


@functools.lru_cache(maxsize=1)
def _idle_exact():
    from ..rods.ratios import parse_gamma

    ratio = parse_gamma("1/2")
    return _exact_rule(ratio, 2 * ratio.p * ratio.s)


def collision_rules(rule, ratio, *, epsilon, pbeta=None, exact_resolution=None):
    """Build the :class:`CollisionRules` of a run whose rule is ``rule``.

    Parameters
    ----------
    rule : {"constant", "approximate", "exact"}
    ratio : LengthRatio
    epsilon : float
        The constant rule's ε.
    pbeta : dict, optional
        The approximate rule's analytic form (:func:`pbeta_table`).
    exact_resolution : int, optional
        The exact rule's grid points per unit τ.

    Returns
    -------
    (CollisionRules, QuantileTable or None)
        The bundle, and the table of the approximate rule (for its error).
    """
    table = pbeta_table(ratio, pbeta) if rule == "approximate" else None
    exact = _exact_rule(ratio, exact_resolution) if rule == "exact" else _idle_exact()
    kernel = table.kernel if table is not None else idle_table_kernel()
    return CollisionRules(float(epsilon), kernel, exact), table


@numba.njit(cache=True, nogil=True, inline="always")
def approximate_rule(e_tr, t_short, t_long, table):
    """ε from the tabulated analytic p_β(ε), β = E_tr / T̄_B; returns (ε, β, used_table)."""
    mean_t = 0.5 * (t_short + t_long)
    beta = e_tr / mean_t if mean_t > 0.0 else np.inf
    eps, used = table_draw(np.random.random(), beta, table)
    return eps, beta, used


@numba.njit(cache=True, nogil=True)
def exact_rule(e_tr, t_short, t_long, exact):
    """ε from the memory equation (2.18), each rod's bath in its own bridge (2.21)."""
    if t_short <= 0.0 and t_long <= 0.0:
        return exact.gamma, np.inf, True  # q ≡ 0: ε = γ exactly (sec. 2.2.2)
    grid = exact.grid
    # σ_i² = Δτ/(2β_i) = Δτ T_i/(2 E_tr) (eq. 2.21)
    sd_short = math.sqrt(grid.fine_step * max(t_short, 0.0) / (2.0 * e_tr))
    sd_long = math.sqrt(grid.fine_step * max(t_long, 0.0) / (2.0 * e_tr))
    zc_short, zc_long = exact.noise_short, exact.noise_long
    for k in range(zc_short.shape[0]):
        zc_short[k] = np.random.standard_normal()
    for k in range(zc_long.shape[0]):
        zc_long[k] = np.random.standard_normal()
    u = np.random.random()
    key = np.uint64(np.random.randint(0, 2**62))
    crit = critical_value(sd_short, sd_long, grid)
    eps, _, _ = solve_refined(zc_short, zc_long, u, key, sd_short, sd_long, crit, grid)
    return eps, e_tr / (0.5 * (t_short + t_long)), True
