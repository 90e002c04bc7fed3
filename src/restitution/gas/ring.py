"""Event-driven dynamics of N vibrating rods on a ring (thesis ch. 3.1–3.2).

Point particles (the rods' lengths only enter through γ, ch. 3.1) on a ring of
length N, masses Γ₁ = 1 + γ and Γ₂ = 1 + 1/γ alternating (in units of the
reduced mass μ, so μ = 1 and E_tr = Δv²/2). Between collisions particles fly
freely and their baths relax, T_B(t) = T_B(t₀) e^{−(t−t₀)/τ} (ch. 3.5.2), which
is applied exactly at a particle's next collision. At a collision of the pair
(i, i+1) with relative velocity u = v_i − v_{i+1} > 0:

    ε from the collision rule (:mod:`.rules`),
    v_i' = V − ε u m_{i+1}/M,  v_{i+1}' = V + ε u m_i/M   (M = m_i + m_{i+1}, V = P/M),
    T_B' = T̄_B + (1 − ε²) E_tr / (2 N_mod) for both     (eq. 3.5).

The velocity update conserves momentum for unequal masses; the thesis' form
(3.6)–(3.8) with (1 + ε)/2 does so only for equal masses and is what this
reduces to at γ = 1.

Only the two pairs next to a collision change their next collision time, so
the times sit in a tournament tree (:mod:`.queue`) and positions are
advanced lazily: O(log N) per collision instead of the thesis' O(N) scan
(:func:`run_events_scan` keeps that one as the benchmark's baseline).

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

from .queue import EventQueue, tree_build, tree_top, tree_update_range
from .rules import APPROXIMATE, CONSTANT, CollisionRules, approximate_rule, exact_rule

__all__ = [
    "COLLAPSE",
    "COLLISION_LIMIT",
    "PRECISION_LIMIT",
    "RUNNING",
    "Progress",
    "Ring",
    "gaps_at",
    "init_queue",
    "run_events",
    "run_events_scan",
    "to_gaps",
    "to_positions",
]

RUNNING, COLLAPSE, COLLISION_LIMIT, PRECISION_LIMIT = 0, 1, 2, 3


# Columns of the state array: one row (one cache line) per particle.
X, LAST, V, BATH = 0, 1, 2, 3


class Ring(NamedTuple):
    """The gas: N rods on a ring of length N."""

    #: One row per particle: position at its last collision, time of that collision,
    #: velocity, bath temperature (columns X, LAST, V, BATH).
    state: np.ndarray
    #: Masses Γ₁ (even particles, the shorter rods) and Γ₂ (odd ones).
    masses: np.ndarray
    length: float
    #: N_mod, vibrational modes per rod (eq. 3.5).
    n_modes: int
    #: 1/τ of the bath damping (ch. 3.5.2); 0 for none.
    damping_rate: float
    #: Weight w of the pair's mean bath temperature in each rod's new one: 1 is eq. (3.5),
    #: which sets both to the mean; 0 keeps each rod's own (each gets half the energy).
    bath_mixing: float = 1.0


class Progress(NamedTuple):
    """The event loop's clock and counters, updated in place, and its limits."""

    #: [current time, time of the last collapse check].
    clock: np.ndarray
    #: [collisions, table fallbacks, collisions at the last collapse check, approaching
    #: pairs found out of order since then (round-off)].
    counters: np.ndarray
    #: Collisions per bin of log10 β (length 0: not recorded).
    beta_histogram: np.ndarray
    histogram_lo: float
    histogram_inv_width: float
    #: Collisions between two collapse checks.
    collapse_window: int
    #: Stop with COLLISION_LIMIT after this many collisions.
    max_collisions: int


@numba.njit(cache=True, nogil=True, inline="always")
def _pair_time(i, n, length, state, now, gaps):
    """Collision time of the pair (i, i+1 mod n) seen from ``now`` (inf if separating),
    and whether the pair, approaching, was found out of order.

    Exact arithmetic never puts approaching particles out of order, nor (but for
    simultaneous collisions, of measure zero) at zero distance; rounding of positions near
    a float spacing does both. Such a gap counts as zero (the collision is now), and the
    event loop counts these as a loss of precision. With ``gaps`` the state holds gaps,
    not positions (:func:`to_gaps`), and only a negative gap is round-off.
    """
    j = i + 1 if i + 1 < n else 0
    rel = state[i, V] - state[j, V]
    if rel <= 0.0:
        return np.inf, False
    if gaps:
        gap = state[i, X] - rel * (now - max(state[i, LAST], state[j, LAST]))
    else:
        xi = state[i, X] + state[i, V] * (now - state[i, LAST])
        xj = state[j, X] + state[j, V] * (now - state[j, LAST])
        if j == 0:
            xj += length
        gap = xj - xi
    # Positions: a zero gap is round-off too. Gaps: a zero gap of an approaching pair also
    # arises once collisions come faster than the float spacing of the time (the pair
    # has not moved since its last collision): a diverging rate, which is the collapse.
    if gap < 0.0 or (gap == 0.0 and not gaps):
        return now, True
    return now + gap / rel, False


@numba.njit(cache=True, nogil=True)
def _init_queue(state, length, now, times, tree, size, gaps):
    n = state.shape[0]
    for i in range(n):
        times[size + i] = _pair_time(i, n, length, state, now, gaps)[0]
    tree_build(times, tree, size, n)


def init_queue(ring: Ring, queue: EventQueue, now: float = 0.0, *, gaps: bool = False) -> None:
    """Fill ``queue`` with every pair's next collision time seen from ``now``; ``gaps``:
    the state holds gaps (:func:`to_gaps`)."""
    _init_queue(ring.state, ring.length, now, queue.times, queue.tree, queue.size, bool(gaps))


def gaps_at(ring: Ring, now: float, *, gaps: bool = False) -> np.ndarray:
    """Every gap (i, i + 1 mod N) at ``now``, the last across the ring; ``gaps``: the state
    holds gaps (:func:`to_gaps`), each at the later of its two particles' last collisions."""
    x, last, v = ring.state[:, X], ring.state[:, LAST], ring.state[:, V]
    if gaps:
        return x - (v - np.roll(v, -1)) * (now - np.maximum(last, np.roll(last, -1)))
    positions = x + v * (now - last)
    return np.diff(np.r_[positions, positions[0] + ring.length])


def _clocks_to(ring: Ring, now: float) -> None:
    """Baths decayed to ``now`` and every particle's clock set to it."""
    state = ring.state
    state[:, BATH] *= np.exp(-ring.damping_rate * (now - state[:, LAST]))
    state[:, LAST] = now


def to_gaps(ring: Ring, now: float) -> None:
    """Hold gaps instead of positions, in place: column X becomes the gap from each
    particle to its right neighbour (across the ring for the last), at the later of the
    two particles' last collisions.

    Positions near x carry an absolute rounding of ~1e-16 x, so gaps far below the float
    spacing of the positions cannot be told from zero; a gap carries a rounding
    relative to itself, and translations do not enter at all. Run with ``gaps=True``
    (:func:`init_queue`, :func:`run_events`) and back with :func:`to_positions`.
    """
    g = gaps_at(ring, now)
    _clocks_to(ring, now)
    ring.state[:, X] = g


def to_positions(ring: Ring, now: float, origin: float = 0.0) -> None:
    """Undo :func:`to_gaps` at ``now``, in place, with particle 0 at ``origin``."""
    g = gaps_at(ring, now, gaps=True)
    _clocks_to(ring, now)
    ring.state[:, X] = origin + np.r_[0.0, np.cumsum(g[:-1])]


@numba.njit(cache=True, nogil=True, inline="always")
def _collide(i, tc, state, masses, n_modes, damping_rate, bath_mixing, rule, epsilon, table,
             exact, beta_hist, hist_lo, hist_inv_width, gaps):  # fmt: skip
    """Advance the pair (i, i+1) to time tc and apply one collision. Returns used_table.

    Even particles are the shorter rods (mass masses[0]), odd ones the longer. The
    ring's fields come unpacked: the caller's loop unpacks them once (reading an
    array out of a tuple costs a reference count each time). With ``gaps``, the two
    neighbouring gaps are brought to tc (their rates of change are about to change)
    and the pair's own gap is 0; the rule is the same.
    """
    n = state.shape[0]
    j = i + 1 if i + 1 < n else 0
    if gaps:
        left = i - 1 if i > 0 else n - 1
        right = j + 1 if j + 1 < n else 0
        state[left, X] -= (state[left, V] - state[i, V]) * (
            tc - max(state[left, LAST], state[i, LAST]))  # fmt: skip
        if j != left:  # a ring of two has one neighbouring gap
            state[j, X] -= (state[j, V] - state[right, V]) * (
                tc - max(state[j, LAST], state[right, LAST]))  # fmt: skip
        state[i, X] = 0.0
    else:
        state[i, X] += state[i, V] * (tc - state[i, LAST])
        state[j, X] += state[j, V] * (tc - state[j, LAST])
    dt = tc - state[i, LAST]
    state[i, LAST] = tc
    if damping_rate > 0.0:
        state[i, BATH] *= math.exp(-damping_rate * dt)
    dt = tc - state[j, LAST]
    state[j, LAST] = tc
    if damping_rate > 0.0:
        state[j, BATH] *= math.exp(-damping_rate * dt)
    m_i = masses[i & 1]
    m_j = masses[j & 1]
    u = state[i, V] - state[j, V]
    big_m = m_i + m_j
    e_tr = 0.5 * (m_i * m_j / big_m) * u * u
    if i & 1 == 0:
        t_short, t_long = state[i, BATH], state[j, BATH]
    else:
        t_short, t_long = state[j, BATH], state[i, BATH]
    if rule == CONSTANT:
        eps, beta, used = epsilon, np.inf, True
    elif rule == APPROXIMATE:
        eps, beta, used = approximate_rule(e_tr, t_short, t_long, table)
    else:
        eps, beta, used = exact_rule(e_tr, t_short, t_long, exact)
    if beta_hist.shape[0] > 0 and beta < np.inf:
        b = int((math.log10(beta) - hist_lo) * hist_inv_width) if beta > 0.0 else 0
        b = min(max(b, 0), beta_hist.shape[0] - 1)
        beta_hist[b] += 1
    velocity_cm = (m_i * state[i, V] + m_j * state[j, V]) / big_m
    state[i, V] = velocity_cm - eps * u * m_j / big_m
    state[j, V] = velocity_cm + eps * u * m_i / big_m
    # Each bath receives half the translational energy lost, (1 − ε²) E_tr / (2 N_mod)
    share = (1.0 - eps * eps) * e_tr / (2.0 * n_modes)
    if bath_mixing == 1.0:  # eq. (3.5): both baths at the pair's mean
        new_bath = 0.5 * (state[i, BATH] + state[j, BATH]) + share
        state[i, BATH] = new_bath
        state[j, BATH] = new_bath
    else:
        pull = 0.5 * bath_mixing * (state[j, BATH] - state[i, BATH])
        state[i, BATH] += pull + share
        state[j, BATH] += share - pull
    return used


@numba.njit(cache=True, nogil=True, inline="always")
def _event_loop(ring, queue, rule, rules, progress, t_stop, gaps):
    """Process collisions up to time ``t_stop`` (tournament-tree algorithm).

    Every ``progress.collapse_window`` collisions the time advanced is compared
    with the time: if it is below 1e-12 of it, the collision rate has diverged: an
    inelastic collapse (ch. 3.2.2), or PRECISION_LIMIT if more than 1 % of those
    collisions met approaching pairs that round-off had put at zero distance or out of
    order. Returns the status.
    """
    state, masses, length = ring.state, ring.masses, ring.length
    n_modes, damping_rate, bath_mixing = ring.n_modes, ring.damping_rate, ring.bath_mixing
    epsilon, table, exact = rules
    times, tree, size = queue.times, queue.tree, queue.size
    clock, counters = progress.clock, progress.counters
    beta_hist = progress.beta_histogram
    hist_lo, hist_inv_width = progress.histogram_lo, progress.histogram_inv_width
    collapse_window, max_collisions = progress.collapse_window, progress.max_collisions
    n = state.shape[0]
    while True:
        pair = tree_top(tree)
        tc = times[1]
        if tc > t_stop or tc == np.inf:  # every pair separating: nothing left to happen
            return RUNNING
        if counters[0] >= max_collisions:
            return COLLISION_LIMIT
        used = _collide(pair, tc, state, masses, n_modes, damping_rate, bath_mixing, rule,
                        epsilon, table, exact, beta_hist, hist_lo, hist_inv_width,
                        gaps)  # fmt: skip
        if not used:
            counters[1] += 1
        clock[0] = tc
        left = pair - 1 if pair > 0 else n - 1
        right = pair + 1 if pair + 1 < n else 0
        t_pair, lost_pair = _pair_time(pair, n, length, state, tc, gaps)
        t_left, lost_left = _pair_time(left, n, length, state, tc, gaps)
        t_right, lost_right = _pair_time(right, n, length, state, tc, gaps)
        times[size + pair] = t_pair
        times[size + left] = t_left
        times[size + right] = t_right
        counters[3] += lost_pair + lost_left + lost_right
        if 0 < pair < n - 1:
            tree_update_range(times, tree, size, left, right)
        else:  # the three leaves wrap around the ring: two runs
            tree_update_range(times, tree, size, 0, 1 if pair == 0 else 0)
            tree_update_range(times, tree, size, n - 2 if pair == n - 1 else n - 1, n - 1)
        counters[0] += 1
        if counters[0] - counters[2] >= collapse_window:
            if tc - clock[1] <= 1e-12 * max(1.0, tc):
                # A diverging collision rate; from round-off if approaching pairs were
                # found out of order in more than 1 % of the window's collisions.
                if counters[3] > 0.01 * (counters[0] - counters[2]):
                    return PRECISION_LIMIT
                return COLLAPSE
            counters[2] = counters[0]
            counters[3] = 0
            clock[1] = tc


# One compiled loop per rule: the rule is a constant inside each, so the compiler drops the
# other rules' code, which otherwise costs most of the time of a collision. The
# representation is an argument: its branches are a few operations.
@numba.njit(cache=True, nogil=True)
def _run_constant(ring, queue, rules, progress, t_stop, gaps):
    return _event_loop(ring, queue, 0, rules, progress, t_stop, gaps)


@numba.njit(cache=True, nogil=True)
def _run_approximate(ring, queue, rules, progress, t_stop, gaps):
    return _event_loop(ring, queue, 1, rules, progress, t_stop, gaps)


@numba.njit(cache=True, nogil=True)
def _run_exact(ring, queue, rules, progress, t_stop, gaps):
    return _event_loop(ring, queue, 2, rules, progress, t_stop, gaps)


_LOOPS = (_run_constant, _run_approximate, _run_exact)  # indexed by rules.RULES


def run_events(ring: Ring, queue: EventQueue, rule: int, rules: CollisionRules,
               progress: Progress, t_stop: float, *, gaps: bool = False) -> int:  # fmt: skip
    """Process collisions up to ``t_stop`` with rule ``rule`` (``rules.RULES``).

    Updates ``ring.state``, ``queue`` and ``progress`` in place and returns the
    status: RUNNING (``t_stop`` reached, or nothing left to happen), COLLAPSE,
    COLLISION_LIMIT or PRECISION_LIMIT. ``gaps``: the state holds gaps
    (:func:`to_gaps`; the queue filled with ``gaps=True``).
    """
    if queue.size < ring.state.shape[0] or queue.times.shape != (2 * queue.size,):
        raise ValueError("queue must come from queue.tree_arrays(n_particles)")
    return _LOOPS[rule](ring, queue, rules, progress, float(t_stop), bool(gaps))


@numba.njit(cache=True, nogil=True)
def _scan(ring, rule, rules, progress, t_stop):
    state, masses, length = ring.state, ring.masses, ring.length
    epsilon, table, exact = rules
    clock, counters = progress.clock, progress.counters
    n = state.shape[0]
    no_hist = np.zeros(0, dtype=np.int64)
    while counters[0] < progress.max_collisions:
        now = clock[0]
        best, best_t = -1, np.inf
        for i in range(n):
            t = _pair_time(i, n, length, state, now, False)[0]
            if t < best_t:
                best, best_t = i, t
        if best < 0 or best_t > t_stop:
            return RUNNING
        _collide(best, best_t, state, masses, ring.n_modes, 0.0, ring.bath_mixing, rule, epsilon,
                 table, exact, no_hist, 0.0, 0.0, False)  # fmt: skip
        clock[0] = best_t
        counters[0] += 1
    return COLLISION_LIMIT


def run_events_scan(ring: Ring, rule: int, rules: CollisionRules, progress: Progress,
                    t_stop: float) -> int:  # fmt: skip
    """The thesis' algorithm (ch. 3.2.1): scan all pairs for the next collision, O(N) each.

    Kept as the baseline of ``benchmarks/``; no damping, no collapse check.
    """
    return _scan(ring._replace(damping_rate=0.0), rule, rules, progress, float(t_stop))
