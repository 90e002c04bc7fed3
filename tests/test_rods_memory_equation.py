"""The memory-equation solver (eq. 2.18): exact properties of ch. 2.2 and a numpy reference."""

from fractions import Fraction

import numpy as np
import pytest
from scipy import stats

from restitution.rods import grid_spec, parse_gamma, sample_exact, solve_from_noise
from restitution.rods.bridges import bridge_covariance, periodic_bridge, periodic_bridge_reference
from restitution.rods.memory_equation_reference import solve_reference


def _noise(gamma, resolution, n, seed):
    grid = grid_spec(gamma, resolution)
    rng = np.random.default_rng(seed)
    return (rng.standard_normal((n, grid.n_short)), rng.standard_normal((n, grid.n_long)),
            rng.random(n))  # fmt: skip


@pytest.mark.parametrize(
    ("gamma", "beta", "beta_long", "resolution"),
    [("4/5", 1.0, None, 40), ("1/2", 0.3, None, 20), ("2/3", 5.0, 0.5, 60), ("3/7", 20.0, None, 21),
     ("1", 2.0, None, 10)],
)  # fmt: skip
def test_kernel_matches_numpy_reference(gamma, beta, beta_long, resolution):
    z_short, z_long, u = _noise(gamma, resolution, 12, seed=3)
    fast = solve_from_noise(gamma, beta, z_short, z_long, u, resolution=resolution,
                            beta_long=beta_long)  # fmt: skip
    slow = [solve_reference(gamma, beta, z_short[i], z_long[i], u[i], resolution=resolution,
                            beta_long=beta_long) for i in range(u.size)]  # fmt: skip
    np.testing.assert_allclose(fast, slow, rtol=0, atol=1e-12)
    assert np.ptp(fast) > 0.01 or gamma == "1"  # the noise really changes ε


def test_bridge_kernel_matches_reference_and_covariance():
    rng = np.random.default_rng(0)
    z = rng.standard_normal(50)
    out = np.empty(50)
    periodic_bridge(z, 0.3, out)
    np.testing.assert_allclose(out, periodic_bridge_reference(z, 0.3), atol=1e-13)
    # Covariance of increments against eq. (2.21): Var[q(τ) − q(0)] = 2 (C(0) − C(τ)).
    period, beta, n, samples = 1.8, 0.5, 36, 40000
    step = period / n
    z = rng.standard_normal((samples, n))
    q = np.cumsum(np.sqrt(step / (2 * beta)) * (z - z.mean(axis=1, keepdims=True)), axis=1)
    lag = np.arange(1, n)
    measured = (q[:, :-1] ** 2).mean(axis=0)  # q at τ = lag·step relative to q(0) = 0
    expected = 2 * (
        bridge_covariance(0.0, period, beta) - bridge_covariance(lag * step, period, beta)
    )
    np.testing.assert_allclose(measured, expected, rtol=0.05)  # 5 % ≫ sampling error 1.4 %


@pytest.mark.parametrize("gamma", ["4/5", "1/2", "2/3", "3/7", "5/8"])
def test_cold_baths_give_gamma(gamma):
    """q ≡ 0: the deterministic collision, ε = γ (sec. 2.2.2)."""
    ratio = parse_gamma(gamma)
    z_short, z_long, u = _noise(gamma, ratio.p * ratio.s * 3, 5, seed=1)
    eps = solve_from_noise(gamma, np.inf, z_short, z_long, u, resolution=ratio.p * ratio.s * 3)
    np.testing.assert_allclose(eps, ratio.gamma, rtol=0, atol=1e-12)
    assert np.all(sample_exact(gamma, np.inf, 4, seed=0) == ratio.gamma)


@pytest.mark.parametrize("beta", [0.01, 1.0, 100.0])
def test_equal_rods_always_elastic(beta):
    """γ = 1: p_β(ε) = δ(ε − 1) for every β (eq. 2.38), exactly."""
    eps = sample_exact("1", beta, 500, seed=4, resolution=100)
    assert np.all(eps == 1.0)


@pytest.mark.parametrize(
    ("gamma", "beta"), [("4/5", 0.05), ("4/5", 3.0), ("1/2", 0.02), ("2/3", 1.0)]
)
def test_bounds(gamma, beta):
    """ξ ≤ ε ≤ 1/ξ, ξ = 1/(p + s − 1) (eqs. 2.32–2.35), for every sample."""
    ratio = parse_gamma(gamma)
    eps = sample_exact(gamma, beta, 3000, seed=5, resolution=ratio.p * ratio.s * 20)
    assert eps.min() >= ratio.xi - 1e-12
    assert eps.max() <= 1 / ratio.xi + 1e-12
    # At β ≤ 3 the distribution is wide (guards against a solver that returns γ).
    assert eps.max() - eps.min() > 0.1


def test_low_temperature_limit():
    """β → ∞: ε → γ (eq. 2.41); the spread shrinks like 1/√β."""
    spreads = []
    for beta in (1e2, 1e4):
        eps = sample_exact("4/5", beta, 400, seed=6, resolution=2000)
        assert abs(np.median(eps) - 0.8) < 5 / np.sqrt(beta)
        spreads.append(eps.std())
    assert spreads[1] < spreads[0] / 5  # √100 = 10 expected


def test_high_temperature_limit_uniform():
    """β → 0: ε is uniform on [ξ, 1/ξ] (App. A.4). KS test at β = 1e-5, 1000 samples.

    The limit needs (p + s)² β ≪ 1: at β = 1e-3 (and still at 1e-4, near 1/ξ) the
    γ = 4/5 distribution is measurably non-uniform at every resolution (docs/findings.md).
    The grid also leaves an atom at ε = 1/ξ (starts at the grid maximum, zero
    plateau) of mass ∝ √(Δτ/β), which takes its weight from just below 1/ξ; so the
    KS test is on ε < 1/ξ − 1, and the atom is bounded here and shown to shrink below.
    """
    xi = 1 / 8
    eps = sample_exact("4/5", 1e-5, 1000, seed=8, resolution=100000)
    body = eps[eps < 1 / xi - 1]
    assert body.size > 0.75 * eps.size  # (7 − ξ)/(8 − ξ) = 0.87 of a uniform law
    assert stats.kstest(body, stats.uniform(loc=xi, scale=1 / xi - 1 - xi).cdf).pvalue > 1e-3
    assert np.mean(eps > 1 / xi - 1e-9) < 0.1


def test_high_temperature_limit_uniform_default_resolution():
    """The stability test at small β: at β = 1e-3, 4000 samples from
    ``sample_exact(..., resolution=None)`` pass a KS test against the uniform law on
    [ξ, 1/ξ] (p > 1e-3), for γ = 1/2 (p + s = 3, where App. A.4's limit is reached).

    The default grid (Δτ = β/1600, r = 1.6e6, ~1 s here) keeps the atom at ε = 1/ξ
    below 1 % (0.8 % for this seed; KS 0.016, p = 0.27); the old default, Δτ = β/10,
    left 7 % there and failed (KS 0.072).
    """
    eps = sample_exact("1/2", 1e-3, 4000, seed=21)
    assert stats.kstest(eps, stats.uniform(loc=0.5, scale=1.5).cdf).pvalue > 1e-3
    assert np.mean(eps > 2 - 1e-9) < 0.01


def test_high_temperature_limit_is_slow_for_four_fifths():
    """For γ = 4/5 the law of (2.18) at β = 1e-3 is still far from uniform, at any grid:
    the KS distance to the uniform law is ≈ 0.16 at the default (r = 1.6e6) and at four
    times that, with hardly any atom: physics, not discretisation (docs/findings.md). The mean
    approaches the uniform law's (ξ + 1/ξ)/2 = 4.06 from below as β falls."""
    uniform = stats.uniform(loc=1 / 8, scale=8 - 1 / 8).cdf
    default = sample_exact("4/5", 1e-3, 1500, seed=22)
    finer = sample_exact("4/5", 1e-3, 1500, seed=22, resolution=4 * 1_600_000)
    for eps in (default, finer):
        assert stats.kstest(eps, uniform).statistic > 0.1  # p < 1e-13 at n = 1500
        assert np.mean(eps > 8 - 1e-9) < 0.01
    assert abs(default.mean() - finer.mean()) < 0.15  # standard error ≈ 0.05 each
    assert default.mean() < 4.06 - 0.4  # measured 3.31 ± 0.03 (4000 samples)


def test_default_resolution_bounds_the_grid_atom():
    """Δτ = β/1600 below β = 4/3: the atom at ε = 1/ξ, ≈ 0.2 √(Δτ/β) = 0.5 % (measured
    0.43 %), stays below 1 % where the noise is large (γ = 1/2, β = 0.01; 10⁴ samples,
    counting error 0.07 %)."""
    from restitution.rods import default_resolution

    assert default_resolution("1/2", 0.01) == 160_000
    assert default_resolution("4/5", 1.0) == 1600
    assert default_resolution("4/5", 10.0) == 1200
    eps = sample_exact("1/2", 0.01, 10_000, seed=23)
    assert np.mean(eps > 2 - 1e-9) < 0.01


def test_low_beta_grid_atom_shrinks_with_resolution():
    """The atom at ε = 1/ξ is a grid artefact: its mass falls like √(Δτ/β)."""
    coarse = sample_exact("1/2", 1e-3, 2000, seed=11, resolution=2000)
    fine = sample_exact("1/2", 1e-3, 2000, seed=11, resolution=32000)
    atom_coarse, atom_fine = np.mean(coarse > 2 - 1e-9), np.mean(fine > 2 - 1e-9)
    assert atom_coarse > 0.1  # ≈ 0.2 √(Δτ/β) = 0.14 at Δτ/β = 0.5
    assert atom_fine < 0.5 * atom_coarse  # √16 = 4 expected; counting error ~15 %


def test_detailed_balance():
    """p_β(ε) e^{−β} = p_{ε²β}(1/ε) e^{−ε²β} (eq. 2.26), from histograms at pairs (β, ε²β).

    In terms of distribution functions on small intervals: for ε in a bin [a, b] at β,
    the reverse process at β' = ε²β lands in [1/b, 1/a]. With β' fixed per ε we use a
    narrow bin around ε₀ and compare P_β(ε ∈ bin) e^{−β} with
    P_{β'}(1/ε ∈ bin) e^{−β'} · (Jacobian of ε → 1/ε, ε₀²).
    """
    rng_seed = 9
    beta, eps0, half = 2.0, 1.25, 0.05
    beta_rev = eps0**2 * beta
    fwd = sample_exact("4/5", beta, 200000, seed=rng_seed, resolution=400)
    rev = sample_exact("4/5", beta_rev, 200000, seed=rng_seed + 1, resolution=400)
    p_fwd = np.mean(np.abs(fwd - eps0) < half) / (2 * half)
    lo, hi = 1 / (eps0 + half), 1 / (eps0 - half)
    p_rev = np.mean((rev > lo) & (rev < hi)) / (hi - lo)
    lhs = p_fwd * np.exp(-beta)
    rhs = p_rev * np.exp(-beta_rev)
    # Relative sampling error of each side ≈ 1/√count ≈ 1.5 %; bins of width 0.1 add
    # O(half²) curvature error. Tolerance 8 %.
    assert lhs == pytest.approx(rhs, rel=0.08)


def test_resolution_convergence():
    """⟨ε⟩ and the histogram change by less than their statistical error when the default
    resolution is doubled (β = 1, 20000 samples, same seed)."""
    from restitution.rods import default_resolution

    r = default_resolution("4/5", 1.0)
    a = sample_exact("4/5", 1.0, 20000, seed=10, resolution=r)
    b = sample_exact("4/5", 1.0, 20000, seed=10, resolution=2 * r)
    se = np.hypot(a.std(), b.std()) / np.sqrt(a.size)
    assert abs(a.mean() - b.mean()) < 2 * se
    edges = np.linspace(1 / 8, 3.0, 30)
    ha, _ = np.histogram(a, edges)
    hb, _ = np.histogram(b, edges)
    chi2 = np.sum((ha - hb) ** 2 / np.maximum(ha + hb, 1))
    assert stats.chi2(edges.size - 1).sf(chi2) > 1e-3


def test_reproducible_and_thread_independent():
    a = sample_exact("4/5", 1.0, 3000, seed=12, resolution=200, threads=1)
    b = sample_exact("4/5", 1.0, 3000, seed=12, resolution=200, threads=2)
    c = sample_exact("4/5", 1.0, 1000, seed=12, resolution=200)
    d = sample_exact("4/5", 1.0, 1000, seed=13, resolution=200)
    assert np.array_equal(a, b)
    assert np.array_equal(a[:1000], c)
    assert not np.array_equal(c, d)


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"gamma": "5/4"}, "gamma"),
        ({"gamma": 0.8}, "gamma"),
        ({"gamma": (0, 3)}, "gamma"),
        ({"gamma": "a/b"}, "gamma"),
        ({"beta": 0.0}, "beta"),
        ({"beta": -1.0}, "beta"),
        ({"beta": float("nan")}, "beta"),
        ({"n": 0}, "n must"),
        ({"resolution": 30}, "multiple of p"),
        ({"seed": -1}, "seed"),
    ],
)
def test_bad_input_names_the_argument(kwargs, match):
    args = {"gamma": "4/5", "beta": 1.0, "n": 3, "seed": 0} | kwargs
    with pytest.raises(ValueError, match=match):
        sample_exact(args.pop("gamma"), args.pop("beta"), args.pop("n"), **args)


def test_gamma_forms_agree():
    ref = sample_exact("4/5", 1.0, 10, seed=1, resolution=100)
    for g in (Fraction(4, 5), (4, 5), "8/10", Fraction(8, 10)):
        assert np.array_equal(sample_exact(g, 1.0, 10, seed=1, resolution=100), ref)


@pytest.mark.parametrize(
    ("gamma", "beta", "beta_long", "resolution"),
    [("4/5", 0.1, None, 400), ("4/5", 3.0, None, 400), ("4/5", 100.0, 0.5, 800),
     ("1/2", 1.0, None, 200), ("2/3", 30.0, None, 300), ("1", 1.0, None, 100)],
)  # fmt: skip
def test_refined_scheme_is_the_fine_grid_solution(gamma, beta, beta_long, resolution):
    """The two-level scheme returns, bit for bit, the plain fine-grid solution of its
    own fine path (its coarse noise with every phase cell interpolated)."""
    from restitution.rods.memory_equation import _grid, _parse, _RefinedSolver, _solve_bridges
    from restitution.rods.refinement import fill_all_phase_cells

    grid, sd_short, sd_long = _grid(*_parse(gamma, beta, beta_long), resolution)
    solver = _RefinedSolver(grid, sd_short, sd_long)
    assert solver.factor > 1
    noise = solver.draw(np.random.default_rng(17), 60)
    refined = solver.solve(noise, 60)
    z_short, z_long, u, keys = noise
    n = grid.n_window
    work = np.empty(n), np.empty(n + 1), np.empty(n + 1), np.empty(n + 1)
    for i in range(60):
        q_short = fill_all_phase_cells(z_short[i], int(keys[i]), solver.factor, sd_short, 0)
        q_long = fill_all_phase_cells(z_long[i], int(keys[i]), solver.factor, sd_long, 1)
        fine, _ = _solve_bridges(q_short, q_long, u[i], grid.step, float(grid.ratio.period), *work)
        assert refined[i] == fine, i


def test_refined_scheme_grows_its_list_of_changes():
    """A collision that overflows the work arrays' list of changes of w is solved again
    with a longer list: the same ε, bit for bit, as with room from the start."""
    from restitution.rods import refinement
    from restitution.rods.memory_equation import _grid, _parse, _RefinedSolver

    grid, sd_short, sd_long = _grid(*_parse("4/5", 30.0, None), 400)
    solver = _RefinedSolver(grid, sd_short, sd_long)
    noise = solver.draw(np.random.default_rng(5), 20)
    roomy = refinement.refined_grid(grid)
    tight = refinement.refined_grid(grid, capacity=4)
    eps, visited, _ = refinement.solve_batch(*noise, sd_short, sd_long, roomy)
    eps_tight, visited_tight, grown = refinement.solve_batch(*noise, sd_short, sd_long, tight)
    assert np.array_equal(eps, eps_tight)
    assert np.array_equal(visited, visited_tight)
    assert grown.work.change_time.shape[0] > 4  # it did overflow: w changes many times here


def test_counter_normal_is_standard_normal():
    import numba

    from restitution.rods.refinement import counter_normal

    @numba.njit
    def draw(n):
        out = np.empty(n)
        for j in range(n):
            out[j] = counter_normal(np.uint64(j) * np.uint64(0x9E3779B97F4A7C15))
        return out

    z = draw(200000)
    assert stats.kstest(z, "norm").pvalue > 1e-3
    assert abs(z.mean()) < 5 / np.sqrt(z.size)
    assert abs(z.var() - 1) < 5 * np.sqrt(2 / z.size)
    # The ziggurat's tail branch (|z| > 3.44) is exercised and right in mass.
    tail = np.mean(np.abs(z) > 3.442620)
    expected = 2 * stats.norm.sf(3.442620)
    assert abs(tail - expected) < 5 * np.sqrt(expected / z.size)
