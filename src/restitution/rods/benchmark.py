"""Cost against accuracy of the memory-equation solver (thesis eq. 2.18).

Both schemes solve (2.18) on the same fine grid: the refined one returns the
plain grid's solution of its fine path bit for bit (tested), so one bias per
resolution serves both, and each gets its own cost.

The discretisation bias of ⟨ε⟩ is tiny compared with the spread of ε, so it is
measured with common random numbers: each collision's noise is drawn once at
the reference resolution and aggregated to every coarser grid (the coarse
increments of a Brownian path are sums of its fine increments), with the same
start phase. The paired differences ε_r − ε_ref then have a small variance and
resolve biases far below the statistical error of ⟨ε⟩ itself.

The reference has a bias of its own, and it is not small: the bias of the grid
solution is not ∝ Δτ but has a √Δτ part as well (the sub-grid maxima of h
that the memory terms do not cancel), so :func:`extrapolate_bias` fits

    ⟨ε⟩_r − ⟨ε⟩_ref = a (r^−½ − r_ref^−½) + b (r^−1 − r_ref^−1)

to the paired differences and reports a r^−½ + b r^−1, the bias against the
continuum, with its standard error.
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr
from scipy import stats

from .analytic import keywords
from .memory_equation import _draw_noise, grid_spec, sample_exact, solve_from_noise
from .ratios import parse_gamma

__all__ = [
    "aggregate_noise",
    "benchmark_exact",
    "benchmark_samplers",
    "benchmark_small_beta",
    "extrapolate_bias",
    "resolution_at_target",
]

#: The accuracy target for ⟨ε⟩ (the benchmark marks where it is reached).
TARGET_BIAS = 1e-3
#: Coarser grids are left out of the extrapolation (higher orders of Δτ matter there).
FIT_MIN_RESOLUTION = 200


def aggregate_noise(z, factor):
    """Normals of a grid ``factor`` times coarser: sums of ``factor`` fine ones / √factor."""
    n, m = z.shape
    if m % factor:
        raise ValueError(f"cannot aggregate {m} steps by {factor}")
    return z.reshape(n, m // factor, factor).sum(axis=2) / np.sqrt(factor)


def extrapolate_bias(resolutions, bias, stderr, reference_resolution, covariance=None):
    """Bias against the continuum from paired differences to a finite reference grid.

    Generalised least squares of ``bias`` (⟨ε⟩_r − ⟨ε⟩_ref) on
    a (r^−½ − r_ref^−½) + b (r^−1 − r_ref^−1), the two leading orders of the grid
    error.

    Parameters
    ----------
    resolutions, bias, stderr : array_like, shape (n,)
        Grid points per unit τ, paired differences to the reference and their
        standard errors.
    reference_resolution : int
    covariance : array_like, shape (n, n), optional
        Covariance of ``bias`` (the differences share the reference's samples
        and one path, so they are correlated); default diagonal, ``stderr``².

    Returns
    -------
    dict
        ``a``, ``b`` and their covariance ``cov`` (2 × 2), ``chi2`` and ``dof``,
        ``continuum`` = a r^−½ + b r^−1 at each resolution with ``continuum_stderr``,
        and ``reference`` (the reference's own bias) with ``reference_stderr``.
        All NaN if fewer than three resolutions with finite, positive errors.
    """
    r = np.asarray(resolutions, dtype=float)
    y = np.asarray(bias, dtype=float)
    e = np.asarray(stderr, dtype=float)
    r_ref = float(reference_resolution)
    design = np.stack([r**-0.5 - r_ref**-0.5, 1.0 / r - 1.0 / r_ref], axis=1)
    basis = np.stack([r**-0.5, 1.0 / r], axis=1)
    ok = np.isfinite(y) & np.isfinite(e) & (e > 0)
    nan = np.full(r.shape, np.nan)
    if ok.sum() < 3:
        return {"a": np.nan, "b": np.nan, "cov": np.full((2, 2), np.nan), "chi2": np.nan,
                "dof": 0, "continuum": nan, "continuum_stderr": nan, "reference": np.nan,
                "reference_stderr": np.nan}  # fmt: skip
    if covariance is None:
        weight = np.diag(1.0 / e[ok] ** 2)
    else:
        weight = np.linalg.inv(np.asarray(covariance, dtype=float)[np.ix_(ok, ok)])
    x = design[ok]
    cov = np.linalg.inv(x.T @ weight @ x)
    coef = cov @ (x.T @ weight @ y[ok])
    residual = x @ coef - y[ok]
    ref_basis = np.array([r_ref**-0.5, 1.0 / r_ref])
    return {
        "a": float(coef[0]),
        "b": float(coef[1]),
        "cov": cov,
        "chi2": float(residual @ weight @ residual),
        "dof": int(ok.sum() - 2),
        "continuum": basis @ coef,
        "continuum_stderr": np.sqrt(np.einsum("ij,jk,ik->i", basis, cov, basis)),
        "reference": float(ref_basis @ coef),
        "reference_stderr": float(np.sqrt(ref_basis @ cov @ ref_basis)),
    }


def resolution_at_target(resolutions, bias, stderr, target=TARGET_BIAS):
    """Smallest resolution whose |bias| + 2 σ stays below ``target`` there and on every finer grid.

    Returns the index into ``resolutions`` (sorted ascending), or −1 if none.
    """
    bound = np.abs(np.asarray(bias, dtype=float)) + 2.0 * np.asarray(stderr, dtype=float)
    bad = np.flatnonzero(~(bound < target))  # NaN (not measurable) counts as missed
    first = bad[-1] + 1 if bad.size else 0
    return int(first) if first < bound.size else -1


def _throughput(gamma, beta, resolution, *, seed, scheme, min_seconds=0.3, min_samples=64,
                repeats=3):  # fmt: skip
    """Samples per second on one thread (noise generation included), after a warm-up.

    The best of ``repeats`` timed runs of at least ``min_seconds`` each: single
    timings on a shared machine scatter, always towards slower.
    """
    kwargs = {"seed": seed, "resolution": resolution, "threads": 1, "scheme": scheme}
    sample_exact(gamma, beta, 4, **kwargs)  # compile / warm up
    n = min_samples
    while True:
        t0 = time.perf_counter()
        sample_exact(gamma, beta, n, **kwargs)
        elapsed = time.perf_counter() - t0
        if elapsed >= min_seconds or n >= 1 << 20:
            break
        n *= 2
    for _ in range(repeats - 1):
        t0 = time.perf_counter()
        sample_exact(gamma, beta, n, **kwargs)
        elapsed = min(elapsed, time.perf_counter() - t0)
    return n / elapsed


def benchmark_exact(gamma, betas, resolutions, *, samples, reference_resolution, seeds,
                    target_bias=TARGET_BIAS, fit_min_resolution=FIT_MIN_RESOLUTION, chunk=100,
                    log=None):  # fmt: skip
    """Bias of ⟨ε⟩ and ⟨ε²⟩ against a fine reference, and samples/s per core, per (β, resolution).

    Parameters
    ----------
    gamma : str, Fraction or (int, int)
        Length ratio p/s.
    betas : sequence of float
        β values.
    resolutions : sequence of int
        Grid points per unit τ; each must divide ``reference_resolution``.
    samples : int
        Paired collisions per β.
    reference_resolution : int
        The fine grid the errors are measured against.
    seeds : sequence of int or SeedSequence
        One per β.
    target_bias : float
        |bias ⟨ε⟩| to reach: ``resolution_at_target`` is the
        coarsest grid whose continuum bias (+ 2σ) stays below it there and on
        every finer grid benchmarked.
    fit_min_resolution : int
        Grids at least this fine enter :func:`extrapolate_bias`.

    Returns
    -------
    xarray.Dataset
        ``bias_mean_epsilon(beta, resolution)`` (against the reference) with its
        standard error, ``bias_mean_epsilon_sq``, the continuum bias
        ``continuum_bias_mean_epsilon`` and its fit, ``samples_per_second`` (both
        schemes), the reference moments, and ``resolution_at_target`` with the
        refined scheme's ``samples_per_second_at_target``.
    """
    ratio = parse_gamma(gamma)
    betas = np.asarray(betas, dtype=float)
    resolutions = np.sort(np.asarray(resolutions, dtype=np.int64))
    ref_grid = grid_spec(ratio, int(reference_resolution))
    shape = (betas.size, resolutions.size)
    bias, bias_se = np.empty(shape), np.empty(shape)
    bias2, bias2_se = np.empty(shape), np.empty(shape)
    rate, rate_grid = np.empty(shape), np.empty(shape)
    ref_mean, ref_mean_sq, ref_se = np.empty(betas.size), np.empty(betas.size), np.empty(betas.size)
    ref_rate = np.empty(betas.size)
    in_fit = resolutions >= fit_min_resolution
    continuum, continuum_se = np.full(shape, np.nan), np.full(shape, np.nan)
    coef, coef_se = np.empty((betas.size, 2)), np.empty((betas.size, 2))
    chi2, dof = np.empty(betas.size), np.empty(betas.size, dtype=np.int64)
    ref_bias, ref_bias_se = np.empty(betas.size), np.empty(betas.size)
    at_target, rate_at_target = np.full(betas.size, np.nan), np.full(betas.size, np.nan)
    for b, (beta, seed) in enumerate(zip(betas, seeds, strict=True)):
        rng = np.random.Generator(np.random.PCG64(seed))
        eps_ref = []
        eps_coarse = [[] for _ in resolutions]
        done = 0
        while done < samples:
            m = min(chunk, samples - done)
            z_short, z_long, u = _draw_noise(rng, m, ref_grid)
            eps_ref.append(
                solve_from_noise(ratio, beta, z_short, z_long, u, resolution=ref_grid.resolution)
            )
            for r, res in enumerate(resolutions):
                factor = ref_grid.resolution // int(res)
                eps_coarse[r].append(
                    solve_from_noise(
                        ratio, beta, aggregate_noise(z_short, factor),
                        aggregate_noise(z_long, factor), u, resolution=int(res),
                    )
                )  # fmt: skip
            done += m
        eps_ref = np.concatenate(eps_ref)
        ref_mean[b], ref_mean_sq[b] = eps_ref.mean(), (eps_ref**2).mean()
        ref_se[b] = eps_ref.std(ddof=1) / np.sqrt(eps_ref.size)
        differences = np.empty((resolutions.size, eps_ref.size))
        for r, res in enumerate(resolutions):
            eps = np.concatenate(eps_coarse[r])
            d, d2 = eps - eps_ref, eps**2 - eps_ref**2
            differences[r] = d
            bias[b, r], bias_se[b, r] = d.mean(), d.std(ddof=1) / np.sqrt(d.size)
            bias2[b, r], bias2_se[b, r] = d2.mean(), d2.std(ddof=1) / np.sqrt(d2.size)
            rate[b, r] = _throughput(ratio, beta, int(res), seed=seed, scheme="refined")
            rate_grid[b, r] = _throughput(ratio, beta, int(res), seed=seed, scheme="grid")
        ref_rate[b] = _throughput(ratio, beta, ref_grid.resolution, seed=seed, scheme="refined",
                                  min_samples=4)  # fmt: skip
        # The differences at different r share the reference and one path: correlated.
        covariance = np.atleast_2d(np.cov(differences[in_fit])) / eps_ref.size
        fit = extrapolate_bias(resolutions[in_fit], bias[b, in_fit], bias_se[b, in_fit],
                               ref_grid.resolution, covariance=covariance)  # fmt: skip
        coef[b] = fit["a"], fit["b"]
        coef_se[b] = np.sqrt(np.diag(fit["cov"]))
        chi2[b], dof[b] = fit["chi2"], fit["dof"]
        continuum[b, in_fit], continuum_se[b, in_fit] = fit["continuum"], fit["continuum_stderr"]
        ref_bias[b], ref_bias_se[b] = fit["reference"], fit["reference_stderr"]
        i = resolution_at_target(resolutions[in_fit], continuum[b, in_fit],
                                 continuum_se[b, in_fit], target_bias)  # fmt: skip
        if i >= 0:
            at_target[b] = resolutions[in_fit][i]
            rate_at_target[b] = rate[b, in_fit][i]
        if log is not None:
            log(f"beta={beta:.4g}: bias <eps> = {np.array2string(bias[b], precision=5)}, "
                f"continuum a = {fit['a']:.3g}, b = {fit['b']:.3g} (chi2 {fit['chi2']:.1f}/"
                f"{fit['dof']}), at target: r = {at_target[b]:g}, {rate_at_target[b]:.3g}/s; "
                f"samples/s = {np.array2string(rate[b], precision=0)}")  # fmt: skip
    dims = ("beta", "resolution")
    return xr.Dataset(
        {
            "bias_mean_epsilon": (dims, bias, {"units": "1", "long_name":
                "<epsilon> at this resolution minus <epsilon> at the reference resolution "
                "(same noise)"}),
            "stderr_bias_mean_epsilon": (dims, bias_se, {"units": "1", "long_name":
                "standard error of bias_mean_epsilon (paired samples)"}),
            "bias_mean_epsilon_sq": (dims, bias2, {"units": "1", "long_name":
                "<epsilon^2> at this resolution minus <epsilon^2> at the reference resolution"}),
            "stderr_bias_mean_epsilon_sq": (dims, bias2_se, {"units": "1", "long_name":
                "standard error of bias_mean_epsilon_sq (paired samples)"}),
            "samples_per_second": (dims, rate, {"units": "1/s", "long_name":
                "collisions per second on one thread, refined scheme (default), noise included"}),
            "samples_per_second_grid": (dims, rate_grid, {"units": "1/s", "long_name":
                "collisions per second on one thread, plain grid, noise included"}),
            "reference_mean_epsilon": (("beta",), ref_mean, {"units": "1", "long_name":
                "<epsilon> at the reference resolution"}),
            "reference_stderr_mean_epsilon": (("beta",), ref_se, {"units": "1", "long_name":
                "standard error of reference_mean_epsilon"}),
            "reference_mean_epsilon_sq": (("beta",), ref_mean_sq, {"units": "1", "long_name":
                "<epsilon^2> at the reference resolution"}),
            "reference_samples_per_second": (("beta",), ref_rate, {"units": "1/s", "long_name":
                "collisions per second on one thread at the reference resolution"}),
            "continuum_bias_mean_epsilon": (dims, continuum, {"units": "1", "long_name":
                "bias of <epsilon> against the continuum, a r^-1/2 + b r^-1 fitted to "
                "bias_mean_epsilon (NaN below fit_min_resolution)"}),
            "stderr_continuum_bias_mean_epsilon": (dims, continuum_se, {"units": "1",
                "long_name": "standard error of continuum_bias_mean_epsilon"}),
            "bias_coefficient_sqrt": (("beta",), coef[:, 0], {"units": "1", "long_name":
                "a: coefficient of r^-1/2 (i.e. of sqrt(delta tau)) in the bias of <epsilon>"}),
            "stderr_bias_coefficient_sqrt": (("beta",), coef_se[:, 0], {"units": "1",
                "long_name": "standard error of bias_coefficient_sqrt"}),
            "bias_coefficient_linear": (("beta",), coef[:, 1], {"units": "1", "long_name":
                "b: coefficient of r^-1 (i.e. of delta tau) in the bias of <epsilon>"}),
            "stderr_bias_coefficient_linear": (("beta",), coef_se[:, 1], {"units": "1",
                "long_name": "standard error of bias_coefficient_linear"}),
            "bias_fit_chi2": (("beta",), chi2, {"units": "1", "long_name":
                "chi^2 of the bias fit (bias_fit_dof degrees of freedom)"}),
            "bias_fit_dof": (("beta",), dof, {"units": "1", "long_name":
                "degrees of freedom of the bias fit"}),
            "reference_bias_mean_epsilon": (("beta",), ref_bias, {"units": "1", "long_name":
                "bias of <epsilon> at the reference resolution against the continuum (fit)"}),
            "stderr_reference_bias_mean_epsilon": (("beta",), ref_bias_se, {"units": "1",
                "long_name": "standard error of reference_bias_mean_epsilon"}),
            "resolution_at_target": (("beta",), at_target, {"units": "1/tau", "long_name":
                "coarsest benchmarked resolution with |continuum bias| + 2 sigma < target_bias "
                "there and on every finer grid (NaN: none)"}),
            "samples_per_second_at_target": (("beta",), rate_at_target, {"units": "1/s",
                "long_name": "collisions per second on one thread, refined scheme, at "
                "resolution_at_target"}),
        },
        coords={
            "beta": ("beta", betas, {"units": "1", "long_name": "beta = E_tr / T_B"}),
            "resolution": ("resolution", resolutions, {"units": "1/tau", "long_name":
                "grid points per unit dimensionless time"}),
        },
        attrs={
            "title": f"cost and discretisation bias of the memory-equation solver, gamma = {ratio}",
            "gamma": str(ratio),
            "reference_resolution": int(reference_resolution),
            "samples": int(samples),
            "target_bias": float(target_bias),
            "fit_min_resolution": int(fit_min_resolution),
        },
    )  # fmt: skip


def benchmark_small_beta(gamma, betas, steps_per_beta, *, samples, seeds, max_grid=200_000,
                         log=None):  # fmt: skip
    """Cost against the grid's error where the noise is large (β → 0, App. A.4).

    There the error that matters is the grid atom at ε = 1/ξ (a start at the
    grid maximum of the period leaves a zero plateau), of mass ≈ 0.2 √(Δτ/β),
    so the grid is set by Δτ = β / ``steps_per_beta``. Per (β, steps): the atom's
    mass, the KS distance to the uniform law on [ξ, 1/ξ] (the β → 0 limit),
    ⟨ε⟩, and collisions per second on one thread for the refined scheme and,
    up to ``max_grid`` points per unit τ, the plain grid.

    Parameters
    ----------
    gamma : str, Fraction or (int, int)
        Length ratio p/s.
    betas, steps_per_beta : sequence of float
        β values and Δτ/β ratios (inverse).
    samples : int
        Collisions per point.
    seeds : sequence of int or SeedSequence
        One per β (the same noise stream for every grid of that β).

    Returns
    -------
    xarray.Dataset
    """
    ratio = parse_gamma(gamma)
    betas = np.asarray(betas, dtype=float)
    steps = np.asarray(steps_per_beta, dtype=float)
    unit = ratio.p * ratio.s
    lo, hi = ratio.xi, 1.0 / ratio.xi
    uniform = stats.uniform(loc=lo, scale=hi - lo).cdf
    shape = (betas.size, steps.size)
    res, atom, ks, mean, mean_se = (np.empty(shape, dtype=np.int64), np.empty(shape),
                                    np.empty(shape), np.empty(shape), np.empty(shape))  # fmt: skip
    rate, rate_grid = np.empty(shape), np.full(shape, np.nan)
    sample_exact(ratio, 1.0, 2, seed=0, threads=1)  # compile / load the kernels first
    for b, (beta, seed) in enumerate(zip(betas, seeds, strict=True)):
        for k, st in enumerate(steps):
            r = int(unit * np.ceil(st / beta / unit))
            t0 = time.perf_counter()
            eps = sample_exact(ratio, beta, samples, seed=seed, resolution=r, threads=1)
            elapsed = time.perf_counter() - t0
            res[b, k] = r
            atom[b, k] = np.mean(eps >= hi - 1e-12)
            ks[b, k] = stats.kstest(eps, uniform).statistic
            mean[b, k] = eps.mean()
            mean_se[b, k] = eps.std(ddof=1) / np.sqrt(eps.size)
            # The run itself is the timing when it is long enough (compiled before the loop).
            rate[b, k] = samples / elapsed
            if elapsed < 0.3:
                rate[b, k] = _throughput(ratio, beta, r, seed=seed, scheme="refined")
            if r <= max_grid:
                rate_grid[b, k] = _throughput(ratio, beta, r, seed=seed, scheme="grid",
                                              min_samples=4)  # fmt: skip
            if log is not None:
                log(f"beta={beta:.4g} dtau/beta=1/{st:g} (r={r}): atom {atom[b, k]:.4f}, "
                    f"KS {ks[b, k]:.4f}, {rate[b, k]:.3g}/s")  # fmt: skip
    dims = ("beta", "steps_per_beta")
    return xr.Dataset(
        {
            "resolution": (dims, res, {"units": "1/tau", "long_name":
                "grid points per unit dimensionless time, ceil(steps_per_beta / beta)"}),
            "atom": (dims, atom, {"units": "1", "long_name":
                "fraction of samples at epsilon = 1/xi (the grid atom)"}),
            "ks_uniform": (dims, ks, {"units": "1", "long_name":
                "Kolmogorov-Smirnov distance to the uniform law on [xi, 1/xi] (beta -> 0)"}),
            "mean_epsilon": (dims, mean, {"units": "1", "long_name": "<epsilon>"}),
            "stderr_mean_epsilon": (dims, mean_se, {"units": "1", "long_name":
                "standard error of mean_epsilon"}),
            "samples_per_second": (dims, rate, {"units": "1/s", "long_name":
                "collisions per second on one thread, refined scheme (default), noise included"}),
            "samples_per_second_grid": (dims, rate_grid, {"units": "1/s", "long_name":
                "collisions per second on one thread, plain grid (NaN: not measured, "
                "resolution above max_grid)"}),
        },
        coords={
            "beta": ("beta", betas, {"units": "1", "long_name": "beta = E_tr / T_B"}),
            "steps_per_beta": ("steps_per_beta", steps, {"units": "1", "long_name":
                "beta / delta tau"}),
        },
        attrs={
            "title": f"grid atom and cost of the memory-equation solver at small beta, "
                     f"gamma = {ratio}",
            "gamma": str(ratio),
            "samples": int(samples),
            "max_grid": int(max_grid),
        },
    )  # fmt: skip


def _ks_to_quantiles(samples, quantiles, levels):
    """max_k |F_n(Q_k) − u_k| with F_n the samples' empirical CDF (both sides of each Q_k)."""
    s = np.sort(samples)
    upper = np.searchsorted(s, quantiles, side="right") / s.size
    lower = np.searchsorted(s, quantiles, side="left") / s.size
    below = np.concatenate([[0.0], levels[:-1]])
    return float(max(np.max(np.abs(upper - levels)), np.max(np.abs(lower - below))))


def benchmark_samplers(mc, fit, *, samples, seed, forms=None, log=None):
    """Cost and accuracy of the ways to draw ε: inversion and table per form, the exact solver.

    Accuracy is the KS distance of each method's draws at every β of the
    Monte-Carlo file to that file's sample (through its stored quantiles);
    cost is draws per second on one thread, with one β per draw drawn from the
    file's β grid for the analytic methods (as in the gas) and one β at a time
    for the exact solver. ``forms``: the fit's forms to benchmark (default all).
    Samplers are named ``"<form> invert"``, ``"<form> table"`` and ``"exact"``.
    """
    from .fit import fitted_parameters
    from .sampling import build_table, sample_analytic

    gamma = mc.attrs["gamma"]
    forms = list(fit.form.values) if forms is None else list(forms)
    betas = mc.beta.values
    quantiles, levels = mc["epsilon_quantile"].values, mc.probability.values
    rng = np.random.default_rng(seed)
    children = [int(c) for c in rng.integers(2**31, size=betas.size)]
    n_rate = max(samples * betas.size, 200_000)
    mixed = betas[rng.integers(0, betas.size, n_rate)]
    names, ks, rates, table_error, build_seconds = [], [], [], [], []
    for form in forms:
        a, b, extra = keywords(form, fitted_parameters(fit, form))
        t0 = time.perf_counter()
        table = build_table(gamma, a, b, form=form, **extra)
        build_seconds.append(time.perf_counter() - t0)
        table_error.append(table.max_cdf_error)
        for method in ("invert", "table"):
            kwargs = {"method": method, "table": table} if method == "table" else {}
            names.append(f"{form} {method}")
            draws = [sample_analytic(gamma, beta, samples, a, b, seed=child, form=form,
                                     **kwargs, **extra)
                     for beta, child in zip(betas, children, strict=True)]  # fmt: skip
            ks.append([_ks_to_quantiles(d, q, levels)
                       for d, q in zip(draws, quantiles, strict=True)])  # fmt: skip
            sample_analytic(gamma, mixed[:10], 10, a, b, seed=0, form=form, **kwargs, **extra)
            n = n_rate if method == "table" else min(n_rate, 50_000)
            t1 = time.perf_counter()
            sample_analytic(gamma, mixed[:n], n, a, b, seed=1, form=form, **kwargs, **extra)
            rates.append(n / (time.perf_counter() - t1))
    exact_seconds = 0.0
    exact_ks = []
    for i, (beta, child) in enumerate(zip(betas, children, strict=True)):
        sample_exact(gamma, beta, 4, seed=child, threads=1)  # warm
        t1 = time.perf_counter()
        eps = sample_exact(gamma, beta, samples, seed=child, threads=1)
        exact_seconds += time.perf_counter() - t1
        exact_ks.append(_ks_to_quantiles(eps, quantiles[i], levels))
    names.append("exact")
    ks.append(exact_ks)
    rates.append(samples * betas.size / exact_seconds)
    rates = np.array(rates)
    if log is not None:
        log("draws/s: " + ", ".join(f"{n} {r:.3g}" for n, r in zip(names, rates, strict=True))
            + "; table CDF errors " + ", ".join(f"{e:.2g}" for e in table_error))  # fmt: skip
    one = {"units": "1"}
    speedups = {
        f"speedup_{n.replace(' ', '_')}_over_exact": float(r / rates[-1])
        for n, r in zip(names[:-1], rates[:-1], strict=True)
    }
    return xr.Dataset(
        {
            "ks_distance": (("sampler", "beta"), np.array(ks), one | {
                "long_name": "KS distance of the method's draws to the Monte-Carlo sample"}),
            "draws_per_second": (("sampler",), rates, {"units": "1/s", "long_name":
                "draws of epsilon per second on one thread"}),
            "table_max_cdf_error": (("form",), np.array(table_error), one | {
                "long_name": "max |D(eps_table(u)) - u| of the quantile table"}),
            "table_build_seconds": (("form",), np.array(build_seconds), {"units": "s",
                "long_name": "time to build the quantile table"}),
        },
        coords={
            "sampler": ("sampler", names, one | {"long_name": "sampling method"}),
            "form": ("form", forms, one | {"long_name": "form of h(z, y)"}),
            "beta": ("beta", betas, one | {"long_name": "beta = E_tr / T_B"}),
        },
        attrs={"gamma": gamma, "samples_per_beta": int(samples)} | speedups,
    )  # fmt: skip
