"""The signed gap between two deformed spheres near their contact (thesis ch. 5.2).

The thesis finds contacts from the minimum distance between the two deformed surfaces,
which is never negative, so it declares contact below a threshold (ch. 5.2 step 4).
Here the gap is signed and smooth through contact: in the frame of the line of centres,
ê = (C₂ − C₁)/|C₂ − C₁| with transverse axes e₁, e₂ and origin C₁, each surface near the
contact is a graph over the transverse plane, and

    g(ξ) = h₂(ξ) − h₁(ξ),    G = min_ξ g(ξ),

where h_i(ξ) is the ê-coordinate of the point of surface i above ξ (sphere 1's face
towards sphere 2, sphere 2's face towards sphere 1). G > 0 when the spheres are apart,
G = 0 at a contact and G < 0 when they overlap. At the minimiser ∇h₁ = ∇h₂: the two
surfaces share their normal there, the normal of the δ-collision (4.20).

A point of sphere i is x = C_i + T_i p(θ, φ) with p = r̂ (R + S) + ∇₁T (module
:mod:`.surface`), so h_i(ξ) needs the body angles (θ, φ) whose point projects onto ξ:
two equations solved by Newton's method from the undeformed sphere's angles, which
converges in a few steps because the deformation is small. g is minimised by BFGS
from the starts the caller gives (the previous local minima and the best points of a
grid over the region where contact is possible, :func:`contact_cap`). All the local
minima found are kept: after a δ-collision on a ring of near-contacts (two quiet
spheres head-on, ch. 4.4) the other side of the ring still approaches.

All kernels take the :class:`Surface` bundle of each sphere, whose arrays the caller
updates in place for the time of the evaluation.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from .surface import legendre_fill, legendre_tables

__all__ = ["Surface", "contact_cap", "gap_at", "minimise_gap", "surface_bundle"]


class Surface(NamedTuple):
    """One sphere's surface as the gap kernels see it (arrays updated in place)."""

    n_max: int
    radius: float
    #: +1 for sphere 1 (its face towards +ê), −1 for sphere 2.
    side: float
    #: Coefficients of S and T per harmonic (n, m): Σ_l q U(1), Σ_l q V(1), lengths.
    s_coef: np.ndarray
    t_coef: np.ndarray
    #: Rows ê, e₁, e₂ of the contact frame, in the sphere's body frame.
    axes: np.ndarray
    #: ê·(C − C₁), e₁·(C − C₁), e₂·(C − C₁).
    offset: np.ndarray
    #: Scratch: normalised Legendre functions, harmonics with derivatives.
    legendre: np.ndarray
    harm: np.ndarray
    #: Body angles (θ, φ) of the last point solved for.
    angles: np.ndarray
    #: Coefficients of the Legendre recurrences (:func:`.surface.legendre_tables`).
    rec_a: np.ndarray
    rec_b: np.ndarray
    rec_d: np.ndarray


def surface_bundle(n_max, radius, side):
    """A :class:`Surface` with zero deformation and an identity frame."""
    n_max = int(n_max)
    nh = (n_max + 1) ** 2
    return Surface(n_max, float(radius), float(side), np.zeros(nh), np.zeros(nh), np.eye(3),
                   np.zeros(3), np.zeros((n_max + 1, n_max + 1)), np.zeros((nh, 6)),
                   np.zeros(2), *legendre_tables(n_max))  # fmt: skip


@numba.njit(cache=True, nogil=True, fastmath=True)
def _sums(s, theta, phi, sc, tc):
    """Σ sc Y, ∂θ, ∂φ and Σ tc ∂θY, ∂φY, ∂θθY, ∂θφY, ∂φφY over all harmonics at (θ, φ).

    Fused: the normalised Legendre functions by their recurrences, cos mφ and sin mφ by
    angle addition, and the sums in the same pass (no table of harmonics).
    """
    n_max, p, rec_d = s.n_max, s.legendre, s.rec_d
    x, sn = math.cos(theta), math.sin(theta)
    legendre_fill(n_max, x, sn, p, s.rec_a, s.rec_b)
    inv_s = 1.0 / sn
    cot = x * inv_s
    c1, s1 = math.cos(phi), math.sin(phi)
    cm, sm = 1.0, 0.0
    r2 = math.sqrt(2.0)
    sv = st = sp = tt = tp = ttt = ttp = tpp = 0.0
    for m in range(0, n_max + 1):
        mm = m * m
        for n in range(m, n_max + 1):
            pnm = p[n, m]
            below = p[n - 1, m] if n - 1 >= m else 0.0
            dp = (n * x * pnm - rec_d[n, m] * below) * inv_s
            ddp = -cot * dp - (n * (n + 1.0) - mm * inv_s * inv_s) * pnm
            row = n * n + n
            if m == 0:
                a, b = sc[row], tc[row]
                sv += a * pnm
                st += a * dp
                tt += b * dp
                ttt += b * ddp
            else:
                ap, am = sc[row + m], sc[row - m]
                bp, bm = tc[row + m], tc[row - m]
                fa = r2 * (ap * cm + am * sm)  # Σ over ±m of a Y / P̄
                ga = r2 * m * (am * cm - ap * sm)  # its φ-derivative
                fb = r2 * (bp * cm + bm * sm)
                gb = r2 * m * (bm * cm - bp * sm)
                sv += pnm * fa
                st += dp * fa
                sp += pnm * ga
                tt += dp * fb
                tp += pnm * gb
                ttt += ddp * fb
                ttp += dp * gb
                tpp -= mm * pnm * fb
        cm, sm = cm * c1 - sm * s1, sm * c1 + cm * s1
    return sv, st, sp, tt, tp, ttt, ttp, tpp


@numba.njit(cache=True, nogil=True)
def body_point(s, theta, phi, out):
    """Point p(θ, φ) of the deformed surface and ∂θp, ∂φp (body frame) into out[3, 3]."""
    sv, st, sp, tt, tp, ttt, ttp, tpp = _sums(s, theta, phi, s.s_coef, s.t_coef)
    sn, cs = math.sin(theta), math.cos(theta)
    sf, cf = math.sin(phi), math.cos(phi)
    rad = s.radius + sv
    # r̂, θ̂, φ̂ and their derivatives: ∂θ r̂ = θ̂, ∂θ θ̂ = −r̂, ∂φ r̂ = sinθ φ̂,
    # ∂φ θ̂ = cosθ φ̂, ∂φ φ̂ = −sinθ r̂ − cosθ θ̂
    r = (sn * cf, sn * sf, cs)
    t = (cs * cf, cs * sf, -sn)
    p = (-sf, cf, 0.0)
    for k in range(3):
        out[0, k] = r[k] * rad + t[k] * tt + p[k] * tp / sn
        out[1, k] = (t[k] * rad + r[k] * st + t[k] * ttt - r[k] * tt
                     + p[k] * (ttp / sn - tp * cs / (sn * sn)))  # fmt: skip
        out[2, k] = (sn * p[k] * rad + r[k] * sp + t[k] * ttp + cs * p[k] * tt
                     + p[k] * tpp / sn - (sn * r[k] + cs * t[k]) * tp / sn)  # fmt: skip


@numba.njit(cache=True, nogil=True)
def body_velocity(s, sdot, tdot, theta, phi):
    """Displacement velocity r̂ Ṡ + ∇₁Ṫ at (θ, φ), body frame, for coefficients Ṡ, Ṫ."""
    sv, _, _, tt, tp, _, _, _ = _sums(s, theta, phi, sdot, tdot)
    sn, cs = math.sin(theta), math.cos(theta)
    sf, cf = math.sin(phi), math.cos(phi)
    out = np.empty(3)
    out[0] = sn * cf * sv + cs * cf * tt - sf * tp / sn
    out[1] = sn * sf * sv + cs * sf * tt + cf * tp / sn
    out[2] = cs * sv - sn * tt
    return out


@numba.njit(cache=True, nogil=True)
def _dot(axes, row, v):
    return axes[row, 0] * v[0] + axes[row, 1] * v[1] + axes[row, 2] * v[2]


@numba.njit(cache=True, nogil=True)
def height(s, x1, x2, work):
    """h(ξ) and ∂h/∂ξ₁, ∂h/∂ξ₂ of surface ``s`` above ξ = (x1, x2); NaN if not found.

    Newton's method on the two transverse coordinates of p(θ, φ) from the undeformed
    sphere's angles; the solution is left in ``s.angles``.
    """
    axes, off = s.axes, s.offset
    d1, d2 = x1 - off[1], x2 - off[2]
    rho2 = d1 * d1 + d2 * d2
    z = s.side * math.sqrt(max(s.radius * s.radius - rho2, 0.0))
    bx = z * axes[0, 0] + d1 * axes[1, 0] + d2 * axes[2, 0]
    by = z * axes[0, 1] + d1 * axes[1, 1] + d2 * axes[2, 1]
    bz = z * axes[0, 2] + d1 * axes[1, 2] + d2 * axes[2, 2]
    theta = math.acos(max(-1.0, min(1.0, bz / math.sqrt(bx * bx + by * by + bz * bz))))
    phi = math.atan2(by, bx)
    ok = False
    for _ in range(30):
        body_point(s, theta, phi, work)
        f1 = _dot(axes, 1, work[0]) + off[1] - x1
        f2 = _dot(axes, 2, work[0]) + off[2] - x2
        j11, j12 = _dot(axes, 1, work[1]), _dot(axes, 1, work[2])
        j21, j22 = _dot(axes, 2, work[1]), _dot(axes, 2, work[2])
        det = j11 * j22 - j12 * j21
        if det == 0.0:
            return math.nan, math.nan, math.nan
        dth = (j22 * f1 - j12 * f2) / det
        dph = (-j21 * f1 + j11 * f2) / det
        theta -= dth
        phi -= dph
        if abs(dth) + abs(dph) < 1e-13:
            ok = True
            break
    if not ok:
        return math.nan, math.nan, math.nan
    body_point(s, theta, phi, work)
    j11, j12 = _dot(axes, 1, work[1]), _dot(axes, 1, work[2])
    j21, j22 = _dot(axes, 2, work[1]), _dot(axes, 2, work[2])
    det = j11 * j22 - j12 * j21
    if det == 0.0:
        return math.nan, math.nan, math.nan
    ht, hp = _dot(axes, 0, work[1]), _dot(axes, 0, work[2])
    s.angles[0] = theta
    s.angles[1] = phi
    return (_dot(axes, 0, work[0]) + off[0], (ht * j22 - hp * j21) / det,
            (-ht * j12 + hp * j11) / det)  # fmt: skip


@numba.njit(cache=True, nogil=True)
def gap_at(s1, s2, x1, x2, work):
    """g(ξ) = h₂(ξ) − h₁(ξ) and its gradient."""
    h1, a1, b1 = height(s1, x1, x2, work)
    h2, a2, b2 = height(s2, x1, x2, work)
    return h2 - h1, a2 - a1, b2 - b1


@numba.njit(cache=True, nogil=True)
def gap_grid(s1, s2, points):
    """g at each row of ``points`` (shape (k, 2))."""
    work = np.empty((3, 3))
    out = np.empty(points.shape[0])
    for i in range(points.shape[0]):
        out[i] = gap_at(s1, s2, points[i, 0], points[i, 1], work)[0]
    return out


@numba.njit(cache=True, nogil=True)
def minimise_gap(s1, s2, starts, inverse_curvature):
    """BFGS descents of g from each row of ``starts``: rows (g, ξ₁, ξ₂) and the evaluations.

    ``inverse_curvature`` is the initial inverse Hessian, R₁R₂/(R₁ + R₂) for the
    undeformed spheres. A descent stops when the predicted further decrease is below
    1e-17 or when eight halvings of the step find no decrease (the rounding floor of g).
    """
    work = np.empty((3, 3))
    out = np.full((starts.shape[0], 3), np.nan)
    evaluations = 0
    for k in range(starts.shape[0]):
        x1, x2 = starts[k, 0], starts[k, 1]
        g, g1, g2 = gap_at(s1, s2, x1, x2, work)
        evaluations += 1
        if not math.isfinite(g):
            continue
        h11, h12, h22 = inverse_curvature, 0.0, inverse_curvature
        for _ in range(100):
            d1 = -(h11 * g1 + h12 * g2)
            d2 = -(h12 * g1 + h22 * g2)
            slope = g1 * d1 + g2 * d2
            if -slope < 2e-17:
                break
            step = 1.0
            accepted = False
            for _ in range(9):
                n1, n2 = x1 + step * d1, x2 + step * d2
                gn, gn1, gn2 = gap_at(s1, s2, n1, n2, work)
                evaluations += 1
                if math.isfinite(gn) and gn <= g + 1e-4 * step * slope:
                    accepted = True
                    break
                step *= 0.5
            if not accepted:
                break
            sx1, sx2 = n1 - x1, n2 - x2
            y1, y2 = gn1 - g1, gn2 - g2
            sy = sx1 * y1 + sx2 * y2
            if sy > 1e-300:
                # BFGS update of the inverse Hessian
                hy1 = h11 * y1 + h12 * y2
                hy2 = h12 * y1 + h22 * y2
                yhy = y1 * hy1 + y2 * hy2
                c = (sy + yhy) / (sy * sy)
                h11 += c * sx1 * sx1 - (hy1 * sx1 + sx1 * hy1) / sy
                h12 += c * sx1 * sx2 - (hy1 * sx2 + sx1 * hy2) / sy
                h22 += c * sx2 * sx2 - (hy2 * sx2 + sx2 * hy2) / sy
            x1, x2, g, g1, g2 = n1, n2, gn, gn1, gn2
        out[k, 0], out[k, 1], out[k, 2] = g, x1, x2
    return out, evaluations


def contact_cap(gap, undeformed_gap, amplitude, radii):
    """Radius in ξ of the region where the spheres can touch, given a gap found.

    Outside it the undeformed surfaces are further apart than ``gap`` plus the largest
    displacement of both (``amplitude``), so no point there can be closer: with
    1/R = 1/R₁ + 1/R₂ the undeformed vertical gap at |ξ| = ρ is at least
    ``undeformed_gap`` + ρ²/(2R).
    """
    r1, r2 = radii
    reduced = r1 * r2 / (r1 + r2)
    room = max(gap - undeformed_gap + 2.0 * amplitude, 0.0)
    return min(math.sqrt(2.0 * reduced * room), 0.9 * min(r1, r2))
