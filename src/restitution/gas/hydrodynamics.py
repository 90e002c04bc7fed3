"""Nonlinear fluctuating hydrodynamics of the hard-point gas: normal modes and couplings.

The gas conserves three fields, u = (n, g, e): number, momentum and energy per unit
length. Its Euler currents, with mean mass m (alternating masses coarse-grain to
their mean), pressure p = nT of hard points and energy e = g²/(2mn) + c_v n T
(c_v = 1/2 for point particles; 1/2 + N_mod for rods whose baths are in
equilibrium with the translation, thesis ch. 3.2), are

    j = (g/m,  g²/(mn) + p,  (e + p) g/(mn)),   p = (e − g²/(2mn))/c_v.

Linearised at rest, ∂_t u + A ∂_x u = 0 with A = ∂j/∂u has the speeds 0 and
±c, c = √(γ_ad T/m), γ_ad = 1 + 1/c_v. The normal modes φ = R (u − ū) diagonalise A
(R A R⁻¹ = diag(−c, 0, c)) and are normalised by the static susceptibility C (the
covariance of the fields per unit length, C = ∫⟨u(x) u(0)⟩_c dx) to R C Rᵀ = 1.
Second order in the deviations gives the couplings (Spohn 2014, eq. 2.15)

    G^α_βγ = ½ Σ_α' R_αα' (R⁻ᵀ H^α' R⁻¹)_βγ,   H^α' = ∂²j_α'/∂u∂u,

and nonlinear fluctuating hydrodynamics predicts for a sound mode σ = ±, when
G^σ_σσ ≠ 0, the KPZ scaling of its correlation (Spohn 2014, eq. 4.13)

    S_σσ(x, t) ≃ (λ_s t)^{−2/3} f_KPZ((x − σ c t) / (λ_s t)^{2/3}),  λ_s = 2√2 |G^σ_σσ|,

with f_KPZ the Prähofer–Spohn function (:mod:`.kpz`). For the hard-point gas the
closed forms are (docs/sound-peaks.md derives them)

    G^σ_σσ = (2 c_v + 1) √(T/(m n)) / (4√2 c_v),   λ_s = (1 + 1/(2 c_v)) √(T/(m n)),
    G^0_00 = 0,   |G^0_σσ| = √(T/(m n)) / (2 √c_v),

so λ_s = 2 √(T/(m n)) for point particles. The weight of each sound mode in the density
correlation, (R⁻¹)_nσ² = n/(2 γ_ad), is the Landau–Placzek ratio.

References
----------
.. [1] H. Spohn, "Nonlinear fluctuating hydrodynamics for anharmonic chains",
   J. Stat. Phys. 154, 1191–1227 (2014).
.. [2] C. B. Mendl and H. Spohn, "Equilibrium time-correlation functions for
   one-dimensional hard-point systems", Phys. Rev. E 90, 012147 (2014).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

__all__ = ["NormalModes", "euler_hessians", "euler_jacobian", "gibbs_susceptibility",
           "kpz_coupling", "normal_modes"]  # fmt: skip

#: Names of the conserved fields and of the normal modes, in the order used throughout.
FIELDS = ("number", "momentum", "energy")
MODES = ("sound_left", "heat", "sound_right")


class NormalModes(NamedTuple):
    """Normal modes of the linearised Euler equations and their couplings."""

    #: Speeds (−c, 0, c).
    speeds: np.ndarray
    #: φ = R (u − ū), rows ordered as :data:`MODES`.
    transform: np.ndarray
    #: R⁻¹: the fields' content of each mode (columns).
    inverse: np.ndarray
    #: G[α, β, γ] = G^α_βγ.
    coupling: np.ndarray
    #: C, the susceptibility the modes are normalised by.
    susceptibility: np.ndarray


def _check(mean_mass, temperature, density, heat_capacity):
    for name, value in (("mean_mass", mean_mass), ("temperature", temperature),
                        ("density", density), ("heat_capacity", heat_capacity)):  # fmt: skip
        if not (np.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be finite and > 0 (got {value!r})")


def euler_jacobian(mean_mass, temperature=1.0, density=1.0, heat_capacity=0.5):
    """A = ∂j/∂u at rest (u = (n, 0, c_v n T)); rows and columns as :data:`FIELDS`."""
    _check(mean_mass, temperature, density, heat_capacity)
    m, t, cv = mean_mass, temperature, heat_capacity
    return np.array([[0.0, 1.0 / m, 0.0], [0.0, 0.0, 1.0 / cv], [0.0, t * (cv + 1) / m, 0.0]])


def euler_hessians(mean_mass, temperature=1.0, density=1.0, heat_capacity=0.5):
    """H[α, β, γ] = ∂²j_α/∂u_β∂u_γ at rest.

    The number current g/m is linear; the momentum current g²/(mn) + p has only its
    (g, g) entry, (2 c_v − 1)/(c_v m n), zero for point particles; the energy current
    (e + p) g/(mn) couples g with n and with e.
    """
    _check(mean_mass, temperature, density, heat_capacity)
    m, t, n, cv = mean_mass, temperature, density, heat_capacity
    h = np.zeros((3, 3, 3))
    h[1, 1, 1] = (2 * cv - 1) / (cv * m * n)
    h[2, 0, 1] = h[2, 1, 0] = -t * (cv + 1) / (m * n)
    h[2, 1, 2] = h[2, 2, 1] = (cv + 1) / (cv * m * n)
    return h


def gibbs_susceptibility(mean_mass, temperature=1.0, density=1.0, heat_capacity=0.5):
    """C of the Gibbs state, per unit length (rows and columns as :data:`FIELDS`).

    Independent particles at uniform density (Poisson numbers), each with momentum of
    variance m T and energy of mean c_v T and variance c_v T² (canonical): C_nn = n,
    C_ne = c_v n T, C_gg = m n T, C_ee = c_v (1 + c_v) n T², the rest zero.
    """
    _check(mean_mass, temperature, density, heat_capacity)
    m, t, n, cv = mean_mass, temperature, density, heat_capacity
    return np.array([[n, 0.0, cv * n * t], [0.0, m * n * t, 0.0],
                     [cv * n * t, 0.0, cv * (1 + cv) * n * t**2]])  # fmt: skip


def normal_modes(mean_mass, temperature=1.0, density=1.0, heat_capacity=0.5, *,
                 susceptibility=None) -> NormalModes:  # fmt: skip
    """Normal modes and couplings of the hard-point gas (module docstring).

    Parameters
    ----------
    mean_mass : float
        m, the mean particle mass ((Γ₁ + Γ₂)/2 for alternating masses).
    temperature, density : float
        T and n of the equilibrium state.
    heat_capacity : float
        c_v per particle (1/2: point particles).
    susceptibility : (3, 3) array, optional
        C to normalise by (default :func:`gibbs_susceptibility`); pass the measured
        one for a stationary state that is not Gibbs.

    Each mode's sign is fixed so that its density content (R⁻¹)_nα is ≥ 0.
    """
    a = euler_jacobian(mean_mass, temperature, density, heat_capacity)
    h = euler_hessians(mean_mass, temperature, density, heat_capacity)
    c = (gibbs_susceptibility(mean_mass, temperature, density, heat_capacity)
         if susceptibility is None else np.asarray(susceptibility, dtype=float))  # fmt: skip
    if c.shape != (3, 3) or not np.allclose(c, c.T) or np.any(np.linalg.eigvalsh(c) <= 0):
        raise ValueError("susceptibility must be a symmetric positive definite 3x3 matrix")
    # Right eigenvectors of A are the columns of R⁻¹; A C is symmetric for a
    # thermodynamically consistent C, so they are C⁻¹-orthogonal and R C Rᵀ = 1 is
    # (R⁻¹)ᵀ C⁻¹ R⁻¹ = 1, a normalisation of each column.
    speeds, vectors = np.linalg.eig(a)
    order = np.argsort(speeds.real)
    speeds, vectors = speeds.real[order], vectors.real[:, order]
    c_inv = np.linalg.inv(c)
    for k in range(3):
        v = vectors[:, k]
        v /= math.sqrt(v @ c_inv @ v)
        if v[0] < 0 or (v[0] == 0 and v[np.flatnonzero(v)[0]] < 0):
            v *= -1
    inverse = vectors
    transform = np.linalg.inv(inverse)
    coupling = 0.5 * np.einsum("ap,bq,pqr,rc->abc", transform, inverse.T, h, inverse)
    return NormalModes(speeds, transform, inverse, coupling, c)


def kpz_coupling(modes: NormalModes) -> float:
    """λ_s = 2√2 |G^σ_σσ| of the right-moving sound mode (Spohn 2014, eq. 4.13)."""
    return 2.0 * math.sqrt(2.0) * abs(float(modes.coupling[2, 2, 2]))
