"""The gap and the δ-collision of two spheres deformed symmetrically about their line of
centres (the model ``"axisymmetric"`` of :func:`~restitution.spheres.collide`).

A head-on collision of quiet spheres excites only the modes with m = 0 about the line
of centres (up to the noise that breaks the symmetry in the full model, ch. 5.2 step
1). With those modes alone each surface is a surface of revolution: in the meridian
plane (ρ the distance from the axis, z along the sphere's polar axis)

    ρ(θ) = (R + S) sin θ + T' cos θ,    z(θ) = (R + S) cos θ − T' sin θ,

with S(θ) = Σ_n a_n Ȳ_n(θ), T(θ) = Σ_n b_n Ȳ_n(θ), Ȳ_n = P̄_n^0(cos θ) and T' = dT/dθ
(the point r̂(R + S) + ∇₁T of :mod:`.surface` at m = 0). Each sphere's polar axis points
at the other, so that the contact is at small θ, where these are regular (the Legendre
derivatives come from recurrences in x = cos θ, with dȲ/dθ = −sin θ Ȳ'(x)).

The gap is a function of ρ alone, g(ρ) = h₂(ρ) − h₁(ρ), with h_i = X_i + s_i z_i(θ_i(ρ))
the axial coordinate of surface i above ρ (X_i the centre, s_i = ±1 the direction of
its polar axis). Its local minima are the axis (ρ = 0, always stationary) and rings:
the sign changes of g' on a fine grid over the contact cap, refined by bisection and
secant steps on g'. A δ-collision on a ring of radius ρ is an impulse J spread evenly
around it: the transverse parts cancel, so the centres receive J n_z along the axis and
every m = 0 mode its full J n·u_ν (n·u_ν is the same all around the ring), and

    J = −2 Φ̇ / (n_z²/μ + D),    D = Σ_i Σ_ν (n·u_iν)²/M_i,

with Φ̇ the normal relative velocity of the surfaces at the ring: (4.38) with the ring
in place of the point (the rotational term is absent: the torques cancel). This
reverses Φ̇ and conserves the energy exactly.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000), ch. 4.4, 5.2.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

__all__ = ["AxisSurface", "axis_surface", "find_minima", "height", "meridian"]


class AxisSurface(NamedTuple):
    """One sphere's surface of revolution as the kernels see it (arrays updated in place)."""

    n_max: int
    radius: float
    #: +1 if the polar axis points along +ê (sphere 1), −1 for sphere 2.
    side: float
    #: Σ_l q U(1), Σ_l q V(1) per degree n (lengths) and their rates.
    s_coef: np.ndarray
    t_coef: np.ndarray
    s_rate: np.ndarray
    t_rate: np.ndarray
    #: Axial position and velocity of the centre along ê.
    centre: np.ndarray
    #: Scratch: Ȳ_n, dȲ_n/dθ, d²Ȳ_n/dθ² per degree.
    legendre: np.ndarray
    #: θ of the last point solved for.
    angle: np.ndarray


def axis_surface(n_max, radius, side):
    """An :class:`AxisSurface` with zero deformation at the origin."""
    n = int(n_max) + 1
    return AxisSurface(int(n_max), float(radius), float(side), np.zeros(n), np.zeros(n),
                       np.zeros(n), np.zeros(n), np.zeros(2), np.zeros((3, n)),
                       np.zeros(1))  # fmt: skip


@numba.njit(cache=True, nogil=True)
def legendre_axis(n_max, theta, out):
    """Ȳ_n(θ) = √((2n+1)/4π) P_n(cos θ) and its first two θ-derivatives into out[3, n].

    P_n, P_n' and P_n'' by the three-term recurrence and P'_{n+1} = P'_{n−1} + (2n+1)P_n,
    P''_{n+1} = P''_{n−1} + (2n+1)P'_n, all regular at the poles.
    """
    x, s = math.cos(theta), math.sin(theta)
    p0, p1 = 1.0, x
    d0, d1 = 0.0, 1.0
    e0, e1 = 0.0, 0.0
    for n in range(n_max + 1):
        if n == 0:
            p, d, e = p0, d0, e0
        elif n == 1:
            p, d, e = p1, d1, e1
        else:
            p = ((2 * n - 1) * x * p1 - (n - 1) * p0) / n
            d = d0 + (2 * n - 1) * p1
            e = e0 + (2 * n - 1) * d1
            p0, p1, d0, d1, e0, e1 = p1, p, d1, d, e1, e
        norm = math.sqrt((2 * n + 1) / (4 * math.pi))
        out[0, n] = norm * p
        out[1, n] = -s * norm * d  # dȲ/dθ
        out[2, n] = norm * (s * s * e - x * d)  # d²Ȳ/dθ²


@numba.njit(cache=True, nogil=True)
def meridian(surf, theta, a, b):
    """ρ, z, dρ/dθ, dz/dθ at θ of the surface with coefficients a (of S) and b (of T).

    Also fills ``surf.legendre`` at θ.
    """
    leg = surf.legendre
    legendre_axis(surf.n_max, theta, leg)
    sv = s1 = t1 = t2 = 0.0
    for n in range(surf.n_max + 1):
        sv += a[n] * leg[0, n]
        s1 += a[n] * leg[1, n]
        t1 += b[n] * leg[1, n]
        t2 += b[n] * leg[2, n]
    sn, cs = math.sin(theta), math.cos(theta)
    r = surf.radius + sv
    rho = r * sn + t1 * cs
    z = r * cs - t1 * sn
    drho = s1 * sn + r * cs + t2 * cs - t1 * sn
    dz = s1 * cs - r * sn - t2 * sn - t1 * cs
    return rho, z, drho, dz


@numba.njit(cache=True, nogil=True)
def height(surf, rho):
    """h(ρ) = X + s z(θ(ρ)) and dh/dρ of the surface above the distance ρ from the axis.

    Newton's method on ρ(θ) = ρ from the undeformed sphere's θ; NaN if not found. The
    solution θ is left in ``surf.angle``.
    """
    if rho == 0.0:
        theta = 0.0
    else:
        theta = math.asin(min(rho / surf.radius, 1.0))
        for _ in range(40):
            r, _, dr, _ = meridian(surf, theta, surf.s_coef, surf.t_coef)
            step = (r - rho) / dr
            theta -= step
            if abs(step) < 1e-13:  # quadratic convergence: the next one is at rounding
                break
        else:
            return math.nan, math.nan
    _, z, dr, dz = meridian(surf, theta, surf.s_coef, surf.t_coef)
    surf.angle[0] = theta
    slope = surf.side * dz / dr if theta != 0.0 else 0.0
    return surf.centre[0] + surf.side * z, slope


@numba.njit(cache=True, nogil=True)
def gap(s1, s2, rho):
    """g(ρ) = h₂(ρ) − h₁(ρ) and g'(ρ)."""
    h1, d1 = height(s1, rho)
    h2, d2 = height(s2, rho)
    return h2 - h1, d2 - d1


@numba.njit(cache=True, nogil=True)
def material_velocity(surf, theta):
    """(radial, axial) velocity of the material point at θ: the centre's axial velocity
    plus r̂ Ṡ + θ̂ Ṫ' of the modes' rates, in the world's (ρ, ê) components."""
    leg = surf.legendre
    legendre_axis(surf.n_max, theta, leg)
    sv = t1 = 0.0
    for n in range(surf.n_max + 1):
        sv += surf.s_rate[n] * leg[0, n]
        t1 += surf.t_rate[n] * leg[1, n]
    sn, cs = math.sin(theta), math.cos(theta)
    return sv * sn + t1 * cs, surf.centre[1] + surf.side * (sv * cs - t1 * sn)


@numba.njit(cache=True, nogil=True)
def gap_rate(s1, s2, rho):
    """dG/dt at a minimiser ρ: the rate of h₂ − h₁ at fixed ρ (the envelope theorem)."""
    rate = 0.0
    for surf, sign in ((s1, -1.0), (s2, 1.0)):
        _, slope = height(surf, rho)
        v_rho, v_axis = material_velocity(surf, surf.angle[0])
        rate += sign * (v_axis - slope * v_rho)
    return rate


@numba.njit(cache=True, nogil=True)
def _refine(s1, s2, lo, hi, d_lo, d_hi):
    """The zero of g' in [lo, hi] (g'(lo) < 0 < g'(hi)) by Illinois regula falsi, and the
    evaluations of g it took."""
    side = 0
    count = 0
    for _ in range(100):
        mid = hi - d_hi * (hi - lo) / (d_hi - d_lo)
        if not lo < mid < hi:
            mid = 0.5 * (lo + hi)
        _, d = gap(s1, s2, mid)
        count += 1
        if d < 0:
            lo, d_lo = mid, d
            if side == -1:
                d_hi *= 0.5
            side = -1
        else:
            hi, d_hi = mid, d
            if side == 1:
                d_lo *= 0.5
            side = 1
        if hi - lo < 1e-14 * max(hi, 1e-3):
            break
    return 0.5 * (lo + hi), count


@numba.njit(cache=True, nogil=True)
def _scan(s1, s2, lo, hi, points, rows, n_rows):
    """Rings in [lo, hi]: the sign changes of g' from − to + on ``points`` intervals,
    refined and appended to ``rows``. Returns the rows filled and the evaluations."""
    step = (hi - lo) / points
    _, d_prev = gap(s1, s2, lo)
    evaluations = 1
    for k in range(1, points + 1):
        rho = lo + k * step
        _, d_k = gap(s1, s2, rho)
        evaluations += 1
        if d_prev < 0 <= d_k and n_rows < rows.shape[0]:
            r, count = _refine(s1, s2, rho - step, rho, d_prev, d_k)
            g_r, _ = gap(s1, s2, r)
            evaluations += count + 1
            rows[n_rows] = (g_r, r, 0.0, 0.0)
            n_rows += 1
        d_prev = d_k
    return n_rows, evaluations


@numba.njit(cache=True, nogil=True)
def find_minima(s1, s2, cap, points, keep):
    """Local minima of g(ρ) on [0, cap], lowest first: rows (G, ρ, 0, dG/dt).

    The axis is one where g rises away from it; rings are the sign changes of g' from −
    to + on ``points`` equal intervals, refined to 1e-14 (in the first interval above
    the axis, where g'(0) = 0, on a finer scan of it if g falls there); the edge of the
    cap is one if g still falls there. Returns the rows and the evaluations of g.
    """
    rows = np.empty((points + 20, 4))
    step = cap / points
    g0, _ = gap(s1, s2, 0.0)
    g1, d1 = gap(s1, s2, step)
    n_rows, evaluations = 0, 2
    if g1 >= g0:
        rows[0] = (g0, 0.0, 0.0, 0.0)
        n_rows = 1
    elif d1 >= 0:  # g falls from the axis and turns within the first interval
        n_rows, count = _scan(s1, s2, 1e-6 * step, step, 16, rows, n_rows)
        evaluations += count
    n_rows, count = _scan(s1, s2, step, cap, points - 1, rows, n_rows)
    evaluations += count
    g_e, d_e = gap(s1, s2, cap)
    evaluations += 1
    if d_e < 0 and n_rows < rows.shape[0]:  # still falling at the edge of the cap
        rows[n_rows] = (g_e, cap, 0.0, 0.0)
        n_rows += 1
    order = np.argsort(rows[:n_rows, 0])
    out = np.empty((min(keep, n_rows), 4))
    for j in range(out.shape[0]):
        out[j] = rows[order[j]]
        out[j, 3] = gap_rate(s1, s2, out[j, 1])
    return out, evaluations


@numba.njit(cache=True, nogil=True)
def couplings(surf, theta, n_rho, n_axis, harmonic, radial, tangential, out):
    """n·u_ν of every m = 0 mode at θ, for the world normal (n_ρ, n_ê), into ``out``.

    In the sphere's meridian plane the normal is (n_ρ, s n_ê); u = U Ȳ r̂ + V Ȳ' θ̂.
    """
    leg = surf.legendre
    legendre_axis(surf.n_max, theta, leg)
    sn, cs = math.sin(theta), math.cos(theta)
    nz = surf.side * n_axis
    along_r = n_rho * sn + nz * cs
    along_t = n_rho * cs - nz * sn
    for i in range(out.shape[0]):
        n = harmonic[i]
        out[i] = radial[i] * leg[0, n] * along_r + tangential[i] * leg[1, n] * along_t
