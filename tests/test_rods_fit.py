"""Maximum-likelihood fit of the analytic form: recovers known parameters from its own samples."""

import numpy as np
import pytest
from scipy import stats

from restitution.rods.analytic import analytic_cdf
from restitution.rods.fit import chi_square, fit_analytic, ks_distance
from restitution.rods.monte_carlo import QUANTILE_LEVELS
from restitution.rods.sampling import sample_analytic

GAMMA, A, B = "4/5", 2.0, 15.0
BETAS = np.array([0.3, 3.0, 30.0])
N = 20000


@pytest.fixture(scope="module")
def synthetic():
    samples = [sample_analytic(GAMMA, beta, N, A, B, seed=10 + i) for i, beta in enumerate(BETAS)]
    quantiles = np.array([np.quantile(s, QUANTILE_LEVELS, method="inverted_cdf") for s in samples])
    return samples, quantiles


def test_fit_recovers_parameters(synthetic):
    _, quantiles = synthetic
    res = fit_analytic(GAMMA, BETAS, quantiles, np.full(BETAS.size, N), QUANTILE_LEVELS)
    assert res.converged
    assert np.all(np.isfinite(res.stderr)) and np.all(res.stderr > 0)
    # Within 4 standard errors of the truth (a false alarm rate of ~1e-4 per parameter).
    assert abs(res.values[0] - A) < 4 * res.stderr[0]
    assert abs(res.values[1] - B) < 4 * res.stderr[1]
    # and the errors are informative: a few percent at 6e4 samples.
    assert res.stderr[0] / A < 0.1 and res.stderr[1] / B < 0.1


def test_quality_measures_on_the_true_form(synthetic):
    samples, quantiles = synthetic
    ks = ks_distance(GAMMA, BETAS, quantiles, QUANTILE_LEVELS, (A, B))
    for sample, beta, k in zip(samples, BETAS, ks, strict=True):
        exact = stats.kstest(sample, lambda x, beta=beta: analytic_cdf(x, beta, GAMMA, A, B))
        # Quantiles resolve the KS distance to the level spacing 1e-3.
        assert k == pytest.approx(exact.statistic, abs=1.5e-3)
        assert k < 1.63 / np.sqrt(N) + 1e-3  # the 1 % critical value
    edges = np.linspace(1 / 8, 8, 200)
    counts = np.array([np.histogram(s, edges)[0] for s in samples])
    chi2, dof = chi_square(GAMMA, BETAS, counts, edges, (A, B))
    # For data drawn from the form, χ²/dof ≈ 1 within its spread √(2/dof).
    assert np.all(np.abs(chi2 / dof - 1) < 5 * np.sqrt(2 / dof))


def test_wrong_parameters_are_rejected(synthetic):
    """The quality measures can fail: a, b off by a factor of 3 give large KS distances."""
    _, quantiles = synthetic
    ks = ks_distance(GAMMA, BETAS, quantiles, QUANTILE_LEVELS, (3 * A, B / 3))
    assert ks.max() > 0.05


GENERALISED = {"a": 2.0, "b": 45.0, "k": 1.0, "alpha": 0.5, "nu": 6.0, "delta": 0.03}
G_BETAS = np.array([0.1, 1.0, 10.0, 100.0])


@pytest.fixture(scope="module")
def synthetic_generalised():
    a, b = GENERALISED["a"], GENERALISED["b"]
    extra = {k: v for k, v in GENERALISED.items() if k not in ("a", "b")}
    samples = [sample_analytic(GAMMA, beta, N, a, b, seed=30 + i, form="generalised", **extra)
               for i, beta in enumerate(G_BETAS)]  # fmt: skip
    return np.array([np.quantile(s, QUANTILE_LEVELS, method="inverted_cdf") for s in samples])


def test_generalised_fit_recovers_its_own_law(synthetic_generalised):
    """Six parameters from 4 × 2·10⁴ draws of the form itself: the fit is at least as likely
    as the truth, and parameters within 4 standard errors of it."""
    from restitution.rods.fit import _counts, log_likelihood

    quantiles = synthetic_generalised
    res = fit_analytic(GAMMA, G_BETAS, quantiles, np.full(G_BETAS.size, N), QUANTILE_LEVELS,
                       form="generalised")  # fmt: skip
    assert res.converged and res.names == ("a", "b", "k", "alpha", "nu", "delta")
    truth = np.array(list(GENERALISED.values()))
    counts = _counts(QUANTILE_LEVELS, np.full(G_BETAS.size, N))
    at_truth = log_likelihood(truth, GAMMA, G_BETAS, quantiles, counts, "generalised")
    assert res.log_likelihood >= at_truth - 1e-3
    # Twice the log-likelihood gain over the truth is ~χ²(6): 99.9 % below 22.5.
    assert 2 * (res.log_likelihood - at_truth) < 22.5
    assert np.all(np.isfinite(res.stderr)) and np.all(res.stderr > 0)
    assert np.all(np.abs(res.values - truth) < 4 * res.stderr)
    ks = ks_distance(GAMMA, G_BETAS, quantiles, QUANTILE_LEVELS, res.values, "generalised")
    assert ks.max() < 1.63 / np.sqrt(N) + 1e-3
