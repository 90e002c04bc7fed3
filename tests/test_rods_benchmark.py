"""The solver benchmark's statistics: paired noise, the bias extrapolation, the target."""

import numpy as np
import pytest

from restitution.rods.benchmark import aggregate_noise, extrapolate_bias, resolution_at_target
from restitution.rods.bridges import periodic_bridge_reference


def test_aggregated_noise_is_the_subsampled_fine_path():
    # The pairing rests on this: the coarse bridge built from aggregated normals is the
    # fine bridge at every factor-th point, so the two grids see one Brownian path.
    rng = np.random.default_rng(3)
    z = rng.standard_normal((2, 360))
    sd = 0.07
    for factor in (2, 3, 8, 45):
        coarse = aggregate_noise(z, factor)
        for row in range(2):
            fine = periodic_bridge_reference(z[row], sd)
            np.testing.assert_allclose(
                periodic_bridge_reference(coarse[row], sd * np.sqrt(factor)), fine[::factor],
                rtol=0, atol=1e-12,
            )  # fmt: skip
    with pytest.raises(ValueError, match="aggregate"):
        aggregate_noise(z, 7)


def _differences(a, b, resolutions, reference):
    r = np.asarray(resolutions, dtype=float)
    return a * (r**-0.5 - reference**-0.5) + b * (1 / r - 1 / reference)


def test_extrapolation_recovers_an_exact_two_term_bias():
    resolutions = np.array([200, 400, 800, 1600, 3200])
    a, b, reference = -0.02, 0.3, 9600
    fit = extrapolate_bias(resolutions, _differences(a, b, resolutions, reference),
                           np.full(5, 1e-5), reference)  # fmt: skip
    assert fit["a"] == pytest.approx(a, rel=1e-9)
    assert fit["b"] == pytest.approx(b, rel=1e-9)
    assert fit["chi2"] == pytest.approx(0, abs=1e-12)
    assert fit["dof"] == 3
    np.testing.assert_allclose(fit["continuum"], a / np.sqrt(resolutions) + b / resolutions,
                               rtol=1e-9)  # fmt: skip
    # The reference's own bias is what the paired differences cannot see.
    assert fit["reference"] == pytest.approx(a / np.sqrt(reference) + b / reference, rel=1e-9)


def test_extrapolation_errors_are_calibrated():
    # 400 synthetic benchmarks with Gaussian errors of known size: the fitted a lies
    # within 2 of its standard errors in 95 % of them (binomial: 88-99 % at 3 sigma), and
    # the mean chi^2 per degree of freedom is 1 (within 0.15 for 1200 degrees of freedom).
    rng = np.random.default_rng(11)
    resolutions = np.array([200, 400, 600, 800, 1600])
    stderr = np.array([3e-4, 2e-4, 1.5e-4, 1.3e-4, 1e-4])
    truth = _differences(-0.03, 0.1, resolutions, 9600)
    pulls, chi2 = [], []
    for _ in range(400):
        fit = extrapolate_bias(resolutions, truth + stderr * rng.standard_normal(5), stderr,
                               9600)  # fmt: skip
        pulls.append((fit["a"] + 0.03) / np.sqrt(fit["cov"][0, 0]))
        chi2.append(fit["chi2"] / fit["dof"])
    inside = np.mean(np.abs(pulls) < 2)
    assert 0.88 < inside < 0.99
    assert np.mean(chi2) == pytest.approx(1.0, abs=0.15)


def test_extrapolation_with_correlated_errors_is_calibrated():
    # The benchmark's differences share the reference samples and one path, so their
    # errors are correlated (rho = 0.9 here): with the covariance the fit's errors are
    # right (2-sigma coverage 95 %, binomial 3-sigma band 88-99 % for 400 replicas;
    # mean chi^2 per degree of freedom 1 within 0.15 for 1200 degrees of freedom).
    rng = np.random.default_rng(5)
    resolutions = np.array([200, 400, 600, 800, 1600])
    stderr = np.array([3e-4, 2e-4, 1.5e-4, 1.3e-4, 1e-4])
    covariance = (0.1 * np.eye(5) + 0.9) * np.outer(stderr, stderr)
    factor = np.linalg.cholesky(covariance)
    truth = _differences(-0.03, 0.1, resolutions, 9600)
    pulls, chi2 = [], []
    for _ in range(400):
        bias = truth + factor @ rng.standard_normal(5)
        fit = extrapolate_bias(resolutions, bias, stderr, 9600, covariance=covariance)
        pulls.append((fit["b"] - 0.1) / np.sqrt(fit["cov"][1, 1]))
        chi2.append(fit["chi2"] / fit["dof"])
    assert 0.88 < np.mean(np.abs(pulls) < 2) < 0.99
    assert np.mean(chi2) == pytest.approx(1.0, abs=0.15)


def test_extrapolation_needs_three_resolutions():
    fit = extrapolate_bias([200, 400], [1e-4, 5e-5], [1e-5, 1e-5], 800)
    assert np.isnan(fit["a"]) and np.isnan(fit["reference"])
    assert np.all(np.isnan(fit["continuum"]))
    # A point without an error bar (zero samples' worth) does not count either.
    fit = extrapolate_bias([200, 400, 800], [1e-4, 5e-5, 1e-5], [1e-5, 1e-5, np.nan], 1600)
    assert np.isnan(fit["b"])


def test_resolution_at_target_needs_every_finer_grid_below_target():
    bias = np.array([-3e-3, -9e-4, -1.2e-3, -5e-4, -2e-4])
    stderr = np.array([1e-4, 1e-4, 1e-4, 1e-4, 1e-4])
    # Index 1 is below the target but index 2 is not: the first safe grid is index 3.
    assert resolution_at_target([1, 2, 3, 4, 5], bias, stderr, 1e-3) == 3
    # The 2 sigma margin counts.
    assert resolution_at_target([1, 2], [-8.5e-4, -1e-4], [1e-4, 1e-4], 1e-3) == 1
    assert resolution_at_target([1, 2], [-7.9e-4, -1e-4], [1e-4, 1e-4], 1e-3) == 0
    # Not reached, or not measurable (NaN): -1.
    assert resolution_at_target([1, 2], [-3e-3, -2e-3], [1e-4, 1e-4], 1e-3) == -1
    assert resolution_at_target([1, 2], [-1e-4, np.nan], [1e-4, np.nan], 1e-3) == -1
