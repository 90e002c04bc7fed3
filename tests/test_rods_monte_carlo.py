"""The Monte-Carlo stage: histograms, moments and config checks."""

import numpy as np
import pytest

from restitution.config import ConfigError, beta_grid, check_config
from restitution.rods.grid import default_resolution
from restitution.rods.monte_carlo import pbeta_histograms, summarize_samples


def test_histogram_normalised_and_moments():
    ds = pbeta_histograms("4/5", [0.5, 5.0], 2000, seeds=[1, 2], bins=40, resolution=200)
    widths = np.diff(ds.epsilon_edges.values)
    np.testing.assert_allclose((ds.pdf * widths).sum("epsilon"), 1.0, rtol=1e-12)
    assert ds.counts.sum("epsilon").values.tolist() == [2000, 2000]
    # ⟨ε⟩ decreases towards γ as β grows (sec. 2.2.2) and Var ε shrinks.
    assert ds.mean_epsilon[0] > ds.mean_epsilon[1] > 0.8
    assert ds.var_epsilon[0] > ds.var_epsilon[1]
    assert (ds.min_epsilon >= 1 / 8 - 1e-12).all() and (ds.max_epsilon <= 8 + 1e-12).all()
    for name, var in {**ds.data_vars, **ds.coords}.items():
        assert var.attrs.get("units") and var.attrs.get("long_name"), name


def test_resolution_is_rounded_up_to_the_grid_of_each_gamma():
    # 3200 is a multiple of p s = 20 (γ = 4/5), not of 3 (γ = 1/3): the memory shifts of
    # (2.18) land on the grid only at a multiple, so the next one up is used and recorded
    for gamma, want in (("4/5", 3200), ("1/3", 3201)):
        ds = pbeta_histograms(gamma, [10.0], 20, seeds=[3], bins=10, resolution=3200)
        assert int(ds.resolution.values[0]) == want
    # a β small enough that the default grid is finer than the request keeps the default
    ds = pbeta_histograms("1/3", [0.1], 5, seeds=[3], bins=10, resolution=3200)
    assert int(ds.resolution.values[0]) == default_resolution("1/3", 0.1) > 3201


def test_samples_outside_range_are_an_error_not_clipped():
    with pytest.raises(ValueError, match="outside"):
        summarize_samples(np.array([0.5, 9.0]), np.linspace(0.125, 8, 5))


_SMALL = {"gamma": "1/2", "betas": [0.01], "steps_per_beta": [100], "samples": 5}


def _config(**pbeta):
    base = {
        "gammas": ["4/5", "1"], "beta": {"min": 0.1, "max": 100.0, "count": 4},
        "samples_per_beta": 10, "resolution": None, "bins": 10, "stability_grid": 3,
        "trajectory": {"gamma": "1/2", "beta": 1.0, "resolution": 200},
        "benchmark": {"gamma": "4/5", "betas": [1.0], "resolutions": [40, 200],
                      "samples": 5, "reference_resolution": 800, "small_beta": _SMALL},
    }  # fmt: skip
    base.update(pbeta)
    return {"run_name": "t", "base_seed": 1, "pbeta": base}


@pytest.mark.parametrize(
    ("change", "key"),
    [
        ({"gammas": ["5/4"]}, "pbeta.gammas[0]"),
        ({"gammas": ["4/5", "8/10"]}, "pbeta.gammas"),
        ({"beta": {"min": 10.0, "max": 1.0, "count": 3}}, "pbeta.beta"),
        ({"benchmark": {"gamma": "4/5", "betas": [1.0], "resolutions": [60],
                        "samples": 5, "reference_resolution": 800,
                      "sampler_samples": 100, "small_beta": _SMALL}},
         "pbeta.benchmark.resolutions[0]"),
        ({"benchmark": {"gamma": "4/5", "betas": [1.0], "resolutions": [40],
                        "samples": 5, "reference_resolution": 800, "sampler_samples": 100,
                        "small_beta": _SMALL | {"gamma": "1"}}},
         "pbeta.benchmark.small_beta.gamma"),
    ],
)  # fmt: skip
def test_config_errors_name_the_key(change, key):
    with pytest.raises(ConfigError, match=key.replace("[", r"\[").replace("]", r"\]")):
        check_config(_config(**change))


def test_beta_grid_log_spaced():
    grid = beta_grid({"min": 0.1, "max": 100.0, "count": 16})
    assert grid.size == 16 and grid[0] == pytest.approx(0.1) and grid[-1] == pytest.approx(100.0)
    np.testing.assert_allclose(np.diff(np.log(grid)), np.log(1000) / 15)
    check_config(_config())
