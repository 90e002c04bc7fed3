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
