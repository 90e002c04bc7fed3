"""S(k, ω) and S(k) from in-run density modes, checked on the ideal gas (thesis ch. 3.5.1)."""

import numpy as np
import pytest

from restitution.gas import dynamic_structure_factor, simulate, static_structure_factor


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
