"""The first-order model: the Hertz force pulse drives the free sphere's modes (Rayleigh).

To first order in the energy given to the vibrations, a head-on collision of two quiet
spheres is Hertz' quasistatic one (App. C): the overlap δ(t) of μδ̈ = −F(δ), a pulse of
duration τ, with the pressure p(r) = (3F/(2πa²)) √(1 − r²/a²) on the contact disc of
radius a = √(δL/2). That pressure drives each sphere's modes symmetric about the line of
centres (m = 0 about it) with the generalised force

    Q_ν(t) = −∫ p(r, t) u_ν·ẑ dA = −F(t) w_ν(a(t)),
    w_ν(a) = ∫₀^a (3/(2πa²)) √(1 − r²/a²) u_ν·ẑ(θ(r)) 2πr dr,  sin θ = r/R,

(ẑ the polar axis, pointing at the other sphere; u_ν·ẑ = U Ȳ_n cos θ − V Ȳ_n' sin θ on
the surface), and a mode that starts at rest keeps the energy

    E_ν = |∫ Q_ν(t) e^{iω_ν t} dt|² / (2M)

(M q̈ + Mω²q = Q with ∫ρ u·u dV = M). The vibrational energy of both spheres against
the kinetic energy μv²/2 of the approach gives 1 − ε². This is Rayleigh's estimate
(ref. [Ray06] of the thesis) made quantitative: it needs no δ-collisions, and its mode
sum converges with ω_max because the pulse's spectrum falls off beyond 1/τ and the
contact disc averages out the modes finer than a.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000), ch. 5.3, App. C.
.. [2] Lord Rayleigh, On the production of vibrations by forces of relatively long
   duration, with application to the theory of collisions, Phil. Mag. 11, 283 (1906).
"""

from __future__ import annotations

import functools
import math

import numba
import numpy as np
from scipy.integrate import solve_ivp

from . import hertz
from .axisymmetric import legendre_axis
from .collision import _check_pair, _mode_set, thesis_units

__all__ = ["hertz_pulse", "restitution_coefficient", "vibrational_energy"]

#: Points of the Gauss–Legendre rule over the contact disc (in r/a).
_DISC_POINTS = 24
#: Contact radii at which the disc couplings are tabulated.
_RADII = 257


@functools.lru_cache(maxsize=8)
def _unit_pulse(points):
    """x(s) of x'' = −(5/4) x^{3/2}, x(0) = 0, x'(0) = 1 on ``points`` equal steps of
    s ∈ [0, τv/δ_max]: every Hertz collision is this one with δ = δ_max x and
    t = s δ_max/v (μδ̈ = −Kδ^{3/2} with K δ_max^{5/2} = (5/4) μv²)."""
    end = hertz.DURATION_FACTOR
    s = np.linspace(0.0, end, points)
    sol = solve_ivp(lambda _, y: [y[1], -1.25 * max(y[0], 0.0) ** 1.5], (0.0, end),
                    [0.0, 1.0], method="DOP853", t_eval=s, rtol=1e-12, atol=1e-16,
                    first_step=1e-6 * end)  # fmt: skip
    x = np.maximum(sol.y[0], 0.0)
    x.flags.writeable = False  # cached: shared by every caller
    return s, x


def hertz_pulse(v, *, points=4001, radii=(1.0, 1.0), masses=(1.0, 1.0), c_t=(1.0, 1.0),
                sigma=(1 / 3, 1 / 3)):  # fmt: skip
    """The Hertz collision μδ̈ = −F(δ) at approach speed v, on ``points`` equal steps.

    Returns times t, the overlap δ(t) and the force F(t) from first touch to separation
    (one dimensionless pulse, integrated once to 1e-12 and scaled by δ_max and δ_max/v).
    """
    keys = dict(radii=radii, masses=masses, c_t=c_t, sigma=sigma)
    if not (isinstance(points, (int, np.integer)) and points >= 3):
        raise ValueError(f"points must be an integer >= 3 (got {points!r})")
    peak = float(hertz.max_overlap(v, **keys))
    s, x = _unit_pulse(int(points))
    delta = peak * x
    return s * (peak / float(v)), delta, hertz.force(delta, **keys)


@numba.njit(cache=True, nogil=True)
def _disc_kernel(n_max, radius, contact_radius, x, weights, degree, radial, tangential, out):
    leg = np.empty((3, n_max + 1))
    for j in range(contact_radius.shape[0]):
        for k in range(x.shape[0]):
            theta = math.asin(min(contact_radius[j] * x[k] / radius, 1.0))
            legendre_axis(n_max, theta, leg)
            cs, sn = math.cos(theta), math.sin(theta)
            for i in range(degree.shape[0]):
                n = degree[i]
                u_z = radial[i] * leg[0, n] * cs - tangential[i] * leg[1, n] * sn
                out[i, j] += weights[k] * u_z


def _disc_couplings(modes, contact_radius):
    """w_ν(a) for every mode (rows) at every contact radius a (columns): the Hertz
    pressure's average of u_ν·ẑ over the disc, by Gauss–Legendre in r/a."""
    nodes, weights = np.polynomial.legendre.leggauss(_DISC_POINTS)
    # ∫ (3/(2πa²)) √(1 − r²/a²) f 2πr dr = ∫₀¹ 3 √(1 − x²) f x dx with x = r/a; with
    # x = √(1 − s²) it is ∫₀¹ 3 s² f ds, smooth at the rim where √(1 − x²) is not
    s = 0.5 * (nodes + 1.0)
    x = np.sqrt(1.0 - s * s)
    w = 1.5 * weights * s * s
    contact_radius = np.ascontiguousarray(contact_radius, dtype=float)
    out = np.zeros((len(modes), contact_radius.size))
    _disc_kernel(modes.n_max, modes.radius, contact_radius, x, w, modes.n.astype(np.int64),
                 modes.surface_radial, modes.surface_tangential, out)  # fmt: skip
    return out


@numba.njit(cache=True, nogil=True)
def _pulse_amplitudes(table, low, frac, scale, dt, omega, a0, a1, out):
    """∫ Q_ν(t) e^{iω_ν t} dt for every mode on equal steps dt from t = 0, with
    Q_ν(t_j) = scale_j · (row ν of ``table`` interpolated between columns low_j and
    low_j + 1): the piecewise linear integral of :func:`_fourier`, with e^{iω t_j} by the
    recurrence e^{iω dt} (no array of exponentials; the recurrence loses ~1e-13 over
    10⁴ steps)."""
    n_t = scale.shape[0]
    for i in range(table.shape[0]):
        step = complex(math.cos(omega[i] * dt), math.sin(omega[i] * dt))
        phase = 1.0 + 0.0j
        q = scale[0] * (table[i, low[0]] * (1.0 - frac[0]) + table[i, low[0] + 1] * frac[0])
        value, slope = 0.0j, 0.0j
        for j in range(1, n_t):
            w = table[i, low[j]] * (1.0 - frac[j]) + table[i, low[j] + 1] * frac[j]
            q_next = scale[j] * w
            value += phase * q
            slope += phase * (q_next - q)
            phase *= step
            q = q_next
        out[i] = a0[i] * value + a1[i] * slope


def _table_amplitudes(table, position, scale, dt, omega):
    """∫ Q_ν(t) e^{iω_ν t} dt on equal steps dt from t = 0, Q_ν(t_j) = scale_j times row
    ν of ``table`` at the fractional column ``position_j`` (linear between columns)."""
    low = np.minimum(position.astype(np.int64), table.shape[1] - 2)
    frac = position - low
    omega = np.ascontiguousarray(omega, dtype=float)
    a0, a1 = _panel_weights(omega * dt, dt)
    out = np.empty(omega.size, dtype=complex)
    _pulse_amplitudes(np.ascontiguousarray(table, dtype=float), low, frac,
                      np.ascontiguousarray(scale, dtype=float), dt, omega, a0, a1, out)  # fmt: skip
    return out


def _sphere_energy(omega_max, sigma, radius, mass, times, force, a):
    """Energy E_ν each mode of one sphere (radius, mass) keeps from the pulse F(t) on
    the disc a(t) (a point force where a = 0 throughout); returns the axisymmetric
    modes and E_ν."""
    modes = _mode_set(float(omega_max), None, float(sigma), float(radius)).axisymmetric()
    top = float(a.max())
    if top > 0:
        # w_ν is smooth in a: tabulated on _RADII radii and interpolated linearly in a²
        # (∝ δ, the variable in which it is closest to linear)
        table_a = np.sqrt(np.linspace(0.0, 1.0, _RADII)) * top
        position = np.interp(a * a, table_a * table_a, np.arange(_RADII))
    else:  # a point force: the pole's value throughout
        table_a, position = np.zeros(2), np.zeros_like(a)
    table = _disc_couplings(modes, table_a)
    amplitude = _table_amplitudes(table, position, -force, float(times[1] - times[0]),
                                  modes.omega)  # Q_ν = −F w_ν  # fmt: skip
    return modes, 0.5 * np.abs(amplitude) ** 2 / mass  # |∫Q e^{iωt} dt|²/(2M)


def _mode_energies(v, omega_max, sigma, radii, masses, points, contact_stiffness,
                   point_force=False):  # fmt: skip
    """Each sphere's modes and the energy E_ν each keeps, and μv²/2 (see
    :func:`vibrational_energy` for the arguments)."""
    radii = _check_pair("radii", radii)
    if masses is None:
        _, masses, _ = thesis_units(radii, tuple(r**3 for r in radii), (1.0, 1.0))
    masses = _check_pair("masses", masses)
    if not (math.isfinite(contact_stiffness) and contact_stiffness > 0):
        raise ValueError(f"contact_stiffness must be > 0 (got {contact_stiffness!r})")
    # D ∝ 1/c_t² in (C.3): c_t √k in the contact alone (the modes keep c_t = 1)
    root = math.sqrt(contact_stiffness)
    times, delta, force = hertz_pulse(
        v,
        points=points,
        radii=radii,
        masses=masses,
        sigma=(float(sigma), float(sigma)),
        c_t=(root, root),
    )
    a = np.zeros_like(delta) if point_force else hertz.contact_radius(delta, radii=radii)
    kinetic = 0.5 * masses[0] * masses[1] / (masses[0] + masses[1]) * v * v
    kept = {}  # identical spheres keep the same energies: computed once
    for sphere in zip(radii, masses, strict=True):
        if sphere not in kept:
            kept[sphere] = _sphere_energy(omega_max, sigma, *sphere, times, force, a)
    return [kept[sphere] for sphere in zip(radii, masses, strict=True)], kinetic


def vibrational_energy(v, omega_max, *, sigma=1 / 3, radii=(1.0, 1.0), masses=None,
                       points=4001, contact_stiffness=1.0, point_force=False):  # fmt: skip
    """The energy each sphere's modes keep after the Hertz pulse, over μv²/2.

    Parameters
    ----------
    v : float
        Approach speed in the units (5.4)–(5.6) (c_t = 1).
    omega_max : float
        The modes of Ω_ωmax of each sphere symmetric about the line of centres.
    sigma : float
        Poisson number (both spheres).
    radii : pair of float
        Radii in the units (5.4).
    masses : pair of float, optional
        Masses in the units (5.6); default one material, M ∝ R³ (as in
        :func:`~restitution.spheres.collide`).
    points : int
        Time steps of the pulse.
    contact_stiffness : float
        Factor k on Hertz' force (C.2) (D of (C.3) divided by k; 1: Hertz). The pulse
        then lasts k^{−2/5} as long; this asks how the loss depends on the duration
        of the pulse alone, for a contact stiffer than Hertz'.
    point_force : bool
        Apply the pulse at the pole instead of spreading it over the contact disc, as
        the half-space limit of :mod:`.half_space` does (it tests that limit).

    Returns
    -------
    numpy.ndarray
        (E₁, E₂) / (μv²/2); their sum is 1 − ε².
    """
    spheres, kinetic = _mode_energies(v, omega_max, sigma, radii, masses, points,
                                      contact_stiffness, point_force)  # fmt: skip
    return np.array([float(energy.sum()) for _, energy in spheres]) / kinetic


def restitution_coefficient(v, omega_max, *, sigma=1 / 3, points=4001, by_mode=False,
                            radii=(1.0, 1.0), masses=None):  # fmt: skip
    """ε of a head-on collision of two quiet spheres in the first-order model.

    Parameters
    ----------
    v : float
        Approach speed in the units (5.4)–(5.6) (c_t = 1).
    omega_max : float
        The modes of Ω_ωmax symmetric about the line of centres (m = 0 about it).
    sigma : float
        Poisson number.
    points : int
        Time steps of the pulse; its Fourier integrals are exact for the piecewise
        linear Q_ν (no condition on ω_ν·τ/points).
    by_mode : bool
        Also return the energy each mode of sphere 1 keeps.
    radii, masses : pair of float
        As for :func:`vibrational_energy`; default two identical unit spheres.

    Returns
    -------
    float, or (float, (ω_ν, n_ν, E_ν))
        ε = √(1 − E_vib/(μv²/2)); with ``by_mode`` also each mode's frequency, degree
        and kept energy (sphere 1; energies in the units (5.4)–(5.6)).
    """
    spheres, kinetic = _mode_energies(v, omega_max, sigma, radii, masses, points, 1.0)
    loss = sum(float(energy.sum()) for _, energy in spheres) / kinetic
    eps = math.sqrt(1.0 - loss) if loss < 1 else math.nan
    if by_mode:
        modes, energy = spheres[0]
        return eps, (modes.omega, modes.n, energy)
    return eps


def _panel_weights(x, h):
    """∫₀^h e^{iωs} ds and ∫₀^h (s/h) e^{iωs} ds with x = ωh: closed forms, and for small
    x (where they cancel) their series Σ (ix)^k/(k+1)! and Σ (ix)^k/(k!(k+2)), to 1e-14."""
    small = np.abs(x) < 0.1
    xs = np.where(small, 1.0, x)
    ex = np.exp(1j * xs)
    a0 = h * (ex - 1) / (1j * xs)
    a1 = h * (-1j * ex / xs + (ex - 1) / xs**2)
    if np.any(small):
        s0 = np.zeros_like(a0)
        s1 = np.zeros_like(a1)
        term = np.ones_like(a0)
        for k in range(10):
            s0 += term / (k + 1)
            s1 += term / (k + 2)
            term = term * 1j * x / (k + 1)
        a0 = np.where(small, h * s0, a0)
        a1 = np.where(small, h * s1, a1)
    return a0, a1


def _fourier(values, times, omega):
    """∫ f(t) e^{iωt} dt of each row of ``values`` (one ω per row), f piecewise linear
    between the times: exact per panel, so no condition on ω dt. The plain numpy
    reference of :func:`_pulse_amplitudes` (tests), and for unequal steps."""
    h = np.diff(times)
    w = np.asarray(omega, dtype=float)[:, None]
    f0, df = values[:, :-1], np.diff(values, axis=1)
    start = np.exp(1j * w * times[None, :-1])
    if np.allclose(h, h[0], rtol=1e-12, atol=0.0):
        # equal steps: the panel weights are one pair per mode
        a0, a1 = _panel_weights(w * h[0], h[0])
        return (a0 * np.sum(start * f0, axis=1, keepdims=True)
                + a1 * np.sum(start * df, axis=1, keepdims=True))[:, 0]  # fmt: skip
    a0, a1 = _panel_weights(w * h[None, :], h[None, :])
    return np.sum(start * (f0 * a0 + df * a1), axis=1)
