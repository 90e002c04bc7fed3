"""Collision rules of the granular gas: where the coefficient of restitution comes from.

The event loop (:mod:`.ring`) is shared; only this choice differs (ch. 3.2):

* ``constant`` — a fixed ε (default γ): the deterministic model that runs into
  the inelastic collapse (ch. 3.2.2).
* ``approximate`` — ε drawn from the analytic p_β(ε) (ch. 2.3, 3.2.3) with
  β = E_tr / T̄_B, T̄_B the mean bath temperature of the pair, through the
  tabulated inverse of :mod:`restitution.rods.sampling`.
* ``exact`` — ε from the memory equation (2.18) solved for this collision,
  each rod's bridge with its *own* bath temperature in (2.21), by the
  refined solver of :mod:`restitution.rods.refinement`.

The event loop branches on the rule's integer (``RULES``) and calls
:func:`approximate_rule` or :func:`exact_rule`. The loop is compiled once per
rule with the rule a constant, so the other rules' code drops out. (An inlined
dispatch function with the rules' bodies in it measured 3× slower per
collision even for the constant rule.)
"""

from __future__ import annotations

import math

import numba
import numpy as np

from ..rods.refinement import _solve_refined
from ..rods.sampling import table_draw

__all__ = ["APPROXIMATE", "CONSTANT", "EXACT", "RULES", "approximate_rule", "exact_rule"]

RULES = {"constant": 0, "approximate": 1, "exact": 2}
CONSTANT, APPROXIMATE, EXACT = 0, 1, 2


@numba.njit(cache=True, nogil=True, inline="always")
def approximate_rule(e_tr, t_short, t_long, approx):
    """ε from the tabulated analytic p_β(ε), β = E_tr / T̄_B; returns (ε, β, used_table)."""
    mean_t = 0.5 * (t_short + t_long)
    beta = e_tr / mean_t if mean_t > 0.0 else np.inf
    (log_beta0, inv_dlog_beta, n_beta, seg_end, seg_inv_du, seg_cells, seg_first, values,
     form, theta, xi, c, gamma) = approx  # fmt: skip
    eps, used = table_draw(np.random.random(), beta, log_beta0, inv_dlog_beta, n_beta,
                           seg_end, seg_inv_du, seg_cells, seg_first, values, form, theta, xi,
                           c, gamma)  # fmt: skip
    return eps, beta, used


@numba.njit(cache=True, nogil=True)
def exact_rule(e_tr, t_short, t_long, exact):
    """ε from the memory equation (2.18), each rod's bath in its own bridge (2.21)."""
    (fine_step, m, period, neg_log_tol, coarse_step, bridge_factor, zc_short, zc_long,
     work, gamma) = exact  # fmt: skip
    if t_short <= 0.0 and t_long <= 0.0:
        return gamma, np.inf, True  # q ≡ 0: ε = γ exactly (sec. 2.2.2)
    # σ_i² = Δτ/(2β_i) = Δτ T_i/(2 E_tr) (eq. 2.21)
    sd_short = math.sqrt(fine_step * max(t_short, 0.0) / (2.0 * e_tr))
    sd_long = math.sqrt(fine_step * max(t_long, 0.0) / (2.0 * e_tr))
    for k in range(zc_short.shape[0]):
        zc_short[k] = np.random.standard_normal()
    for k in range(zc_long.shape[0]):
        zc_long[k] = np.random.standard_normal()
    u = np.random.random()
    key = np.uint64(np.random.randint(0, 2**62))
    crit = neg_log_tol * (sd_short**2 + sd_long**2) / fine_step * coarse_step / 2.0
    # work holds one change of w per fine point of the window, so it cannot overflow.
    eps, _, _ = _solve_refined(zc_short, zc_long, u, key, sd_short, sd_long, fine_step, m,
                               period, crit, bridge_factor, work)  # fmt: skip
    return eps, e_tr / (0.5 * (t_short + t_long)), True
