"""The ring gas (thesis ch. 3): conservation laws, stationary state, collapse, elastic limit."""

import numpy as np
import pytest
from scipy import stats

from restitution.gas import simulate
from restitution.gas.benchmark import DEFAULT_PBETA
from restitution.gas.ring import (
    COLLAPSE,
    COLLISION_LIMIT,
    PRECISION_LIMIT,
    init_queue,
    run_events,
    to_gaps,
    to_positions,
)
from restitution.gas.simulation import prepare_run

PBETA = DEFAULT_PBETA  # the γ = 4/5 thesis-form fit of the default run


@pytest.fixture(scope="module")
def equilibrium_run():
    # ≥ 1e6 collisions, undamped, stochastic rule, started at equipartition.
    return simulate(1000, rule="approximate", pbeta=PBETA, t_max=8000.0, seed=1,
                    initial="equilibrium", n_modes=10)  # fmt: skip


def test_energy_and_momentum_conserved(equilibrium_run):
    ds = equilibrium_run
    assert ds.attrs["status"] == "completed"
    assert ds.attrs["n_collisions"] >= 1_000_000
    e = ds.total_energy.values
    assert np.max(np.abs(e / e[0] - 1)) < 1e-10  # E_kin + N_mod Σ T_B (eq. 3.5)
    assert abs(ds.attrs["energy_drift"]) < 1e-10
    scale = np.sqrt(2 * ds.kinetic_energy.values[0] * 1000)  # ~ Σ m |v|
    assert np.max(np.abs(ds.momentum.values)) < 1e-10 * scale


def test_stationary_state_equipartition_and_maxwell(equilibrium_run):
    """E_kin/N → E/(N(2N_mod + 1)) (ch. 3.3.1); Maxwell velocities (3.13) per rod type."""
    ds = equilibrium_run
    late = ds.time > 2000
    e_kin = ds.kinetic_energy.where(late, drop=True).values / 1000
    expected = ds.attrs["stationary_kinetic_energy"] / 1000
    # Fluctuations of E_kin/N: ~ T/√(2N) = 0.5/√2000 ≈ 0.011 relative per sample.
    assert e_kin.mean() == pytest.approx(expected, rel=0.02)
    final = simulate(1000, rule="approximate", pbeta=PBETA, t_max=4000.0, seed=2,
                     initial="equilibrium", snapshot_times=[4000.0])  # fmt: skip
    v = final.velocity.isel(snapshot_time=0).values
    temperature = 2 * float(final.kinetic_energy[-1]) / 1000
    for parity, mass in ((0, 1.8), (1, 2.25)):
        sample = v[parity::2] * np.sqrt(mass / temperature)
        assert stats.kstest(sample, "norm").pvalue > 1e-3


def test_stationary_collision_rate_kinetic_theory(equilibrium_run):
    """Ṅ = N √(T/(2π)) (T = 2 E_kin/N): ideal-gas gaps (density 1 at contact) times
    ⟨(v_i − v_{i+1})₊⟩ = √(T/μ)/√(2π), μ = 1. The thesis' (3.14), N/(2√π (2N_mod + 1)),
    does not scale as √T; at N_mod = 10 it is 0.15 of this."""
    ds = equilibrium_run
    late = ds.where(ds.time > 2000, drop=True)
    rate = (late.collisions[-1] - late.collisions[0]) / (late.time[-1] - late.time[0])
    temperature = 2 * late.kinetic_energy.mean() / 1000
    predicted = 1000 * np.sqrt(temperature / (2 * np.pi))
    assert float(rate) == pytest.approx(float(predicted), rel=0.03)
    thesis = 1000 / (2 * np.sqrt(np.pi) * 21)
    assert abs(float(rate) / thesis - 1) > 0.3  # the printed formula is off


def test_constant_rule_collapses_stochastic_does_not():
    """ε = γ = 0.8 runs into the inelastic collapse (ch. 3.2.2); the vibrating rods,
    from the same initial state, do not."""
    collapsed = simulate(500, rule="constant", t_max=200.0, seed=3, state="gaps")
    assert collapsed.attrs["status"] == "inelastic_collapse"
    assert 0 < collapsed.attrs["collapse_time"] < 200
    stochastic = simulate(500, rule="approximate", pbeta=PBETA, t_max=200.0, seed=3)
    assert stochastic.attrs["status"] == "completed"
    assert stochastic.time[-1] == 200.0
    # Same initial state: identical kinetic energy at t = 0.
    assert collapsed.kinetic_energy[0] == stochastic.kinetic_energy[0]


def test_positions_end_every_collapse_at_the_float_floor():
    """The constant-ε collapse with positions as the state, once near 0 and once shifted
    by 10⁹ (float spacing 1.2e-7): both end as a precision limit, at approaching pairs
    that round-off put at zero distance or out of order. Positions cannot follow a
    collapse to its end; the gap state can (the next tests)."""
    for shift in (0.0, 1e9):
        run = prepare_run(500, rule="constant", seed=3)
        run.ring.state[:, 0] += shift  # a translation: exact arithmetic would not notice
        init_queue(run.ring, run.queue, 0.0)
        code = run_events(run.ring, run.queue, run.rule, run.rules, run.progress, 200.0)
        assert code == PRECISION_LIMIT
        assert run.progress.counters[3] > 1000


def test_gap_state_follows_the_position_state():
    """The damped stochastic gas run with gaps as its state makes the same collisions as
    with positions (same pairs, same random numbers) to rounding: velocities, baths and
    positions agree after 10 000 collisions (the gas is chaotic: they part by
    4e-13 there, growing tenfold every ~2000 collisions), and a round trip through to_gaps and
    to_positions returns the positions."""

    def run_10k(gaps):
        run = prepare_run(200, rule="approximate", pbeta=PBETA, seed=8, damping_time=50.0)
        if gaps:
            to_gaps(run.ring, 0.0)
            init_queue(run.ring, run.queue, 0.0, gaps=True)
        step = run.progress._replace(max_collisions=10_000)
        code = run_events(run.ring, run.queue, run.rule, run.rules, step, 1e9, gaps=gaps)
        assert code == COLLISION_LIMIT
        return run, float(run.progress.clock[0])

    by_positions, now = run_10k(False)
    state = by_positions.ring.state
    positions = state[:, 0] + state[:, 2] * (now - state[:, 1])
    by_gaps, now_gaps = run_10k(True)
    assert now_gaps == pytest.approx(now, rel=1e-12)
    to_positions(by_gaps.ring, now, origin=positions[0])
    np.testing.assert_allclose(by_gaps.ring.state[:, 2], state[:, 2], rtol=0, atol=1e-9)
    baths = state[:, 3] * np.exp(-(now - state[:, 1]) / 50.0)
    np.testing.assert_allclose(by_gaps.ring.state[:, 3], baths, rtol=1e-8)
    np.testing.assert_allclose(by_gaps.ring.state[:, 0], positions, rtol=0, atol=1e-9)
    # the round trip alone
    run = prepare_run(200, rule="approximate", pbeta=PBETA, seed=8)
    start = run.ring.state[:, 0].copy()
    to_gaps(run.ring, 0.0)
    to_positions(run.ring, 0.0, origin=start[0])
    np.testing.assert_allclose(run.ring.state[:, 0], start, rtol=0, atol=1e-12)


def test_gap_state_finds_the_constant_epsilon_collapse_too():
    """The unshifted constant-ε collapse of the test above, with gaps as the state: an
    inelastic collapse, with no pair ever out of order, within 1 % of the time where the
    positions run hits the float floor (the gas is chaotic, so the two runs part long
    before; 106.85 and 107.32)."""
    ends = []
    for gaps in (False, True):
        run = prepare_run(500, rule="constant", seed=3)
        if gaps:
            to_gaps(run.ring, 0.0)
            init_queue(run.ring, run.queue, 0.0, gaps=True)
        code = run_events(run.ring, run.queue, run.rule, run.rules, run.progress, 200.0,
                          gaps=gaps)  # fmt: skip
        ends.append((code, float(run.progress.clock[0]), int(run.progress.counters[3])))
    (code_x, t_x, _), (code_g, t_g, lost_g) = ends
    assert (code_x, code_g) == (PRECISION_LIMIT, COLLAPSE)
    assert lost_g == 0
    assert t_g == pytest.approx(t_x, rel=0.01)


def test_simulate_with_gaps_records_the_same_observables():
    """simulate(state="gaps") reads positions off the gaps and the centre of mass: its
    snapshots, density modes and time series equal the position run's over a short
    stretch (the gas is chaotic, so short: ~2700 collisions)."""
    kw = dict(rule="approximate", pbeta=PBETA, t_max=100.0, seed=9, damping_time=50.0,
              snapshot_times=[100.0], density_modes=4, sample_interval=5.0)  # fmt: skip
    by_positions = simulate(200, **kw)
    by_gaps = simulate(200, state="gaps", **kw)
    assert by_gaps.attrs["state"] == "gaps" and by_positions.attrs["state"] == "positions"
    assert by_gaps.attrs["n_collisions"] == by_positions.attrs["n_collisions"] > 2000
    for name in ("position", "velocity", "bath_temperature"):
        np.testing.assert_allclose(by_gaps[name], by_positions[name], rtol=1e-9, atol=1e-9)
    np.testing.assert_allclose(by_gaps.density_modes, by_positions.density_modes, atol=1e-7)
    np.testing.assert_allclose(by_gaps.kinetic_energy, by_positions.kinetic_energy, rtol=1e-9)
    with pytest.raises(ValueError, match="state must be"):
        simulate(200, rule="constant", t_max=1.0, seed=1, state="velocities")


def test_elastic_equal_masses_exchange_velocities():
    """ε = 1, γ = 1: energy conserved, velocities only exchanged (the ideal gas)."""
    ds = simulate(200, rule="constant", epsilon=1.0, gamma="1", t_max=100.0, seed=4,
                  snapshot_times=[0.0, 100.0])  # fmt: skip
    v0, v1 = ds.velocity.values
    np.testing.assert_allclose(np.sort(v0), np.sort(v1), rtol=0, atol=1e-12)
    assert not np.allclose(v0, v1)
    assert abs(ds.attrs["energy_drift"]) < 1e-12
    assert ds.attrs["n_collisions"] > 1000


def test_elastic_unequal_masses_conserve_energy():
    ds = simulate(200, rule="constant", epsilon=1.0, t_max=100.0, seed=5)
    assert abs(ds.attrs["energy_drift"]) < 1e-12
    assert np.all(ds.bath_temperature_mean.values == 0)


def test_damping_dissipates():
    ds = simulate(300, rule="approximate", pbeta=PBETA, t_max=300.0, seed=6, damping_time=20.0)
    e = ds.total_energy.values
    assert e[-1] < 0.5 * e[0]
    assert np.all(np.diff(e) <= 1e-9 * e[0])  # never gains energy


def test_exact_rule_runs_and_conserves_energy():
    ds = simulate(100, rule="exact", t_max=30.0, seed=7, exact_resolution=200)
    assert ds.attrs["status"] == "completed"
    assert abs(ds.attrs["energy_drift"]) < 1e-10
    assert ds.bath_temperature_mean[-1] > 0


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({"n_particles": 101}, "even"), ({"rule": "magic"}, "rule"), ({"n_modes": 0}, "n_modes"),
     ({"t_max": -1.0}, "t_max"), ({"rule": "approximate"}, "pbeta"),
     ({"damping_time": 0.0}, "damping_time"), ({"initial": "hot"}, "initial"),
     ({"epsilon": 1.5}, "epsilon must be in"), ({"epsilon": 0.0}, "epsilon must be in"),
     ({"bath_mixing": 1.5}, "bath_mixing"), ({"bath_mixing": -0.1}, "bath_mixing")],
)  # fmt: skip
def test_bad_arguments(kwargs, match):
    args = {"n_particles": 100, "rule": "constant", "t_max": 1.0, "seed": 0} | kwargs
    with pytest.raises(ValueError, match=match):
        simulate(args.pop("n_particles"), **args)


@pytest.mark.parametrize("mixing", [1.0, 0.3, 0.0])
def test_bath_mixing_sets_each_bath_by_its_rule(mixing):
    """One collision of a constant-ε pair with unequal baths, against the update written
    out: T_i' = (1 − w) T_i + w T̄ + (1 − ε²) E_tr / (2 N_mod), w = 1 being eq. (3.5);
    the total energy E_tr + N_mod (T_i + T_j) is conserved for every w."""
    eps, n_modes = 0.6, 4
    run = prepare_run(2, rule="constant", epsilon=eps, seed=0, gamma="1/2", n_modes=n_modes,
                      bath_mixing=mixing)  # fmt: skip
    state = run.ring.state
    state[:] = [[0.0, 0.0, 1.0, 0.3], [0.5, 0.0, -0.5, 1.7]]  # X, LAST, V, BATH
    m = run.mass
    before = 0.5 * np.sum(m * state[:, 2] ** 2) + n_modes * state[:, 3].sum()
    e_tr = 0.5 * m[0] * m[1] / m.sum() * 1.5**2
    init_queue(run.ring, run.queue, 0.0)
    step = run.progress._replace(max_collisions=1)
    assert run_events(run.ring, run.queue, run.rule, run.rules, step, 1e9) == COLLISION_LIMIT
    share = (1 - eps**2) * e_tr / (2 * n_modes)
    want = [(1 - mixing) * 0.3 + mixing * 1.0 + share, (1 - mixing) * 1.7 + mixing * 1.0 + share]
    np.testing.assert_allclose(state[:, 3], want, rtol=1e-14)
    after = 0.5 * np.sum(m * state[:, 2] ** 2) + n_modes * state[:, 3].sum()
    assert after == pytest.approx(before, rel=1e-14)


def test_constant_epsilon_above_one_would_make_baths_negative():
    """Why ε > 1 is refused: one collision at ε = 1.5 with cold baths gives
    T_B' = (1 − ε²) E_tr / (2 N_mod) < 0 (eq. 3.5), which the refusal prevents."""
    e_tr, n_modes, eps = 0.5, 10, 1.5
    assert (1 - eps**2) * e_tr / (2 * n_modes) < 0
    ds = simulate(100, rule="constant", epsilon=1.0, t_max=5.0, seed=0)  # the bound is allowed
    assert ds.attrs["n_collisions"] > 0
    assert ds.bath_temperature_mean.values.max() == 0.0  # elastic: the baths stay cold


def test_cluster_count_on_the_ring():
    from restitution.gas.observables import cluster_count

    rho = np.ones(10)
    assert cluster_count(rho) == 0
    rho[[0, 1, 5, 9]] = 3.0  # bins 9, 0, 1 form one cluster across the seam; bin 5 another
    assert cluster_count(rho) == 2
    assert cluster_count(np.full(10, 3.0)) == 1


def test_particle_order_never_changes():
    """Particle i always has i + 1 as its right neighbour: the gaps (x_{i+1} − x_i) mod L
    add up to one winding, L, at every snapshot (a swapped pair would add another L)."""
    times = np.linspace(10.0, 400.0, 40)
    ds = simulate(200, rule="approximate", pbeta=PBETA, t_max=400.0, seed=3,
                  snapshot_times=times)  # fmt: skip
    length = 200.0
    for k in range(times.size):
        x = ds.position.isel(snapshot_time=k).values
        gaps = np.mod(np.diff(np.append(x, x[0])), length)
        assert gaps.sum() == pytest.approx(length, rel=1e-9)


def test_beta_of_collisions_is_exponential_and_coverage_adds_up(equilibrium_run):
    """In equilibrium (T_B = T) β = E_tr/T_B of a colliding pair is exponential with mean 1,
    so a fit over 0.1 ≤ β ≤ 100 misses 1 − e^(−0.1) = 9.5 % of the collisions below it.

    ``fit_coverage`` is fed a stand-in fit file whose KS is 0.1 up to β = 1 and 0 above.
    """
    import xarray as xr

    from restitution.rods.fit import fit_coverage

    betas = np.geomspace(0.1, 100, 16)
    fit = xr.Dataset({"ks_distance": (("form", "beta"), [np.where(betas <= 1, 0.1, 0.0)])},
                     coords={"form": ["thesis"], "beta": betas})  # fmt: skip
    ds = equilibrium_run
    cov = fit_coverage(ds.beta_histogram.values, ds.log10_beta.values, fit, "thesis", 0.05)
    below, inside, above = (cov[f"fraction_{k}"] for k in
                            ("below_fit_range", "in_fit_range", "above_fit_range"))  # fmt: skip
    assert below + inside + above == pytest.approx(1.0, abs=1e-12)
    # The histogram's bins are 0.1 in log10 β and its edge sits at β = 0.1 exactly.
    assert below == pytest.approx(1 - np.exp(-0.1), rel=0.05)
    assert above < 1e-6
    # Poorly fit: bins whose centre has an interpolated KS > 0.05. KS falls linearly in
    # log β from 0.1 at β = 1 to 0 at 10^0.2, so the bin [1, 10^0.1] (centre 0.075) is in
    # and [10^0.1, 10^0.2] (0.025) is out: 0.1 ≤ β ≤ 10^0.1.
    expected = np.exp(-0.1) - np.exp(-(10**0.1))
    assert cov["fraction_poorly_fit"] == pytest.approx(expected, rel=0.05)
