"""The "exact" two-rod collision: the memory equation (2.18) of the thesis.

In the hard-core limit the normalised velocity gain w(τ) of two colliding rods
with length ratio γ = p/s obeys (eq. 2.18)

    w(τ) = max(0, max_{τ' ≤ τ} { τ' − τ₀ − Σ_{i=1,2} Σ_{ν≥1} w(τ' − νΓ_i) + q(τ') }),

with Γ₁ = 1 + γ, Γ₂ = 1 + 1/γ and q the bath noise (two periodic Brownian
bridges, eq. 2.21, see :mod:`restitution.rods.bridges`). The coefficient of
restitution is ε = w(τ* + p + s) − 1 (eq. 2.22, sec. 2.2.3), τ* the start of
contact.

Discretisation
--------------
On the grid of :mod:`.grid` (Δτ = 1/(p s K)) every memory shift νΓ_i lands on a
grid point, so the memory sums can be kept as running sums,
S_i(τ) = S_i(τ − Γ_i) + w(τ − Γ_i), which makes each step O(1).

Start of contact. The rods start far apart (τ₀ → ∞) with a uniformly
distributed phase, so the contact starts at the first passage of the free
approach F(τ) = τ + q(τ) through a level L that is uniform modulo the period
(F(τ + p + s) = F(τ) + p + s). On the grid, the first passage happens at a
record point j of F (a value above every earlier one), with probability
proportional to the record increment F_j − max_{i<j} F_i. We start the
collision exactly *at* that grid point (w(τ*) = 0 with zero overshoot): any
overshoot of w at the first step would be subtracted again by the memory terms
later and break, e.g., ε ≡ 1 at γ = 1 (eq. 2.38).

With this construction the discrete solution keeps every exact property of
sec. 2.2 to rounding: ε = γ for q ≡ 0, ε ≡ 1 for γ = 1, ξ ≤ ε ≤ 1/ξ.

Accuracy. The running maximum of a Brownian path sampled on a grid is biased
low by O(√(Δτ/β)); in ε these errors largely cancel (the memory terms are biased
the same way), but not entirely: the bias of ⟨ε⟩ has a part ∝ √Δτ besides the
one ∝ Δτ. As β → 0 the path rises by p + s within a time ~(p + s)²β around the
maximum of q; when the chosen start is the grid maximum itself the plateau of w
is zero and ε = 1/ξ exactly, an atom whose mass falls like √(Δτ/β). The default
grid (:func:`~.grid.default_resolution`) therefore ties Δτ to β at small β. Both
are measured in ``docs/memory-equation.md``.

Cost. :func:`sample_exact` uses by default the refined scheme of
:mod:`.refinement`: a coarse grid whose cells are split, as a tree, down to the
requested resolution only where w can change. It returns the same fine-grid
solution (bit for bit, tested) at a fraction of the work, which is what makes the
small-β default grid affordable; ``scheme="grid"`` evaluates every fine step.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import math
import numbers
import threading
from concurrent.futures import ThreadPoolExecutor

import numba
import numpy as np

from ..seeds import chunk_seed_sequences
from . import refinement
from .bridges import bridge_step_sd, free_approach, periodic_bridge
from .grid import check_beta, coarse_grid, default_resolution, grid_spec
from .ratios import parse_gamma

__all__ = [
    "collision_trajectory",
    "default_resolution",
    "grid_spec",
    "sample_exact",
    "solve_from_noise",
]

#: Normal variates per chunk of samples (bounds the memory of one chunk: 16 MiB).
_CHUNK_NORMALS = 1 << 21
_MAX_CHUNK_SAMPLES = 1024


def _check_n(n) -> int:
    if not isinstance(n, numbers.Integral) or isinstance(n, bool) or n < 1:
        raise ValueError(f"n must be an integer >= 1 (got {n!r})")
    return int(n)


# --------------------------------------------------------------------------------------
# numba kernels
# --------------------------------------------------------------------------------------


@numba.njit(cache=True, nogil=True)
def _contact_start(free, top, period, u):
    """Grid index of the first passage of a level uniform modulo the period.

    ``free`` holds F over one period; F_{j + n} = F_j + period, so everything
    before the period lies below max(F) − period and the level
    L = max(F) − period + u · period is first reached inside it. That first
    grid point is a record of F, chosen with probability proportional to its
    record increment, as the first passage of a uniform level must be.
    """
    level = (top - period) + u * period
    for j in range(free.shape[0]):
        if free[j] >= level:
            return j
    return 0  # unreachable: max(F) >= level


@numba.njit(cache=True, nogil=True)
def _solve_window(free, start, period, n_short, n_long, w, memory_short, memory_long):
    """Solve eq. (2.18) on the collision window; return ε = w(τ* + p + s) − 1.

    ``w``, ``memory_short`` and ``memory_long`` (length n + 1, n = len(free))
    receive w and the two memory sums Σ_ν w(τ − νΓ_i) at τ = τ* + k Δτ. The
    approach relative to contact is g_k = F_{start+k} − F_start (+ period on
    wrap-around), computed as (F_i − F_start) + period so that g_n = period
    exactly. The loop is split where the memory terms switch on, so that the
    hot loop has no branches but the running maximum.
    """
    n = free.shape[0]
    f0 = free[start]
    split = n - start
    for k in range(split):
        w[k] = free[start + k] - f0  # w holds g until overwritten below
    for k in range(split, n + 1):
        w[k] = (free[start + k - n] - f0) + period
    running = 0.0
    w[0] = 0.0
    memory_short[0] = 0.0
    memory_long[0] = 0.0
    first = min(n_short, n_long, n + 1)
    for k in range(1, first):
        memory_short[k] = 0.0
        memory_long[k] = 0.0
        if w[k] > running:
            running = w[k]
        w[k] = running
    second = min(n_long, n + 1)
    for k in range(first, second):
        m1 = memory_short[k - n_short] + w[k - n_short]
        memory_short[k] = m1
        memory_long[k] = 0.0
        h = w[k] - m1
        if h > running:
            running = h
        w[k] = running
    for k in range(second, n + 1):
        m1 = memory_short[k - n_short] + w[k - n_short]
        m2 = memory_long[k - n_long] + w[k - n_long]
        memory_short[k] = m1
        memory_long[k] = m2
        h = w[k] - m1 - m2
        if h > running:
            running = h
        w[k] = running
    return w[n] - 1.0


@numba.njit(cache=True, nogil=True)
def _solve_bridges(q_short, q_long, u, grid_step, period, free, w, memory_short, memory_long):
    """ε from given bridge values q₁, q₂ on the fine grid (the plain-grid solver)."""
    top = free_approach(q_short, q_long, grid_step, 1, free)
    start = _contact_start(free, top, period, u)
    eps = _solve_window(
        free, start, period, q_short.shape[0], q_long.shape[0], w, memory_short, memory_long
    )
    return eps, start


@numba.njit(cache=True, nogil=True)
def _solve_one(z_short, z_long, u, sd_short, sd_long, grid_step, period, q_short, q_long, free,
               w, memory_short, memory_long):  # fmt: skip
    periodic_bridge(z_short, sd_short, q_short)
    periodic_bridge(z_long, sd_long, q_long)
    return _solve_bridges(q_short, q_long, u, grid_step, period, free, w, memory_short,
                          memory_long)  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _solve_batch(z_short, z_long, u, sd_short, sd_long, grid_step, period, n_window, out):
    """ε for every row of the noise arrays (serial; parallelism is over chunks)."""
    n_short = z_short.shape[1]
    n_long = z_long.shape[1]
    q_short = np.empty(n_short)
    q_long = np.empty(n_long)
    free = np.empty(n_window)
    w = np.empty(n_window + 1)
    memory_short = np.empty(n_window + 1)
    memory_long = np.empty(n_window + 1)
    for r in range(out.shape[0]):
        out[r], _ = _solve_one(
            z_short[r], z_long[r], u[r], sd_short, sd_long, grid_step, period,
            q_short, q_long, free, w, memory_short, memory_long,
        )  # fmt: skip


# --------------------------------------------------------------------------------------
# public API
# --------------------------------------------------------------------------------------


def _parse(gamma, beta, beta_long):
    """Parse the physical arguments once: (LengthRatio, β, β_long)."""
    beta = check_beta(beta)
    return parse_gamma(gamma), beta, beta if beta_long is None else check_beta(beta_long)


def _grid(ratio, beta, beta_long, resolution):
    """The fine grid and the bridges' step deviations (eq. 2.21) for parsed arguments."""
    if resolution is None:
        resolution = default_resolution(ratio, min(beta, beta_long))
    grid = grid_spec(ratio, resolution)
    return grid, bridge_step_sd(grid.step, beta), bridge_step_sd(grid.step, beta_long)


def _chunk_size(grid):
    """Collisions per random stream: fixed by the grid, so results never depend on n or threads."""
    return max(1, min(_MAX_CHUNK_SAMPLES, _CHUNK_NORMALS // (grid.n_short + grid.n_long)))


def _draw_noise(rng, n, grid):
    """Standard normals for both bridges and the uniform start phase of n collisions."""
    z_short = rng.standard_normal((n, grid.n_short))
    z_long = rng.standard_normal((n, grid.n_long))
    u = rng.random(n)
    return z_short, z_long, u


def solve_from_noise(gamma, beta, z_short, z_long, u, *, resolution, beta_long=None):
    """Solve eq. (2.18) for given standard-normal noise (the kernel behind :func:`sample_exact`).

    Parameters
    ----------
    gamma : str, Fraction or (int, int)
        Length ratio p/s.
    beta : float
        β₁ = E_tr/T_B⁽¹⁾ of the shorter rod (``inf``: its bath is cold).
    z_short, z_long : numpy.ndarray, shape (n, n₁) and (n, n₂)
        Standard normals building q₁ and q₂ (n₁, n₂ = grid steps in Γ₁, Γ₂).
    u : numpy.ndarray, shape (n,)
        Uniform variates in [0, 1) choosing the phase of the start of contact.
    resolution : int
        Grid points per unit τ (a multiple of p s).
    beta_long : float, optional
        β₂ of the longer rod if its bath temperature differs (default: β).

    Returns
    -------
    numpy.ndarray, shape (n,)
        ε per collision.
    """
    grid, sd_short, sd_long = _grid(*_parse(gamma, beta, beta_long), resolution)
    z_short = np.ascontiguousarray(z_short, dtype=float)
    z_long = np.ascontiguousarray(z_long, dtype=float)
    u = np.ascontiguousarray(u, dtype=float)
    if z_short.shape[1:] != (grid.n_short,) or z_long.shape[1:] != (grid.n_long,):
        raise ValueError(
            f"noise arrays must have shapes (n, {grid.n_short}) and (n, {grid.n_long}) "
            f"for {grid} (got {z_short.shape} and {z_long.shape})"
        )
    out = np.empty(z_short.shape[0])
    _solve_batch(
        z_short, z_long, u, sd_short, sd_long, grid.step, float(grid.ratio.period),
        grid.n_window, out,
    )  # fmt: skip
    return out


def sample_exact(gamma, beta, n, *, seed, resolution=None, beta_long=None, threads=None,
                 scheme="refined"):  # fmt: skip
    """Draw coefficients of restitution by solving the memory equation.

    Solves eq. (2.18) of the thesis for ``n`` independent realisations of the
    bath noise q(τ) (two periodic Brownian bridges, eq. 2.21) and returns
    ε = w(τ* + p + s) − 1 (eq. 2.22).

    Parameters
    ----------
    gamma : str, Fraction or (int, int)
        Length ratio l₁/l₂ = p/s of the two rods, 0 < p ≤ s.
    beta : float
        E_tr / T_B, dimensionless; ``inf`` for cold baths (then ε = γ).
    n : int
        Number of collisions, ≥ 1.
    seed : int or numpy.random.SeedSequence
        Root of the random streams. Samples are drawn in fixed chunks, each
        with its own child stream, so the result does not depend on
        ``threads`` and the first m of n samples equal those of a call with n = m.
    resolution : int, optional
        Grid points per unit τ, a multiple of p s; default
        :func:`~restitution.rods.grid.default_resolution` (β-dependent). This fixes
        the accuracy: both schemes solve (2.18) on this grid.
    beta_long : float, optional
        E_tr / T_B⁽²⁾ for the longer rod when the two bath temperatures
        differ (the gas' "exact" rule); default ``beta``.
    threads : int, optional
        Worker threads (default ``numba.get_num_threads()``).
    scheme : {"refined", "grid"}
        ``"refined"`` (default) solves on a coarse grid and refines it, as a
        tree of Brownian-bridge splits down to ``resolution``, only where w
        can change (:mod:`.refinement`); it returns the fine-grid solution of
        its fine path, sample by sample, except with probability ≤ 1e-10 per
        node entered.
        ``"grid"`` evaluates every fine step (and is what
        :func:`collision_trajectory` shows). The two draw their noise
        differently, so the same seed gives different (equally distributed)
        samples.

    Returns
    -------
    numpy.ndarray, shape (n,)
        ε, each in [ξ, 1/ξ], ξ = 1/(p + s − 1) (eqs. 2.32–2.35).

    Raises
    ------
    ValueError
        For γ not a ratio p/s of positive integers with p ≤ s, β ≤ 0 or NaN,
        n < 1, a resolution that is not a multiple of p s, or an unknown scheme.
    """
    ratio, beta, beta_long = _parse(gamma, beta, beta_long)
    n = _check_n(n)
    if scheme not in _SOLVERS:
        raise ValueError(f"scheme must be one of {sorted(_SOLVERS)} (got {scheme!r})")
    if math.isinf(beta) and math.isinf(beta_long):
        # Cold baths: q ≡ 0 and the collision is deterministic, ε = γ (sec. 2.2.2).
        chunk_seed_sequences(seed, 1)  # validate the seed all the same
        return np.full(n, ratio.gamma)
    solver = _SOLVERS[scheme](*_grid(ratio, beta, beta_long, resolution))
    chunk = solver.chunk
    n_chunks = -(-n // chunk)
    children = chunk_seed_sequences(seed, n_chunks)
    out = np.empty(n)

    def run(i):
        lo, hi = i * chunk, min(n, (i + 1) * chunk)
        rng = np.random.Generator(np.random.PCG64(children[i]))
        # Always draw a full chunk so the stream of chunk i is the same for every n.
        noise = solver.draw(rng, chunk)
        out[lo:hi] = solver.solve(noise, hi - lo)

    threads = numba.get_num_threads() if threads is None else int(threads)
    if threads <= 1 or n_chunks == 1:
        for i in range(n_chunks):
            run(i)
    else:
        with ThreadPoolExecutor(max_workers=threads) as pool:
            list(pool.map(run, range(n_chunks)))
    return out


class _GridSolver:
    """Every fine step (the plain grid); noise: fine normals and the start phase."""

    def __init__(self, grid, sd_short, sd_long):
        self.grid, self.sd_short, self.sd_long = grid, sd_short, sd_long
        self.chunk = _chunk_size(grid)

    def draw(self, rng, n):
        return _draw_noise(rng, n, self.grid)

    def solve(self, noise, m):
        z_short, z_long, u = noise
        out = np.empty(m)
        _solve_batch(
            z_short[:m], z_long[:m], u[:m], self.sd_short, self.sd_long, self.grid.step,
            float(self.grid.ratio.period), self.grid.n_window, out,
        )  # fmt: skip
        return out


class _RefinedSolver:
    """Coarse grid, refined where w can change; noise: coarse normals, phase, fill keys."""

    def __init__(self, grid, sd_short, sd_long):
        self.grid, self.sd_short, self.sd_long = grid, sd_short, sd_long
        self.coarse = coarse_grid(grid)
        self.factor = grid.steps_per_slab // self.coarse.steps_per_slab
        c = self.coarse
        self.chunk = max(1, min(_MAX_CHUNK_SAMPLES, _CHUNK_NORMALS // (c.n_short + c.n_long)))
        self._local = threading.local()

    def draw(self, rng, n):
        c = self.coarse
        z_short = rng.standard_normal((n, c.n_short))
        z_long = rng.standard_normal((n, c.n_long))
        u = rng.random(n)
        keys = rng.bit_generator.random_raw(n).astype(np.uint64)
        return z_short, z_long, u, keys

    def solve(self, noise, m):
        z_short, z_long, u, keys = noise
        grid = getattr(self._local, "grid", None)  # one set of work arrays per thread
        if grid is None:
            grid = refinement.refined_grid(self.grid)
        out, _, self._local.grid = refinement.solve_batch(
            z_short[:m], z_long[:m], u[:m], keys[:m], self.sd_short, self.sd_long, grid,
        )  # fmt: skip
        return out


_SOLVERS = {"grid": _GridSolver, "refined": _RefinedSolver}


def collision_trajectory(gamma, beta, *, seed, resolution=None, beta_long=None):
    """One collision's full trajectory, for plotting (thesis Fig. 2.1).

    Parameters
    ----------
    gamma, beta, seed, resolution, beta_long
        As in :func:`sample_exact` (this is the collision that
        ``sample_exact(gamma, beta, 1, seed=seed, resolution=resolution)`` returns).

    Returns
    -------
    dict
        ``tau`` (time since first contact, over [−(p+s)/4, 5(p+s)/4]),
        ``approach`` (τ − τ₀ + q(τ): the free approach, zero at τ*),
        ``q`` (q(τ) − q(τ*)), ``w``, ``memory_short`` and ``memory_long``
        (Σ_ν w(τ − νΓ_i) for i = 1, 2; NaN after the window), ``tau_star`` (absolute start of
        contact on the noise's grid), ``epsilon``, ``resolution``.
    """
    grid, sd_short, sd_long = _grid(*_parse(gamma, beta, beta_long), resolution)
    ratio = grid.ratio
    chunk = _chunk_size(grid)
    rng = np.random.Generator(np.random.PCG64(chunk_seed_sequences(seed, 1)[0]))
    z_short, z_long, u = _draw_noise(rng, chunk, grid)
    n = grid.n_window
    q_short, q_long, free = np.empty(grid.n_short), np.empty(grid.n_long), np.empty(n)
    w, m_short, m_long = np.empty(n + 1), np.empty(n + 1), np.empty(n + 1)
    eps, start = _solve_one(
        z_short[0], z_long[0], u[0], sd_short, sd_long,
        grid.step, float(ratio.period), q_short, q_long, free, w, m_short, m_long,
    )  # fmt: skip
    # Extend to a quarter period before and after the window: before contact
    # w = 0; after p + s, w is constant (maximum collision time, sec. 2.2.3).
    pad = n // 4
    k = np.arange(-pad, n + pad + 1)
    idx = start + k
    wraps, phase = np.divmod(idx, n)
    approach = (free[phase] - free[start]) + wraps * ratio.period
    tau = k * grid.step
    inside = np.clip(k, 0, n)
    before, after = k < 0, k > n
    w_full = np.where(before, 0.0, w[inside])
    # The memory sums keep growing after the window but no longer matter; not computed.
    ms_full = np.where(before, 0.0, np.where(after, np.nan, m_short[inside]))
    ml_full = np.where(before, 0.0, np.where(after, np.nan, m_long[inside]))
    return {
        "tau": tau,
        "approach": approach,
        "q": approach - tau,
        "w": w_full,
        "memory_short": ms_full,
        "memory_long": ml_full,
        "tau_star": start * grid.step,
        "epsilon": eps,
        "resolution": grid.resolution,
    }
