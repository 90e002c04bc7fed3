"""The analytic approximation of p_β(ε) constructed in thesis sec. 2.3.

In the variables x = βε²/2, y = β/2 detailed balance (2.44) and normalisation
(2.39) are solved by p(x, y) = ½ e^{y−x−f}((1 + f_x)(1 + f_y) − f_xy) (eq. 2.52)
for any symmetric f with f(0, y) = y. Writing f(x, y) = y f̃(x/y, y) (eq. 2.61),

    f̃(z, y) = √( f̃(z, 0)² + h(z, y) ((1 − z)² − f̃(z, 0)²) )         (2.65)

with f̃(z, 0) from the β → 0 limit (2.64) and h(z, y) of eq. (2.68) (parameters
a, b), the density of ε is eq. (2.62) and its distribution function eq. (3.10).
The derivatives of f̃ are partial derivatives in its first argument z; the one
of f in y is, by the symmetry of f, f_y(x, y) = f̃_z(1/z, x) — the factor
(1 + ∂f̃/∂z(ε⁻², ε²β/2)) of (2.62) and (3.10). All derivatives are exact
(generated symbolically by ``tools/derive_analytic.py``).

Outside ξ² < z < ξ⁻², f̃ = |1 − z| exactly, which confines ε to [ξ, 1/ξ]
(eq. 2.43).
"""

from __future__ import annotations

import math

import numba
import numpy as np

from . import _analytic_generated as gen
from .ratios import parse_gamma

__all__ = [
    "FORMS",
    "analytic_cdf",
    "analytic_pdf",
    "cdf_and_pdf",
    "form_constants",
    "f_tilde",
]

#: Analytic forms of h(z, y); "thesis" is eq. (2.68).
FORMS = ("thesis",)


@numba.njit(cache=True, nogil=True)
def f_tilde(z, y, a, b, xi, c):
    """f̃(z, y) (eq. 2.65) and ∂f̃/∂z, ∂²f̃/∂z², ∂²f̃/∂z∂y at one point.

    ``c`` = (2 log γ)²; ``xi`` = ξ = 1/(p + s − 1).
    """
    if z <= xi * xi:
        return 1.0 - z, -1.0, 0.0, 0.0
    if z * xi * xi >= 1.0:
        return z - 1.0, 1.0, 0.0, 0.0
    if math.log(z) ** 2 <= c:  # γ² ≤ z ≤ γ⁻²: the argument of v⁻¹ in (2.68) is ≥ 0
        return (
            gen.ft_inner(z, y, a, b, xi, c),
            gen.ft_z_inner(z, y, a, b, xi, c),
            gen.ft_zz_inner(z, y, a, b, xi, c),
            gen.ft_zy_inner(z, y, a, b, xi, c),
        )
    return (
        gen.ft_outer(z, y, a, b, xi, c),
        gen.ft_z_outer(z, y, a, b, xi, c),
        gen.ft_zz_outer(z, y, a, b, xi, c),
        gen.ft_zy_outer(z, y, a, b, xi, c),
    )


@numba.njit(cache=True, nogil=True)
def _pdf(eps, beta, a, b, xi, c, gamma):
    """Eq. (2.62); written so that β = 0 gives ε³ ∂²f̃/∂z²(ε², 0) (eq. 2.63) exactly."""
    if not eps > 0.0:
        return 0.0
    if math.isinf(beta):
        return 0.0  # δ(ε − γ) (eq. 2.41): no density away from γ
    z = eps * eps
    ft, ft_z, ft_zz, ft_zy = f_tilde(z, 0.5 * beta, a, b, xi, c)
    ft_z_reverse = f_tilde(1.0 / z, 0.5 * z * beta, a, b, xi, c)[1]
    # The exponent is ≤ 0 because f̃(z, y) ≥ |1 − z|: no overflow.
    weight = math.exp(0.5 * beta * ((1.0 - z) - ft))
    bracket = 0.5 * eps * beta * ((1.0 + ft_z) * (1.0 + ft_z_reverse) - ft_zy)
    return weight * (bracket + eps * z * ft_zz)


@numba.njit(cache=True, nogil=True)
def _cdf(eps, beta, a, b, xi, c, gamma):
    """Eq. (3.10): D_β(ε) = 1 − ½ e^{β(1−ε²)/2 − β f̃(ε², β/2)/2} (1 + ∂f̃/∂z(ε⁻², ε²β/2))."""
    if not eps > 0.0:
        return 0.0
    if math.isinf(beta):
        return 1.0 if eps >= gamma else 0.0
    z = eps * eps
    ft = f_tilde(z, 0.5 * beta, a, b, xi, c)[0]
    ft_z_reverse = f_tilde(1.0 / z, 0.5 * z * beta, a, b, xi, c)[1]
    value = 1.0 - 0.5 * math.exp(0.5 * beta * ((1.0 - z) - ft)) * (1.0 + ft_z_reverse)
    # Rounding can leave |value| ~ 1e-16 outside [0, 1] at the bounds only.
    return min(1.0, max(0.0, value))


@numba.njit(cache=True, nogil=True)
def cdf_and_pdf(eps, beta, a, b, xi, c):
    """D_β(ε) (eq. 3.10) and p_β(ε) (eq. 2.62) from one evaluation of f̃ (finite β, ε > 0)."""
    z = eps * eps
    ft, ft_z, ft_zz, ft_zy = f_tilde(z, 0.5 * beta, a, b, xi, c)
    ft_z_reverse = f_tilde(1.0 / z, 0.5 * z * beta, a, b, xi, c)[1]
    weight = math.exp(0.5 * beta * ((1.0 - z) - ft))
    cdf = 1.0 - 0.5 * weight * (1.0 + ft_z_reverse)
    bracket = 0.5 * eps * beta * ((1.0 + ft_z) * (1.0 + ft_z_reverse) - ft_zy)
    return cdf, weight * (bracket + eps * z * ft_zz)


_SIGNATURE = ["float64(float64, float64, float64, float64, float64, float64, float64)"]
_pdf_ufunc = numba.vectorize(_SIGNATURE, cache=True)(_pdf)
_cdf_ufunc = numba.vectorize(_SIGNATURE, cache=True)(_cdf)


def form_constants(gamma, a, b, *, form="thesis"):
    """Validate a form's parameters; return (ξ, c = (2 log γ)², γ) for the kernels."""
    ratio = parse_gamma(gamma)
    if form not in FORMS:
        raise ValueError(f"form must be one of {FORMS} (got {form!r})")
    if ratio.p == ratio.s:
        raise ValueError(
            "gamma = 1 has p_beta(eps) = delta(eps - 1) exactly (eq. 2.38); the analytic "
            "construction needs p < s"
        )
    for name, value in (("a", a), ("b", b)):
        if not (isinstance(value, (int, float, np.floating)) and math.isfinite(value)):
            raise ValueError(f"{name} must be a finite number (got {value!r})")
    if not b > 0:
        raise ValueError(f"b must be > 0 (got {b!r}); eq. (2.68) needs b y sqrt(z) > -3/2")
    return ratio.xi, (2.0 * math.log(ratio.gamma)) ** 2, ratio.gamma


def _check_beta_array(beta):
    beta = np.asarray(beta, dtype=float)
    if np.any(np.isnan(beta)) or np.any(beta < 0):
        raise ValueError("beta must be >= 0 (0: hot baths, inf: cold baths); got NaN or < 0")
    return beta


def analytic_pdf(eps, beta, gamma, a, b, *, form="thesis"):
    """The analytic density p_β(ε) of eq. (2.62).

    Parameters
    ----------
    eps : array_like
        Coefficient of restitution ε ≥ 0.
    beta : array_like
        β = E_tr / T_B ≥ 0 (0: the uniform limit, eq. 2.42; inf: δ(ε − γ)).
        Broadcasts against ``eps``.
    gamma : str, Fraction or (int, int)
        Length ratio p/s < 1.
    a, b : float
        Parameters of h(z, y), eq. (2.68); b > 0.
    form : {"thesis"}
        The form of h.

    Returns
    -------
    numpy.ndarray
        p_β(ε) (units 1), zero outside [ξ, 1/ξ].
    """
    xi, c, g = form_constants(gamma, a, b, form=form)
    return _pdf_ufunc(np.asarray(eps, dtype=float), _check_beta_array(beta), a, b, xi, c, g)


def analytic_cdf(eps, beta, gamma, a, b, *, form="thesis"):
    """The analytic distribution function D_β(ε), eq. (3.10); arguments as in analytic_pdf."""
    xi, c, g = form_constants(gamma, a, b, form=form)
    return _cdf_ufunc(np.asarray(eps, dtype=float), _check_beta_array(beta), a, b, xi, c, g)
