"""Two-level grid for the memory equation: fine steps only where w can change.

The plain grid of :mod:`.memory_equation` evaluates eq. (2.18) at every fine
step Δτ. But w(τ) is a running maximum: it changes only in cells where the
bracket h(τ) = g(τ) − Σ w(τ − νΓ_i) of (2.18) comes up to the current w. Since
every memory term is non-decreasing, h ≤ g − M(τ_left) inside a coarse cell, and
g is a Brownian bridge between its values at the cell's ends, so

    P(max_cell h > w) ≤ exp(−2 (T − g_left)(T − g_right) / (σ² Δ_c)),
    T = w(τ_left) + M(τ_left),   σ² = variance rate of q₁ + q₂

(the law of the maximum of a Brownian bridge; the discrete fine maximum is
smaller still). A coarse cell of m fine steps is *refined* — its fine values
of q₁ and q₂ are drawn by Brownian-bridge interpolation and (2.18) is solved
at every fine step — unless this bound is below ``tolerance``. In an unrefined
cell w stays constant up to its right end, so the memory terms that later
cells read from it are known without its fine values.

The result is then, sample by sample, the plain fine-grid solution of the
same fine path, except with probability ≤ ``tolerance`` per cell; the tests
check exactly that. The start of contact (first passage of a level uniform
modulo p + s) is found the same way: the fine maximum of the free approach and
the first fine point above the level are searched only in cells the bound
cannot exclude.

Fine values are drawn lazily from a counter-based generator keyed by
(collision, bridge, phase cell, step), so they do not depend on the order in
which cells are refined, and a phase cell of q_i that recurs (q_i has period
Γ_i, the window p + s holds s or p of them) reuses its values.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from .bridges import free_approach, periodic_bridge

__all__ = ["counter_normal", "fill_all_phase_cells"]

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MIX1 = np.uint64(0xBF58476D1CE4E5B9)
_MIX2 = np.uint64(0x94D049BB133111EB)


@numba.njit(cache=True, nogil=True, inline="always")
def _splitmix64(x):
    z = x + _GOLDEN
    z = (z ^ (z >> np.uint64(30))) * _MIX1
    z = (z ^ (z >> np.uint64(27))) * _MIX2
    return z ^ (z >> np.uint64(31))


def _ziggurat_tables():
    """Marsaglia & Tsang's (2000) 128-layer ziggurat tables for the standard normal."""
    scale = 2147483648.0
    dn = tn = 3.442619855899
    vn = 9.91256303526217e-3
    kn = np.zeros(128, np.int64)
    wn = np.zeros(128)
    fn = np.zeros(128)
    q = vn / math.exp(-0.5 * dn * dn)
    kn[0] = int((dn / q) * scale)
    wn[0] = q / scale
    wn[127] = dn / scale
    fn[0] = 1.0
    fn[127] = math.exp(-0.5 * dn * dn)
    for i in range(126, 0, -1):
        dn = math.sqrt(-2.0 * math.log(vn / dn + math.exp(-0.5 * dn * dn)))
        kn[i + 1] = int((dn / tn) * scale)
        tn = dn
        fn[i] = math.exp(-0.5 * dn * dn)
        wn[i] = dn / scale
    return kn, wn, fn


_ZIG_K, _ZIG_W, _ZIG_F = _ziggurat_tables()
_ZIG_R = 3.442620
_STEP = np.uint64(0xD1B54A32D192ED03)
_SPREAD = np.uint64(0x632BE59BD9B4E019)
_INV53 = 1.0 / 9007199254740992.0


@numba.njit(cache=True, nogil=True, inline="always")
def _uniform(counter):
    """A uniform variate in (0, 1) from a 64-bit counter (53 bits of splitmix64)."""
    return (float(_splitmix64(counter) >> np.uint64(11)) + 0.5) * _INV53


@numba.njit(cache=True, nogil=True)
def _normal_slow(counter, hz, iz):
    """The ziggurat's rejection branch (about 2.8 % of draws): wedges and the tail."""
    t = np.uint64(1)
    for _ in range(10_000):
        x = hz * _ZIG_W[iz]
        if iz == 0:  # the tail beyond r, by Marsaglia's exponential method
            for _ in range(10_000):
                x = -math.log(_uniform(counter ^ (t * _STEP))) / _ZIG_R
                y = -math.log(_uniform(counter ^ ((t + np.uint64(1)) * _STEP)))
                t += np.uint64(2)
                if y + y >= x * x:
                    break
            return _ZIG_R + x if hz > 0 else -_ZIG_R - x
        wedge = _ZIG_F[iz] + _uniform(counter ^ (t * _STEP)) * (_ZIG_F[iz - 1] - _ZIG_F[iz])
        if wedge < math.exp(-0.5 * x * x):
            return x
        z = _splitmix64(counter ^ ((t + np.uint64(1)) * _STEP))
        t += np.uint64(2)
        hz = np.int64(z >> np.uint64(32)) - 2147483648
        iz = hz & 127
        if abs(hz) < _ZIG_K[iz]:
            return hz * _ZIG_W[iz]
    return 0.0  # unreachable (probability < 0.03**10000)


@numba.njit(cache=True, nogil=True, inline="always")
def counter_normal(counter):
    """A standard normal variate that is a pure function of a 64-bit counter (ziggurat)."""
    z = _splitmix64(counter)
    hz = np.int64(z >> np.uint64(32)) - 2147483648
    iz = hz & 127
    if abs(hz) < _ZIG_K[iz]:
        return hz * _ZIG_W[iz]
    return _normal_slow(counter, hz, iz)


@numba.njit(cache=True, nogil=True)
def _fill_phase_cell(coarse, cell, m, step_sd, key, stream, bridge_factor, out):
    """Brownian-bridge interpolation of one coarse cell of a periodic bridge.

    ``out[0] = coarse[cell]``, ``out[m] = coarse[cell + 1]`` (periodic) and
    ``out[1 … m−1]`` the fine values: x_j = x_{j−1} + (b − x_{j−1})/(m − j + 1)
    + σ √((m − j)/(m − j + 1)) z_j, the exact conditional law of a Brownian
    path between its values at the cell's ends. z_j = counter_normal of a
    counter derived from (key, stream, cell, j).
    """
    n = coarse.shape[0]
    left = coarse[cell]
    right = coarse[cell + 1] if cell + 1 < n else coarse[0]
    out[0] = left
    out[m] = right
    base = _splitmix64(
        key ^ (np.uint64(stream) << np.uint64(62)) ^ (np.uint64(cell) << np.uint64(32))
    )
    x = left
    for j in range(1, m):
        z = counter_normal(base + np.uint64(j) * _SPREAD)
        # bridge_factor[0, j] = 1/(m − j + 1), bridge_factor[1, j] = √((m − j)/(m − j + 1))
        x = x + (right - x) * bridge_factor[0, j] + step_sd * bridge_factor[1, j] * z
        out[j] = x


@numba.njit(cache=True, nogil=True, inline="always")
def _ensure(cache, have, coarse, cell, m, step_sd, key, stream, bridge_factor):
    if not have[cell]:
        _fill_phase_cell(coarse, cell, m, step_sd, key, stream, bridge_factor, cache[cell])
        have[cell] = True


@numba.njit(cache=True, nogil=True, inline="always")
def _coarse_memory(s_c, w_c, point, shift):
    """Running memory sum at coarse point ``point``: S(point − shift) + w(point − shift)."""
    if point >= shift:
        return s_c[point - shift] + w_c[point - shift]
    return 0.0


@numba.njit(cache=True, nogil=True, inline="always")
def _g_right(c, wrap, free_c, f0, npc, period):
    """g at the right coarse point of absolute cell c (the plain grid's value, bit for bit)."""
    c_right = c + 1
    if c_right >= npc:
        return (free_c[c_right - npc] - f0) + (wrap + period)
    return (free_c[c_right] - f0) + wrap


@numba.njit(cache=True, nogil=True, inline="always")
def _refine_cell(c, f1, have1, q1c, f2, have2, q2c, m, sd_short, sd_long, key, bridge_factor):
    """Make sure the fine values of both bridges exist in absolute coarse cell c.

    Returns the phase cells (c mod n₁, c mod n₂) that index them.
    """
    a1 = c % q1c.shape[0]
    a2 = c % q2c.shape[0]
    _ensure(f1, have1, q1c, a1, m, sd_short, key, 0, bridge_factor)
    _ensure(f2, have2, q2c, a2, m, sd_long, key, 1, bridge_factor)
    return a1, a2


@numba.njit(cache=True, nogil=True, inline="always")
def _may_exceed(level, a, b, crit):
    """Could a Brownian bridge from a to b exceed ``level`` with probability > tolerance?"""
    if a >= level or b >= level:
        return True
    return (level - a) * (level - b) < crit


@numba.njit(cache=True, nogil=True)
def _solve_refined(zc_short, zc_long, u, key, sd_short, sd_long, fine_step, m, period, crit,
                   bridge_factor, work):  # fmt: skip
    """ε of one collision on the two-level grid (see module docstring).

    ``work`` is a tuple of preallocated arrays (see :func:`_work_arrays`).
    Returns (ε, number of refined window cells).
    """
    (q1c, q2c, f1, f2, have1, have2, free_c, w_c, s1_c, s2_c, refined, w_f) = work
    n1c = zc_short.shape[0]
    n2c = zc_long.shape[0]
    npc = free_c.shape[0] - 1
    periodic_bridge(zc_short, sd_short * math.sqrt(m), q1c)
    periodic_bridge(zc_long, sd_long * math.sqrt(m), q2c)
    have1[:] = False
    have2[:] = False

    # Free approach F = τ + q₁ + q₂ at the coarse points of one period.
    top = free_approach(q1c, q2c, fine_step, m, free_c[:npc])
    free_c[npc] = free_c[0] + period

    # Fine maximum of F over the period: refine only cells that could exceed it.
    for c in range(npc):
        if _may_exceed(top, free_c[c], free_c[c + 1], crit):
            a1, a2 = _refine_cell(c, f1, have1, q1c, f2, have2, q2c, m, sd_short, sd_long, key,
                                  bridge_factor)  # fmt: skip
            for o in range(1, m):
                f = (c * m + o) * fine_step + f1[a1, o] + f2[a2, o]
                if f > top:
                    top = f

    # First fine point at or above the level L, uniform modulo the period.
    level = (top - period) + u * period
    start = -1
    f0 = 0.0
    for c in range(npc):
        if free_c[c] >= level:
            start = c * m
            f0 = free_c[c]
            break
        if _may_exceed(level, free_c[c], free_c[c + 1], crit):
            a1, a2 = _refine_cell(c, f1, have1, q1c, f2, have2, q2c, m, sd_short, sd_long, key,
                                  bridge_factor)  # fmt: skip
            for o in range(1, m):
                f = (c * m + o) * fine_step + f1[a1, o] + f2[a2, o]
                if f >= level:
                    start = c * m + o
                    f0 = f
                    break
            if start >= 0:
                break
    if start < 0:  # unreachable: the maximum itself is at or above the level
        start = 0
        f0 = free_c[0]
    c_start = start // m
    o_start = start - c_start * m

    # Window cells κ = 0 … npc cover absolute coarse cells c_start + κ; coarse
    # point κ sits at window time κ m − o_start (fine steps after contact).
    n1cc = n1c  # memory shifts in coarse cells
    n2cc = n2c
    w_run = 0.0
    n_refined = 0
    for kappa in range(npc + 1):
        # Coarse point κ: its w is the running maximum so far; its memory sums.
        w_c[kappa] = w_run
        s1 = _coarse_memory(s1_c, w_c, kappa, n1cc)
        s2 = _coarse_memory(s2_c, w_c, kappa, n2cc)
        s1_c[kappa] = s1
        s2_c[kappa] = s2
        if kappa == npc and o_start == 0:
            break  # the window ends at this coarse point
        c = c_start + kappa
        wrap = 0.0
        if c >= npc:
            c -= npc
            wrap = period
        o_lo = o_start if kappa == 0 else 0
        o_hi = o_start if kappa == npc else m
        full = kappa > 0 and kappa < npc
        # g at the cell's right coarse point (needed in both branches when full).
        if full:
            g_left = (free_c[c] - f0) + wrap
            g_right = _g_right(c, wrap, free_c, f0, npc, period)
            threshold = w_run + s1 + s2
            if not _may_exceed(threshold, g_left, g_right, crit):
                refined[kappa] = False
                # Only the right end: its memory sums are those of coarse point κ + 1.
                m1 = _coarse_memory(s1_c, w_c, kappa + 1, n1cc)
                m2 = _coarse_memory(s2_c, w_c, kappa + 1, n2cc)
                h = g_right - m1 - m2
                if h > w_run:
                    w_run = h
                continue
        refined[kappa] = True
        n_refined += 1
        a1, a2 = _refine_cell(c, f1, have1, q1c, f2, have2, q2c, m, sd_short, sd_long, key,
                              bridge_factor)  # fmt: skip
        w_f[kappa, o_lo] = w_run
        for o in range(o_lo + 1, o_hi + 1):
            f = (c * m + o) * fine_step + f1[a1, o] + f2[a2, o]
            if o == m:
                # The right coarse point; same value as the plain grid's free[j].
                g = _g_right(c, wrap, free_c, f0, npc, period)
                m1 = _coarse_memory(s1_c, w_c, kappa + 1, n1cc)
                m2 = _coarse_memory(s2_c, w_c, kappa + 1, n2cc)
            else:
                g = (f - f0) + wrap
                m1 = _memory(w_c, w_f, refined, kappa, o, n1cc, o_start)
                m2 = _memory(w_c, w_f, refined, kappa, o, n2cc, o_start)
            h = g - m1 - m2
            if h > w_run:
                w_run = h
            w_f[kappa, o] = w_run
    return w_run - 1.0, n_refined


@numba.njit(cache=True, nogil=True, inline="always")
def _memory(w_c, w_f, refined, kappa, o, shift_coarse, o_start):
    """Σ_ν w(τ − νΓ_i) at fine offset o of window cell κ, summed from the farthest term.

    The order matches the plain grid's running sum, so both give the same bits.
    In an unrefined cell w is constant up to its right end: its left value.
    Terms before the start of contact (cell 0, offset < o_start) are absent.
    """
    total = 0.0
    nu = kappa // shift_coarse
    if nu >= 1 and kappa - nu * shift_coarse == 0 and o < o_start:
        nu -= 1
    while nu >= 1:
        kk = kappa - nu * shift_coarse
        if refined[kk]:
            total += w_f[kk, o]
        else:
            total += w_c[kk]
        nu -= 1
    return total


def _work_arrays(n1c, n2c, m):
    npc = (n1c * n2c) // math.gcd(n1c, n2c)  # = p s (p+s) Kc
    return (
        np.empty(n1c),
        np.empty(n2c),
        np.empty((n1c, m + 1)),
        np.empty((n2c, m + 1)),
        np.zeros(n1c, dtype=np.bool_),
        np.zeros(n2c, dtype=np.bool_),
        np.empty(npc + 1),
        np.empty(npc + 2),
        np.empty(npc + 2),
        np.empty(npc + 2),
        np.zeros(npc + 1, dtype=np.bool_),
        np.empty((npc + 1, m + 1)),
    )


def bridge_factors(m):
    """Rows 1/(m − j + 1) and √((m − j)/(m − j + 1)), j = 0 … m: bridge-interpolation weights."""
    j = np.arange(m + 1)
    remaining = m - j + 1.0
    return np.ascontiguousarray(np.stack([1.0 / remaining, np.sqrt((m - j) / remaining)]))


@numba.njit(cache=True, nogil=True)
def _solve_refined_batch(zc_short, zc_long, u, keys, sd_short, sd_long, fine_step, m, period,
                         crit, bridge_factor, work, out, cells):  # fmt: skip
    for r in range(out.shape[0]):
        out[r], cells[r] = _solve_refined(
            zc_short[r], zc_long[r], u[r], keys[r], sd_short, sd_long, fine_step, m, period,
            crit, bridge_factor, work,
        )  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _fill_all(coarse, m, step_sd, key, stream, bridge_factor, out):
    row = np.empty(m + 1)
    n = coarse.shape[0]
    for c in range(n):
        _fill_phase_cell(coarse, c, m, step_sd, key, stream, bridge_factor, row)
        for o in range(m):
            out[c * m + o] = row[o]


def fill_all_phase_cells(zc, key, m, step_sd, stream):
    """The complete fine bridge that the two-level solver samples from lazily (for tests).

    Parameters
    ----------
    zc : numpy.ndarray
        Standard normals of the coarse bridge (one per coarse step).
    key : int
        The collision's 64-bit key.
    m : int
        Fine steps per coarse step.
    step_sd : float
        Standard deviation of one *fine* step.
    stream : int
        0 for q₁ (shorter rod), 1 for q₂.

    Returns
    -------
    numpy.ndarray
        The bridge at every fine grid point of its period.
    """
    coarse = np.empty(zc.shape[0])
    periodic_bridge(np.ascontiguousarray(zc, dtype=float), step_sd * math.sqrt(m), coarse)
    out = np.empty(zc.shape[0] * m)
    _fill_all(coarse, m, step_sd, np.uint64(key), stream, bridge_factors(m), out)
    return out
