"""S(k, ω) and S(k) from in-run density modes, checked on the ideal gas (thesis ch. 3.5.1)."""

import numpy as np
import pytest
import xarray as xr

from restitution.gas import (
    dynamic_structure_factor,
    intermediate_scattering_function,
    simulate,
    static_structure_factor,
)
from restitution.gas.benchmark import DEFAULT_PBETA
from restitution.gas.brillouin import (
    adiabatic_sound_speed,
    fit_sound_modes,
    sound_mode_model,
    sound_speed,
)

PBETA = DEFAULT_PBETA  # the γ = 4/5 thesis-form fit of the default run


@pytest.fixture(scope="module")
def ideal_gas():
    # Equal masses (γ = 1) and ε = 1: particles only exchange velocities, so the density
    # is that of free particles with the initial Maxwell velocities (T = 1, m = 2).
    return simulate(1000, rule="constant", epsilon=1.0, gamma="1", t_max=4000.0, seed=1,
                    density_modes=40, sample_interval=0.5)  # fmt: skip


def test_density_modes_match_direct_sum():
    ds = simulate(50, rule="constant", epsilon=1.0, t_max=3.0, seed=2, density_modes=5,
                  sample_interval=1.0, snapshot_times=[3.0])  # fmt: skip
    x = ds.position.isel(snapshot_time=0).values
    k = ds.k.values
    direct = np.exp(1j * k[None, :] * x[:, None]).sum(axis=0)
    np.testing.assert_allclose(ds.density_modes.isel(time_sample=-1).values, direct, atol=1e-9)


def test_ideal_gas_static_structure_factor_is_one(ideal_gas):
    s = static_structure_factor(ideal_gas).values
    # Each |ρ_k|²/N is exponential (mean 1); ~4000/(1/(k v)) independent values per k.
    assert s[5:].mean() == pytest.approx(1.0, abs=0.05)


def test_ideal_gas_free_streaming_form(ideal_gas):
    """S(k, ω) = √(2π)/(k v) exp(−ω²/(2k²v²)), v² = T/m = 1/2, within the Welch noise."""
    skw = dynamic_structure_factor(ideal_gas, segments=8)
    k, om = skw.k.values, skw.omega.values
    v = np.sqrt(0.5)
    ratios = []
    for i in range(15, 40):
        sel = np.abs(om) < 2 * k[i] * v
        exact = np.sqrt(2 * np.pi) / (k[i] * v) * np.exp(-(om[sel] ** 2) / (2 * (k[i] * v) ** 2))
        ratios.append(skw.values[i, sel] / exact)
    ratios = np.concatenate(ratios)
    # 8 segments: each bin's ratio has spread ~1/√8; ~1000 bins → mean to ±0.02.
    assert ratios.mean() == pytest.approx(1.0, abs=0.06)


def test_f_sum_rule(ideal_gas):
    """∫ ω² S(k, ω) dω/2π = k² T ⟨1/m⟩ (T = 1, m = 2)."""
    skw = dynamic_structure_factor(ideal_gas, segments=8)
    dw = float(skw.omega[1] - skw.omega[0])
    moment = (skw * skw.omega**2).sum("omega").values * dw / (2 * np.pi)
    k = skw.k.values
    ratio = moment[10:] / (k[10:] ** 2 * 0.5)
    assert ratio.mean() == pytest.approx(1.0, abs=0.05)


def test_parseval_with_rectangular_window(ideal_gas):
    """Without a window the ω-integral of S(k, ω) is exactly the time-averaged |ρ_k|²/N."""
    segments = 4
    skw = dynamic_structure_factor(ideal_gas, segments=segments, window="boxcar")
    dw = float(skw.omega[1] - skw.omega[0])
    total = skw.sum("omega").values * dw / (2 * np.pi)
    rho = ideal_gas.density_modes.values
    used = (rho.shape[0] // segments) * segments
    direct = (np.abs(rho[:used]) ** 2).mean(axis=0) / 1000
    np.testing.assert_allclose(total, direct, rtol=1e-10)


def test_intermediate_scattering_function_matches_direct_average():
    """F(k, t) by FFT equals the plain average over all pairs of samples a lag apart."""
    rng = np.random.default_rng(3)
    n, nk = 300, 3
    rho = rng.normal(size=(n, nk)) + 1j * rng.normal(size=(n, nk))
    ds = xr.Dataset(
        {"density_modes": (("time_sample", "k"), rho)},
        coords={"time_sample": 0.5 * np.arange(n), "k": [0.1, 0.2, 0.3]},
        attrs={"n_particles": 7},
    )
    f = intermediate_scattering_function(ds, max_lag=20.0)
    direct = np.array([[np.mean(rho[m:, i] * np.conj(rho[: n - m, i])).real / 7
                        for m in range(f.sizes["lag"])] for i in range(nk)])  # fmt: skip
    np.testing.assert_allclose(f.values, direct, rtol=1e-10, atol=1e-12)
    assert f.lag.values[-1] == 20.0


def test_sound_mode_fit_recovers_known_parameters():
    """Noise-free hydrodynamic F(k, t) in, its parameters out."""
    k = np.array([0.01, 0.02])
    lag = np.arange(0.0, 6000.0, 2.0)
    truth = {"rayleigh_fraction": [0.08, 0.05], "sound_frequency": 0.74 * k,
             "attenuation": 10 * k**2, "asymmetry": [0.05, 0.1],
             "heat_rate": [2e-3, 5e-3]}  # fmt: skip
    fits = xr.Dataset({n: ("k", np.asarray(v, dtype=float)) for n, v in truth.items()},
                      coords={"k": k})  # fmt: skip
    fkt = 1.3 * sound_mode_model(lag, fits)  # S(k) = 1.3 divides out
    got = fit_sound_modes(fkt, speed_guess=0.7)
    for name, value in truth.items():
        np.testing.assert_allclose(got[name].values, value, rtol=1e-4, err_msg=name)


@pytest.fixture(scope="module")
def vibrating_gas_fits():
    """Eight equilibrium runs of vibrating rods (N = 1000): fits of F(k, t), n = 1 ... 5."""
    fits, temperatures, f_sums = [], [], []
    for seed in range(8):
        ds = simulate(1000, rule="approximate", pbeta=PBETA, t_max=2.0e4, seed=seed,
                      initial="equilibrium", density_modes=5, sample_interval=2.0)  # fmt: skip
        temperature = 2 * float(ds.kinetic_energy.mean()) / 1000
        c_ad, _ = adiabatic_sound_speed(temperature, ds.attrs["n_modes"], 0.8)
        fits.append(fit_sound_modes(intermediate_scattering_function(ds), speed_guess=c_ad))
        temperatures.append(temperature)
        skw = dynamic_structure_factor(ds, segments=4)
        dw = float(skw.omega[1] - skw.omega[0])
        f_sums.append((skw * skw.omega**2).sum("omega").values * dw / (2 * np.pi)
                      / (skw.k.values**2 * temperature * np.mean([1 / 1.8, 1 / 2.25])))  # fmt: skip
    return xr.concat(fits, dim="seed"), float(np.mean(temperatures)), np.concatenate(f_sums)


def test_sound_speed_is_adiabatic_not_isothermal(vibrating_gas_fits):
    """c_s = √(γ_ad T/⟨m⟩) within 3 %, and the isothermal √(T/⟨m⟩) (4.5 % lower) rejected.

    40 independent modes (8 seeds × 5 k, kℓ ≤ 0.06) give c_s to about 0.6 %.
    """
    fits, temperature, _ = vibrating_gas_fits
    c_ad, c_iso = adiabatic_sound_speed(temperature, 10, 0.8)
    result = sound_speed(fits, min_periods=10)
    assert result["n_modes_used"] >= 30
    assert result["speed_err"] < 0.01 * c_ad  # sharp enough to tell the two apart
    assert abs(result["speed"] / c_ad - 1) < 0.03
    assert abs(result["speed"] - c_ad) < 3 * result["speed_err"]
    assert result["speed"] - c_iso > 4 * result["speed_err"]


def test_vibrating_gas_f_sum_rule(vibrating_gas_fits):
    """∫ ω² S(k, ω) dω/2π = k² T ⟨1/m⟩ for the vibrating rods, pooled over seeds and k.

    Each mode's ratio scatters by ~20 % (the current j_k is a slow hydrodynamic
    variable); 40 modes pin the mean to ±3 %, tested at 3σ.
    """
    ratios = vibrating_gas_fits[2]
    err = ratios.std(ddof=1) / np.sqrt(ratios.size)
    assert err < 0.04
    assert abs(ratios.mean() - 1) < 3 * err
