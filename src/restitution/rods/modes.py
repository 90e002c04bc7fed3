"""Finite-mode rods: a collision as a sequence of δ-collisions (thesis ch. 4.1–4.3).

Two free elastic rods of lengths l₁ = γ l₂ (same material, sound speed c), each with
its N_mod lowest free–free longitudinal modes, collide end to end through a hard core.
In the hard-core limit at finite N_mod the collision is a finite sequence of
δ-collisions (eq. 4.1, App. B): at each contact the endpoints' relative velocity
reverses (4.8), the relative centre-of-mass velocity changes by (4.19)

    C = −2 ṙ(t_c⁻) / (1 + μD),   D = Σ_i (1/m_i) Σ_ν (u⁰_iν)²   (4.16),

and each mode's momentum by p_iν → p_iν + C u⁰_iν μ (4.14). Between contacts the
motion is exact: the centre-of-mass distance is linear in time and every mode a free
harmonic oscillator.

Units and normalisation (the same as :func:`~restitution.rods.sample_exact`)
---------------------------------------------------------------------------
Lengths in l = 2 l₁ l₂/(l₁ + l₂), times in l/c, masses in the reduced mass μ, and the
approach speed is 1. Then the rods' masses are m_i = Γ_i (Γ₁ = 1 + γ, Γ₂ = 1 + 1/γ),
their modes have ω_iν = c π ν / l_i = 2πν/Γ_i, and with the modes normalised so that
the Hamiltonian is (2.1), u_iν(s) = √2 cos(πν(s + l_i/2)/l_i), the endpoint amplitudes
of (2.2) are u⁰_1ν = −√2 (−1)^ν and u⁰_2ν = √2, so D = 2 N_mod (1/Γ₁ + 1/Γ₂) =
2 N_mod. Thermal modes at bath temperature T_B carry T_B each (⟨p²/2m⟩ = ⟨mω²q²/2⟩ =
T_B/2), and β = E_tr/T_B with E_tr = μ/2. The endpoint noise Q(t) = Σ u⁰_iν Q_iν(t) of
(2.9) then has increments of variance Σ_ν 4T_B/(m_i ω_iν²) (1 − cos ω_iν τ), which sums,
as N_mod → ∞, to τ(1 − τ/Γ_i)/(2β): the periodic Brownian bridge of (2.21) that
:func:`~restitution.rods.sample_exact` draws, with no free factor.

Representation. Each mode's displacement is q_iν(t) = Re(a_iν e^{iω_iν t}) in a frame
fixed at the start of the collision, and c_iν = u⁰_iν a_iν, so that the vibrational
part of the end-to-end distance (2.2) is V(t) = Re Σ_ν c_iν w_i^ν with w_i =
e^{2πit/Γ_i}: a polynomial in one phase factor per rod. Evaluating it and its first three
time derivatives costs one sine and cosine per rod, two complex multiplies and four
multiply-adds per mode (the powers w^ν by recurrence in blocks), no transcendental call
per mode. A δ-collision at t_c adds
−2iC/(Γ_i ω_iν) w_i(t_c)^{−ν} to c_iν: the energy of every mode changes, |a| does not
drift between contacts.

Contact detection that cannot miss a contact
--------------------------------------------
Between δ-collisions the gap r(t) = R(t) − (l₁ + l₂)/2 + V(t) obeys, for every split of
the modes at a block boundary k (fixed until the next contact),

    r(t + s) ≥ R(t) − (l₁ + l₂)/2 + V_<k(t) − A_≥k + (Ṙ + V̇_<k(t)) s
               + min(V̈_<k(t), 0) s²/2 + min(V⃛_<k(t), 0) s³/6 − B_<k s⁴/24,

A_≥k = Σ_{ν≥k}|c_ν| bounding the modes above the cut (|V_≥k| ≤ A_≥k) and
B_<k = Σ_{ν<k}|c_ν| ω_ν⁴ those below (|V_<k⁗| ≤ B_<k, Taylor's remainder). Keeping only
the negative second and third derivatives makes the bound a concave quartic in s, so it
is positive from 0 to its first root and every trial point either certifies a step or
lies past the root; each split certifies r > 0 up to that root, and the search steps by
the largest of these, so r > 0 on every step it takes. With every mode below the cut
this is the Taylor bound, which converges to the first zero of r from the left,
quadratically where r crosses it with a finite slope; with none, the amplitude bound,
which jumps over the approach. A contact is a time where 0 ≤ r ≤ ``tolerance`` and
ṙ < 0. The collision is over when Ṙ > 0 and R − (l₁ + l₂)/2 ≥ A = Σ|c_ν|: from then on
the amplitude bound is positive for every s > 0, so no contact can ever follow (the
modes are free and bounded by A, while R grows linearly).

The fixed-step search of the thesis is kept as a baseline (``search="fixed"``): it
steps by a fixed Δt and brackets a contact only where r < 0 at a step's end, so it
misses every contact shorter than a step. It counts those it missed, with the
rigorous search run over each of its steps, without acting on them.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import math
import numbers
from typing import NamedTuple

import numba
import numpy as np
import xarray as xr

from ..seeds import chunk_seed_sequences
from .grid import check_beta
from .ratios import parse_gamma

__all__ = [
    "CONTACT_TOLERANCE",
    "RodModes",
    "collide_modes",
    "collision_history",
    "rod_modes",
    "thermal_modes",
]

#: A contact is a time where the gap is at most this (units of l), closing.
CONTACT_TOLERANCE = 1e-12
#: Modes per block of the kernels' arrays.
_BLOCK = 64
#: A step's root search stops within this fraction below the root of the bound.
_ROOT_SLACK = 0.05
#: Another split is tried only if it lengthens the best step by this factor.
_LENGTHEN = 1.05
#: Reassociated sums in the mode loops (SIMD), the rest exact.
_FASTMATH = {"reassoc", "contract", "nsz"}
#: Evaluations of the gap per collision before the search gives up (status −1).
_MAX_EVALUATIONS = 50_000_000
#: Status of a collision: finished, or stopped at the evaluation limit.
_DONE, _LIMIT = 0, -1
#: Codes of the contact searches.
SEARCHES = {"bounded": 0, "fixed": 1}
#: Collisions per random stream: fixed, so results never depend on n.
_CHUNK = 64


class RodModes(NamedTuple):
    """The two rods' modes (units of the module docstring); built by :func:`rod_modes`.

    The frequencies come in blocks, shape (n_blocks, BLOCK), mode ν at
    [(ν − 1) // BLOCK, (ν − 1) % BLOCK], 0 past N_mod.
    """

    #: N_mod per rod.
    n_modes: int
    #: Masses m₁ = Γ₁, m₂ = Γ₂ (units of μ).
    mass_short: float
    mass_long: float
    #: Fundamental angular frequencies 2π/Γ_i.
    fundamental_short: float
    fundamental_long: float
    #: ω_iν = 2πν/Γ_i in blocks.
    omega_short: np.ndarray
    omega_long: np.ndarray
    #: Endpoint amplitudes u⁰_iν of (2.5), ν = 1 … N_mod: −√2 (−1)^ν and √2.
    endpoint_short: np.ndarray
    endpoint_long: np.ndarray
    #: μD of (4.16).
    mu_d: float


def _blocks(values):
    """Zero-pad a per-mode array to whole blocks and reshape it (…, n_blocks, BLOCK)."""
    n = values.shape[-1]
    nb = max(1, -(-n // _BLOCK))
    out = np.zeros((*values.shape[:-1], nb * _BLOCK), dtype=values.dtype)
    out[..., :n] = values
    return np.ascontiguousarray(out.reshape(*values.shape[:-1], nb, _BLOCK))


def rod_modes(gamma, n_modes) -> RodModes:
    """The free–free longitudinal modes of both rods (see module docstring)."""
    ratio = parse_gamma(gamma)
    if not (isinstance(n_modes, numbers.Integral) and not isinstance(n_modes, bool)
            and n_modes >= 0):  # fmt: skip
        raise ValueError(f"n_modes must be an integer >= 0 (got {n_modes!r})")
    nu = np.arange(1, int(n_modes) + 1, dtype=float)
    g1, g2 = ratio.period_short, ratio.period_long
    u_short = -math.sqrt(2.0) * (-1.0) ** nu
    u_long = np.full(nu.size, math.sqrt(2.0))
    mu_d = float(np.sum(u_short**2) / g1 + np.sum(u_long**2) / g2)
    return RodModes(int(n_modes), g1, g2, 2 * np.pi / g1, 2 * np.pi / g2,
                    _blocks(2 * np.pi * nu / g1), _blocks(2 * np.pi * nu / g2), u_short,
                    u_long, mu_d)  # fmt: skip


def thermal_modes(modes: RodModes, beta, rng, n):
    """Complex amplitudes a_iν of ``n`` thermal initial states at β = E_tr/T_B.

    q ~ N(0, T_B/(m ω²)) and p ~ N(0, m T_B) independently for every mode, T_B = 1/(2β)
    (E_tr = 1/2); a = q − i p/(m ω). ``beta = inf``: rods at rest inside (a = 0).
    Returns (a_short, a_long), each of shape (n, N_mod).
    """
    shape = (n, modes.n_modes)
    z = rng.standard_normal((4, *shape))  # always drawn, so streams do not depend on β
    if math.isinf(beta):
        return np.zeros(shape, complex), np.zeros(shape, complex)
    temperature = 0.5 / beta
    nu = np.arange(1, modes.n_modes + 1)
    rods = ((modes.mass_short, modes.fundamental_short), (modes.mass_long, modes.fundamental_long))
    out = []
    for k, (mass, fundamental) in enumerate(rods):
        amplitude = np.sqrt(temperature / mass) / (fundamental * nu)  # sd of q and of p/(mω)
        out.append(amplitude * (z[2 * k] - 1j * z[2 * k + 1]))
    return out[0], out[1]


# --------------------------------------------------------------------------------------
# numba kernels
# --------------------------------------------------------------------------------------
#
# Each rod's coefficients c = u⁰ a sit in arrays of shape (n_blocks, BLOCK), modes
# ν = k·BLOCK + j + 1, zero-padded past N_mod. Every kernel loops over (k, j) from
# range(0, …), so numba needs no wrap-around checks and the inner loops vectorise; and
# no kernel passes arrays to helpers in its hot loops (numba reference-counts them).


@numba.njit(cache=True, nogil=True, fastmath=_FASTMATH)
def _evaluate(t, sep0, vel, t0, c1r, c1i, c2r, c2i, modes, work):
    """The gap r(t) and its first three time derivatives, and their partial sums.

    V_i(t) = Re Σ c_ν w_i^ν, w_i = e^{iω_i t}, and V_i^(q) = Re Σ (iω_ν)^q c_ν w_i^ν;
    work.cum1[q, k] (and cum2 for rod 2) is the sum of V^(q) over blocks 0 … k−1. The
    powers: w^{kB+j+1} = w^{kB} · w^{j+1}, w^{j+1} by doubling, w^{kB} by recurrence
    (error ≤ (n_blocks + log₂ B) roundings); then each mode costs two complex multiplies
    and four multiply-adds into four sums. One function for both rods, with no helper
    calls in its loops: numba reference-counts the arrays passed to helpers, which costs
    more than the evaluation of a few hundred modes.
    """
    nb, bsz = c1r.shape
    s_re, s_im = work.s_re, work.s_im
    gap = sep0 + vel * (t - t0)
    rate = vel
    acc = 0.0
    jerk = 0.0
    for rod in range(2):
        if rod == 0:
            c_re, c_im, omega, cum = c1r, c1i, modes.omega_short, work.cum1
            omega1 = modes.fundamental_short
        else:
            c_re, c_im, omega, cum = c2r, c2i, modes.omega_long, work.cum2
            omega1 = modes.fundamental_long
        theta = omega1 * t
        s_re[0] = math.cos(theta)
        s_im[0] = math.sin(theta)
        m = 1
        while m < bsz:  # s[m + j] = s[j] · w^m: each pass vectorises
            wr = s_re[m - 1]
            wi = s_im[m - 1]
            for j in range(m):
                s_re[m + j] = s_re[j] * wr - s_im[j] * wi
                s_im[m + j] = s_re[j] * wi + s_im[j] * wr
            m *= 2
        step_r = s_re[bsz - 1]  # w^B
        step_i = s_im[bsz - 1]
        br = 1.0
        bi = 0.0
        v0 = 0.0
        v1 = 0.0
        v2 = 0.0
        v3 = 0.0
        for q in range(4):
            cum[q, 0] = 0.0
        for k in range(nb):
            p0 = 0.0
            p1 = 0.0
            p2 = 0.0
            p3 = 0.0
            for j in range(bsz):
                xr = br * s_re[j] - bi * s_im[j]  # w^ν
                xi = br * s_im[j] + bi * s_re[j]
                a = c_re[k, j]
                b = c_im[k, j]
                re = a * xr - b * xi  # c_ν w^ν
                im = a * xi + b * xr
                w1 = omega[k, j]
                w2 = w1 * w1
                p0 += re
                p1 += w1 * im
                p2 += w2 * re
                p3 += w2 * w1 * im
            # Re of i^q: V = Σ re, V̇ = −Σ ω im, V̈ = −Σ ω² re, V⃛ = Σ ω³ im
            v0 += p0
            v1 -= p1
            v2 -= p2
            v3 += p3
            cum[0, k + 1] = v0
            cum[1, k + 1] = v1
            cum[2, k + 1] = v2
            cum[3, k + 1] = v3
            br, bi = br * step_r - bi * step_i, br * step_i + bi * step_r
        gap += v0
        rate += v1
        acc += v2
        jerk += v3
    return gap, rate, acc, jerk


@numba.njit(cache=True, nogil=True, fastmath=_FASTMATH)
def _rod_bounds(c_re, c_im, omega, amp_high, quartic_low):
    """Per cut k: amp_high[k] = Σ_{blocks ≥ k} |c| (bounds |V_high|) and quartic_low[k] =
    Σ_{blocks < k} |c| ω⁴ (bounds |V_low⁗|); the total amplitude is amp_high[0]."""
    nb, bsz = c_re.shape
    quartic_low[0] = 0.0
    amp_high[nb] = 0.0
    for k in range(nb):
        a_k = 0.0
        m_k = 0.0
        for j in range(bsz):
            size = math.sqrt(c_re[k, j] * c_re[k, j] + c_im[k, j] * c_im[k, j])
            w2 = omega[k, j] * omega[k, j]
            a_k += size
            m_k += size * w2 * w2
        amp_high[k] = a_k  # block sums for now
        quartic_low[k + 1] = quartic_low[k] + m_k
    for k in range(nb - 1, -1, -1):
        amp_high[k] += amp_high[k + 1]


@numba.njit(cache=True, nogil=True, fastmath=_FASTMATH)
def _kick_rod(c_re, c_im, omega, mass, omega1, t, big_c, work, cum):
    """Δc_ν = −2iC/(m ω_ν) w(t)^{−ν} (from Δp_ν = C u⁰_ν μ, eq. 4.14, and |u⁰|² = 2).

    The powers w^{kB+j+1} = w^{kB} · w^{j+1} as in :func:`_evaluate`; padded modes (ω = 0)
    stay zero. The partial sums ``cum`` of :func:`_evaluate` at t are updated in closed
    form: Δc_ν w^ν(t) = −2iC/(m ω_ν), so V and V̈ do not change, V̇ gains 2C/m and V⃛
    loses 2Cω_ν²/m per mode; the search then needs no evaluation at the kick.
    """
    nb, bsz = c_re.shape
    s_re, s_im = work.s_re, work.s_im
    # the power table as in _evaluate, written out: an inlined helper measured 10-20 %
    # slower there
    theta = omega1 * t
    s_re[0] = math.cos(theta)
    s_im[0] = math.sin(theta)
    m = 1
    while m < bsz:
        wr = s_re[m - 1]
        wi = s_im[m - 1]
        for j in range(m):
            s_re[m + j] = s_re[j] * wr - s_im[j] * wi
            s_im[m + j] = s_re[j] * wi + s_im[j] * wr
        m *= 2
    step_r = s_re[bsz - 1]
    step_i = s_im[bsz - 1]
    br = 1.0
    bi = 0.0
    f = 2.0 * big_c / mass
    d_rate = 0.0
    d_jerk = 0.0
    for k in range(nb):
        n_k = 0.0
        w2_k = 0.0
        for j in range(bsz):
            pr = br * s_re[j] - bi * s_im[j]  # w^ν
            pi = br * s_im[j] + bi * s_re[j]
            w_nu = omega[k, j]
            # −i f/ω · conj(w^ν) = (−f/ω)(pi + i pr); ω = 0 (padding) adds nothing
            g = -f / w_nu if w_nu > 0.0 else 0.0
            c_re[k, j] += g * pi
            c_im[k, j] += g * pr
            n_k += 1.0 if w_nu > 0.0 else 0.0
            w2_k += w_nu * w_nu
        br, bi = br * step_r - bi * step_i, br * step_i + bi * step_r
        d_rate += f * n_k
        d_jerk -= f * w2_k
        cum[1, k + 1] += d_rate
        cum[3, k + 1] += d_jerk


class _Work(NamedTuple):
    """Scratch of one collision: power tables, partial sums, bounds (per rod)."""

    s_re: np.ndarray
    s_im: np.ndarray
    #: Partial sums of V^(q) over blocks, shape (4, n_blocks + 1), per rod.
    cum1: np.ndarray
    cum2: np.ndarray
    amp1: np.ndarray
    quartic1: np.ndarray
    amp2: np.ndarray
    quartic2: np.ndarray


@numba.njit(cache=True, nogil=True)
def _new_work(nb):
    return _Work(np.empty(_BLOCK), np.empty(_BLOCK), np.zeros((4, nb + 1)),
                 np.zeros((4, nb + 1)), np.zeros(nb + 1), np.zeros(nb + 1), np.zeros(nb + 1),
                 np.zeros(nb + 1))  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _quartic(s, c0, c1, c2, c3, c4):
    return c0 + s * (c1 + s * (c2 + s * (c3 + s * c4)))


@numba.njit(cache=True, nogil=True)
def _past_root(c0, c1, c2, c3, c4):
    """A point past the first positive root of q = c0 + c1 s + … + c4 s⁴ (c0 > 0;
    c2, c3, c4 ≤ 0, not all zero): the root of the quadratic part, which bounds q from
    above, or else a point where the leading negative term alone exceeds 2 c0 and 2 c1 s."""
    if c2 < 0.0:
        return (c1 + math.sqrt(c1 * c1 - 4.0 * c2 * c0)) / (-2.0 * c2)
    if c1 < 0.0:  # the tangent at 0, above a concave q
        return -c0 / c1
    if c3 < 0.0:
        return (2.0 * c0 / -c3) ** (1.0 / 3.0) + math.sqrt(2.0 * c1 / -c3)
    return (2.0 * c0 / -c4) ** 0.25 + (2.0 * c1 / -c4) ** (1.0 / 3.0)


@numba.njit(cache=True, nogil=True)
def _concave_root(c0, c1, c2, c3, c4, lo, guess):
    """A step s ≥ lo with q ≥ 0 on [0, s], within 5 % below the first root of the
    concave q = c0 + c1 s + … + c4 s⁴ (c0 > 0; c2, c3, c4 ≤ 0, not all zero; q(lo) ≥ 0);
    ``guess``, if > lo, is tried first.

    For a concave q with q(0) > 0, any s with q(s) ≥ 0 is certified (q ≥ 0 on [0, s])
    and any s with q(s) < 0 lies past the root, so every trial point narrows a bracket:
    the guess, the tangent from the lower end (past the root), Newton from the upper
    end (stays past it), the chord (below q, so before it), and a bisection when the
    bracket did not halve.
    """
    hi = np.inf
    q_hi = -np.inf
    if guess > lo:
        q_g = _quartic(guess, c0, c1, c2, c3, c4)
        if q_g >= 0.0:
            lo = guess
        else:
            hi = guess
            q_hi = q_g
    q_lo = _quartic(lo, c0, c1, c2, c3, c4)
    slope = c1 + lo * (2.0 * c2 + lo * (3.0 * c3 + lo * 4.0 * c4))
    if slope < 0.0 and lo - q_lo / slope < hi:
        hi = lo - q_lo / slope
        q_hi = _quartic(hi, c0, c1, c2, c3, c4)
    if hi == np.inf:
        hi = _past_root(c0, c1, c2, c3, c4)
        q_hi = _quartic(hi, c0, c1, c2, c3, c4)
    if not hi > lo:
        return lo
    width = hi - lo
    for _ in range(60):
        if q_hi >= 0.0:  # hi is the root to rounding
            return hi
        if hi - lo <= _ROOT_SLACK * hi:
            break
        slope = c1 + hi * (2.0 * c2 + hi * (3.0 * c3 + hi * 4.0 * c4))
        if slope < 0.0:
            s = hi - q_hi / slope
            if lo < s < hi:
                hi = s
                q_hi = _quartic(hi, c0, c1, c2, c3, c4)
                if q_hi >= 0.0:
                    return hi
        for trial in range(2):
            if trial == 0:
                s = lo + q_lo * (hi - lo) / (q_lo - q_hi)
            elif hi - lo > 0.5 * width:
                s = 0.5 * (lo + hi)
            else:
                break
            q_s = _quartic(s, c0, c1, c2, c3, c4)
            if q_s >= 0.0:
                lo = s
                q_lo = q_s
            else:
                hi = s
                q_hi = q_s
        width = hi - lo
    return lo


@numba.njit(cache=True, nogil=True)
def _certified_step(separation, vel, work, nb, guess):
    """The longest step over which some split of the modes certifies r > 0.

    For the cut k, the modes below it obey |V_<k⁗| ≤ B_<k = Σ_{<k}|c|ω⁴ and those above
    |V_≥k| ≤ A_≥k, so with the exact derivatives of V_<k at t and only the negative ones
    of second and third order kept,

        r(t + s) ≥ q_k(s) = R + V_<k − A_≥k + (Ṙ + V̇_<k) s + min(V̈_<k, 0) s²/2
                            + min(V⃛_<k, 0) s³/6 − B_<k s⁴/24:

    a concave quartic, positive from 0 to its first root (module docstring). A cut
    can only lengthen the best step s* so far if q_k(s*) > 0; it is tried only if it
    lengthens it by 5 % at least.
    """
    cum1, cum2 = work.cum1, work.cum2
    best = 0.0
    for k in range(nb, -1, -1):  # the full Taylor bound first: it wins most steps
        margin = separation + cum1[0, k] + cum2[0, k] - work.amp1[k] - work.amp2[k]
        if margin < 0.0:
            continue
        c1 = vel + cum1[1, k] + cum2[1, k]
        c4 = -(work.quartic1[k] + work.quartic2[k]) / 24.0
        if c4 == 0.0:  # no modes below the cut: the amplitude bound, linear in s
            if c1 >= 0.0:
                return np.inf
            step = margin / -c1
        else:
            c2 = min(cum1[2, k] + cum2[2, k], 0.0) / 2.0
            c3 = min(cum1[3, k] + cum2[3, k], 0.0) / 6.0
            if margin > 0.0:
                if _quartic(_LENGTHEN * best, margin, c1, c2, c3, c4) <= 0.0:
                    continue
                step = _concave_root(margin, c1, c2, c3, c4, _LENGTHEN * best, guess)
            elif c1 > 0.0:  # r = 0 just after a δ-collision: q(s)/s, a concave cubic
                if _quartic(_LENGTHEN * best, c1, c2, c3, c4, 0.0) <= 0.0:
                    continue
                step = _concave_root(c1, c2, c3, c4, 0.0, _LENGTHEN * best, guess)
            else:
                continue
        if step > best:
            best = step
    return best


@numba.njit(cache=True, nogil=True)
def _search(t, t_end, sep0, vel, t0, c1r, c1i, c2r, c2i, modes, work, tolerance, counters,
            fresh=False):  # fmt: skip
    """The first contact in [t, t_end) by certified steps (:func:`_certified_step`):
    (time, ṙ there), (t_end, inf) if none, (t, nan) at the evaluation limit. ``fresh``:
    the partial sums in ``work`` already hold the state at t (just after a δ-collision,
    where r ≥ 0 and ṙ > 0), so the first step needs no evaluation."""
    nb = c1r.shape[0]
    best = 0.0
    while True:
        if fresh:
            fresh = False
        else:
            gap, rate, _, _ = _evaluate(t, sep0, vel, t0, c1r, c1i, c2r, c2i, modes, work)
            counters[0] += 1
            if gap <= tolerance and rate < 0.0:
                return t, rate
        if counters[0] > _MAX_EVALUATIONS:
            return t, np.nan
        best = _certified_step(sep0 + vel * (t - t0), vel, work, nb, best)  # warm start
        if best == np.inf or t + best >= t_end:
            return t_end, np.inf
        if best <= 0.0:  # a grazing touch, r = ṙ = 0 to rounding: move on by a hair
            best = 1e-15 * max(1.0, abs(t))
        t += best


@numba.njit(cache=True, nogil=True)
def _fixed_search(t, sep0, vel, t0, c1r, c1i, c2r, c2i, modes, work, tolerance, fixed_step,
                  count_missed, counters):  # fmt: skip
    """The thesis' search: fixed steps; a contact only where r < 0 at a step's end,
    bisected in that step. With ``count_missed``, counts in counters[1] the contacts it
    stepped over (the bounded search over each step, which costs more than the step)."""
    probe = np.zeros(1, dtype=np.int64)
    while True:
        if counters[0] > _MAX_EVALUATIONS:
            return t, np.nan
        separation = sep0 + vel * (t - t0)
        if vel > 0.0 and separation >= work.amp1[0] + work.amp2[0]:
            return t, np.inf  # separated forever
        gap_b, _, _, _ = _evaluate(t + fixed_step, sep0, vel, t0, c1r, c1i, c2r, c2i, modes, work)
        counters[0] += 1
        if gap_b < 0.0:
            lo = t
            hi = t + fixed_step
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                g_mid, _, _, _ = _evaluate(mid, sep0, vel, t0, c1r, c1i, c2r, c2i, modes, work)
                counters[0] += 1
                if g_mid < 0.0:
                    hi = mid
                else:
                    lo = mid
                if hi - lo <= 1e-15 * max(1.0, abs(hi)):
                    break
            _, rate, _, _ = _evaluate(lo, sep0, vel, t0, c1r, c1i, c2r, c2i, modes, work)
            counters[0] += 1
            return lo, rate
        if count_missed:  # what the fixed step did not see: a contact inside this step
            _, rate_m = _search(t, t + fixed_step, sep0, vel, t0, c1r, c1i, c2r, c2i, modes,
                                work, tolerance, probe)  # fmt: skip
            if rate_m < 0.0:
                counters[1] += 1
        t += fixed_step


@numba.njit(cache=True, nogil=True)
def _collide(c1r, c1i, c2r, c2i, modes, search, fixed_step, count_missed, tolerance, record,
             history):  # fmt: skip
    """One collision from t = 0 at approach speed 1, modes in place; returns (ε, status).

    ``record``: [δ-collisions, evaluations, first contact, last contact, missed
    contacts]. ``history`` (m, 3): time, C and Ṙ after each of the first m δ-collisions.
    """
    nb = c1r.shape[0]
    work = _new_work(nb)
    counters = np.zeros(2, dtype=np.int64)
    _rod_bounds(c1r, c1i, modes.omega_short, work.amp1, work.quartic1)
    _rod_bounds(c2r, c2i, modes.omega_long, work.amp2, work.quartic2)
    # Start where no contact can yet have happened: R − (l₁ + l₂)/2 = Σ|c| (the rods
    # come from far away, and their thermal modes are stationary, so this is any time).
    sep0 = work.amp1[0] + work.amp2[0]
    t0 = 0.0
    t = 0.0
    vel = -1.0
    kicks = 0
    first = np.nan
    last = np.nan
    status = _DONE
    while True:
        if vel > 0.0 and sep0 + vel * (t - t0) >= work.amp1[0] + work.amp2[0]:
            break  # no contact can follow (module docstring)
        if search == 0:
            t_c, rate = _search(t, np.inf, sep0, vel, t0, c1r, c1i, c2r, c2i, modes, work,
                                tolerance, counters, kicks > 0)  # fmt: skip
        else:
            t_c, rate = _fixed_search(t, sep0, vel, t0, c1r, c1i, c2r, c2i, modes, work,
                                      tolerance, fixed_step, count_missed, counters)  # fmt: skip
        if rate != rate:
            status = _LIMIT
            break
        if not rate < 0.0:
            break  # separated forever
        # The δ-collision (4.1), (4.14), (4.19) at t_c.
        big_c = -2.0 * rate / (1.0 + modes.mu_d)
        _kick_rod(c1r, c1i, modes.omega_short, modes.mass_short, modes.fundamental_short, t_c,
                  big_c, work, work.cum1)  # fmt: skip
        _kick_rod(c2r, c2i, modes.omega_long, modes.mass_long, modes.fundamental_long, t_c,
                  big_c, work, work.cum2)  # fmt: skip
        _rod_bounds(c1r, c1i, modes.omega_short, work.amp1, work.quartic1)
        _rod_bounds(c2r, c2i, modes.omega_long, work.amp2, work.quartic2)
        sep0 = sep0 + vel * (t_c - t0)
        t0 = t_c
        t = t_c
        vel += big_c
        if kicks < history.shape[0]:
            history[kicks, 0] = t_c
            history[kicks, 1] = big_c
            history[kicks, 2] = vel
        kicks += 1
        if kicks == 1:
            first = t_c
        last = t_c
    record[0] = kicks
    record[1] = counters[0]
    record[2] = first
    record[3] = last
    record[4] = counters[1]
    return vel, status


@numba.njit(cache=True, nogil=True)
def _vibrational_energy(c_re, c_im, mass, omega):
    """Σ m ω² |a|²/2 with |a|² = |c|²/(u⁰)² = |c|²/2."""
    e = 0.0
    nb, bsz = c_re.shape
    for k in range(nb):
        for j in range(bsz):
            e += 0.25 * mass * omega[k, j] ** 2 * (c_re[k, j] ** 2 + c_im[k, j] ** 2)
    return e


@numba.njit(cache=True, nogil=True)
def _collide_batch(c_short, c_long, modes, search, fixed_step, count_missed, tolerance, out,
                   records, energy_error):  # fmt: skip
    history = np.zeros((0, 3))
    for r in range(out.shape[0]):
        c1r = c_short[r].real.copy()
        c1i = c_short[r].imag.copy()
        c2r = c_long[r].real.copy()
        c2i = c_long[r].imag.copy()
        e_before = (
            0.5
            + _vibrational_energy(c1r, c1i, modes.mass_short, modes.omega_short)
            + (_vibrational_energy(c2r, c2i, modes.mass_long, modes.omega_long))
        )
        vel, status = _collide(c1r, c1i, c2r, c2i, modes, search, fixed_step, count_missed,
                               tolerance, records[r], history)  # fmt: skip
        e_after = (
            0.5 * vel * vel
            + _vibrational_energy(c1r, c1i, modes.mass_short, modes.omega_short)
            + (_vibrational_energy(c2r, c2i, modes.mass_long, modes.omega_long))
        )
        energy_error[r] = (e_after - e_before) / e_before
        out[r] = vel if status == _DONE else np.nan


# --------------------------------------------------------------------------------------
# public API
# --------------------------------------------------------------------------------------


def _parse(gamma, n_modes, beta, search, fixed_step, tolerance):
    modes = rod_modes(gamma, n_modes)
    beta = check_beta(beta)
    if search not in SEARCHES:
        raise ValueError(f"search must be one of {sorted(SEARCHES)} (got {search!r})")
    if search == "fixed":
        if fixed_step is None or not fixed_step > 0:
            raise ValueError("search='fixed' needs fixed_step > 0 (units of l/c)")
    if not tolerance > 0:
        raise ValueError(f"tolerance must be > 0 (got {tolerance!r})")
    return modes, beta


def collide_modes(gamma, n_modes, beta, n, *, seed, details=False, search="bounded",
                  fixed_step=None, count_missed=True, tolerance=CONTACT_TOLERANCE):  # fmt: skip
    """Coefficients of restitution of finite-mode rods colliding through a hard core.

    Solves the collision of ch. 4.1–4.3 exactly (module docstring): thermal modes at
    β = E_tr/T_B, independent of the approach (the rods come from far away), then
    δ-collisions (4.1), (4.14), (4.19) until no further contact is possible.

    Parameters
    ----------
    gamma : str, Fraction or (int, int)
        Length ratio l₁/l₂ = p/s, 0 < p ≤ s.
    n_modes : int
        N_mod, the lowest free–free modes of each rod (0: rigid rods).
    beta : float
        E_tr / T_B > 0, as in :func:`~restitution.rods.sample_exact`; ``inf``: rods at
        rest inside.
    n : int
        Number of collisions.
    seed : int or numpy.random.SeedSequence
        Root of the random streams; collisions are drawn in fixed chunks, so the first
        m of n equal those of a call with n = m.
    details : bool
        Return an :class:`xarray.Dataset` with, per collision, ε, the number of
        δ-collisions, the collision duration (first to last δ-collision), the relative
        energy error, the gap evaluations and (fixed search) the missed contacts.
    search : {"bounded", "fixed"}
        ``"bounded"``: safe steps that cannot miss a contact (module docstring);
        ``"fixed"``: the baseline that steps by ``fixed_step``.
    fixed_step : float, optional
        Step of the fixed search (units of l/c).
    count_missed : bool
        With ``search="fixed"``: also run the bounded search over each fixed step to
        count the contacts it misses (without acting on them; slower).
    tolerance : float
        A contact is a time where the gap is at most this, closing (units of l).

    Returns
    -------
    numpy.ndarray, shape (n,), or xarray.Dataset
        ε = Ṙ_after/|Ṙ_before| per collision (NaN if a collision hit the limit of
        gap evaluations).
    """
    modes, beta = _parse(gamma, n_modes, beta, search, fixed_step, tolerance)
    if not isinstance(n, numbers.Integral) or isinstance(n, bool) or n < 1:
        raise ValueError(f"n must be an integer >= 1 (got {n!r})")
    n_chunks = -(-int(n) // _CHUNK)
    seeds = chunk_seed_sequences(seed, n_chunks)
    eps = np.empty(n)
    records = np.zeros((n, 5))
    energy_error = np.empty(n)
    step = 0.0 if fixed_step is None else float(fixed_step)
    for k in range(n_chunks):
        lo, hi = k * _CHUNK, min(n, (k + 1) * _CHUNK)
        a_short, a_long = thermal_modes(modes, beta, np.random.default_rng(seeds[k]), _CHUNK)
        c_short = _blocks(a_short[: hi - lo] * modes.endpoint_short)
        c_long = _blocks(a_long[: hi - lo] * modes.endpoint_long)
        _collide_batch(c_short, c_long, modes, SEARCHES[search], step, bool(count_missed),
                       float(tolerance), eps[lo:hi], records[lo:hi],
                       energy_error[lo:hi])  # fmt: skip
    if not details:
        return eps
    one = {"units": "1"}
    time = {"units": "l/c"}
    return xr.Dataset(
        {
            "restitution_coefficient": ("collision", eps, one | {"long_name":
                "coefficient of restitution epsilon = R'_after / |R'_before|"}),
            "n_contacts": ("collision", records[:, 0].astype(np.int64), one | {"long_name":
                "delta-collisions in the collision"}),
            "evaluations": ("collision", records[:, 1].astype(np.int64), one | {"long_name":
                "evaluations of the gap r(t)"}),
            "duration": ("collision", records[:, 3] - records[:, 2], time | {"long_name":
                "time from the first to the last delta-collision"}),
            "missed_contacts": ("collision", records[:, 4].astype(np.int64), one | {
                "long_name": "contacts the fixed-step search stepped over"}),
            "energy_error": ("collision", energy_error, one | {"long_name":
                "relative change of translational + vibrational energy"}),
        },
        attrs={"gamma": str(parse_gamma(gamma)), "n_modes": modes.n_modes, "beta": beta,
               "search": search, "fixed_step": step, "tolerance": float(tolerance)},
    )  # fmt: skip


def collision_history(gamma, n_modes, beta, *, seed, index=0, max_contacts=100_000):
    """The δ-collisions of one collision of :func:`collide_modes` (for figures and tests).

    Returns a dict: ``time``, ``impulse`` (C of each δ-collision), ``velocity`` (Ṙ after
    it), the initial amplitudes ``a_short``, ``a_long`` (a = q − ip/(mω) at t = 0), the
    start separation R(0) − (l₁ + l₂)/2 and ε. Collision ``index`` of the call with this
    seed (index < 64).
    """
    modes, beta = _parse(gamma, n_modes, beta, "bounded", None, CONTACT_TOLERANCE)
    if not 0 <= index < _CHUNK:
        raise ValueError(f"index must be in [0, {_CHUNK}) (got {index!r})")
    rng = np.random.default_rng(chunk_seed_sequences(seed, 1)[0])
    a_short, a_long = thermal_modes(modes, beta, rng, _CHUNK)
    c1 = _blocks(a_short[index] * modes.endpoint_short)
    c2 = _blocks(a_long[index] * modes.endpoint_long)
    start = float(np.abs(c1).sum() + np.abs(c2).sum())
    history = np.zeros((max_contacts, 3))
    record = np.zeros(5)
    vel, status = _collide(c1.real.copy(), c1.imag.copy(), c2.real.copy(), c2.imag.copy(),
                           modes, 0, 0.0, False, CONTACT_TOLERANCE, record, history)  # fmt: skip
    kicks = int(record[0])
    if kicks > max_contacts:
        raise ValueError(f"{kicks} delta-collisions exceed max_contacts = {max_contacts}")
    return {
        "time": history[:kicks, 0].copy(),
        "impulse": history[:kicks, 1].copy(),
        "velocity": history[:kicks, 2].copy(),
        "a_short": a_short[index],
        "a_long": a_long[index],
        "start_separation": start,
        "epsilon": vel if status == _DONE else np.nan,
        "modes": modes,
    }
