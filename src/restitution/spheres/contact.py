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

__all__ = [
    "Surface",
    "contact_cap",
    "find_minima",
    "gap_at",
    "gap_rate",
    "height_rate",
    "minimise_gap",
    "surface_bundle",
]


class Surface(NamedTuple):
    """One sphere's surface as the gap kernels see it (arrays updated in place)."""

    n_max: int
    radius: float
    #: +1 for sphere 1 (its face towards +ê), −1 for sphere 2.
    side: float
    #: Coefficients of S and T per harmonic (n, m): Σ_l q U(1), Σ_l q V(1), lengths.
    s_coef: np.ndarray
    t_coef: np.ndarray
    #: Their rates of change, Σ_l q̇ U(1), Σ_l q̇ V(1).
    s_rate: np.ndarray
    t_rate: np.ndarray
    #: The rigid motion in the contact frame: the centre's velocity, then the angular
    #: velocity (components along ê, e₁, e₂).
    motion: np.ndarray
    #: Rows ê, e₁, e₂ of the contact frame, in the sphere's body frame.
    axes: np.ndarray
    #: ê·(C − C₁), e₁·(C − C₁), e₂·(C − C₁).
    offset: np.ndarray
    #: Scratch: normalised Legendre functions, harmonics with derivatives.
    legendre: np.ndarray
    harm: np.ndarray
    #: Body angles (θ, φ) of the last point solved for.
    angles: np.ndarray
    #: Its ξ and the inverse Jacobian ∂(θ, φ)/∂ξ there (row-major): the first guess of
    #: the next point nearby. NaN: none.
    guess: np.ndarray
    #: Coefficients of the Legendre recurrences (:func:`.surface.legendre_tables`).
    rec_a: np.ndarray
    rec_b: np.ndarray
    rec_d: np.ndarray


def surface_bundle(n_max, radius, side):
    """A :class:`Surface` with zero deformation and an identity frame."""
    n_max = int(n_max)
    nh = (n_max + 1) ** 2
    return Surface(n_max, float(radius), float(side), np.zeros(nh), np.zeros(nh), np.zeros(nh),
                   np.zeros(nh), np.zeros(6), np.eye(3), np.zeros(3),
                   np.zeros((n_max + 1, n_max + 1)), np.zeros((nh, 6)), np.zeros(2),
                   np.full(6, np.nan), *legendre_tables(n_max))  # fmt: skip


@numba.njit(cache=True, nogil=True)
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


#: Newton's last step on the angles of :func:`height` (radians): its square is below
#: the rounding of a point on the unit sphere.
_NEWTON_LAST = 1e-8
#: Largest distance (in radii) from the last point solved for at which Newton starts
#: from that point's angles.
_NEAR_GUESS = 0.05


@numba.njit(cache=True, nogil=True)
def _undeformed_angles(s, x1, x2):
    """Body angles of the point above ξ on the undeformed sphere (its face of ``s.side``)."""
    axes, off = s.axes, s.offset
    d1, d2 = x1 - off[1], x2 - off[2]
    rho2 = d1 * d1 + d2 * d2
    z = s.side * math.sqrt(max(s.radius * s.radius - rho2, 0.0))
    bx = z * axes[0, 0] + d1 * axes[1, 0] + d2 * axes[2, 0]
    by = z * axes[0, 1] + d1 * axes[1, 1] + d2 * axes[2, 1]
    bz = z * axes[0, 2] + d1 * axes[1, 2] + d2 * axes[2, 2]
    theta = math.acos(max(-1.0, min(1.0, bz / math.sqrt(bx * bx + by * by + bz * bz))))
    return theta, math.atan2(by, bx)


@numba.njit(cache=True, nogil=True)
def height(s, x1, x2, work, last=_NEWTON_LAST):
    """h(ξ) and ∂h/∂ξ₁, ∂h/∂ξ₂ of surface ``s`` above ξ = (x1, x2); NaN if not found.

    Newton's method on the two transverse coordinates of p(θ, φ) from the undeformed
    sphere's angles, to ~1e-16; the solution is left in ``s.angles``. ``last=math.inf``
    makes the first step the last: an estimate with an error of about the square of the
    deformation over the radius, for one surface evaluation instead of about three.
    """
    d1, d2 = x1 - s.offset[1], x2 - s.offset[2]
    if d1 * d1 + d2 * d2 >= s.radius * s.radius:
        return math.nan, math.nan, math.nan  # beyond the rim: no contact there
    guess = s.guess
    e1, e2 = x1 - guess[0], x2 - guess[1]
    if abs(e1) + abs(e2) < _NEAR_GUESS * s.radius:  # (NaN: no guess)
        # from the last point solved for, to first order in the distance: for the points
        # of a descent about one Newton step less than from the undeformed sphere
        theta = s.angles[0] + guess[2] * e1 + guess[3] * e2
        phi = s.angles[1] + guess[4] * e1 + guess[5] * e2
        h, d1, d2 = _newton(s, x1, x2, theta, phi, work, last)
        if math.isfinite(h):
            return h, d1, d2
    theta, phi = _undeformed_angles(s, x1, x2)
    return _newton(s, x1, x2, theta, phi, work, last)


@numba.njit(cache=True, nogil=True)
def _newton(s, x1, x2, theta, phi, work, last):
    """Newton's method of :func:`height` from the angles (θ, φ)."""
    axes, off, guess = s.axes, s.offset, s.guess
    for _ in range(30):
        if abs(math.sin(theta)) < 1e-9:
            return math.nan, math.nan, math.nan  # at a pole of the body frame (singular)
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
        ht, hp = _dot(axes, 0, work[1]), _dot(axes, 0, work[2])
        if abs(dth) + abs(dph) < last:
            # Newton converges quadratically: the angles after this last step are exact
            # to ~|Δ|² (rounding), and h at them follows from the tangents here to the
            # same order, which saves the evaluation there. The gradient keeps an error
            # ~|Δ| relative, which moves the minimiser by ~|Δ| |∇h| and G by its square.
            s.angles[0] = theta - dth
            s.angles[1] = phi - dph
            guess[0], guess[1] = x1, x2
            guess[2], guess[3] = j22 / det, -j12 / det
            guess[4], guess[5] = -j21 / det, j11 / det
            return (_dot(axes, 0, work[0]) + off[0] - ht * dth - hp * dph,
                    (ht * j22 - hp * j21) / det, (-ht * j12 + hp * j11) / det)  # fmt: skip
        theta -= dth
        phi -= dph
    return math.nan, math.nan, math.nan


@numba.njit(cache=True, nogil=True)
def gap_at(s1, s2, x1, x2, work, last=_NEWTON_LAST):
    """g(ξ) = h₂(ξ) − h₁(ξ) and its gradient (``last``: see :func:`height`)."""
    h1, a1, b1 = height(s1, x1, x2, work, last)
    h2, a2, b2 = height(s2, x1, x2, work, last)
    return h2 - h1, a2 - a1, b2 - b1


@numba.njit(cache=True, nogil=True)
def gap_grid(s1, s2, points, last=_NEWTON_LAST):
    """g at each row of ``points`` (shape (k, 2); ``last``: see :func:`height`)."""
    work = np.empty((3, 3))
    out = np.empty(points.shape[0])
    for i in range(points.shape[0]):
        out[i] = gap_at(s1, s2, points[i, 0], points[i, 1], work, last)[0]
    return out


@numba.njit(cache=True, nogil=True)
def _descend(s1, s2, x1, x2, h11, h12, h22, known, n_known, near, work):
    """One BFGS descent of g from ξ = (x1, x2), starting with the inverse Hessian
    (h11, h12, h22).

    Stops when the predicted further decrease is below 1e-17 or when eight halvings of
    the step find no decrease (the rounding floor of g), or, returning ``aborted``, as
    soon as the iterate comes within ``near`` of one of the first ``n_known`` rows
    (g, ξ₁, ξ₂) of ``known`` with a gap no lower: it is then on its way to that minimum.
    Returns g, ξ₁, ξ₂, the final inverse Hessian, the evaluations and ``aborted``.
    """
    g, g1, g2 = gap_at(s1, s2, x1, x2, work)
    evaluations = 1
    if not math.isfinite(g):
        return math.nan, x1, x2, h11, h12, h22, evaluations, False
    for _ in range(100):
        for j in range(n_known):
            if g >= known[j, 0] and math.hypot(x1 - known[j, 1], x2 - known[j, 2]) < near:
                return g, x1, x2, h11, h12, h22, evaluations, True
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
        if sy > 1e-12 * math.sqrt((sx1 * sx1 + sx2 * sx2) * (y1 * y1 + y2 * y2)) and sy > 1e-150:
            # BFGS update of the inverse Hessian (skipped where the curvature along the
            # step is lost in rounding: on a flat ring of minima, say, it would blow up)
            hy1 = h11 * y1 + h12 * y2
            hy2 = h12 * y1 + h22 * y2
            yhy = y1 * hy1 + y2 * hy2
            c = (sy + yhy) / (sy * sy)
            h11 += c * sx1 * sx1 - (hy1 * sx1 + sx1 * hy1) / sy
            h12 += c * sx1 * sx2 - (hy1 * sx2 + sx1 * hy2) / sy
            h22 += c * sx2 * sx2 - (hy2 * sx2 + sx2 * hy2) / sy
        x1, x2, g, g1, g2 = n1, n2, gn, gn1, gn2
    return g, x1, x2, h11, h12, h22, evaluations, False


@numba.njit(cache=True, nogil=True)
def minimise_gap(s1, s2, starts, inverse_curvature):
    """BFGS descents of g from each row of ``starts``: rows (g, ξ₁, ξ₂) and the evaluations.

    ``inverse_curvature`` is the initial inverse Hessian, R₁R₂/(R₁ + R₂) for the
    undeformed spheres. A descent stops when the predicted further decrease is below
    1e-17 or when eight halvings of the step find no decrease (the rounding floor of g).
    """
    work = np.empty((3, 3))
    out = np.full((starts.shape[0], 3), np.nan)
    none = np.empty((0, 3))
    evaluations = 0
    for k in range(starts.shape[0]):
        c = inverse_curvature
        g, x1, x2, _, _, _, n, _ = _descend(s1, s2, starts[k, 0], starts[k, 1], c, 0.0, c,
                                            none, 0, 0.0, work)  # fmt: skip
        evaluations += n
        if math.isfinite(g):
            out[k, 0], out[k, 1], out[k, 2] = g, x1, x2
    return out, evaluations


@numba.njit(cache=True, nogil=True)
def contact_cap(gap, undeformed_gap, amplitude, radii):
    """Radius in ξ of the region where the spheres can touch, given a gap found.

    Outside it the undeformed surfaces are further apart than ``gap`` plus the largest
    displacement of both (``amplitude``), so no point there can be closer: with
    1/R = 1/R₁ + 1/R₂ the undeformed vertical gap at |ξ| = ρ is at least
    ``undeformed_gap`` + ρ²/(2R). An unknown (NaN) gap gives the largest cap.
    """
    r1, r2 = radii
    reduced = r1 * r2 / (r1 + r2)
    largest = 0.9 * min(r1, r2)
    if not math.isfinite(gap):
        return largest
    room = max(gap - undeformed_gap + 2.0 * amplitude, 0.0)
    return min(math.sqrt(2.0 * reduced * room), largest)


@numba.njit(cache=True, nogil=True)
def height_rate(s, x1, x2, work):
    """∂h/∂t at fixed ξ: the ê-velocity of the surface point above ξ less ∇h times its
    transverse velocity, from the rigid motion (``s.motion``) and the modes' rates
    (``s.s_rate``, ``s.t_rate``). NaN if the point is not found."""
    h, d1, d2 = height(s, x1, x2, work)
    if not math.isfinite(h):
        return math.nan
    vib = body_velocity(s, s.s_rate, s.t_rate, s.angles[0], s.angles[1])
    axes, off, mo = s.axes, s.offset, s.motion
    arm0, arm1, arm2 = h - off[0], x1 - off[1], x2 - off[2]  # from the centre
    v0 = mo[0] + mo[4] * arm2 - mo[5] * arm1 + _dot(axes, 0, vib)
    v1 = mo[1] + mo[5] * arm0 - mo[3] * arm2 + _dot(axes, 1, vib)
    v2 = mo[2] + mo[3] * arm1 - mo[4] * arm0 + _dot(axes, 2, vib)
    return v0 - d1 * v1 - d2 * v2


@numba.njit(cache=True, nogil=True)
def gap_rate(s1, s2, x1, x2):
    """dG/dt at a minimiser ξ of g: by the envelope theorem the rate of h₂ − h₁ at fixed ξ."""
    work = np.empty((3, 3))
    return height_rate(s2, x1, x2, work) - height_rate(s1, x1, x2, work)


@numba.njit(cache=True, nogil=True)
def _is_new(rows, n_rows, x1, x2, distinct):
    for j in range(n_rows):
        if math.hypot(x1 - rows[j, 1], x2 - rows[j, 2]) <= distinct:
            return False
    return True


@numba.njit(cache=True, nogil=True)
def find_minima(s1, s2, starts, rings, spacing, inverse_curvature, undeformed_gap,
                amplitude, grid_starts, keep):  # fmt: skip
    """Local minima of g at the surfaces' present state, lowest first.

    Descends from ``starts``, rows (ξ₁, ξ₂): the previous minima (each descent starts
    from the undeformed inverse Hessian ``inverse_curvature``: the one a previous descent
    ended with is long along the flat directions of a flattened contact and throws the
    first step far). Then from the ``grid_starts`` best points, at least 0.3 cap
    apart (by estimates of g, :func:`height`), of a grid over the contact cap
    (:func:`contact_cap` of the least gap at the starts, ``undeformed_gap`` and the
    modes' largest displacement ``amplitude``): the rings of :func:`hex_rings` (table
    ``rings``), as many as put them at most ``spacing`` apart (at least 4), so that a
    basin as wide as ``spacing`` holds a grid point; a descent from the grid stops once
    it comes within 0.05 cap of a minimum already found (it would end there). Keeps up
    to ``keep`` distinct minima.

    Returns rows (G, ξ₁, ξ₂, dG/dt), lowest G first, and the number of evaluations of g.
    """
    work = np.empty((3, 3))
    n_starts = starts.shape[0]
    found = np.full((n_starts + grid_starts, 3), np.nan)
    n_found = 0
    evaluations = 0
    g0 = math.inf
    c = inverse_curvature
    for k in range(n_starts):
        g, x1, x2, _, _, _, n, _ = _descend(s1, s2, starts[k, 0], starts[k, 1], c, 0.0, c,
                                            found, 0, 0.0, work)  # fmt: skip
        evaluations += n
        if math.isfinite(g):
            found[n_found] = (g, x1, x2)
            n_found += 1
            g0 = min(g0, g)
    if g0 == math.inf:
        g0 = math.nan
    cap = contact_cap(g0, undeformed_gap, amplitude, (s1.radius, s2.radius))
    n_rings = int(rings[-1, 0])
    if spacing > 0 and cap / spacing < n_rings:
        n_rings = max(_MIN_RINGS, int(math.ceil(cap / spacing)))
    n_points = 1 + 3 * n_rings * (n_rings + 1)
    grid = np.empty((n_points, 2))
    for k in range(n_points):
        r = rings[k, 0] / n_rings * cap
        grid[k, 0] = r * rings[k, 1]
        grid[k, 1] = r * rings[k, 2]
    # estimates suffice to choose where to descend from; they cost a third
    values = gap_grid(s1, s2, grid, math.inf)
    evaluations += grid.shape[0]
    chosen = np.empty(grid_starts, dtype=np.int64)
    n_chosen = 0
    for k in np.argsort(values):
        if not math.isfinite(values[k]) or n_chosen == grid_starts:
            break
        far = True
        for j in range(n_chosen):
            i = chosen[j]
            if math.hypot(grid[k, 0] - grid[i, 0], grid[k, 1] - grid[i, 1]) <= 0.3 * cap:
                far = False
                break
        if far:
            chosen[n_chosen] = k
            n_chosen += 1
    for j in range(n_chosen):
        k = chosen[j]
        g, x1, x2, _, _, _, n, aborted = _descend(s1, s2, grid[k, 0], grid[k, 1], c, 0.0, c,
                                                  found, n_found, _GRID_NEAR * cap,
                                                  work)  # fmt: skip
        evaluations += n
        if math.isfinite(g) and not aborted:
            found[n_found] = (g, x1, x2)
            n_found += 1
    order = np.argsort(found[:n_found, 0])
    out = np.empty((keep, 4))
    n_out = 0
    distinct = 1e-6 * max(cap, 1e-6)
    for k in order:
        if n_out == keep:
            break
        if _is_new(out, n_out, found[k, 1], found[k, 2], distinct):
            out[n_out, :3] = found[k]
            out[n_out, 3] = gap_rate(s1, s2, found[k, 1], found[k, 2])
            n_out += 1
    return out[:n_out], evaluations


#: Fewest rings of the grid over the contact cap.
_MIN_RINGS = 4


def hex_rings(n_rings):
    """Rows (ring, cos α, sin α) of a grid over the unit disc: the centre and ring r of
    6r points (hexagonal packing, rings ordered outwards), so that the first
    1 + 3n(n+1) rows with radii r/n cover the disc evenly at spacing ≈ 1/n."""
    rows = [(0.0, 1.0, 0.0)]
    for r in range(1, n_rings + 1):
        for k in range(6 * r):
            a = 2 * math.pi * (k + 0.5 * (r % 2)) / (6 * r)
            rows.append((float(r), math.cos(a), math.sin(a)))
    return np.array(rows)


#: A descent from the grid that comes this close to a known minimum, in units of the
#: contact cap, is taken to end there.
_GRID_NEAR = 0.05
