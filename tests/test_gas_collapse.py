"""The collapse map of the constant-ε gas (restitution.gas.collapse_map)."""

import numpy as np
import pytest

from restitution.gas import collapse_map, simulate
from restitution.gas.collapse import END_STATES
from restitution.seeds import chunk_seed_sequences


def test_two_rods_never_collapse():
    """Two rods on a ring meet alternately on either side; each collision multiplies the
    relative speed by ε and the free path stays the ring, so the intervals grow like
    ε^-k: no accumulation of collisions in finite time, for any ε."""
    ds = collapse_map([2], [0.1, 0.5, 0.9], t_max=1e3, seed=1, seeds=2)
    assert (ds.end_state == END_STATES.index("completed")).all()
    assert np.isnan(ds.collapse_time).all()


def test_elastic_gas_never_collapses():
    ds = collapse_map([100], [1.0], t_max=50.0, seed=2, seeds=2)
    assert (ds.end_state == END_STATES.index("completed")).all()
    assert (ds.n_collisions > 1000).all()


def test_strongly_inelastic_gas_collapses_and_the_map_is_simulate():
    """N = 100 at ε = 0.5 collapses within a few free times (McNamara and Young's regime
    N(1 − ε) ≫ 1); each entry of the map is the run gas.simulate gives for that seed."""
    ds = collapse_map([100], [0.5, 0.99], t_max=1e3, seed=3, seeds=2)
    assert (ds.collapse_fraction.sel(epsilon=0.5) == 1).all()
    assert (ds.collapse_fraction.sel(epsilon=0.99) == 0).all()
    assert (ds.collapse_time.sel(epsilon=0.5) < 100).all()
    stream = chunk_seed_sequences(3, 2)[1]
    run = simulate(100, rule="constant", epsilon=0.5, t_max=1e3, seed=stream, state="gaps",
                   n_log_times=2, n_linear_times=2, max_collisions=20_000_000)  # fmt: skip
    at = ds.sel(n_particles=100, epsilon=0.5, realisation=1)
    assert END_STATES[int(at.end_state)] == run.attrs["status"] == "inelastic_collapse"
    assert float(at.collapse_time) == run.attrs["collapse_time"]
    assert int(at.n_collisions) == run.attrs["n_collisions"]


def test_a_run_out_of_budget_is_undecided():
    ds = collapse_map([100], [1.0], t_max=1e3, seed=4, max_collisions=500)
    assert int(ds.end_state.squeeze()) == END_STATES.index("collision_limit")
    assert float(ds.collapse_fraction.squeeze()) == 0


@pytest.mark.parametrize("bad", [0.0, -0.5, 1.2])
def test_epsilon_outside_the_unit_interval_is_refused(bad):
    with pytest.raises(ValueError, match="epsilon"):
        collapse_map([10], [bad], t_max=1.0, seed=0)
