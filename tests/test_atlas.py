"""The speed-against-accuracy atlas (restitution.atlas): each entry is the cost and error
its benchmark file measured, read the way the module documents."""

import numpy as np
import pandas as pd
import pytest
import xarray as xr

from restitution.atlas import COLUMNS, PAIRS, atlas, from_dataset, to_dataset
from restitution.spheres.hertz import contact_duration

from conftest import output_of


def _samplers():
    return xr.Dataset(
        {"ks_distance": (("sampler", "beta"), [[0.01, 0.03], [0.2, 0.1]]),
         "draws_per_second": ("sampler", [1e6, 4e4])},
        coords={"sampler": ["thesis table", "exact"], "beta": [1.0, 10.0]},
    )  # fmt: skip


def _fixed_step():
    return xr.Dataset(
        {"collisions_per_second": ("step", [500.0, 2000.0]),
         "mean_epsilon_error": ("step", [1e-6, 1e-2])},
        coords={"step": [0.1, 1.0]},
    )  # fmt: skip


def _bench():
    return xr.Dataset({"collisions_per_second_median": ("n_modes", [8000.0, 4000.0])},
                      coords={"n_modes": [16, 64]})  # fmt: skip


def test_samplers_cost_is_the_inverse_rate_and_error_the_largest_ks():
    table = atlas({"samplers": {"4-5": _samplers()}})
    assert list(table.columns) == list(COLUMNS)
    exact = table[table.method == "exact, γ = 4/5"].iloc[0]
    assert exact.cost == pytest.approx(1 / 4e4)
    assert exact.error == pytest.approx(0.2)
    assert exact.source == "benchmarks/samplers_4-5.nc"


def test_the_bounded_search_is_the_reference_at_the_fixed_steps_n_mod():
    table = atlas({"rods_fixed_step": _fixed_step(), "rods_bench": _bench()},
                  rod_fixed_step_n_modes=64)  # fmt: skip
    bounded = table[table.method == "bounded"].iloc[0]
    assert bounded.error == 0
    assert bounded.cost == pytest.approx(1 / 4000.0)  # N_mod = 64, not 16
    fixed = table[table.method == "fixed step"].sort_values("knob")
    np.testing.assert_allclose(fixed.cost, [1 / 500, 1 / 2000])
    np.testing.assert_allclose(fixed.error, [1e-6, 1e-2])


def test_sphere_error_is_the_distance_from_hertz_duration():
    v = 0.02
    summary = xr.Dataset(
        {"contact_duration": ("point", [0.9 * contact_duration(v), contact_duration(v) * 1.1,
                                        5.0]),
         "wall_time_s": ("point", [2.0, 4.0, 1.0]), "b": ("point", [0.0, 0.0, 1.0]),
         "radius_ratio": ("point", [1.0, 1.0, 1.0]), "v": ("point", [v, v, v]),
         "omega_max": ("point", [15.0, 15.0, 15.0]),
         "model": ("point", ["full", "full", "full"])},
    )  # fmt: skip
    table = atlas({"spheres_summary": summary})
    assert len(table) == 1  # the off-centre point (b = 1) is not a head-on duration
    row = table.iloc[0]
    assert row.error == pytest.approx(0.0, abs=1e-12)  # mean of 0.9 and 1.1 of τ_Hertz
    assert row.cost == pytest.approx(3.0)


def test_a_cost_that_is_not_positive_is_refused():
    bad = _samplers()
    bad["draws_per_second"] = ("sampler", [1e6, -1.0])
    with pytest.raises(ValueError, match="positive cost"):
        atlas({"samplers": {"4-5": bad}})


def test_the_table_round_trips_through_its_dataset():
    table = atlas({"samplers": {"4-5": _samplers()}, "rods_fixed_step": _fixed_step(),
                   "rods_bench": _bench()}, rod_fixed_step_n_modes=16)  # fmt: skip
    ds = to_dataset(table)
    for name in ds.data_vars:
        assert {"units", "long_name"} <= set(ds[name].attrs), name
    assert set(ds.cost_unit.values) == {PAIRS["samplers"][1], PAIRS["contact_search_rods"][1]}
    back = from_dataset(ds)
    for column in COLUMNS:
        if back[column].dtype.kind == "f":
            np.testing.assert_array_equal(back[column], table[column])
        else:
            assert list(back[column]) == list(table[column])


@pytest.mark.workflow
def test_the_smoke_run_has_every_pair_of_the_atlas(smoke_run):
    """The atlas of the smoke run has entries of every pair, no empty cell, each pair with
    at least two methods, and its reference methods (error 0) only where the pair has one."""
    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    results = workdir / "results" / "smoke"
    table = pd.read_csv(results / "atlas" / "atlas.csv", keep_default_na=False)
    assert set(table.pair) == set(PAIRS)
    assert not (table[["pair", "method", "cost", "error", "source"]] == "").any().any()
    for pair, rows in table.groupby("pair"):
        assert rows.method.nunique() >= 2, pair
        assert (rows.cost > 0).all() and (rows.error >= 0).all(), pair
    references = set(table[table.error == 0].pair)
    assert references <= {"contact_search_rods", "contact_search_spheres", "sphere_models"}
    for pair in PAIRS:
        assert (results / "figures" / f"atlas_{pair}.png").exists(), pair
    assert (results / "figures" / "atlas_stability.png").exists()
