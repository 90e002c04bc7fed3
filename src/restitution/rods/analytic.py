"""The analytic approximation of p_β(ε) constructed in thesis sec. 2.3, and a generalisation.

In the variables x = βε²/2, y = β/2 detailed balance (2.44) and normalisation
(2.39) are solved by p(x, y) = ½ e^{y−x−f}((1 + f_x)(1 + f_y) − f_xy) (eq. 2.52)
for any symmetric f with f(0, y) = y. Writing f(x, y) = y f̃(x/y, y) (eq. 2.61),

    f̃(z, y) = √( f̃(z, 0)² + h(z, y) ((1 − z)² − f̃(z, 0)²) )         (2.65)

with f̃(z, 0) from the β → 0 limit (2.64) and a function h(z, y) with h(z, 0) = 0
and h(z, y) = h(1/z, zy), the density of ε is eq. (2.62) and its distribution
function eq. (3.10). The derivatives of f̃ are partial derivatives in its first
argument z; the one of f in y is, by the symmetry of f, f_y(x, y) = f̃_z(1/z, x) —
the factor (1 + ∂f̃/∂z(ε⁻², ε²β/2)) of (2.62) and (3.10). All derivatives are exact
(generated symbolically by ``tools/derive_analytic.py``).

Outside ξ² < z < ξ⁻², f̃ = |1 − z| exactly, which confines ε to [ξ, 1/ξ]
(eq. 2.43).

Forms of h. Both depend on (z, y) only through the invariants t = y√z = βε/2 and
L = log(z p²/s²) log(z s²/p²), so the symmetry, and with it every exact property
of sec. 2.2, holds for any parameters. With v(η) = η − 1/η (2.69):

* ``"thesis"``, eq. (2.68), parameters (a, b):
  h = 1 − v(1 + v⁻¹(−a t L)) / (v(2) + b t).
  As β → ∞ its step at ε = γ narrows like 1/β, while the memory equation's
  distribution sits above γ with a width ∝ 1/√β.
* ``"generalised"``, parameters (a, b, k, alpha, nu, delta):
  h = 1 − v(1 + η) (2η/(1 + η))^ν / (v(2) + b t (1 + k t)^δ),
  η = v⁻¹(−a t (1 + k t)^(−α) L).
  It is the thesis form at k = 0, ν = 0. With α = ½, δ = 0 the exponent
  β(1 − h)(…) of (3.10) becomes a function of √β (ε − γ) for large β: a width
  ∝ 1/√β, as the Monte-Carlo shows, where the thesis form's a t gives 1/β;
  (1 + k t) crosses over from the thesis form at small β. The fit finds
  α near ½ and a small δ (docs/analytic-pbeta.md). The factor (2η/(1 + η))^ν (= 1 at X = 0,
  η = 1) shapes the tail below γ, which falls off much faster than the thesis
  form lets it. Every factor is analytic at t = 0, so h(z, 0) = 0 and the
  density at β → 0 (2.42) is untouched.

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

from . import _analytic_generated as gen
from .ratios import parse_gamma

__all__ = [
    "FORMS",
    "FormKernel",
    "analytic_cdf",
    "analytic_pdf",
    "cdf_and_pdf",
    "check_density",
    "f_tilde",
    "form_parameters",
    "keywords",
    "parameter_dict",
    "prepare",
]

#: Forms of h(z, y) and the names of their parameters, in order.
FORMS = {
    "thesis": ("a", "b"),
    "generalised": ("a", "b", "k", "alpha", "nu", "delta"),
}
#: Further parameters that must be ≥ 0 (δ may take either sign).
NONNEGATIVE = frozenset({"k", "alpha", "nu"})
#: Length of the kernels' parameter tuple θ (the longest form's; shorter ones are padded).
N_THETA = max(len(names) for names in FORMS.values())
#: Kernel code of each form.
FORM_CODES = {"thesis": 0, "generalised": 1}


class FormKernel(NamedTuple):
    """What the numba kernels of one analytic form need; built by :func:`prepare`.

    Every kernel of this module and of :mod:`.sampling` takes these five fields
    as its trailing arguments (``*kernel``), so that one compiled kernel serves
    every form and parameter set.
    """

    #: Code of the form (``FORM_CODES``).
    code: int
    #: The form's parameters in ``FORMS`` order, padded with zeros to ``N_THETA``.
    theta: tuple
    #: ξ = 1/(p + s − 1) (eq. 2.35).
    xi: float
    #: (2 log γ)², the squared width of the inner region γ² ≤ z ≤ γ⁻² in log z.
    c: float
    #: γ = p/s, where the density is δ(ε − γ) at β = ∞ (eq. 2.41).
    gamma: float


@numba.njit(cache=True, nogil=True)
def f_tilde(z, y, form, theta, xi, c):
    """f̃(z, y) (eq. 2.65) and ∂f̃/∂z, ∂²f̃/∂z², ∂²f̃/∂z∂y at one point.

    ``form``: code of the form (``FORM_CODES``); ``theta``: its parameters
    (float array, in the order of ``FORMS``); ``c`` = (2 log γ)²;
    ``xi`` = ξ = 1/(p + s − 1).
    """
    if z <= xi * xi:
        return 1.0 - z, -1.0, 0.0, 0.0
    if z * xi * xi >= 1.0:
        return z - 1.0, 1.0, 0.0, 0.0
    inner = math.log(z) ** 2 <= c  # γ² ≤ z ≤ γ⁻²: the argument of v⁻¹ is ≥ 0
    if form == 0:
        if inner:
            return gen.thesis_inner(z, y, theta, xi, c)
        return gen.thesis_outer(z, y, theta, xi, c)
    if inner:
        return gen.generalised_inner(z, y, theta, xi, c)
    return gen.generalised_outer(z, y, theta, xi, c)


@numba.njit(cache=True, nogil=True)
def _pdf(eps, beta, form, theta, xi, c, gamma):
    """Eq. (2.62); written so that β = 0 gives ε³ ∂²f̃/∂z²(ε², 0) (eq. 2.63) exactly."""
    if math.isnan(eps):
        return np.nan
    if not eps > 0.0:
        return 0.0
    if math.isinf(beta):
        return 0.0  # δ(ε − γ) (eq. 2.41): no density away from γ
    z = eps * eps
    ft, ft_z, ft_zz, ft_zy = f_tilde(z, 0.5 * beta, form, theta, xi, c)
    ft_z_reverse = f_tilde(1.0 / z, 0.5 * z * beta, form, theta, xi, c)[1]
    # The exponent is ≤ 0 because f̃(z, y) ≥ |1 − z|: no overflow.
    weight = math.exp(0.5 * beta * ((1.0 - z) - ft))
    bracket = 0.5 * eps * beta * ((1.0 + ft_z) * (1.0 + ft_z_reverse) - ft_zy)
    return weight * (bracket + eps * z * ft_zz)


@numba.njit(cache=True, nogil=True)
def _cdf(eps, beta, form, theta, xi, c, gamma):
    """Eq. (3.10): D_β(ε) = 1 − ½ e^{β(1−ε²)/2 − β f̃(ε², β/2)/2} (1 + ∂f̃/∂z(ε⁻², ε²β/2))."""
    if math.isnan(eps):
        return np.nan
    if not eps > 0.0:
        return 0.0
    if math.isinf(beta):
        return 1.0 if eps >= gamma else 0.0
    z = eps * eps
    ft = f_tilde(z, 0.5 * beta, form, theta, xi, c)[0]
    ft_z_reverse = f_tilde(1.0 / z, 0.5 * z * beta, form, theta, xi, c)[1]
    value = 1.0 - 0.5 * math.exp(0.5 * beta * ((1.0 - z) - ft)) * (1.0 + ft_z_reverse)
    # Rounding can leave |value| ~ 1e-16 outside [0, 1] at the bounds only.
    return min(1.0, max(0.0, value))


@numba.njit(cache=True, nogil=True)
def cdf_and_pdf(eps, beta, form, theta, xi, c):
    """D_β(ε) (eq. 3.10) and p_β(ε) (eq. 2.62) from one evaluation of f̃ (finite β, ε > 0)."""
    z = eps * eps
    ft, ft_z, ft_zz, ft_zy = f_tilde(z, 0.5 * beta, form, theta, xi, c)
    ft_z_reverse = f_tilde(1.0 / z, 0.5 * z * beta, form, theta, xi, c)[1]
    weight = math.exp(0.5 * beta * ((1.0 - z) - ft))
    cdf = 1.0 - 0.5 * weight * (1.0 + ft_z_reverse)
    bracket = 0.5 * eps * beta * ((1.0 + ft_z) * (1.0 + ft_z_reverse) - ft_zy)
    return cdf, weight * (bracket + eps * z * ft_zz)


@numba.njit(cache=True, nogil=True)
def _pdf_many(eps, beta, form, theta, xi, c, gamma, out):
    for i in range(eps.shape[0]):
        out[i] = _pdf(eps[i], beta[i], form, theta, xi, c, gamma)


@numba.njit(cache=True, nogil=True)
def _cdf_many(eps, beta, form, theta, xi, c, gamma, out):
    for i in range(eps.shape[0]):
        out[i] = _cdf(eps[i], beta[i], form, theta, xi, c, gamma)


def form_parameters(form, a, b, params=None):
    """Validate a form's parameters; return them as a float array in the order of ``FORMS``.

    ``a``, ``b`` are every form's first two; ``params`` holds the further ones
    by name (e.g. ``{"k": 1.0, "alpha": 0.5, "nu": 6.0, "delta": 0.0}`` for
    ``"generalised"``).
    """
    if form not in FORMS:
        raise ValueError(f"form must be one of {tuple(FORMS)} (got {form!r})")
    names = FORMS[form]
    params = dict(params or {})
    unknown = sorted(set(params) - set(names[2:]))
    if unknown:
        raise ValueError(f"form {form!r} takes the parameters {names}; unknown: {unknown}")
    missing = [name for name in names[2:] if name not in params]
    if missing:
        raise ValueError(f"form {form!r} needs the parameters {missing} (as keywords)")
    values = {"a": a, "b": b} | params
    for name in names:
        value = values[name]
        if not (isinstance(value, (int, float, np.integer, np.floating))
                and not isinstance(value, bool) and math.isfinite(value)):  # fmt: skip
            raise ValueError(f"{name} must be a finite number (got {value!r})")
    if not b > 0:
        raise ValueError(f"b must be > 0 (got {b!r}); h(z, y) needs b y sqrt(z) > -3/2")
    for name in NONNEGATIVE.intersection(names[2:]):
        if not values[name] >= 0:
            raise ValueError(f"{name} must be >= 0 (got {values[name]!r})")
    return np.array([float(values[name]) for name in names])


def prepare(gamma, a, b, form="thesis", params=None) -> FormKernel:
    """Validate a form's parameters and build its :class:`FormKernel`.

    θ is the form's parameters padded with zeros to ``N_THETA`` floats.
    """
    ratio = parse_gamma(gamma)
    theta = form_parameters(form, a, b, params)
    if ratio.p == ratio.s:
        raise ValueError(
            "gamma = 1 has p_beta(eps) = delta(eps - 1) exactly (eq. 2.38); the analytic "
            "construction needs p < s"
        )
    # θ as a fixed-length tuple of floats: one kernel type for every form, and no
    # reference counting in the kernels' hot loops (an array argument measured several
    # times slower there).
    padded = tuple(float(x) for x in theta) + (0.0,) * (N_THETA - theta.size)
    return FormKernel(FORM_CODES[form], padded, ratio.xi, (2.0 * math.log(ratio.gamma)) ** 2,
                      ratio.gamma)  # fmt: skip


def _check_beta_array(beta):
    beta = np.asarray(beta, dtype=float)
    if np.any(np.isnan(beta)) or np.any(beta < 0):
        raise ValueError("beta must be >= 0 (0: hot baths, inf: cold baths); got NaN or < 0")
    return beta


def _evaluate(kernel, eps, beta, form_kernel):
    eps, beta = np.broadcast_arrays(np.asarray(eps, dtype=float), _check_beta_array(beta))
    flat_eps = np.ascontiguousarray(eps).ravel()
    out = np.empty(flat_eps.size)
    kernel(flat_eps, np.ascontiguousarray(beta).ravel(), *form_kernel, out)
    return out.reshape(eps.shape) if eps.ndim else float(out[0])


#: Where :func:`check_density` evaluates p_β(ε): β log-spaced over the range the gas
#: meets, ε on [ξ, 1/ξ] with γ itself among the points (the densities' sharpest feature).
_CHECK_BETA = np.geomspace(1e-3, 1e4, 57)
_CHECK_EPS_POINTS = 601
#: Relative tolerance of the positivity check: p_β(ε) ≥ −tol · max_ε p_β(ε).
_CHECK_TOLERANCE = 1e-9


@functools.lru_cache(maxsize=64)
def _density_violation(form_kernel):
    """(min p/max p, ε, β) of the most negative relative density on the check grid."""
    eps = np.union1d(np.linspace(form_kernel.xi, 1.0 / form_kernel.xi, _CHECK_EPS_POINTS),
                     [form_kernel.gamma])  # fmt: skip
    p = _evaluate(_pdf_many, eps[:, None], _CHECK_BETA[None, :], form_kernel)
    relative = p / p.max(axis=0)
    i, j = np.unravel_index(np.argmin(relative), relative.shape)
    return float(relative[i, j]), float(eps[i]), float(_CHECK_BETA[j])


def check_density(form_kernel: FormKernel, form: str = "") -> None:
    """Refuse parameters for which the form is not a probability density.

    The construction of sec. 2.3 guarantees normalisation (2.39) and detailed
    balance (2.44) for any parameters, but positivity (2.40) only in a region
    of them (App. A.1): outside it, e.g. for large a/b, p_β(ε) < 0 near ε = γ at
    large β. This evaluates p_β(ε) on a fixed (ε, β) grid (β from 1e-3 to 1e4)
    and raises if min p < −1e-9 · max p at any β. Samplers call it, since
    inverting a non-monotone D_β gives no sample of anything.

    Raises
    ------
    ValueError
        Naming the parameters and where the density is negative.
    """
    worst, eps, beta = _density_violation(form_kernel)
    if worst < -_CHECK_TOLERANCE:
        names = FORMS[form] if form in FORMS else ()
        given = ", ".join(f"{n} = {v:g}" for n, v in zip(names, form_kernel.theta, strict=False))
        raise ValueError(
            f"the analytic form {form!r} with {given or form_kernel.theta} is not a probability "
            f"density: p_beta(eps) / max p_beta = {worst:.3g} at eps = {eps:.4g}, beta = "
            f"{beta:.4g} (positivity, eq. 2.40, fails; see docs/analytic-pbeta.md)"
        )


def analytic_pdf(eps, beta, gamma, a, b, *, form="thesis", **params):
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
        Parameters of h(z, y) (eq. 2.68 for the thesis form); b > 0.
    form : {"thesis", "generalised"}
        The form of h (module docstring).
    **params : float
        The form's further parameters (``"generalised"``: k, alpha, nu ≥ 0 and delta).

    Returns
    -------
    numpy.ndarray
        p_β(ε) (units 1), zero outside [ξ, 1/ξ].
    """
    return _evaluate(_pdf_many, eps, beta, prepare(gamma, a, b, form, params))


def analytic_cdf(eps, beta, gamma, a, b, *, form="thesis", **params):
    """The analytic distribution function D_β(ε), eq. (3.10); arguments as in analytic_pdf."""
    return _evaluate(_cdf_many, eps, beta, prepare(gamma, a, b, form, params))


def parameter_dict(form, values):
    """{name: value} of a form's parameters from their values in ``FORMS`` order."""
    names = FORMS[form]
    if len(values) != len(names):
        raise ValueError(f"form {form!r} has {len(names)} parameters {names} (got {len(values)})")
    return dict(zip(names, (float(v) for v in values), strict=True))


def keywords(form, values):
    """(a, b, {further parameters}) of a form from its values in ``FORMS`` order."""
    d = parameter_dict(form, values)
    return d.pop("a"), d.pop("b"), d
