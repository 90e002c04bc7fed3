"""Equilibrium space–time correlations of the gas' normal modes: the sound peaks.

The conserved fields u = (n, g, e) are binned on the ring (bins of width Δ) at a
series of times; the normal modes φ = R (u − ū) of :mod:`.hydrodynamics` are
correlated between every pair of times a lag τ apart (time origins), and across the
ring by FFT:

    S_α(x, τ) = ⟨φ_α(x' + x, t₀ + τ) φ_α(x', t₀)⟩,  averaged over x' and t₀.

With R C Rᵀ = 1 each bin's φ has variance 1/Δ, so S_α(x, 0) = δ(x) and, for an infinite
system, ∫ S_α(x, τ) dx = 1 at every τ (the fields are conserved). On a ring the
totals are fixed, so Σ_x φ_α = 0 and the ring's ∫ S_α vanishes: the peak's unit
weight is balanced by a uniform −1/L, which :func:`mode_correlations` adds back
(``ring_correction``). The right-moving sound mode's peak is then compared with
(λ_s τ)^{−2/3} f_KPZ((x − c τ)/(λ_s τ)^{2/3}) (:mod:`.kpz`), valid while the two
sound peaks do not meet across the ring (2cτ plus their widths below L).

References
----------
.. [1] C. B. Mendl and H. Spohn, "Equilibrium time-correlation functions for
   one-dimensional hard-point systems", Phys. Rev. E 90, 012147 (2014).
.. [2] H. Spohn, J. Stat. Phys. 154, 1191–1227 (2014).
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr

from ..rods.ratios import parse_gamma
from .hydrodynamics import MODES, NormalModes, kpz_coupling, normal_modes
from .simulation import simulate

__all__ = ["conserved_fields", "mode_correlations", "peak_moments", "sound_peak_run"]


def conserved_fields(position, velocity, mass, length, n_bins, internal_energy=None):
    """(n, g, e) per unit length in ``n_bins`` equal bins of the ring: shape (3, n_bins).

    ``internal_energy``: each particle's energy besides ½ m v² (N_mod T_B for rods
    whose baths exchange energy with the translation; None for point particles).
    """
    position, velocity, mass = (np.asarray(a, dtype=float) for a in (position, velocity, mass))
    width = length / n_bins
    bins = np.floor(np.mod(position, length) / width).astype(np.int64) % n_bins
    energy = 0.5 * mass * velocity**2
    if internal_energy is not None:
        energy = energy + np.asarray(internal_energy, dtype=float)
    fields = [np.bincount(bins, weights=w, minlength=n_bins) / width
              for w in (np.ones_like(mass), mass * velocity, energy)]  # fmt: skip
    return np.array(fields)


def mode_correlations(fields, times, lags, modes: NormalModes, length):
    """S_α(x, τ) of the normal modes from fields at ``times`` (module docstring).

    Parameters
    ----------
    fields : array, shape (n_times, 3, n_bins)
        :func:`conserved_fields` at each time.
    times : array, shape (n_times,)
        Equally spaced times.
    lags : sequence of float
        τ, each a multiple of the spacing of ``times``; every pair of times τ apart is
        a time origin.
    modes : NormalModes
        R and the mean state's speeds (:func:`.hydrodynamics.normal_modes`).
    length : float
        L of the ring.

    Returns
    -------
    xarray.Dataset
        ``correlation`` (mode, lag, x) with the ring's −1/L added back, x centred on 0
        (the bin offset times Δ), and ``origins`` (lag): the number of time origins.
    """
    fields = np.asarray(fields, dtype=float)
    times = np.asarray(times, dtype=float)
    n_bins = fields.shape[-1]
    width = length / n_bins
    spacing = np.diff(times)
    if times.size > 1 and not np.allclose(spacing, spacing[0], rtol=1e-9):
        raise ValueError("times must be equally spaced")
    step = spacing[0] if times.size > 1 else 1.0
    offsets = np.rint(np.asarray(lags, dtype=float) / step).astype(np.int64)
    if np.any(np.abs(offsets * step - np.asarray(lags)) > 1e-9 * max(step, 1.0)) or np.any(
        (offsets < 0) | (offsets >= times.size)
    ):
        raise ValueError(f"lags must be multiples of the time spacing {step} within the run")
    mean = fields.mean(axis=(0, 2))  # the conserved totals fix it, to rounding
    phi = np.einsum("ab,tbx->tax", modes.transform, fields - mean[None, :, None])
    spectra = np.fft.rfft(phi, axis=-1)
    out = np.zeros((3, offsets.size, n_bins))
    origins = np.zeros(offsets.size, dtype=np.int64)
    for i, d in enumerate(offsets):
        pairs = spectra[d:] * np.conj(spectra[: times.size - d])
        out[:, i] = np.fft.irfft(pairs.mean(axis=0), n=n_bins, axis=-1) / n_bins
        origins[i] = times.size - d
    x = (np.arange(n_bins) - n_bins // 2) * width
    out = np.roll(out, n_bins // 2, axis=-1) + 1.0 / length
    return xr.Dataset(
        {
            "correlation": (("mode", "lag", "x"), out, {"units": "N/L", "long_name":
                "S_alpha(x, tau) of the normal modes, ring's -1/L added back"}),
            "origins": ("lag", origins, {"units": "1", "long_name": "time origins averaged"}),
        },
        coords={
            "mode": ("mode", list(MODES)),
            "lag": ("lag", np.asarray(lags, dtype=float), {"units": "L sqrt(mu/T0)/N",
                "long_name": "lag tau"}),
            "x": ("x", x, {"units": "L/N", "long_name": "distance x (bin offsets)"}),
        },
        attrs={"bin_width": float(width), "ring_correction": 1.0 / length},
    )  # fmt: skip


def peak_moments(correlation, x, centre, half_width):
    """Weight, mean and variance of a peak in the window |x − centre| ≤ half_width.

    ``correlation`` and ``x`` are 1-d; the moments are sums times the bin width.
    Returns (weight, mean, variance).
    """
    x = np.asarray(x, dtype=float)
    s = np.asarray(correlation, dtype=float)
    inside = np.abs(x - centre) <= half_width
    dx = x[1] - x[0]
    weight = s[inside].sum() * dx
    mean = (s[inside] * x[inside]).sum() * dx / weight
    variance = (s[inside] * (x[inside] - mean) ** 2).sum() * dx / weight
    return float(weight), float(mean), float(variance)


def sound_peak_run(n_particles, *, gamma, t_max, spacing, lags, n_bins, seed, rule="constant",
                   epsilon=1.0, n_modes=None, **simulate_kwargs):  # fmt: skip
    """One equilibrium run of the gas and its normal-mode correlations.

    The gas starts in equilibrium (``initial="equilibrium"``: uniform positions,
    Maxwellian velocities at T = 1, the Gibbs state of the elastic gas) and is observed
    every ``spacing`` up to ``t_max``; every pair of observations ``lag`` apart is a time
    origin of :func:`mode_correlations`. The default rule (``"constant"`` with ε = 1)
    is the elastic alternating-mass hard-point gas, masses Γ₁ and Γ₂ of ``gamma``; its
    normal modes are those of point particles (c_v = 1/2). Other rules count each rod's
    bath energy N_mod T_B in the energy field and use c_v = 1/2 + N_mod (Gibbs
    susceptibility; the rods' stationary state is not exactly Gibbs, docs/findings.md).

    Returns an :class:`xarray.Dataset`: ``correlation`` (mode, lag, x), ``origins``, and
    in the attributes the theory's speed c and λ_s, the run's collisions, collisions
    per second and wall time.
    """
    ratio = parse_gamma(gamma)
    times = np.arange(0.0, t_max + 0.5 * spacing, spacing)
    kwargs = dict(simulate_kwargs)
    if n_modes is not None:
        kwargs["n_modes"] = n_modes
    wall0 = time.perf_counter()
    ds = simulate(n_particles, rule=rule, epsilon=epsilon if rule == "constant" else None,
                  gamma=gamma, t_max=float(times[-1]), seed=seed, initial="equilibrium",
                  snapshot_times=times, n_log_times=2, n_linear_times=2, **kwargs)  # fmt: skip
    if ds.attrs["status"] != "completed":
        raise RuntimeError(f"the run stopped early: {ds.attrs['status']}")
    mass = np.where(np.arange(n_particles) % 2 == 0, ratio.period_short, ratio.period_long)
    elastic = rule == "constant"
    internal = None if elastic else ds.attrs["n_modes"] * ds.bath_temperature.values
    fields = np.array([
        conserved_fields(ds.position.values[i], ds.velocity.values[i], mass, n_particles,
                         n_bins, None if internal is None else internal[i])
        for i in range(times.size)])  # fmt: skip
    heat_capacity = 0.5 if elastic else 0.5 + ds.attrs["n_modes"]
    modes = normal_modes(float(mass.mean()), 1.0, 1.0, heat_capacity)
    out = mode_correlations(fields, times, lags, modes, float(n_particles))
    out.attrs.update({
        "speed": float(modes.speeds[2]), "kpz_coupling": kpz_coupling(modes),
        "heat_capacity": heat_capacity, "mean_mass": float(mass.mean()),
        "collisions": int(ds.attrs["n_collisions"]),
        "collisions_per_second": float(ds.attrs["collisions_per_second"]),
        "wall_time_s": time.perf_counter() - wall0, "energy_drift": ds.attrs["energy_drift"],
        "rule": rule, "gamma": str(gamma), "n_particles": int(n_particles),
        "t_max": float(times[-1]), "spacing": float(spacing)})  # fmt: skip
    return out
