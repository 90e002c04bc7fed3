"""Finite-mode rods colliding as sequences of δ-collisions (thesis ch. 4.1–4.3)."""

import numpy as np
import pytest
from scipy import stats

from restitution.rods import collide_modes, sample_exact
from restitution.rods.modes import collision_history, rod_modes, thermal_modes
from restitution.rods.modes_reference import collide_reference


def _history_and_reference(gamma, n_modes, beta, seed, index=0):
    fast = collision_history(gamma, n_modes, beta, seed=seed, index=index)
    ref = collide_reference(fast["modes"], fast["a_short"], fast["a_long"])
    return fast, ref


@pytest.mark.parametrize(("gamma", "n_modes", "beta", "seed"),
                         [("4/5", 3, 10.0, 1), ("4/5", 8, 1.0, 2), ("1/2", 5, 3.0, 3),
                          ("2/3", 6, np.inf, 4)])  # fmt: skip
def test_kernel_matches_numpy_reference_contact_by_contact(gamma, n_modes, beta, seed):
    """The fast kernel and the literal numpy evaluation (explicit cos/sin per mode, dense
    grid, brentq) give the same δ-collisions: times, impulses, velocities."""
    fast, ref = _history_and_reference(gamma, n_modes, beta, seed)
    assert fast["time"].size == ref["time"].size > 1
    np.testing.assert_allclose(fast["time"], ref["time"], rtol=0, atol=1e-9)
    np.testing.assert_allclose(fast["impulse"], ref["impulse"], rtol=1e-7, atol=1e-11)
    np.testing.assert_allclose(fast["velocity"], ref["velocity"], rtol=0, atol=1e-9)
    assert fast["epsilon"] == pytest.approx(ref["epsilon"], abs=1e-9)


@pytest.mark.parametrize(("n_modes", "beta"), [(5, 2.0), (12, 30.0)])
def test_every_delta_collision_reverses_the_endpoint_velocity_and_keeps_energy(n_modes, beta):
    """(4.8): ṙ(t_c⁺) = −ṙ(t_c⁻) at every δ-collision; the total energy is the same after
    each of them to rounding (4.17)."""
    _, ref = _history_and_reference("4/5", n_modes, beta, seed=11)
    assert ref["rate_before"].size > 3
    assert np.all(ref["rate_before"] < 0)
    np.testing.assert_allclose(ref["rate_after"], -ref["rate_before"], rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(ref["energy"], ref["initial_energy"], rtol=1e-13)


@pytest.mark.parametrize("beta", [np.inf, 10.0, 1.0])
def test_energy_conserved_over_whole_collisions(beta):
    ds = collide_modes("4/5", 64, beta, 20, seed=5, details=True)
    assert np.abs(ds.energy_error.values).max() <= 1e-12
    assert np.all(ds.n_contacts.values > 1)


def test_momentum_is_conserved_and_the_modes_carry_none():
    """Each δ-collision gives the rods ∓μC: with m₁V₁ + m₂V₂ = 0 at the start it stays 0.
    The free–free modes carry no momentum: ∫ u_ν ds = 0 for ν ≥ 1."""
    modes = rod_modes("4/5", 16)
    fast = collision_history("4/5", 16, 5.0, seed=2)
    m1, m2 = modes.mass_short, modes.mass_long
    v1 = 1.0 * m2 / (m1 + m2)  # relative velocity −1 with zero total momentum
    v2 = -1.0 * m1 / (m1 + m2)
    for big_c in fast["impulse"]:
        v1 -= big_c / m1  # μ = 1: the rods receive ∓C
        v2 += big_c / m2
    assert m1 * v1 + m2 * v2 == pytest.approx(0.0, abs=1e-14)
    assert v2 - v1 == pytest.approx(fast["epsilon"], abs=1e-12)
    s = np.linspace(0, 1, 20001)
    for nu in range(1, 17):
        assert abs(np.trapezoid(np.sqrt(2) * np.cos(np.pi * nu * s), s)) < 1e-8


def test_rigid_rods_one_delta_collision_elastic():
    ds = collide_modes("4/5", 0, 3.0, 5, seed=1, details=True)
    assert np.all(ds.n_contacts.values == 1)
    np.testing.assert_array_equal(ds.restitution_coefficient.values, 1.0)


def test_quiet_rods_approach_saint_venant():
    """At β = ∞, ε → γ as N_mod grows (Saint-Venant, ch. 2.2.2); the collision lasts Γ₁."""
    errors = []
    for n in (16, 256, 2048):
        ds = collide_modes("4/5", n, np.inf, 1, seed=0, details=True)
        errors.append(abs(float(ds.restitution_coefficient[0]) - 0.8))
        assert float(ds.duration[0]) == pytest.approx(1.8, abs=0.1)
    assert errors[0] > 1e-3
    assert errors[2] < 2e-4
    assert errors[2] < errors[0] / 10


def test_equal_rods_are_not_elastic_at_finite_n_modes():
    """γ = 1 gives ε ≡ 1 in the continuum (eq. 2.38), but not at finite N_mod."""
    eps = [float(collide_modes("1", n, np.inf, 1, seed=0)[0]) for n in (1, 4, 64)]
    assert all(e < 1 - 1e-3 for e in eps)


def test_thermal_modes_give_the_bridge_covariance_of_2_21():
    """The normalisation: the endpoint noise of the thermal modes has increments of
    variance Σ_ν 4T/(mω²)(1 − cos ωτ) → τ(1 − τ/Γ)/(2β) (eq. 2.21) as N_mod → ∞; and
    sampled states have that variance."""
    beta = 2.0
    modes = rod_modes("4/5", 4000)
    temperature = 0.5 / beta
    for mass, fundamental in ((modes.mass_short, modes.fundamental_short),
                              (modes.mass_long, modes.fundamental_long)):  # fmt: skip
        omega = fundamental * np.arange(1, 4001)
        for tau in (0.1, 0.5, 0.9 * mass):
            finite = np.sum(4 * temperature / (mass * omega**2) * (1 - np.cos(omega * tau)))
            bridge = tau * (1 - tau / mass) / (2 * beta)
            assert finite == pytest.approx(bridge, rel=2e-3)
    small = rod_modes("4/5", 32)
    a_short, _ = thermal_modes(small, beta, np.random.default_rng(0), 20000)
    omega = small.fundamental_short * np.arange(1, 33)
    tau = 0.4
    increment = np.real(small.endpoint_short * a_short * (np.exp(1j * omega * tau) - 1)).sum(1)
    expected = np.sum(4 * temperature / (small.mass_short * omega**2) * (1 - np.cos(omega * tau)))
    assert increment.var() == pytest.approx(expected, rel=0.05)


def test_fixed_step_misses_contacts_the_bounded_search_does_not():
    """The thesis' fixed-step search steps over contacts when its step is long; the
    bounded search, run on the same initial states, never does (by construction), and
    the fixed search agrees with it when the step is short."""
    bounded = collide_modes("4/5", 32, 10.0, 30, seed=4, details=True)
    period = 2 * np.pi / (2 * np.pi * 32 / 1.8)  # the fastest mode's period
    coarse = collide_modes("4/5", 32, 10.0, 30, seed=4, details=True, search="fixed",
                           fixed_step=1.0 * period)  # fmt: skip
    fine = collide_modes("4/5", 32, 10.0, 30, seed=4, details=True, search="fixed",
                         fixed_step=0.002 * period)  # fmt: skip
    assert (coarse.missed_contacts.values > 0).mean() > 0.3
    assert np.abs(coarse.restitution_coefficient - bounded.restitution_coefficient).max() > 1e-3
    assert (fine.missed_contacts.values == 0).all()
    np.testing.assert_allclose(fine.restitution_coefficient, bounded.restitution_coefficient,
                               atol=1e-6)  # fmt: skip


def test_finite_modes_approach_the_memory_equation():
    """The conjecture of ch. 4.2, at one point: at N_mod = 64 the law of ε is within KS
    0.05 of eq. (2.18)'s at β = 10 (2000 and 20 000 samples: KS noise ≈ 0.03), and far
    from it at N_mod = 4."""
    exact = sample_exact("4/5", 10.0, 20000, seed=1, resolution=1600)
    few = collide_modes("4/5", 4, 10.0, 2000, seed=2)
    many = collide_modes("4/5", 64, 10.0, 2000, seed=2)
    assert stats.ks_2samp(few, exact).statistic > 0.2
    assert stats.ks_2samp(many, exact).statistic < 0.05


def test_reproducible_and_prefix_stable():
    a = collide_modes("4/5", 8, 3.0, 70, seed=9)
    b = collide_modes("4/5", 8, 3.0, 5, seed=9)
    np.testing.assert_array_equal(a[:5], b)
    np.testing.assert_array_equal(a, collide_modes("4/5", 8, 3.0, 70, seed=9))


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({"n_modes": -1}, "n_modes"), ({"beta": 0.0}, "beta"), ({"n": 0}, "n must"),
     ({"search": "magic"}, "search"), ({"search": "fixed"}, "fixed_step"),
     ({"gamma": "5/4"}, "gamma"), ({"tolerance": 0.0}, "tolerance")],
)  # fmt: skip
def test_bad_arguments(kwargs, match):
    args = {"gamma": "4/5", "n_modes": 4, "beta": 1.0, "n": 2} | kwargs
    with pytest.raises(ValueError, match=match):
        collide_modes(args.pop("gamma"), args.pop("n_modes"), args.pop("beta"), args.pop("n"),
                      seed=0, **args)  # fmt: skip


def test_conjecture_statistics_on_known_laws():
    """conjecture_dataset: samples from the law itself sit below the 5 % KS floor and have
    moment differences within their errors; a shifted law is resolved; the decay fit
    recovers the exponent of a synthetic KS ∝ N^−0.5."""
    import xarray as xr

    from restitution.rods.conjecture import conjecture_dataset, convergence_rate

    rng = np.random.default_rng(3)
    exact = {("4/5", 1.0): rng.normal(0.9, 0.1, 20000)}
    samples = []
    for n_modes, shift in ((4, 0.05), (16, 0.0)):
        ds = xr.Dataset({"restitution_coefficient": ("collision", rng.normal(0.9 + shift, 0.1,
                                                                               4000))},
                        attrs={"gamma": "4/5", "beta": 1.0, "n_modes": n_modes,
                               "collisions_per_second": 1.0})  # fmt: skip
        samples.append(ds)
    out = conjecture_dataset(samples, exact).sel(gamma="4/5", beta=1.0)
    same, shifted = out.sel(n_modes=16), out.sel(n_modes=4)
    assert float(same.ks_distance) < float(same.ks_floor)
    assert abs(float(same.mean_difference)) < 3 * float(same.mean_difference_err)
    assert float(shifted.ks_distance) > 5 * float(shifted.ks_floor)
    assert float(shifted.mean_difference) == pytest.approx(0.05, abs=5 * float(
        shifted.mean_difference_err))  # fmt: skip
    n = np.array([4, 16, 64, 256])
    synthetic = xr.Dataset({"ks_distance": (("gamma", "beta", "n_modes"),
                                            (0.4 * n**-0.5)[None, None, :]),
                            "ks_floor": (("gamma", "beta", "n_modes"),
                                         np.full((1, 1, 4), 0.01))},
                           coords={"n_modes": n})  # fmt: skip
    rate = convergence_rate(synthetic)[0]
    assert rate[0, 0] == pytest.approx(0.5, abs=1e-9)


def test_certified_root_of_the_concave_quartic_bound():
    """The step of the quartic bound is certified (q ≥ 0 on [0, s]) and within 5 % of the
    first root, for random concave quartics (numpy.roots the reference), and also for
    the cubic q(s)/s used right after a δ-collision."""
    from restitution.rods.modes import _concave_root

    rng = np.random.default_rng(7)
    for _ in range(300):
        c0 = 10 ** rng.uniform(-12, 0)
        c1 = rng.normal() * 10 ** rng.uniform(-3, 1)
        c2, c3 = (-(10 ** rng.uniform(-2, 4)) * (rng.random() < 0.7) for _ in range(2))
        cubic = rng.random() < 0.2
        c4 = 0.0 if cubic else -(10 ** rng.uniform(2, 10))
        if cubic and c3 == 0.0:
            c3 = -1e3
        coeffs = [c4, c3, c2, c1, c0]
        roots = np.roots(coeffs[1:] if cubic else coeffs)
        real = roots[(abs(roots.imag) < 1e-9 * abs(roots)) & (roots.real > 0)].real
        first = real.min()
        guess = first * rng.uniform(0.0, 3.0)  # the previous step, before or past the root
        s = _concave_root(c0, c1, c2, c3, c4, 0.0, guess)
        grid = np.linspace(0.0, s, 2001)
        assert np.all(np.polyval(coeffs, grid) >= -1e-12 * c0)
        assert 0.95 * first * (1 - 1e-9) <= s <= first * (1 + 1e-9)


def test_direct_baseline_sums_the_gap_and_three_derivatives():
    # The benchmark's same-process baseline must compute what the kernel computes:
    # Re Σ (iω)^q c e^{iωt} for q = 0..3, here summed over q as it returns them.
    from restitution.rods.modes_benchmark import _direct_sums

    rng = np.random.default_rng(5)
    omega = rng.uniform(0.5, 40.0, 37)
    c = rng.standard_normal(37) + 1j * rng.standard_normal(37)
    t = 0.731
    phase = c * np.exp(1j * omega * t)
    expected = sum(np.real(np.sum((1j * omega) ** q * phase)) for q in range(4))
    got = _direct_sums(c.real.copy(), c.imag.copy(), omega, np.array([t]))
    assert got == pytest.approx(expected, rel=1e-12)
