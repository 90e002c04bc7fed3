"""The quasi-static contact of two finite elastic spheres, from their m = 0 modes.

Where the collision is slow against the modes that shape the contact, the δ-collision
models reduce to a static contact problem at every instant: the spheres' surfaces
deform as their modes' static response to the contact pressure, and the pressure is
whatever keeps them from overlapping. This module solves that problem for two
identical spheres pressed together head-on, with the same truncated mode set Ω_ωmax
as the δ-collision models, and so gives what those models converge to at each ω_max
without their dynamics, at a small fraction of their cost, and much further in ω_max.

The contact pressure is represented by rings of total force P_j ≥ 0 at distances ρ_j
from the line of centres (spaced at a quarter of the shortest surface wavelength,
πR/(n_max + ½)/2). A ring at θ_j (sin θ_j = ρ_j/R) gives each m = 0 mode ν the
generalised force −P_j φ_ν(θ_j), φ_ν = u_ν·ẑ the axial component of the mode's surface
displacement (U Ȳ_n cos θ − V Ȳ_n' sin θ), and in the static limit the mode responds
with q_ν = −Σ_j P_j φ_ν(θ_j)/(Mω_ν²). The surface then recedes at ring i by (C P)_i with

    C_ij = Σ_ν φ_ν(θ_i) φ_ν(θ_j) / (M ω_ν²),

the rigid motions being absent from the mode set, which is the free sphere's balance of
the load by its inertia. At an approach δ of the centres (δ = 2R − |R₂ − R₁|) the gap
at ring i is

    g_i = 2(R − √(R² − ρ_i²)) − δ + 2 (C P)_i ≥ 0,     P_i ≥ 0,     P_i g_i = 0,

the frictionless contact conditions; they are the optimality conditions of
min ½ Pᵀ(2C)P + (g⁰ − δ)ᵀP over P ≥ 0, solved as a non-negative least-squares problem
and checked. F(δ) = Σ P_i is the contact law, and the collision μδ̈ = −F(δ) (μ the
reduced mass) gives the duration; the ring forces along that pulse drive the modes for
the loss to first order (:func:`vibrational_energy`).

Hertz (App. C) is the limit of this problem for a contact small against the sphere
(a/R → 0), where the sphere's compliance becomes the half-space's; at finite a/R the
finite sphere is stiffer (Hertz' half-space yields down to infinite depth), and the
duration is shorter than Hertz' by about 0.37 a/R (``docs/hertz.md``).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000), ch. 5.3, App. C.
"""

from __future__ import annotations

import math
import time

import numpy as np
import xarray as xr
from scipy.integrate import solve_ivp
from scipy.interpolate import CubicSpline
from scipy.linalg import solve_triangular
from scipy.optimize import brentq, nnls

from . import hertz
from .axisymmetric import legendre_axis
from .collision import _mode_set
from .first_order import _table_amplitudes

__all__ = [
    "compliance",
    "contact_duration",
    "contact_force",
    "convergence",
    "extrapolate",
    "vibrational_energy",
]

#: Ring spacing as a fraction of half the shortest surface wavelength, πR/(n_max + ½).
_RING_FRACTION = 0.5
#: Rings out to this multiple of the Hertz contact radius at the largest overlap asked.
_RING_REACH = 2.0


def _axial_shapes(modes, theta):
    """φ_ν(θ_j) = u_ν·ẑ on the surface: (modes, rings)."""
    out = np.empty((len(modes), theta.size))
    leg = np.empty((3, modes.n_max + 1))
    for j, angle in enumerate(theta):
        legendre_axis(modes.n_max, float(angle), leg)
        out[:, j] = (modes.surface_radial * leg[0, modes.n] * math.cos(angle)
                     - modes.surface_tangential * leg[1, modes.n] * math.sin(angle))  # fmt: skip
    return out


def compliance(omega_max, rho, *, sigma=1 / 3, radius=1.0, mass=1.0):
    """C_ij: the axial recession of the surface at ring i per unit total force on ring j
    (module docstring), from the m = 0 modes of Ω_ωmax of one sphere.

    Parameters
    ----------
    omega_max : float
        The mode set Ω_ωmax (units c_t/R of the thesis, (5.4)).
    rho : array_like
        Ring radii (distance from the line of centres), 0 ≤ ρ < R.
    sigma, radius, mass : float
        Poisson number, the sphere's radius and mass.
    """
    rho = np.asarray(rho, dtype=float)
    if rho.ndim != 1 or np.any(rho < 0) or np.any(rho >= radius):
        raise ValueError(f"rho must be a 1-d array in [0, radius) (got {rho!r})")
    modes = _mode_set(float(omega_max), None, float(sigma), float(radius)).axisymmetric()
    shapes = _axial_shapes(modes, np.arcsin(rho / radius))
    return (shapes / (mass * modes.omega[:, None] ** 2)).T @ shapes


def _rings(omega_max, reach, sigma, radius):
    modes = _mode_set(float(omega_max), None, float(sigma), float(radius)).axisymmetric()
    spacing = _RING_FRACTION * math.pi * radius / (modes.n_max + 0.5)
    return np.arange(0.0, min(reach, 0.9 * radius) + spacing, spacing)


def _solve(hessian, linear):
    """min ½ PᵀHP + bᵀP over P ≥ 0, as the non-negative least squares problem
    min ‖LᵀP + L⁻¹b‖ with H + ηI = LLᵀ (Lawson–Hanson, exact active set). Rings finer
    than the modes resolve make H singular; η = 1e-10 of its largest diagonal, a contact
    compliance 1e-10 of the sphere's, makes it definite. The contact conditions are
    checked."""
    ridge = 1e-10 * float(np.max(np.diag(hessian)))
    lower = np.linalg.cholesky(hessian + ridge * np.eye(linear.size))
    p, _ = nnls(lower.T, -solve_triangular(lower, linear, lower=True), maxiter=50 * linear.size)
    gap = hessian @ p + linear
    scale = np.abs(linear).max()
    # no ring may pull, the gap may not close below zero, nor stay open where a ring
    # pushes (to the ridge's effect)
    if gap.min() < -1e-7 * scale or np.abs(p * gap).max() > 1e-7 * scale * max(p.max(), 1e-300):
        raise RuntimeError("the contact problem did not converge")
    return p


def _ring_forces(delta, omega_max, sigma, radius, mass):
    """The ring forces P (len(delta), rings) at each approach, with the modes and their
    axial surface shapes φ_ν at the rings (modes, rings)."""
    delta = np.atleast_1d(np.asarray(delta, dtype=float))
    if np.any(~np.isfinite(delta)) or np.any(delta <= 0):
        raise ValueError(f"delta must be finite and > 0 (got {delta!r})")
    reach = _RING_REACH * float(hertz.contact_radius(delta.max(), radii=(radius, radius)))
    rho = _rings(omega_max, reach, sigma, radius)
    modes = _mode_set(float(omega_max), None, float(sigma), float(radius)).axisymmetric()
    shapes = _axial_shapes(modes, np.arcsin(rho / radius))
    hessian = 2.0 * (shapes / (mass * modes.omega[:, None] ** 2)).T @ shapes
    profile = 2.0 * (radius - np.sqrt(radius * radius - rho * rho))
    forces = np.array([_solve(hessian, profile - d) for d in delta])
    return modes, shapes, forces


def contact_force(delta, omega_max, *, sigma=1 / 3, radius=1.0, mass=1.0):
    """F(δ) of two identical spheres pressed together by the approach δ, quasi-statically
    with the m = 0 modes of Ω_ωmax (module docstring).

    Parameters
    ----------
    delta : array_like
        Approaches of the centres, > 0 (units of R).
    omega_max : float
        The mode set of both spheres.
    sigma, radius, mass : float
        Poisson number, radius and mass of each sphere (thesis units: 1/3, 1, 1).

    Returns
    -------
    numpy.ndarray
        The contact force at each δ (units of the thesis, (5.4)–(5.6)).
    """
    return _ring_forces(delta, omega_max, sigma, radius, mass)[2].sum(axis=1)


def _collision(v, law, top, sigma):
    """μδ̈ = −F(δ) (μ = 1/2) from first touch to separation, F = law(δ) δ^{3/2}."""
    mu = 0.5

    def rhs(_, y):
        d = min(max(y[0], 0.0), top)
        return [y[1], -float(law(d)) * d**1.5 / mu]

    def apart(_, y):
        return y[0]

    apart.terminal, apart.direction = True, -1
    scale = float(hertz.contact_duration(v, sigma=(sigma, sigma)))
    sol = solve_ivp(rhs, (0.0, 10 * scale), [0.0, float(v)], method="DOP853", rtol=1e-10,
                    atol=1e-14 * top, events=apart, first_step=1e-6 * scale,
                    max_step=1e-3 * scale, dense_output=True)  # fmt: skip
    if not sol.t_events[0].size:
        raise RuntimeError("the spheres did not separate")
    if sol.y[0].max() > top:
        raise RuntimeError("the overlap left the tabulated contact law")
    return sol


def _check_speed(v):
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"v must be finite and > 0 (got {v!r})")


def contact_duration(v, omega_max, *, sigma=1 / 3, points=48):
    """The duration of a head-on collision of two identical quiet unit spheres (thesis
    units) at approach speed v, with the quasi-static contact law of Ω_ωmax.

    F(δ) is computed at ``points`` overlaps up to 1.3 times Hertz' largest and
    interpolated as a cubic spline of F/δ^{3/2}; μδ̈ = −F(δ) is integrated by DOP853
    (μ = 1/2) from first touch to separation.
    """
    _check_speed(v)
    top = 1.3 * float(hertz.max_overlap(v, sigma=(sigma, sigma)))
    delta = np.linspace(0.0, top, int(points) + 1)[1:]
    law = CubicSpline(delta, contact_force(delta, omega_max, sigma=sigma) / delta**1.5)
    return float(_collision(v, law, top, sigma).t_events[0][0])


def vibrational_energy(v, omega_max, *, sigma=1 / 3, points=192, steps=4001):
    """1 − ε² of the quasi-static collision to first order: the energy its pulse leaves in
    the modes of both (identical, quiet, unit) spheres, over μv²/2.

    As in :mod:`.first_order`, but with this module's contact in place of Hertz': the
    pulse δ(t) of :func:`contact_duration`, and each mode driven by the ring forces
    themselves, Q_ν(t) = −Σ_j P_j(δ(t)) φ_ν(θ_j) (interpolated linearly in δ between
    ``points`` overlaps spaced quadratically from 0), keeping |∫Q_ν e^{iω_ν t} dt|²/(2M)
    on ``steps`` equal steps. It neglects the back-reaction of the vibrations on the
    pulse, as the first-order model does. The overlap table converges like 1/points:
    192 is 2 % low at Ω₆₀ and v = 0.02, 0.5 % at v = 0.1.
    """
    _check_speed(v)
    top = 1.3 * float(hertz.max_overlap(v, sigma=(sigma, sigma)))
    # overlaps spaced quadratically: δ ≈ vt at first touch, when the finest modes are
    # driven hardest, and Q_ν ∝ δ^{3/2} bends most
    delta = top * (np.arange(1, int(points) + 1) / int(points)) ** 2
    modes, shapes, rings = _ring_forces(delta, omega_max, sigma, 1.0, 1.0)
    law = CubicSpline(delta, rings.sum(axis=1) / delta**1.5)
    sol = _collision(v, law, top, sigma)
    times = np.linspace(0.0, sol.t_events[0][0], int(steps))
    overlap = np.clip(sol.sol(times)[0], 0.0, top)
    # Q_ν at the tabulated overlaps (0 at δ = 0), then at δ(t)
    table = np.concatenate([np.zeros((len(modes), 1)), -shapes @ rings.T], axis=1)
    grid = np.concatenate([[0.0], delta])
    position = np.interp(overlap, grid, np.arange(grid.size))
    amplitude = _table_amplitudes(table, position, np.ones(times.size), float(times[1]),
                                  modes.omega)  # fmt: skip
    kept = 0.5 * np.abs(amplitude) ** 2  # M = 1
    return float(2.0 * kept.sum() / (0.5 * 0.5 * v * v))  # both spheres, μ = 1/2


def extrapolate(omega_max, values):
    """(c, A, p) of c + A ω_max^(−p) through the three largest ω_max.

    Three points fix the three parameters: p from the ratio of the two differences, then
    A and c. Where the values do not approach a limit like a power with 0.25 ≤ p ≤ 8
    (not monotone, or a ratio no such power gives: an approach slower than ω^{−1/4}
    puts c far outside the data) the limit is not determined and all three are NaN.
    Quote its spread against p = 1 as the uncertainty.
    """
    omega_max, values = np.asarray(omega_max, dtype=float), np.asarray(values, dtype=float)
    if omega_max.size < 3 or omega_max.shape != values.shape:
        raise ValueError("extrapolate needs three or more (omega_max, value) pairs")
    order = np.argsort(omega_max)[-3:]
    (w1, w2, w3), (d1, d2, d3) = omega_max[order], values[order]
    nothing = (math.nan, math.nan, math.nan)
    if (d1 - d2) * (d2 - d3) <= 0:
        return nothing
    target = (d1 - d2) / (d2 - d3)

    def ratio(p):
        return (w1**-p - w2**-p) / (w2**-p - w3**-p) - target

    lo, hi = 0.25, 8.0
    if ratio(lo) * ratio(hi) > 0:
        return nothing
    p = brentq(ratio, lo, hi, xtol=1e-14)
    a = (d1 - d2) / (w1**-p - w2**-p)
    return float(d3 - a * w3**-p), float(a), float(p)


def convergence(v, omega_max, *, sigma=1 / 3, log=None):
    """The quasi-static durations and first-order losses on a grid of approach speeds and
    mode sets, the durations' deficit 1 − τ/τ_Hertz, and its limit ω_max → ∞ by
    :func:`extrapolate` (with p free and with p = 1 through the two largest), against
    the Hertz contact radius.

    Returns
    -------
    xarray.Dataset
        Over (``omega_max``, ``v``): ``contact_duration``, ``deficit``, ``wall_time``,
        ``dissipation`` (:func:`vibrational_energy`) and ``dissipation_wall_time``;
        over ``v``: ``deficit_limit``, ``deficit_exponent``, ``deficit_limit_p1``,
        ``hertz_contact_radius``, ``hertz_contact_duration``.
    """
    omega = np.sort(np.asarray(omega_max, dtype=float))
    speeds = np.asarray(v, dtype=float)
    keys = dict(sigma=(sigma, sigma))
    tau = np.empty((omega.size, speeds.size))
    loss = np.empty_like(tau)
    wall = np.empty_like(tau)
    loss_wall = np.empty_like(tau)
    for i, w in enumerate(omega):
        for j, speed in enumerate(speeds):
            start = time.perf_counter()
            tau[i, j] = contact_duration(float(speed), float(w), sigma=sigma)
            wall[i, j] = time.perf_counter() - start
            loss[i, j] = vibrational_energy(float(speed), float(w), sigma=sigma)
            loss_wall[i, j] = time.perf_counter() - start - wall[i, j]
        if log is not None:
            log(
                f"omega_max {w:g}: durations {np.round(tau[i], 4)}, 1 - eps^2 "
                f"{np.round(loss[i], 5)} ({wall[i].sum() + loss_wall[i].sum():.0f} s)"
            )
    hertz_tau = hertz.contact_duration(speeds, **keys)
    deficit = 1 - tau / hertz_tau[None, :]
    fits = np.array([extrapolate(omega, deficit[:, j]) for j in range(speeds.size)])
    # p = 1 through the two largest: the other end of the extrapolation's spread
    w1, w2 = omega[-2], omega[-1]
    p1 = deficit[-1] - (deficit[-2] - deficit[-1]) * (1 / w2) / (1 / w1 - 1 / w2)
    radius = hertz.contact_radius(hertz.max_overlap(speeds, **keys))
    one = {"units": "1"}
    return xr.Dataset(
        {
            "contact_duration": (("omega_max", "v"), tau, {"long_name": "quasi-static "
                                 "contact duration", "units": "R/c_t"}),
            "deficit": (("omega_max", "v"), deficit, one | {"long_name":
                        "1 - tau / tau_Hertz"}),
            "wall_time": (("omega_max", "v"), wall, {"long_name": "wall time of one "
                          "duration (the first of a mode set builds it)", "units": "s"}),
            "dissipation": (("omega_max", "v"), loss, one | {"long_name": "1 - eps^2 to "
                            "first order in the quasi-static pulse"}),
            "dissipation_wall_time": (("omega_max", "v"), loss_wall, {"long_name": "wall "
                                      "time of one 1 - eps^2", "units": "s"}),
            "deficit_limit": ("v", fits[:, 0], one | {"long_name": "c of c + A "
                              "omega_max^-p through the three largest omega_max"}),
            "deficit_exponent": ("v", fits[:, 2], one | {"long_name": "p of that fit"}),
            "deficit_limit_p1": ("v", p1, one | {"long_name": "the limit with p = 1 "
                                 "through the two largest omega_max"}),
            "hertz_contact_radius": ("v", radius, {"long_name": "Hertz contact radius at "
                                     "the largest overlap", "units": "R"}),
            "hertz_contact_duration": ("v", hertz_tau, {"long_name": "(C.5)",
                                                        "units": "R/c_t"}),
        },
        coords={"omega_max": ("omega_max", omega, {"long_name": "largest mode frequency",
                                                   "units": "c_t / R"}),
                "v": ("v", speeds, {"long_name": "approach speed", "units": "c_t"})},
    )  # fmt: skip
