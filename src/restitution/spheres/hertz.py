"""Hertz' quasistatic contact of two elastic spheres (thesis App. C).

Two spheres of radii R_i, masses M_i, transversal sound speeds c_ti and Poisson numbers
σ_i, homogeneous (density ρ_i = 3M_i/(4πR_i³), shear modulus ρ_i c_ti², Young's modulus
2ρ_i c_ti²(1 + σ_i)), pressed together by the overlap δ = max(0, R₁ + R₂ − |R₂ − R₁|)
(C.1), repel each other with

    F = (δ/L)^{3/2} L²/(√2 D)                                                    (C.2)

with L = 2R₁R₂/(R₁ + R₂) and

    D = (π/2) Σ_i (1 − σ_i) R_i³/(M_i c_ti²)                                     (C.3)

(= 3/(4E*), E* the contact modulus, 1/E* = Σ (1 − σ_i²)/E_i). The thesis prints c_ti
in (C.3) where the dimensions and E* need c_ti²; the two agree for spheres of one
material in the units (5.4)–(5.6), where c_t1 = c_t2 = 1, which is every case the
thesis computed. The potential energy is

    E_pot = (δ/L)^{5/2} √2 L³/(5D),                                              (C.4)

and a head-on collision at the approach speed v (reduced mass μ = M₁M₂/(M₁ + M₂))
turns at the largest overlap δ_max, where E_pot = μv²/2, and lasts

    τ = 2 ∫₀^δmax dδ / (v √(1 − (δ/δ_max)^{5/2})) = (4√π Γ(2/5)/(5Γ(9/10))) δ_max/v,

which is (C.5) with the thesis' M = 2μ: τ = 2.9432 (25 M²D²/(32 L c))^{1/5} (v/c)^{−1/5}
in units c = 1. Two identical unit spheres (σ = 1/3) at v = 0.02: τ = 8.23 (Table 5.1).
The contact radius is a = √(δ L/2).

All functions take any consistent units; the defaults are the thesis' units (5.4)–(5.6)
for two identical spheres.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000), App. C.
.. [2] H. Hertz, Über die Berührung fester elastischer Körper, J. Reine Angew. Math.
   92, 156 (1882); L. D. Landau and E. M. Lifshitz, *Theory of Elasticity*, §9.
"""

from __future__ import annotations

import math

import numpy as np

from .collision import _check_pair
from .lamb_modes import _check_sigma

__all__ = [
    "constant_d",
    "contact_duration",
    "contact_radius",
    "force",
    "max_overlap",
    "potential_energy",
]

#: 4√π Γ(2/5) / (5 Γ(9/10)): τ v / δ_max of a Hertzian collision.
DURATION_FACTOR = 4 * math.sqrt(math.pi) * math.gamma(0.4) / (5 * math.gamma(0.9))


def _length(radii):
    r1, r2 = radii
    return 2 * r1 * r2 / (r1 + r2)


def constant_d(*, radii=(1.0, 1.0), masses=(1.0, 1.0), c_t=(1.0, 1.0), sigma=(1 / 3, 1 / 3)):
    """D of (C.3), with c_t² (see the module notes): (π/2) Σ (1 − σ_i) R_i³/(M_i c_ti²).

    π(1 − σ) for two identical spheres in the units (5.4)–(5.6).
    """
    radii, masses, c_t = (
        _check_pair("radii", radii),
        _check_pair("masses", masses),
        _check_pair("c_t", c_t),
    )
    sigma = tuple(_check_sigma(s) for s in sigma)
    terms = zip(sigma, radii, masses, c_t, strict=True)
    return 0.5 * math.pi * sum((1 - s) * r**3 / (m * c * c) for s, r, m, c in terms)


def _overlap(delta):
    delta = np.asarray(delta, dtype=float)
    if np.any(np.isnan(delta)):
        raise ValueError("delta contains NaN")
    return np.maximum(delta, 0.0)  # (C.1): no force and no energy when apart


def force(delta, *, radii=(1.0, 1.0), masses=(1.0, 1.0), c_t=(1.0, 1.0), sigma=(1 / 3, 1 / 3)):
    """The repulsion F(δ) of (C.2); 0 where δ ≤ 0 (apart)."""
    length = _length(_check_pair("radii", radii))
    d = constant_d(radii=radii, masses=masses, c_t=c_t, sigma=sigma)
    return (_overlap(delta) / length) ** 1.5 * length**2 / (math.sqrt(2.0) * d)


def potential_energy(delta, *, radii=(1.0, 1.0), masses=(1.0, 1.0), c_t=(1.0, 1.0),
                     sigma=(1 / 3, 1 / 3)):  # fmt: skip
    """The elastic energy E_pot(δ) of (C.4); 0 where δ ≤ 0 (apart)."""
    length = _length(_check_pair("radii", radii))
    d = constant_d(radii=radii, masses=masses, c_t=c_t, sigma=sigma)
    return (_overlap(delta) / length) ** 2.5 * math.sqrt(2.0) * length**3 / (5.0 * d)


def _speed(v):
    v = np.asarray(v, dtype=float)
    if not np.all(np.isfinite(v) & (v > 0)):
        raise ValueError(f"v must be finite positive approach speeds (got {v!r})")
    return v


def max_overlap(v, *, radii=(1.0, 1.0), masses=(1.0, 1.0), c_t=(1.0, 1.0), sigma=(1 / 3, 1 / 3)):
    """The largest overlap of a head-on collision at approach speed v: E_pot(δ_max) = μv²/2."""
    m1, m2 = _check_pair("masses", masses)
    length = _length(_check_pair("radii", radii))
    d = constant_d(radii=radii, masses=masses, c_t=c_t, sigma=sigma)
    kinetic = 0.5 * m1 * m2 / (m1 + m2) * _speed(v) ** 2
    return length * (kinetic * 5.0 * d / (math.sqrt(2.0) * length**3)) ** 0.4


def contact_duration(v, *, radii=(1.0, 1.0), masses=(1.0, 1.0), c_t=(1.0, 1.0),
                     sigma=(1 / 3, 1 / 3)):  # fmt: skip
    """The duration τ of a head-on collision at approach speed v, (C.5); τ ∝ v^(−1/5).

    8.23 for two identical unit spheres (σ = 1/3) at v = 0.02 (thesis Table 5.1).
    """
    keys = dict(radii=radii, masses=masses, c_t=c_t, sigma=sigma)
    return DURATION_FACTOR * max_overlap(v, **keys) / _speed(v)


def contact_radius(delta, *, radii=(1.0, 1.0)):
    """The radius a = √(δ L/2) of the contact face at overlap δ (0 where apart)."""
    return np.sqrt(_overlap(delta) * 0.5 * _length(_check_pair("radii", radii)))
