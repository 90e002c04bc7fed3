"""Nonlinear fluctuating hydrodynamics of the hard-point gas and the measured sound peaks."""

import math

import numpy as np
import pytest
from scipy import integrate

from restitution.gas.hydrodynamics import (
    euler_hessians,
    euler_jacobian,
    gibbs_susceptibility,
    kpz_coupling,
    normal_modes,
)
from restitution.gas.kpz import kpz_scaling_function, kpz_table
from restitution.gas.sound_peaks import (
    collapse,
    conserved_fields,
    measured_susceptibility,
    mode_correlations,
    peak_moments,
    sound_peak_run,
)

STATES = [(8 / 3, 1.0, 1.0, 0.5), (2.025, 0.7, 1.3, 10.5), (1.0, 2.0, 0.5, 3.0)]


def _currents(u, m, cv):
    """Euler currents of the hard-point gas written out from the conservation laws."""
    n, g, e = u
    v = g / (m * n)
    temperature = (e - 0.5 * m * n * v**2) / (cv * n)
    p = n * temperature
    return np.array([n * v, m * n * v**2 + p, (e + p) * v])


@pytest.mark.parametrize(("m", "t", "n", "cv"), STATES)
def test_jacobian_and_hessians_are_the_derivatives_of_the_currents(m, t, n, cv):
    u0 = np.array([n, 0.0, cv * n * t])
    h = 1e-4 * np.array([n, math.sqrt(m * n * t), cv * n * t])
    eye = np.eye(3)
    jac = np.array([(_currents(u0 + h[b] * eye[b], m, cv) - _currents(u0 - h[b] * eye[b], m, cv))
                    / (2 * h[b]) for b in range(3)]).T  # fmt: skip
    np.testing.assert_allclose(euler_jacobian(m, t, n, cv), jac, atol=1e-7)
    hess = np.zeros((3, 3, 3))
    for b in range(3):
        for c in range(3):
            db, dc = h[b] * eye[b], h[c] * eye[c]
            hess[:, b, c] = (_currents(u0 + db + dc, m, cv) - _currents(u0 + db - dc, m, cv)
                             - _currents(u0 - db + dc, m, cv) + _currents(u0 - db - dc, m, cv)
                             ) / (4 * h[b] * h[c])  # fmt: skip
    np.testing.assert_allclose(euler_hessians(m, t, n, cv), hess, atol=1e-6)


@pytest.mark.parametrize(("m", "t", "n", "cv"), STATES)
def test_normal_modes_diagonalise_and_are_normalised(m, t, n, cv):
    modes = normal_modes(m, t, n, cv)
    c = math.sqrt((1 + 1 / cv) * t / m)
    np.testing.assert_allclose(modes.speeds, [-c, 0.0, c], atol=1e-12)
    a = euler_jacobian(m, t, n, cv)
    np.testing.assert_allclose(modes.transform @ a @ modes.inverse, np.diag(modes.speeds),
                               atol=1e-12)  # fmt: skip
    np.testing.assert_allclose(modes.transform @ gibbs_susceptibility(m, t, n, cv)
                               @ modes.transform.T, np.eye(3), atol=1e-12)  # fmt: skip
    # A C is symmetric: the thermodynamic consistency the construction relies on.
    ac = a @ gibbs_susceptibility(m, t, n, cv)
    np.testing.assert_allclose(ac, ac.T, atol=1e-12)
    # Landau–Placzek: each sound mode carries n/(2 γ_ad) of the density, heat n(1 − 1/γ_ad).
    gamma_ad = 1 + 1 / cv
    sound, heat = n / (2 * gamma_ad), n * (1 - 1 / gamma_ad)
    np.testing.assert_allclose(modes.inverse[0] ** 2, [sound, heat, sound])


@pytest.mark.parametrize(("m", "t", "n", "cv"), STATES)
def test_couplings_match_their_closed_forms(m, t, n, cv):
    modes = normal_modes(m, t, n, cv)
    scale = math.sqrt(t / (m * n))
    g = modes.coupling
    assert abs(g[2, 2, 2]) == pytest.approx((2 * cv + 1) * scale / (4 * math.sqrt(2) * cv))
    assert abs(g[0, 0, 0]) == pytest.approx(abs(g[2, 2, 2]))
    assert g[1, 1, 1] == pytest.approx(0.0, abs=1e-12)  # heat mode: no self-coupling (Lévy 5/3)
    assert abs(g[1, 2, 2]) == pytest.approx(scale / (2 * math.sqrt(cv)))
    assert kpz_coupling(modes) == pytest.approx((1 + 1 / (2 * cv)) * scale)


def test_point_particles_with_masses_one_to_three():
    # masses 4/3 and 4 (γ = 1/3): c = √(3T/m̄) = √(9/8), λ_s = 2√(T/m̄) = √(3/2)
    modes = normal_modes(8 / 3)
    assert modes.speeds[2] == pytest.approx(math.sqrt(9 / 8))
    assert kpz_coupling(modes) == pytest.approx(math.sqrt(1.5))


def test_bad_state_is_refused():
    with pytest.raises(ValueError, match="mean_mass"):
        normal_modes(-1.0)
    with pytest.raises(ValueError, match="susceptibility"):
        normal_modes(1.0, susceptibility=-np.eye(3))


def test_kpz_function_normalisation_and_variance():
    y = np.linspace(-8.8, 8.8, 100_001)
    f = kpz_scaling_function(y)
    assert integrate.trapezoid(f, y) == pytest.approx(1.0, abs=1e-8)
    assert integrate.trapezoid(y**2 * f, y) == pytest.approx(0.510523, abs=2e-6)
    np.testing.assert_allclose(kpz_scaling_function(-y), f)
    assert kpz_scaling_function(0.0) == pytest.approx(0.54246, abs=1e-5)
    assert kpz_scaling_function(20.0) == 0.0


def test_kpz_function_is_the_second_derivative_of_g():
    # an independent estimate: second differences of g on the table's own grid
    y, g, f = kpz_table()
    h = y[1] - y[0]
    second = (g[2:] - 2 * g[1:-1] + g[:-2]) / h**2 / 4
    np.testing.assert_allclose(f[1:-1], second, atol=2e-5)


def _gibbs_sample(rng, n_particles, masses):
    x = np.sort(rng.uniform(0.0, n_particles, n_particles))
    mass = np.resize(masses, n_particles)
    v = rng.standard_normal(n_particles) / np.sqrt(mass)
    # the totals the gas fixes: zero momentum, E_kin = N/2 (restitution.gas.simulate)
    v -= np.sum(mass * v) / np.sum(mass)
    v *= np.sqrt(n_particles / np.sum(mass * v**2))
    return x, v, mass


def test_binned_fields_have_the_gibbs_susceptibility():
    # C per unit length from bins of width 20 over 400 samples of 4000 particles; the
    # sample errors are ≈ 1-2 % over a window of 7 bins.
    rng = np.random.default_rng(17)
    masses = np.array([4 / 3, 4.0])
    n, n_bins = 4000, 200
    samples = []
    for _ in range(400):
        x, v, mass = _gibbs_sample(rng, n, masses)
        samples.append(conserved_fields(x, v, mass, float(n), n_bins))
    # independent samples as "times": the equal-time correlation over |x| <= 60
    measured = measured_susceptibility(np.array(samples), np.arange(400.0), float(n), 60.0)
    expected = gibbs_susceptibility(8 / 3)
    np.testing.assert_allclose(measured, expected, atol=0.03 * np.abs(expected).max())


def _slow_correlation(phi_t, phi_0):
    """Plain loops: S(m) = (1/B) Σ_j φ(j + m) φ(j), m = −B/2 … B/2 − 1."""
    b = phi_0.size
    return np.array([sum(phi_t[(j + m) % b] * phi_0[j] for j in range(b)) / b
                     for m in range(-(b // 2), b - b // 2)])  # fmt: skip


def test_mode_correlations_match_a_plain_loop_and_follow_a_moving_pattern():
    # Fields built from a right-moving normal-mode pattern (shifted 3 bins per unit time)
    # over a uniform state: S_+ peaks at x = 3 Δ τ, and equals the explicit sum.
    rng = np.random.default_rng(3)
    modes = normal_modes(8 / 3)
    n_bins, length = 64, 128.0
    pattern = rng.standard_normal(n_bins)
    mean = np.array([1.0, 0.0, 0.5])
    fields = []
    for t in range(5):
        phi = np.zeros((3, n_bins))
        phi[2] = np.roll(pattern, 3 * t)
        phi[1] = rng.standard_normal(n_bins)
        fields.append(mean[:, None] + modes.inverse @ phi)
    fields = np.array(fields)
    out = mode_correlations(fields, np.arange(5.0), [0.0, 2.0], modes, length)
    s = out.correlation.sel(mode="sound_right", lag=2.0).values - out.attrs["ring_correction"]
    centred = fields - fields.mean(axis=(0, 2))[None, :, None]
    expected = np.mean([_slow_correlation((modes.transform @ centred[k + 2])[2],
                                          (modes.transform @ centred[k])[2])
                        for k in range(3)], axis=0)  # fmt: skip
    np.testing.assert_allclose(s, expected, atol=1e-12)
    assert out.x.values[np.argmax(s)] == pytest.approx(6 * length / n_bins)


def test_bad_lags_are_refused():
    modes = normal_modes(8 / 3)
    fields = np.ones((4, 3, 8))
    with pytest.raises(ValueError, match="multiples"):
        mode_correlations(fields, np.arange(4.0), [1.5], modes, 8.0)
    with pytest.raises(ValueError, match="multiples"):
        mode_correlations(fields, np.arange(4.0), [4.0], modes, 8.0)


def test_elastic_gas_correlations_conserve_weight_and_move_at_the_sound_speed():
    # Conservation makes the ring's weight exactly 1 at every lag; the sound peak's
    # centre moves at c = √(9/8) (tolerance: the peak's width over the root of the
    # independent samples, ≈ 3 %, times three).
    out = sound_peak_run(4000, gamma="1/3", t_max=200.0, spacing=10.0, lags=[0.0, 50.0],
                         n_bins=1000, seed=5)  # fmt: skip
    dx = out.attrs["bin_width"]
    np.testing.assert_allclose(out.correlation.sum("x").values * dx, 1.0, atol=1e-9)
    at0 = out.correlation.sel(lag=0.0).values
    np.testing.assert_allclose(at0[:, out.x.size // 2], 1 / dx, rtol=0.05)
    s = out.correlation.sel(mode="sound_right", lag=50.0).values
    c = out.attrs["speed"]
    _, centre, variance = peak_moments(s, out.x.values, c * 50.0, 40.0)
    assert centre == pytest.approx(c * 50.0, rel=0.1)
    assert 0 < variance < 40.0**2


def _synthetic_runs(shape_of_lag, lags, rng, realisations=4, noise=2e-4):
    """Datasets shaped like :func:`sound_peak_run`'s, S_± = the given peak plus noise."""
    import xarray as xr

    n_bins, width = 4000, 2.0
    x = (np.arange(n_bins) - n_bins // 2) * width
    c = 1.0
    runs = []
    for _ in range(realisations):
        corr = np.zeros((3, len(lags), n_bins))
        for i, lag in enumerate(lags):
            corr[2, i] = shape_of_lag(x - c * lag, lag) + noise * rng.standard_normal(n_bins)
            corr[0, i] = shape_of_lag(-x - c * lag, lag) + noise * rng.standard_normal(n_bins)
        coords = {"mode": ["sound_left", "heat", "sound_right"], "lag": np.asarray(lags), "x": x}
        attrs = {
            "kpz_coupling": 1.5,
            "speed": c,
            "collisions": 1,
            "wall_time_s": 1.0,
            "collisions_per_second": 1.0,
            "n_particles": n_bins * 2,
            "t_max": 1.0,
        }
        runs.append(xr.Dataset({"correlation": (("mode", "lag", "x"), corr)}, coords, attrs))
    return runs


def test_collapse_recovers_kpz_scaling_and_tells_it_from_diffusion():
    rng = np.random.default_rng(8)
    lags = [0.0, 100.0, 200.0, 400.0, 800.0]

    def kpz(u, lag):
        scale = (1.5 * lag) ** (2 / 3) if lag > 0 else 1.0
        return kpz_scaling_function(u / scale) / scale

    out = collapse(_synthetic_runs(kpz, lags, rng), window=5.0)
    assert out.attrs["dynamic_exponent"] == pytest.approx(1.5, abs=0.02)
    np.testing.assert_allclose(out.fitted_coupling.values[1:], 1.5, rtol=0.03)
    np.testing.assert_allclose(out.fitted_speed.values[1:], 1.0, atol=0.05)
    np.testing.assert_allclose(out.peak_weight.values[1:], 1.0, atol=0.02)
    assert np.all(out.max_deviation.values[1:] < 0.1)
    assert np.all(out.chi2_kpz.values[1:] < out.chi2_gaussian.values[1:])
    assert out.attrs["k_exponent"] == pytest.approx(1.5, abs=0.03)
    found = np.isfinite(out.half_decay_time.values)
    assert found.sum() >= 5
    np.testing.assert_allclose(out.half_decay_time.values[found],
                               out.half_decay_time_kpz.values[found], rtol=0.03)  # fmt: skip

    def diffusive(u, lag):
        var = 2 * 3.0 * max(lag, 1.0)
        return np.exp(-0.5 * u**2 / var) / np.sqrt(2 * np.pi * var)

    out = collapse(_synthetic_runs(diffusive, lags, rng), window=5.0)
    assert out.attrs["dynamic_exponent"] == pytest.approx(2.0, abs=0.05)
    assert np.all(out.chi2_gaussian.values[1:] < out.chi2_kpz.values[1:])
    assert out.attrs["k_exponent"] == pytest.approx(2.0, abs=0.1)


def _peaks_config(**change):
    base = {"systems": {"hard_point": {"rule": "constant", "gamma": "1/3", "epsilon": 1.0}},
            "n_particles": 2000, "t_max": 200.0, "spacing": 10.0, "lags": [20.0, 50.0],
            "bin_width": 2.0, "realisations": 2, "window": 5.0}  # fmt: skip
    base.update(change)
    return {"run_name": "t", "base_seed": 1, "sound_peaks": base}


@pytest.mark.parametrize(
    ("change", "key"),
    [
        ({"n_particles": 2001}, "sound_peaks.n_particles"),
        ({"compare": ["hard_point", "nope"]}, r"sound_peaks.compare\[1\]"),
        ({"bin_width": 3.0}, "sound_peaks.bin_width"),
        ({"t_max": 205.0}, "sound_peaks.t_max"),
        ({"lags": [20.0, 55.0]}, r"sound_peaks.lags\[1\]"),
        ({"lags": [20.0, 400.0]}, r"sound_peaks.lags\[1\]"),
        ({"lags": [20.0, 800.0], "t_max": 1000.0}, "sound_peaks.lags"),  # peaks meet
        ({"systems": {"a": {"rule": "constant", "gamma": "1/3", "epsilon": 0.9}}},
         "sound_peaks.systems.a.epsilon"),
        ({"systems": {"a": {"rule": "approximate", "gamma": "1"}}}, "sound_peaks.systems.a.gamma"),
    ],
)  # fmt: skip
def test_sound_peak_config_errors_name_the_key(change, key):
    from restitution.config import ConfigError, check_config

    check_config(_peaks_config())
    with pytest.raises(ConfigError, match=key):
        check_config(_peaks_config(**change))


def test_width_models_recover_the_law_they_were_drawn_from():
    from restitution.gas.sound_peaks import KPZ_VARIANCE, _width_models

    lags = np.array([250.0, 500.0, 1000.0, 2000.0, 4000.0])
    lam, d = 1.2, 0.6
    width = np.sqrt(KPZ_VARIANCE * (lam * lags) ** (4 / 3) + 2 * d * lags)
    out = _width_models(lags, width, 1e-3 * width, lam)
    assert out["crossover_coefficient"] == pytest.approx(d, rel=1e-9)
    assert out["crossover_chi2"] == pytest.approx(0.0, abs=1e-12)
    ratio = width**2 / (KPZ_VARIANCE * (lam * lags) ** (4 / 3)) - 1
    np.testing.assert_allclose(ratio, (out["crossover_time"] / lags) ** (1 / 3), rtol=1e-9)
    assert out["diffusive_chi2"] > 100 and out["kpz_free_chi2"] > 100
    pure = np.sqrt(KPZ_VARIANCE * (lam * lags) ** (4 / 3))
    out = _width_models(lags, pure, 1e-3 * pure, lam)
    assert out["kpz_free_coefficient"] == pytest.approx(lam, rel=1e-9)
    assert out["crossover_coefficient"] == pytest.approx(0.0, abs=1e-9)


def test_an_approximate_rule_system_needs_the_fit_of_its_gamma():
    from pathlib import Path

    import yaml

    from restitution.config import ConfigError, check_config

    path = Path(__file__).resolve().parents[1] / "config" / "config.yaml"
    config = yaml.safe_load(path.read_text())
    check_config(config)  # the default config: its rods' gammas are fitted
    config["sound_peaks"]["systems"] = {"rods": {"rule": "approximate", "gamma": "2/3"}}
    with pytest.raises(ConfigError, match="sound_peaks.systems.rods.gamma"):
        check_config(config)
