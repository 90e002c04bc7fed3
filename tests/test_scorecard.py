"""The scorecard (restitution.scorecard): verdicts computed from the numbers, on small
synthetic result files, and the claims the repository's configurations check."""

import csv
import math
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml

from restitution.rods import analytic_cdf
from restitution.scorecard import (
    COLUMNS,
    Claim,
    NotMeasured,
    markdown,
    registry,
    scorecard,
    sources,
    verdict,
    write_csv,
    write_markdown,
)

REPO = Path(__file__).resolve().parents[1]


def load_config(path):
    with open(path, encoding="utf-8") as handle:
        return yaml.safe_load(handle)


def claim_of(config, key):
    claims, _ = registry(config)
    return next(c for c in claims if c.key == key)


# --------------------------------------------------------------------------- synthetic files


def mc_dataset(gamma_value, xi, betas, mean, var, low, high):
    """The variables of a pbeta/mc_<p>-<s>.nc file that the claims read."""
    levels = np.linspace(0.0, 1.0, 1001)
    quantiles = np.array(
        [np.linspace(lo, hi, levels.size) for lo, hi in zip(low, high, strict=True)]
    )
    return xr.Dataset(
        {
            "mean_epsilon": ("beta", np.asarray(mean, float)),
            "var_epsilon": ("beta", np.asarray(var, float)),
            "min_epsilon": ("beta", np.asarray(low, float)),
            "max_epsilon": ("beta", np.asarray(high, float)),
            "n_samples": ("beta", np.full(len(betas), 1000)),
            "epsilon_quantile": (("beta", "probability"), quantiles),
        },
        coords={"beta": np.asarray(betas, float), "probability": levels},
        attrs={"xi": xi, "gamma_value": gamma_value},
    )


def gas_dataset(n_particles, n_modes, rate_per_rod, *, status="completed", t_max=1000.0):
    """A cold-start gas run in its stationary state: E_kin at E_kin(0)/(2 N_mod + 1) and
    collisions at ``rate_per_rod`` per rod and unit time."""
    time = np.linspace(0.0, t_max, 201)
    stationary = 0.5 * n_particles / (2 * n_modes + 1)
    kinetic = np.full(time.size, stationary)
    kinetic[0] = 0.5 * n_particles
    collisions = np.round(rate_per_rod * n_particles * time).astype(np.int64)
    return xr.Dataset(
        {"kinetic_energy": ("time", kinetic), "collisions": ("time", collisions)},
        coords={"time": time},
        attrs={
            "status": status,
            "n_particles": n_particles,
            "n_modes": n_modes,
            "stationary_kinetic_energy": stationary,
        },  # fmt: skip
    )


#: A configuration with two stages only: p_beta at gamma = 1 and one exact gas run.
SMALL_CONFIG = {
    "run_name": "unit",
    "pbeta": {"gammas": ["1"]},
    "gas": {"gamma": "4/5", "n_modes": 10,
            "runs": {"exact_100": {"rule": "exact", "n_particles": 100, "t_max": 1000.0,
                                   "initial": "cold"}}},
}  # fmt: skip

PRINTED_RATE = 1 / (2 * math.sqrt(math.pi) * 21)  # eq. (3.14) at N_mod = 10
DERIVED_RATE = 1 / math.sqrt(2 * math.pi * 21)  # N sqrt(T / 2 pi), T = 1/21


@pytest.fixture
def small_run(tmp_path):
    """results/unit/ with the two files SMALL_CONFIG's claims read."""
    results = tmp_path / "results" / "unit"
    (results / "pbeta").mkdir(parents=True)
    (results / "gas").mkdir()
    mc_dataset(1.0, 1.0, [0.3, 3.0], [1, 1], [0, 0], [1, 1], [1, 1]).to_netcdf(
        results / "pbeta" / "mc_1-1.nc"
    )
    gas_dataset(100, 10, DERIVED_RATE).to_netcdf(results / "gas" / "exact_100.nc")
    return results


def verdicts(table):
    return dict(zip(table["key"], table["verdict"], strict=True))


# --------------------------------------------------------------------------- the rule


@pytest.mark.parametrize(
    ("ours", "uncertainty", "thesis", "tolerance", "corrected", "expected"),
    [
        (1.00, 0.0, 1.0, 0.0, None, "agree"),
        (1.5, 0.25, 1.0, 0.0, None, "agree"),  # exactly 2 sigma away
        (1.5, 0.24, 1.0, 0.0, None, "disagree"),
        (1.75, 0.25, 1.0, 0.25, None, "agree"),  # the tolerance adds to 2 sigma
        (0.087, 0.001, 0.0134, 0.0026, 0.0871, "erratum"),
        (0.0135, 0.001, 0.0134, 0.0026, 0.0871, "agree"),  # the printed value comes first
        (0.05, 0.001, 0.0134, 0.0026, 0.0871, "disagree"),
        (0.0, 0.0, 1.0, 0.0, None, "disagree"),  # a qualitative claim that fails
    ],
)
def test_verdict_follows_the_numbers(ours, uncertainty, thesis, tolerance, corrected, expected):
    assert verdict(ours, uncertainty, thesis, tolerance, corrected) == expected


def test_verdict_refuses_what_it_cannot_judge():
    with pytest.raises(ValueError, match="ours must be finite"):
        verdict(math.nan, 0.0, 1.0, 0.0)
    with pytest.raises(ValueError, match=">= 0"):
        verdict(1.0, -0.1, 1.0, 0.0)
    with pytest.raises(ValueError, match="lower case"):
        Claim("Bad Key", "s", "c", 1.0, 0.0, ("x.nc",), lambda d: (1.0, 0.0))
    with pytest.raises(ValueError, match="tolerance >= 0"):
        Claim("key", "s", "c", 1.0, -1.0, ("x.nc",), lambda d: (1.0, 0.0))
    with pytest.raises(NotMeasured, match="no finite value"):
        Claim("key", "s", "c", 1.0, 0.0, ("x.nc",), lambda d: (math.nan, 0.0)).evaluate([])


# --------------------------------------------------------------------------- single claims


def test_bounds_and_the_cold_limit_follow_the_monte_carlo():
    config = {"pbeta": {"gammas": ["4/5"]}}
    bounds = claim_of(config, "pbeta_bounds_4-5")
    cold = claim_of(config, "pbeta_cold_limit_4-5")
    betas = [0.3, 1.0, 3.0, 10.0]
    mean, var = [1.2, 0.95, 0.86, 0.83], [0.3, 0.05, 0.01, 0.003]
    inside = mc_dataset(0.8, 0.125, betas, mean, var, [0.13] * 4, [7.9, 3.0, 1.5, 1.1])
    assert bounds.evaluate([inside])["verdict"] == "agree"
    assert cold.evaluate([inside])["verdict"] == "agree"
    outside = inside.copy(deep=True)
    outside["max_epsilon"][2] = 8.0 + 1e-9  # one sample beyond 1/xi
    row = bounds.evaluate([outside])
    assert row["verdict"] == "disagree" and row["ours"] == pytest.approx(1e-9)
    widening = inside.copy(deep=True)
    widening["var_epsilon"][3] = 0.02  # wider at beta = 10 than at beta = 3
    assert cold.evaluate([widening])["verdict"] == "disagree"


def test_detailed_balance_holds_for_the_analytic_law_and_fails_without_it():
    """The analytic p_beta obeys (2.44) exactly (sec. 2.3): its quantiles pass; one law
    for every beta does not."""
    claim = claim_of({"pbeta": {"gammas": ["4/5"]}}, "pbeta_detailed_balance_4-5")
    betas = np.geomspace(0.1, 5.0, 10)
    eps, levels = np.linspace(0.125, 8.0, 40001), np.linspace(0.0, 1.0, 1001)
    quantiles = []
    for beta in betas:
        cdf = np.maximum.accumulate(analytic_cdf(eps, beta, "4/5", 3.2, 40.0))
        quantiles.append(np.interp(levels, cdf, eps))
    quantiles = np.array(quantiles)
    ds = xr.Dataset(
        {"epsilon_quantile": (("beta", "probability"), quantiles),
         "n_samples": ("beta", np.full(betas.size, 100_000))},
        coords={"beta": betas, "probability": levels}, attrs={"xi": 0.125},
    )  # fmt: skip
    row = claim.evaluate([ds])
    assert row["verdict"] == "agree"
    assert 0 < row["uncertainty"] < 0.02
    frozen = ds.copy(deep=True)
    frozen["epsilon_quantile"][:] = quantiles[0]
    assert claim.evaluate([frozen])["verdict"] == "disagree"
    coarse = ds.isel(beta=[0, 9])  # a factor 50 apart: no window holds enough samples
    with pytest.raises(NotMeasured, match="too coarse"):
        claim.evaluate([coarse])


def test_the_collision_rate_is_an_erratum_and_the_energy_agrees():
    energy = claim_of(SMALL_CONFIG, "gas_stationary_energy")
    rate = claim_of(SMALL_CONFIG, "gas_collision_rate")
    assert rate.thesis == pytest.approx(PRINTED_RATE)
    assert rate.corrected == pytest.approx(DERIVED_RATE)
    stationary = gas_dataset(100, 10, DERIVED_RATE)
    assert energy.evaluate([stationary])["verdict"] == "agree"
    row = rate.evaluate([stationary])
    assert row["verdict"] == "erratum"
    assert row["ours"] == pytest.approx(DERIVED_RATE, rel=1e-3)
    assert rate.evaluate([gas_dataset(100, 10, PRINTED_RATE)])["verdict"] == "agree"
    assert rate.evaluate([gas_dataset(100, 10, 0.05)])["verdict"] == "disagree"
    hot = stationary.copy(deep=True)
    hot["kinetic_energy"][100:] *= 1.2  # still cooling, or heated: not the stationary value
    assert energy.evaluate([hot])["verdict"] == "disagree"


def test_qualitative_claims_read_the_run_status():
    config = {"gas": {"gamma": "4/5", "n_modes": 10,
                      "runs": {"c": {"rule": "constant", "n_particles": 10, "initial": "cold"},
                               "a": {"rule": "approximate", "n_particles": 10,
                                     "initial": "cold"}}}}  # fmt: skip
    collapse = claim_of(config, "gas_constant_collapse")
    survives = claim_of(config, "gas_no_collapse_approximate")
    collapsed = gas_dataset(10, 10, 0.1, status="inelastic_collapse")
    completed = gas_dataset(10, 10, 0.1, status="completed")
    assert collapse.evaluate([collapsed])["verdict"] == "agree"
    assert collapse.evaluate([completed])["verdict"] == "disagree"
    assert survives.evaluate([completed])["verdict"] == "agree"
    assert survives.evaluate([collapsed])["verdict"] == "disagree"


def test_sphere_claims_read_the_summary_and_its_spread():
    config = load_config(REPO / "config" / "config.yaml")
    claim = claim_of(config, "spheres_epsilon_unequal")
    assert claim.thesis == 0.9645 and claim.sources == ("spheres/summary.nc",)

    def summary(ours, spread):
        return xr.Dataset(
            {"ours": ("claim", [ours]), "spread": ("claim", [spread]),
             "thesis": ("claim", [0.9645])},
            coords={"claim": ["epsilon_unequal"]},
        )  # fmt: skip

    assert claim.evaluate([summary(0.96738, 0.00037)])["verdict"] == "disagree"
    assert claim.evaluate([summary(0.96500, 0.00037)])["verdict"] == "agree"
    assert claim.evaluate([summary(0.96520, math.nan)])["uncertainty"] == 0  # one seed
    other = summary(0.96738, 0.00037).assign_coords(claim=["epsilon_omega20"])
    with pytest.raises(NotMeasured, match="no claim"):
        claim.evaluate([other])


# --------------------------------------------------------------------------- the table


def test_scorecard_table_has_every_column_filled_and_follows_its_inputs(small_run):
    table = scorecard(small_run, SMALL_CONFIG)
    assert tuple(table.columns) == COLUMNS
    assert verdicts(table) == {"pbeta_gamma_one": "agree", "gas_stationary_energy": "agree",
                               "gas_collision_rate": "erratum",
                               "gas_no_collapse_exact": "agree"}  # fmt: skip
    # Claims of stages the configuration lacks are listed, not shown.
    assert {"pbeta_bounds", "dsf_sound_speed", "gas_constant_collapse",
            "spheres_t_slow"} <= set(table.attrs["not_in_run"])  # fmt: skip

    write_csv(table, small_run / "scorecard.csv")
    write_markdown(table, small_run / "scorecard.md")
    with open(small_run / "scorecard.csv", newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    assert tuple(rows[0]) == COLUMNS and len(rows) == 1 + len(table)
    assert all(cell.strip() for row in rows for cell in row)
    text = (small_run / "scorecard.md").read_text(encoding="utf-8")
    assert "| gas_collision_rate |" in text and "erratum" in text
    assert "`dsf_sound_speed`" in text.split("Not in this run:")[1]
    table_lines = [line for line in text.splitlines() if line.startswith("| ")]
    assert len(table_lines) == 1 + len(table)
    assert all("|  |" not in line for line in table_lines)
    assert not list(small_run.glob(".*.tmp"))

    # One input value changed flips the row that reads it, and only that row.
    mc = small_run / "pbeta" / "mc_1-1.nc"
    ds = xr.load_dataset(mc)
    ds["max_epsilon"][1] = 1.01
    ds.to_netcdf(mc)
    changed = verdicts(scorecard(small_run, SMALL_CONFIG))
    assert changed == {**verdicts(table), "pbeta_gamma_one": "disagree"}


def test_markdown_escapes_pipes_in_cells():
    claim = Claim("abs_value", "eq. 1", "the distance |x − y| vanishes", 0.0, 0.0, ("f.nc",),
                  lambda d: (0.0, 0.0))  # fmt: skip
    import pandas as pd

    table = pd.DataFrame([claim.evaluate([])], columns=list(COLUMNS))
    row = next(line for line in markdown(table).splitlines() if line.startswith("| abs_value"))
    assert "\\|x − y\\|" in row
    assert row.count(" | ") == len(COLUMNS) - 1


def test_missing_files_raise_or_are_listed(small_run):
    (small_run / "gas" / "exact_100.nc").unlink()
    with pytest.raises(FileNotFoundError, match="exact_100.nc"):
        scorecard(small_run, SMALL_CONFIG)
    table = scorecard(small_run, SMALL_CONFIG, missing="skip")
    assert list(table["key"]) == ["pbeta_gamma_one"]
    assert set(table.attrs["missing"]) == {"gas_stationary_energy", "gas_collision_rate",
                                           "gas_no_collapse_exact"}  # fmt: skip
    assert "Result file missing:" in markdown(table)


# --------------------------------------------------------------------------- the configurations


def test_the_thesis_configuration_checks_every_listed_claim():
    """config/config.yaml produces the files of every claim the scorecard knows, so
    nothing is "not in this run"; every thesis number of the sphere comparison has a row."""
    from restitution.spheres.comparison import THESIS

    config = load_config(REPO / "config" / "config.yaml")
    claims, absent = registry(config)
    keys = {c.key for c in claims}
    assert absent == []
    assert {f"spheres_{name}" for name in THESIS} <= keys
    assert {"spheres_modes_omega15", "spheres_modes_omega20", "spheres_modes_omega25",
            "pbeta_gamma_one", "gas_collision_rate", "rod_modes_conjecture",
            "spheres_hertz_limit", "sound_peaks_rods_4_5_z"} <= keys  # fmt: skip
    counts = {c.key: c.thesis for c in claims if c.key.startswith("spheres_modes")}
    assert counts == {"spheres_modes_omega15": 393, "spheres_modes_omega20": 860,
                      "spheres_modes_omega25": 1555}  # fmt: skip
    assert all(not s.startswith("/") and s.endswith(".nc") for s in sources(config))


def test_the_smoke_configuration_leaves_out_what_it_does_not_run():
    config = load_config(REPO / ".test" / "config" / "config.yaml")
    claims, absent = registry(config)
    keys = {c.key for c in claims}
    # The smoke mode sets are Omega_6 and Omega_10, and no sweep runs Omega_15 or 20.
    assert {"spheres_modes_omega15", "spheres_duration_omega15", "spheres_epsilon_unequal"} <= set(
        absent
    )
    assert not keys & set(absent)
    assert {"pbeta_gamma_one", "gas_constant_collapse", "spheres_t_slow"} <= keys
