"""A sphere striking an elastic half-space, in the first-order model (Hunter's problem).

The first-order model (:mod:`.first_order`) lets the quasistatic Hertz pulse F(t) drive
each body's linear modes. When body 2 grows into a half-space its modes merge into a
continuum and the energy they keep becomes the energy radiated as elastic waves. For a
pulse that is slow against the contact (ω a/c_t ≪ 1 at the frequencies it contains) the
half-space sees a point force, and:

1. A normal point force F e^{−iωt} on the surface of a half-space (density ρ, shear
   speed c_t, Poisson number σ) radiates the mean power

       P = |F|² ω² ξ(σ) / (4π ρ c_t³),

   from the imaginary part of the surface displacement under the force (Lamb 1904;
   Miller and Pursey 1954). With s = k/k_t the horizontal wavenumber over the shear
   one, κ = c_t/c_l, α = √(s² − κ²), β = √(s² − 1) and the Rayleigh function
   R(s) = (2s² − 1)² − 4s²αβ, the displacement at the force is
   (k_t/(2πμ)) ∫₀^∞ s α/R ds, whose imaginary part is ξ:

       ξ = ∫₀^κ s √(κ² − s²) / ((2s² − 1)² + 4s² √(κ² − s²) √(1 − s²)) ds
         + ∫_κ^1 4s³ (s² − κ²) √(1 − s²) / ((2s² − 1)⁴ + 16 s⁴ (s² − κ²)(1 − s²)) ds
         + π s_R √(s_R² − κ²) / |R'(s_R)|,

   the first two from the waves that leave into the bulk, the last from the Rayleigh
   pole s_R = c_t/c_R (the surface wave). Its static part is Boussinesq's
   (1 − σ)/(2πμ r), which fixes the normalisation.
2. A transient force gives the energy W = (1/π) ∫₀^∞ |F̂(ω)|² Re Y(ω) dω with the
   point mobility Re Y = ω² ξ/(2π ρ c_t³), and by Parseval

       W = ξ/(2π ρ c_t³) ∫ Ḟ(t)² dt.

3. For the Hertz pulse F = K δ^{3/2} (K = √L/(√2 D), (C.2)) of a sphere of mass m,
   where μδ̇² / 2 + (2/5) K δ^{5/2} = m v²/2, each half of the pulse gives
   ∫ Ḟ² dt = (9/4) K² ∫ δ |δ̇| dδ, so

       ∫ Ḟ² dt = (9/5) B(4/5, 3/2) K² v δ_max²,

   and for a sphere (radius R) of the half-space's material (L = 2R,
   D = 3(1 − σ)/(4ρc_t²), δ_max = (5mv²/(4K))^{2/5}) the fraction of m v²/2 radiated is

       λ = C(σ) (v/c_t)^{3/5},
       C(σ) = (9 ξ B(4/5, 3/2)/(5π)) (4/(3(1 − σ)))^{6/5} (5/4)^{4/5} (4π/3)^{−1/5},

   independent of R and ρ: Hunter's (v/c₀)^{3/5} law, with its prefactor. C = 0.8565
   for σ = 1/3, i.e. λ = 1.150 (v/c₀)^{3/5} (c₀ = c_t √(2(1 + σ)), the bar velocity);
   for σ = 0.3, 1.132 (v/c₀)^{3/5}.

References
----------
.. [1] S. C. Hunter, Energy absorbed by elastic waves during plastic impact, J. Mech.
   Phys. Solids 5, 162 (1957).
.. [2] G. F. Miller and H. Pursey, The field and radiation impedance of mechanical
   radiators on the free surface of a semi-infinite isotropic solid, Proc. R. Soc.
   Lond. A 223, 521 (1954).
.. [3] H. Lamb, On the propagation of tremors over the surface of an elastic solid,
   Phil. Trans. R. Soc. Lond. A 203, 1 (1904).
"""

from __future__ import annotations

import functools
import math

import numpy as np
from scipy.integrate import quad
from scipy.optimize import brentq
from scipy.special import beta

from .lamb_modes import _check_sigma, speed_ratio

__all__ = ["radiated_energy", "radiated_fraction", "radiation_constant", "rayleigh_share"]


def _rayleigh_function(s, kappa2):
    return (2 * s * s - 1) ** 2 - 4 * s * s * math.sqrt(s * s - kappa2) * math.sqrt(s * s - 1)


def _rayleigh_slope(s, kappa2):
    a, b = math.sqrt(s * s - kappa2), math.sqrt(s * s - 1)
    return 8 * s * (2 * s * s - 1) - 8 * s * a * b - 4 * s**3 * (b / a + a / b)


@functools.lru_cache(maxsize=64)
def _parts(sigma):
    """The three contributions to ξ(σ) (module docstring, item 1)."""
    kappa2 = speed_ratio(sigma) ** 2
    kappa = math.sqrt(kappa2)

    def bulk_both(s):  # s < κ: both α and β imaginary, R real
        a, b = math.sqrt(kappa2 - s * s), math.sqrt(1 - s * s)
        return s * a / ((2 * s * s - 1) ** 2 + 4 * s * s * a * b)

    def bulk_shear(s):  # κ < s < 1: α real, β imaginary, R complex
        a2, b2 = s * s - kappa2, 1 - s * s
        return 4 * s**3 * a2 * math.sqrt(b2) / ((2 * s * s - 1) ** 4 + 16 * s**4 * a2 * b2)

    both = quad(bulk_both, 0.0, kappa, epsabs=0.0, epsrel=1e-12, limit=200)[0]
    shear = quad(bulk_shear, kappa, 1.0, epsabs=0.0, epsrel=1e-12, limit=200)[0]
    # the one zero of R beyond s = 1 (R(1) = 1 > 0, R → 2s²(κ² − 1) < 0 as s → ∞)
    s_r = brentq(_rayleigh_function, 1.0, 2.0, args=(kappa2,), xtol=1e-15, rtol=1e-15)
    pole = math.pi * s_r * math.sqrt(s_r * s_r - kappa2) / abs(_rayleigh_slope(s_r, kappa2))
    return both, shear, pole


def radiation_constant(sigma=1 / 3):
    """ξ(σ) of the power P = |F|² ω² ξ/(4π ρ c_t³) a normal point force F e^{−iωt}
    radiates into a half-space (module docstring, item 1); 0.8197 for σ = 1/3."""
    return float(sum(_parts(_check_sigma(sigma))))


def rayleigh_share(sigma=1 / 3):
    """The fraction of that power carried by the Rayleigh wave (0.674 for σ = 1/4, Miller
    and Pursey's 67 %); the rest leaves into the bulk."""
    both, shear, pole = _parts(_check_sigma(sigma))
    return pole / (both + shear + pole)


def radiated_energy(times, force, *, density, c_t=1.0, sigma=1 / 3):
    """W = ξ/(2π ρ c_t³) ∫ Ḟ² dt: the energy a normal force pulse F(t), applied at a
    point, radiates into a half-space (module docstring, item 2).

    Parameters
    ----------
    times, force : array_like
        The pulse, sampled; ∫ Ḟ² dt is exact for F piecewise linear between samples.
    density, c_t, sigma : float
        The half-space's density, shear speed and Poisson number (any consistent units).
    """
    t, f = np.asarray(times, dtype=float), np.asarray(force, dtype=float)
    if t.ndim != 1 or t.shape != f.shape or t.size < 2 or np.any(np.diff(t) <= 0):
        raise ValueError("times must increase and match force in shape")
    if not (density > 0 and c_t > 0):
        raise ValueError(f"density and c_t must be > 0 (got {density!r}, {c_t!r})")
    rate_squared = float(np.sum(np.diff(f) ** 2 / np.diff(t)))
    return radiation_constant(sigma) / (2 * math.pi * density * c_t**3) * rate_squared


def radiated_fraction(v, *, c_t=1.0, sigma=1 / 3):
    """λ = C(σ) (v/c_t)^{3/5}: the fraction of its kinetic energy a sphere striking a
    half-space of its own material at speed v radiates during the Hertz pulse (module
    docstring, item 3; first order in λ, point force). Independent of the sphere's size
    and density."""
    v = np.asarray(v, dtype=float)
    if not np.all(np.isfinite(v) & (v > 0)):
        raise ValueError(f"v must be finite positive speeds (got {v!r})")
    sigma = _check_sigma(sigma)
    prefactor = (
        9 * radiation_constant(sigma) * beta(0.8, 1.5) / (5 * math.pi)
        * (4 / (3 * (1 - sigma))) ** 1.2 * 1.25**0.8 * (4 * math.pi / 3) ** -0.2
    )  # fmt: skip
    return prefactor * (v / c_t) ** 0.6
