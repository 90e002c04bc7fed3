"""The bath noise q(τ): two periodic Brownian bridges (thesis eq. 2.21).

A rod whose internal modes are thermalised at bath temperature T_B contributes
to the end-to-end distance a periodic, zero-mean Gaussian process q_i(τ) with
period Γ_i and covariance (eq. 2.21)

    C_i(τ) = [ (τ − Γ_i/2)² / (2Γ_i) − Γ_i/24 ] · T_B⁽ⁱ⁾ / (2 E_tr),   0 ≤ τ < Γ_i,

so that ⟨(q_i(τ) − q_i(0))²⟩ = τ (1 − τ/Γ_i) / (2β_i) with β_i = E_tr / T_B⁽ⁱ⁾:
a Brownian bridge whose increments have variance Δτ/(2β_i). Only increments
of q enter eq. (2.18), so the zero-mean constant is irrelevant and we build the
bridge pinned at q_i(0) = 0.

On a grid of spacing Δτ that divides Γ_i into n points the bridge values are
exactly ``cumsum(σ (z − mean z))`` for n independent standard normals z and
σ = √(Δτ/(2β_i)): subtracting the mean of the increments is the discrete form
of B(τ) − (τ/Γ_i) B(Γ_i).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import math

import numba
import numpy as np

__all__ = [
    "bridge_covariance",
    "bridge_step_sd",
    "free_approach",
    "periodic_bridge",
    "periodic_bridge_reference",
]


def bridge_covariance(tau, period, beta):
    """Covariance C_i(τ) of one periodic Brownian bridge, eq. (2.21).

    Parameters
    ----------
    tau : array_like
        Time lag τ (dimensionless, units of l/c).
    period : float
        Γ_i, the bridge's period.
    beta : float
        β_i = E_tr / T_B⁽ⁱ⁾ > 0.

    Returns
    -------
    numpy.ndarray
        ⟨q_i(τ') q_i(τ' + τ)⟩ for the zero-mean bridge.
    """
    tau = np.mod(np.asarray(tau, dtype=float), period)
    return ((tau - period / 2) ** 2 / (2 * period) - period / 24) / (2 * beta)


def bridge_step_sd(step, beta):
    """Standard deviation √(Δτ/(2β)) of one grid increment of q_i (eq. 2.21)."""
    if math.isinf(beta):
        return 0.0
    return math.sqrt(step / (2.0 * beta))


@numba.njit(cache=True, nogil=True)
def periodic_bridge(z, step_sd, out):
    """Fill ``out[j]`` with a periodic Brownian bridge pinned at ``out[0] = 0``.

    ``out[j] = step_sd · Σ_{i<j} (z_i − z̄)`` for j = 0 … n−1; the next value,
    ``out[n]``, would be 0 again (periodicity).
    """
    n = z.shape[0]
    mean = 0.0
    for i in range(n):
        mean += z[i]
    mean /= n
    acc = 0.0
    for j in range(n):
        out[j] = acc
        acc += step_sd * (z[j] - mean)


def periodic_bridge_reference(z, step_sd):
    """Plain-numpy version of :func:`periodic_bridge` (for tests)."""
    z = np.asarray(z, dtype=float)
    increments = step_sd * (z - z.mean())
    return np.concatenate([[0.0], np.cumsum(increments)[:-1]])


@numba.njit(cache=True, nogil=True)
def free_approach(q_short, q_long, step, stride, out):
    """F_j = (j·stride) Δτ + q₁[j] + q₂[j] over one period p + s; returns max F.

    The free approach τ − τ₀ + q(τ) of eq. (2.18) up to a constant, at every
    ``stride``-th point of the grid of spacing ``step`` (``q_*`` sampled at those
    points, periodic). Written as (j·stride)·Δτ so that a coarse grid's values are
    bit for bit the fine grid's at the same times.
    """
    n_short = q_short.shape[0]
    n_long = q_long.shape[0]
    i1 = 0
    i2 = 0
    top = -np.inf
    for j in range(out.shape[0]):
        f = (j * stride) * step + q_short[i1] + q_long[i2]
        out[j] = f
        if f > top:
            top = f
        # Wrapping counters instead of j % n: integer division dominates otherwise.
        i1 += 1
        if i1 == n_short:
            i1 = 0
        i2 += 1
        if i2 == n_long:
            i2 = 0
    return top
