"""Refined grid for the memory equation: fine points only where w can change.

The plain grid of :mod:`.memory_equation` evaluates eq. (2.18) at every fine
step Δτ. But w(τ) is a running maximum: it changes only where the bracket
h(τ) = g(τ) − Σ w(τ − νΓ_i) of (2.18) comes up to the current w. Every memory
term is non-decreasing, so h ≤ g − M(τ_left) on any interval, and g is a
Brownian bridge between its values at the interval's ends, so

    P(max h > w on the interval) ≤ exp(−2 (T − g_left)(T − g_right) / (σ² Δ)),
    T = w(τ_left) + M(τ_left),   σ² = variance rate of q₁ + q₂

(the law of the maximum of a Brownian bridge; the discrete fine maximum is
smaller still). An interval is *entered* only if this bound exceeds the
tolerance; otherwise w stays constant across it.

The intervals form a tree. Each coarse cell (about 20 per unit τ) is split at
its middle fine point, recursively, down to leaves of at most ``LEAF`` fine
steps; a split point is drawn from the bridge between the node's ends (Lévy's
construction), a leaf's points one after the other. So the fine path is a
pure function of the coarse noise and a counter-based generator keyed by
(collision, bridge, phase cell, fine offset): a node can be drawn on demand,
in any order, and again when its phase cell recurs (q_i has period Γ_i; the
window p + s holds s or p of them). The cost grows only like a small power of
the resolution where the noise is large (small β), since only the nodes near a
crossing of the threshold are entered. That lets the default grid follow
Δτ ∝ β down to β → 0, where a plain grid leaves an atom at ε = 1/ξ.

The result is, sample by sample, the plain fine-grid solution of the same fine
path, except with probability ≤ tolerance per entered node; the tests check
exactly that, bit for bit. The start of contact (first passage of a level
uniform modulo p + s) is found the same way: the fine maximum of the free
approach and the first fine point above the level are searched only in nodes
the bound cannot exclude. w itself is kept as its list of changes (it is a
step function), read by each memory term through a pointer that only moves
forward.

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

from .bridges import free_approach, periodic_bridge
from .grid import GridSpec, coarse_grid

__all__ = [
    "REFINEMENT_TOLERANCE",
    "RefinedGrid",
    "WorkArrays",
    "counter_normal",
    "critical_value",
    "fill_all_phase_cells",
    "refined_grid",
    "solve_batch",
    "solve_refined",
    "work_arrays",
]

#: Probability per entered node that the refined scheme skips a change of w.
REFINEMENT_TOLERANCE = 1e-10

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


#: Largest node (in fine steps) that is filled sequentially instead of split in two.
LEAF = 8
#: Depth of the explicit DFS stack (a cell of 2**60 fine steps would need 61).
_STACK = 64
#: The three sweeps of one collision (see :func:`solve_refined`).
_TOP, _PASSAGE, _WINDOW = 0, 1, 2
#: Sentinel time after the last change of w.
_END = np.iinfo(np.int64).max


@numba.njit(cache=True, nogil=True, inline="always")
def _cell_base(key, stream, cell):
    """Counter base of phase cell ``cell`` of bridge ``stream`` in collision ``key``."""
    return _splitmix64(
        key ^ (np.uint64(stream) << np.uint64(62)) ^ (np.uint64(cell) << np.uint64(32))
    )


@numba.njit(cache=True, nogil=True, inline="always")
def _split_value(x_lo, x_hi, lo, k, hi, step_sd, z):
    """Brownian bridge at fine point k between (lo, x_lo) and (hi, x_hi).

    Mean x_lo + (x_hi − x_lo)(k − lo)/(hi − lo), variance σ²(k − lo)(hi − k)/(hi − lo),
    σ² the variance of one fine step: the exact conditional law (Lévy's
    construction of Brownian motion).
    """
    n = hi - lo
    a = k - lo
    return x_lo + (x_hi - x_lo) * (a / n) + step_sd * math.sqrt(a * (hi - k) / n) * z


@numba.njit(cache=True, nogil=True, inline="always")
def _leaf_value(x_prev, x_hi, inverse_remaining, sd_remaining, step_sd, z):
    """Point j of a leaf of n fine steps, from point j − 1 and the leaf's right end b.

    x_j = x_{j−1} + (b − x_{j−1})/(n − j + 1) + σ √((n − j)/(n − j + 1)) z_j: the
    exact conditional law of a Brownian path given x_{j−1} and b (the two weights
    come from :func:`bridge_factors`).
    """
    return x_prev + (x_hi - x_prev) * inverse_remaining + step_sd * sd_remaining * z


@numba.njit(cache=True, nogil=True, inline="always")
def _may_exceed(level, a, b, crit):
    """Could a Brownian bridge from a to b exceed ``level`` with probability > tolerance?"""
    if a >= level or b >= level:
        return True
    return (level - a) * (level - b) < crit


class WorkArrays(NamedTuple):
    """Preallocated arrays of :func:`solve_refined` (one set per thread); :func:`work_arrays`."""

    q_short: np.ndarray  # q₁ at the coarse points of its period
    q_long: np.ndarray  # q₂ likewise
    free: np.ndarray  # free approach F at the coarse points of one period p + s
    stack_i: np.ndarray  # depth-first stack of nodes: (lo, hi, kind)
    stack_x: np.ndarray  # … and their end values
    point_i: np.ndarray  # the fine points of one leaf
    point_x: np.ndarray
    pointers: np.ndarray  # per memory term, its position in the list of changes of w
    change_time: np.ndarray  # the list of changes of w: fine time …
    change_w: np.ndarray  # … and the new value
    w_coarse: np.ndarray  # w, Σw(τ − νΓ₁), Σw(τ − νΓ₂) at the coarse points
    memory_short: np.ndarray
    memory_long: np.ndarray


class RefinedGrid(NamedTuple):
    """What :func:`solve_refined` needs for one fine grid; built by :func:`refined_grid`."""

    #: Δτ of the fine grid.
    fine_step: float
    #: Fine steps per coarse step, m.
    factor: int
    #: p + s, the period of q (sec. 2.2.3).
    period: float
    #: Δτ of the coarse grid, m Δτ.
    coarse_step: float
    #: −log of the tolerance of the bridge-maximum bound (``REFINEMENT_TOLERANCE``).
    neg_log_tolerance: float
    #: Leaf weights of :func:`bridge_factors`.
    leaf_weights: np.ndarray
    work: WorkArrays


def refined_grid(grid: GridSpec, *, capacity=None) -> RefinedGrid:
    """The refined scheme's bundle for a fine ``grid`` (coarse grid: :func:`.grid.coarse_grid`).

    ``capacity`` bounds the changes of w per collision that the work arrays hold
    (default as in :func:`work_arrays`; a caller that cannot solve again after an
    overflow passes ``grid.n_window + 3``, one per fine point of the window).
    """
    coarse = coarse_grid(grid)
    m = grid.steps_per_slab // coarse.steps_per_slab
    work = work_arrays(coarse.n_short, coarse.n_long, m, capacity=capacity)
    return RefinedGrid(grid.step, int(m), float(grid.ratio.period), coarse.step,
                       -math.log(REFINEMENT_TOLERANCE), bridge_factors(m), work)  # fmt: skip


@numba.njit(cache=True, nogil=True)
def critical_value(sd_short, sd_long, grid):
    """The bridge-maximum bound's critical value for one coarse cell.

    A coarse cell is entered unless P(max > level) ≤ tolerance, i.e. unless
    (L − a)(L − b) ≥ crit = −log(tolerance) σ² Δ_c / 2, σ² = (σ₁² + σ₂²)/Δτ the
    variance rate of q₁ + q₂ (σ_i the fine steps' standard deviations, eq. 2.21).
    """
    return (grid.neg_log_tolerance * (sd_short**2 + sd_long**2) / grid.fine_step
            * grid.coarse_step / 2.0)  # fmt: skip


@numba.njit(cache=True, nogil=True)
def solve_refined(zc_short, zc_long, u, key, sd_short, sd_long, crit, grid):
    """ε of one collision on the refined grid (see module docstring).

    ``zc_short``, ``zc_long``: standard normals of the coarse bridges; ``u``: the
    uniform phase of the start of contact; ``key``: the collision's 64-bit key of
    the counter-based fine normals; ``sd_*``: standard deviations of one *fine*
    step of q₁, q₂ (eq. 2.21); ``crit``: :func:`critical_value`; ``grid``: a
    :class:`RefinedGrid`. Returns (ε, number of fine points visited, overflow):
    ``overflow`` (with ε = NaN) if the list of changes of w in ``grid.work`` is
    full; the caller then solves again with a longer one (:func:`solve_batch`).

    One loop runs three sweeps over coarse cells: ``_TOP`` finds the fine
    maximum of the free approach F over one period, ``_PASSAGE`` the first fine
    point at or above the level L, ``_WINDOW`` solves (2.18) over the window.
    In each cell it walks the tree of fine points depth first, left to right
    (so in time order), entering a node only if the bridge-maximum bound
    cannot exclude that the sweep's threshold is reached inside it.

    Everything is in this one function on purpose: numba reference-counts
    the arrays passed to helpers, inlined or not, and that costs more per fine
    point than the work itself.
    """
    fine_step = grid.fine_step
    m = grid.factor
    period = grid.period
    factor = grid.leaf_weights
    (q1c, q2c, free_c, stack_i, stack_x, point_i, point_x, pointers, change_t, change_w,
     w_c, s1_c, s2_c) = grid.work  # fmt: skip
    n1c = zc_short.shape[0]
    n2c = zc_long.shape[0]
    npc = free_c.shape[0] - 1
    shift1 = n1c * m  # memory shifts Γ₁, Γ₂ in fine steps
    shift2 = n2c * m
    slot2 = npc // n1c  # pointer slots: ν Γ₁ for ν = 1 … s, then μ Γ₂ for μ = 1 … p
    periodic_bridge(zc_short, sd_short * math.sqrt(m), q1c)
    periodic_bridge(zc_long, sd_long * math.sqrt(m), q2c)
    # Free approach F = τ + q₁ + q₂ at the coarse points of one period.
    top = free_approach(q1c, q2c, fine_step, m, free_c[:npc])
    free_c[npc] = free_c[0] + period
    crit_step = crit / m

    level = 0.0
    t0 = 0
    start = 0
    c_start = 0
    o_start = 0
    f0 = 0.0
    w = 0.0  # running maximum of (2.18) …
    memory = 0.0  # … and Σ memory at the last point visited
    n_change = 1
    visited = 0
    overflow = False

    sweep = _TOP
    index = 0
    # Phase cells c mod n₁, c mod n₂ of the current cell, kept as wrapping counters:
    # integer division would cost more than the rest of a cell's work.
    a1 = 0
    a2 = 0
    nu1 = 0  # memory terms in effect at the last window time: t // Γ₁, t // Γ₂
    nu2 = 0
    next1 = shift1
    next2 = shift2
    while True:
        # ---- the next cell of the sweep: c, its wrap, the wanted points (o_lo, o_hi]
        wrap = 0.0
        right_point = False
        if sweep == _TOP:
            if index == npc:
                sweep = _PASSAGE
                index = 0
                a1 = 0
                a2 = 0
                level = (top - period) + u * period
                continue
            c = index
            o_lo = 0
            o_hi = m - 1
            enter = _may_exceed(top, free_c[c], free_c[c + 1], crit)
        elif sweep == _PASSAGE:
            c = index
            if index == npc or free_c[c] >= level:
                # The coarse point c is the first passage (index == npc cannot
                # happen: the maximum itself is at or above the level).
                start = (c % npc) * m
                f0 = free_c[c % npc]
                sweep = _WINDOW
                index = 0
                continue
            o_lo = 0
            o_hi = m - 1
            enter = _may_exceed(level, free_c[c], free_c[c + 1], crit)
        else:
            if index == 0:
                c_start = start // m
                o_start = start - c_start * m
                a1 = c_start % n1c
                a2 = c_start % n2c
                change_t[0] = 0
                change_w[0] = 0.0
                change_t[1] = _END
                pointers[:] = 0
                w_c[0] = 0.0
            kappa = index
            if kappa > npc or (kappa == npc and o_start == 0):
                break  # the window ended at the point start + (p + s)
            c = c_start + kappa
            if c >= npc:
                c -= npc
                wrap = period
            o_lo = o_start if kappa == 0 else 0
            o_hi = o_start if kappa == npc else m - 1
            right_point = kappa < npc
            # Window time of offset o in this cell: t = t0 + o.
            t0 = kappa * m - o_start
            threshold = w + memory + f0 - wrap
            enter = (kappa == 0 or kappa == npc
                     or _may_exceed(threshold, free_c[c], free_c[c + 1], crit))  # fmt: skip
        index += 1

        # ---- walk the cell's tree; visit points in time order ----------------------
        b1 = a1 + 1 if a1 + 1 < n1c else 0
        b2 = a2 + 1 if a2 + 1 < n2c else 0
        base1 = _cell_base(key, 0, a1)
        base2 = _cell_base(key, 1, a2)
        origin = c * m
        sp = 0
        if enter:
            stack_i[0, 0] = 0
            stack_i[0, 1] = m
            stack_i[0, 2] = 0
            stack_x[0, 0] = q1c[a1]
            stack_x[0, 1] = q2c[a2]
            stack_x[0, 2] = q1c[b1]
            stack_x[0, 3] = q2c[b2]
            sp = 1
        n_points = 0
        stop = False
        while True:
            # Visit the points found by the last node (or the cell's right end).
            for i in range(n_points):
                o = point_i[i]
                y1 = point_x[i, 0]
                y2 = point_x[i, 1]
                visited += 1
                if o == m:
                    # The right coarse point, with the plain grid's value of g there.
                    f = free_c[c + 1]
                    g_wrap = wrap
                    if c + 1 == npc:
                        f = free_c[0]
                        g_wrap = wrap + period
                else:
                    f = (origin + o) * fine_step + y1 + y2
                    g_wrap = wrap
                if sweep == _TOP:
                    if f > top:
                        top = f
                elif sweep == _PASSAGE:
                    if f >= level:
                        start = origin + o
                        f0 = f
                        stop = True
                        break
                else:
                    # Eq. (2.18): h = g − Σ_ν w(t − νΓ₁) − Σ_μ w(t − μΓ₂), each sum from
                    # its farthest term, as the plain grid's running sums add them.
                    t = t0 + o
                    while t >= next1:
                        nu1 += 1
                        next1 += shift1
                    while t >= next2:
                        nu2 += 1
                        next2 += shift2
                    h = (f - f0) + g_wrap
                    memory = 0.0
                    if o == m:
                        # A coarse point: the memory sums as running sums over coarse
                        # points, S(κ) = S(κ − n_i) + w(κ − n_i), the same bits.
                        point = kappa + 1
                        m1 = 0.0
                        m2 = 0.0
                        if point >= n1c:
                            m1 = s1_c[point - n1c] + w_c[point - n1c]
                        if point >= n2c:
                            m2 = s2_c[point - n2c] + w_c[point - n2c]
                        s1_c[point] = m1
                        s2_c[point] = m2
                        h = h - m1 - m2
                        memory = m1 + m2
                    for b in range(2 if nu1 + nu2 > 0 and o < m else 0):
                        shift = shift1 if b == 0 else shift2
                        slot0 = 0 if b == 0 else slot2
                        total = 0.0
                        nu = nu1 if b == 0 else nu2
                        while nu >= 1:
                            # w at t − ν shift: its last change at or before then. Each
                            # term's time only grows, so it keeps a pointer (O(1) amortised).
                            when = t - nu * shift
                            slot = slot0 + nu - 1
                            p = pointers[slot]
                            while change_t[p + 1] <= when:  # a sentinel ends the list
                                p += 1
                            pointers[slot] = p
                            total += change_w[p]
                            nu -= 1
                        h -= total
                        memory += total
                    if h > w:
                        w = h
                        if n_change + 1 == change_t.shape[0]:
                            overflow = True  # the caller grows the list and solves again
                            stop = True
                            break
                        change_t[n_change] = t
                        change_w[n_change] = h
                        n_change += 1
                        change_t[n_change] = _END
                    if o == m:
                        w_c[kappa + 1] = w
            n_points = 0
            if stop:
                break
            if sp == 0:
                if right_point:
                    right_point = False
                    point_i[0] = m
                    n_points = 1
                    continue
                break

            # ---- the next node
            sp -= 1
            lo = stack_i[sp, 0]
            hi = stack_i[sp, 1]
            y1_lo = stack_x[sp, 0]
            y2_lo = stack_x[sp, 1]
            y1_hi = stack_x[sp, 2]
            y2_hi = stack_x[sp, 3]
            if stack_i[sp, 2] == 1 and o_lo < lo and lo <= o_hi:
                # A right child: its left end (the parent's split point) comes first.
                point_i[0] = lo
                point_x[0, 0] = y1_lo
                point_x[0, 1] = y2_lo
                n_points = 1
            first = max(lo, o_lo)  # the node's wanted points j: first < j ≤ last
            last = min(hi - 1, o_hi)
            if first >= last:
                continue
            if lo >= o_lo and hi <= o_hi + 1:
                # A whole node after the last point visited (lo): the bound applies.
                if sweep == _TOP:
                    threshold = top
                elif sweep == _PASSAGE:
                    threshold = level
                else:
                    # h ≤ g − Σ memory(lo) inside: every memory term is non-decreasing.
                    threshold = w + memory + f0 - wrap
                f_lo = (origin + lo) * fine_step + y1_lo + y2_lo
                f_hi = (origin + hi) * fine_step + y1_hi + y2_hi
                if not _may_exceed(threshold, f_lo, f_hi, crit_step * (hi - lo)):
                    continue
            n = hi - lo
            if n <= LEAF:
                y1 = y1_lo
                y2 = y2_lo
                for j in range(1, n):
                    o = lo + j
                    z1 = counter_normal(base1 + np.uint64(o) * _SPREAD)
                    z2 = counter_normal(base2 + np.uint64(o) * _SPREAD)
                    y1 = _leaf_value(y1, y1_hi, factor[n, 0, j], factor[n, 1, j], sd_short, z1)
                    y2 = _leaf_value(y2, y2_hi, factor[n, 0, j], factor[n, 1, j], sd_long, z2)
                    if first < o and o <= last:
                        point_i[n_points] = o
                        point_x[n_points, 0] = y1
                        point_x[n_points, 1] = y2
                        n_points += 1
                continue
            k = (lo + hi) >> 1
            y1_k = _split_value(y1_lo, y1_hi, lo, k, hi, sd_short,
                                counter_normal(base1 + np.uint64(k) * _SPREAD))  # fmt: skip
            y2_k = _split_value(y2_lo, y2_hi, lo, k, hi, sd_long,
                                counter_normal(base2 + np.uint64(k) * _SPREAD))  # fmt: skip
            # The right child goes first on the stack, so the left one (earlier) runs
            # first; the right child's left end k is visited when it comes off the stack.
            stack_i[sp, 0] = k
            stack_i[sp, 1] = hi
            stack_i[sp, 2] = 1
            stack_x[sp, 0] = y1_k
            stack_x[sp, 1] = y2_k
            stack_x[sp, 2] = y1_hi
            stack_x[sp, 3] = y2_hi
            stack_i[sp + 1, 0] = lo
            stack_i[sp + 1, 1] = k
            stack_i[sp + 1, 2] = 0
            stack_x[sp + 1, 0] = y1_lo
            stack_x[sp + 1, 1] = y2_lo
            stack_x[sp + 1, 2] = y1_k
            stack_x[sp + 1, 3] = y2_k
            sp += 2
        if overflow:
            return np.nan, visited, True
        if stop:  # the first passage is the fine point just found
            sweep = _WINDOW
            index = 0
        a1 = b1
        a2 = b2
    return w - 1.0, visited, False


def work_arrays(n1c, n2c, m, capacity=None) -> WorkArrays:
    """Preallocated arrays of :func:`solve_refined` for a coarse grid of n₁, n₂ cells.

    ``capacity`` bounds the number of changes of w in one collision; by default
    one per fine point of the window (never exceeded), at most 2**16.
    """
    npc = (n1c * n2c) // math.gcd(n1c, n2c)  # = p s (p+s) Kc
    shifts = npc // n1c + npc // n2c  # = s + p memory terms at most
    if capacity is None:
        capacity = min(npc * m + 3, 1 << 16)
    return WorkArrays(
        np.empty(n1c),
        np.empty(n2c),
        np.empty(npc + 1),
        np.zeros((_STACK, 3), dtype=np.int64),
        np.zeros((_STACK, 4)),
        np.zeros(LEAF + 1, dtype=np.int64),
        np.zeros((LEAF + 1, 2)),
        np.zeros(shifts, dtype=np.int64),
        np.zeros(capacity, dtype=np.int64),
        np.zeros(capacity),
        np.zeros(npc + 2),
        np.zeros(npc + 2),
        np.zeros(npc + 2),
    )


def bridge_factors(m):
    """Leaf weights: ``[n, 0, j] = 1/(n − j + 1)``, ``[n, 1, j] = √((n − j)/(n − j + 1))``.

    For every leaf length n ≤ min(m, ``LEAF``) and point j = 0 … n of the leaf.
    """
    size = min(int(m), LEAF)
    out = np.zeros((size + 1, 2, size + 1))
    for n in range(1, size + 1):
        j = np.arange(n + 1)
        remaining = n - j + 1.0
        out[n, 0, : n + 1] = 1.0 / remaining
        out[n, 1, : n + 1] = np.sqrt((n - j) / remaining)
    return out


@numba.njit(cache=True, nogil=True)
def _solve_refined_batch(zc_short, zc_long, u, keys, sd_short, sd_long, crit, grid, out, visited,
                         first):  # fmt: skip
    """Solve rows first, first + 1, … until one overflows the work arrays; return it (or n)."""
    for r in range(first, out.shape[0]):
        eps, count, overflow = solve_refined(zc_short[r], zc_long[r], u[r], keys[r], sd_short,
                                             sd_long, crit, grid)  # fmt: skip
        if overflow:
            return r
        out[r] = eps
        visited[r] = count
    return out.shape[0]


def solve_batch(zc_short, zc_long, u, keys, sd_short, sd_long, grid):
    """ε and fine points visited for every row of the coarse noise.

    The work arrays of ``grid`` (a :class:`RefinedGrid`) are replaced by ones with
    twice the capacity whenever a collision overflows them, and that collision is
    solved again (the result is a pure function of its noise). Returns
    (ε, visited, grid), the last with the work arrays finally used.
    """
    n = zc_short.shape[0]
    out = np.empty(n)
    visited = np.empty(n, dtype=np.int64)
    crit = critical_value(sd_short, sd_long, grid)
    first = 0
    while True:
        first = _solve_refined_batch(zc_short, zc_long, u, keys, sd_short, sd_long, crit, grid,
                                     out, visited, first)  # fmt: skip
        if first == n:
            return out, visited, grid
        n1c, n2c = zc_short.shape[1], zc_long.shape[1]
        capacity = 2 * grid.work.change_time.shape[0]
        grid = grid._replace(work=work_arrays(n1c, n2c, grid.factor, capacity=capacity))


@numba.njit(cache=True, nogil=True)
def _fill_cell(x_lo, x_hi, base, m, step_sd, factor, stack_i, out):
    """Every fine value of one phase cell's tree (``out[0 … m]``), for tests."""
    out[0] = x_lo
    out[m] = x_hi
    stack_i[0, 0] = 0
    stack_i[0, 1] = m
    sp = 1
    while sp > 0:
        sp -= 1
        lo = stack_i[sp, 0]
        hi = stack_i[sp, 1]
        n = hi - lo
        if n <= LEAF:
            y = out[lo]
            for j in range(1, n):
                y = _leaf_value(y, out[hi], factor[n, 0, j], factor[n, 1, j], step_sd,
                                counter_normal(base + np.uint64(lo + j) * _SPREAD))  # fmt: skip
                out[lo + j] = y
            continue
        k = (lo + hi) >> 1
        out[k] = _split_value(out[lo], out[hi], lo, k, hi, step_sd,
                              counter_normal(base + np.uint64(k) * _SPREAD))  # fmt: skip
        stack_i[sp, 0] = k
        stack_i[sp, 1] = hi
        stack_i[sp + 1, 0] = lo
        stack_i[sp + 1, 1] = k
        sp += 2


@numba.njit(cache=True, nogil=True)
def _fill_all(coarse, m, step_sd, key, stream, factor, out):
    row = np.empty(m + 1)
    stack_i = np.zeros((_STACK, 3), dtype=np.int64)
    n = coarse.shape[0]
    for c in range(n):
        right = coarse[c + 1] if c + 1 < n else coarse[0]
        _fill_cell(coarse[c], right, _cell_base(key, stream, c), m, step_sd, factor, stack_i,
                   row)  # fmt: skip
        for o in range(m):
            out[c * m + o] = row[o]


def fill_all_phase_cells(zc, key, m, step_sd, stream):
    """The complete fine bridge that the refined solver samples from lazily (for tests).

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
