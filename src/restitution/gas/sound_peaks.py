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
from scipy import optimize, stats

from .hydrodynamics import (
    FIELDS,
    MODES,
    NormalModes,
    euler_jacobian,
    gibbs_susceptibility,
    kpz_coupling,
    normal_modes,
)
from .kpz import kpz_scaling_function
from .simulation import rod_masses, simulate

__all__ = ["collapse", "conserved_fields", "field_correlations", "measured_susceptibility",
           "mode_correlations", "peak_moments", "project_modes", "sound_peak_run"]  # fmt: skip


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


def _offsets(times, lags):
    spacing = np.diff(times)
    if times.size > 1 and not np.allclose(spacing, spacing[0], rtol=1e-9):
        raise ValueError("times must be equally spaced")
    step = spacing[0] if times.size > 1 else 1.0
    offsets = np.rint(np.asarray(lags, dtype=float) / step).astype(np.int64)
    if np.any(np.abs(offsets * step - np.asarray(lags)) > 1e-9 * max(step, 1.0)) or np.any(
        (offsets < 0) | (offsets >= times.size)
    ):
        raise ValueError(f"lags must be multiples of the time spacing {step} within the run")
    return offsets


def field_correlations(fields, times, lags):
    """S_ab(x, τ) = ⟨δu_a(x' + x, t₀ + τ) δu_b(x', t₀)⟩ of the fields, as the ring gives it
    (no −C/L added back), x centred on 0: shape (3, 3, n_lags, n_bins), and the number
    of time origins per lag. Arguments as :func:`mode_correlations`."""
    fields = np.asarray(fields, dtype=float)
    times = np.asarray(times, dtype=float)
    offsets = _offsets(times, lags)
    n_bins = fields.shape[-1]
    mean = fields.mean(axis=(0, 2))  # the conserved totals fix it, to rounding
    spectra = np.fft.rfft(fields - mean[None, :, None], axis=-1)
    out = np.zeros((3, 3, offsets.size, n_bins))
    for i, d in enumerate(offsets):
        pairs = spectra[d:, :, None] * np.conj(spectra[: times.size - d, None, :])
        out[:, :, i] = np.fft.irfft(pairs.mean(axis=0), n=n_bins, axis=-1) / n_bins
    return np.roll(out, n_bins // 2, axis=-1), times.size - offsets


def project_modes(field_correlation, modes: NormalModes, length):
    """S_α = Σ_ab R_αa S_ab R_αb, the diagonal of R S Rᵀ, with the ring's −1/L added back
    (R C Rᵀ = 1 turns the fields' −C/L into −1/L per mode)."""
    projected = np.einsum("ai,ij...,aj->a...", modes.transform, field_correlation,
                          modes.transform)  # fmt: skip
    return projected + 1.0 / length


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
        (the bin offset times Δ); ``field_correlation`` (field, field_, lag, x), the
        fields' correlations as the ring gives them (to project on other modes with
        :func:`project_modes`); and ``origins`` (lag): the number of time origins.
    """
    fields = np.asarray(fields, dtype=float)
    n_bins = fields.shape[-1]
    width = length / n_bins
    raw, origins = field_correlations(fields, times, lags)
    out = project_modes(raw, modes, length)
    x = (np.arange(n_bins) - n_bins // 2) * width
    field = {"units": "1", "long_name": "conserved field (number, momentum, energy)"}
    return xr.Dataset(
        {
            "correlation": (("mode", "lag", "x"), out, {"units": "N/L", "long_name":
                "S_alpha(x, tau) of the normal modes, ring's -1/L added back"}),
            "field_correlation": (("field", "field_", "lag", "x"), raw, {"units":
                "field units squared per L/N", "long_name":
                "S_ab(x, tau) of the conserved fields as the ring gives them"}),
            "origins": ("lag", origins, {"units": "1", "long_name": "time origins averaged"}),
        },
        coords={
            "mode": ("mode", list(MODES), {"units": "1", "long_name":
                "normal mode (left-moving sound, heat, right-moving sound)"}),
            "field": ("field", list(FIELDS), field),
            "field_": ("field_", list(FIELDS), field),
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


def measured_susceptibility(fields, times, length, reach):
    """C = ∫ ⟨δu_a(x) δu_b(0)⟩ dx per unit length, from binned fields (n_times, 3, n_bins).

    The equal-time field correlation is summed over |x| ≤ ``reach`` (to include static
    correlations longer than a bin; for the Gibbs state of point particles they are
    δ-correlated) and divided by 1 − w/L, w the window's width, for the −C/L that the
    ring's fixed totals subtract everywhere.
    """
    fields = np.asarray(fields, dtype=float)
    n_bins = fields.shape[-1]
    width = length / n_bins
    raw, _ = field_correlations(fields, np.asarray(times, dtype=float), [0.0])
    x = (np.arange(n_bins) - n_bins // 2) * width
    inside = np.abs(x) <= reach
    return raw[:, :, 0, inside].sum(axis=-1) * width / (1.0 - inside.sum() * width / length)


def sound_peak_run(n_particles, *, gamma, t_max, spacing, lags, n_bins, seed, rule="constant",
                   epsilon=1.0, n_modes=None, susceptibility="gibbs", warmup=0.0,
                   susceptibility_reach=50.0, **simulate_kwargs):  # fmt: skip
    """One equilibrium run of the gas and its normal-mode correlations.

    The gas starts in equilibrium (``initial="equilibrium"``: uniform positions,
    Maxwellian velocities at T = 1, the Gibbs state of the elastic gas) and is observed
    every ``spacing`` for ``t_max`` after ``warmup``; every pair of observations ``lag``
    apart is a time origin of :func:`mode_correlations`. The default rule
    (``"constant"`` with ε = 1) is the elastic alternating-mass hard-point gas, masses
    Γ₁ and Γ₂ of ``gamma``; its normal modes are those of point particles (c_v = 1/2).
    Other rules count each rod's bath energy N_mod T_B in the energy field and use
    c_v = 1/2 + N_mod. The modes are normalised by the Gibbs susceptibility
    (``susceptibility="gibbs"``) or by the one the run measures (``"measured"``,
    :func:`measured_susceptibility` over ``susceptibility_reach``; the rods' stationary
    state is not Gibbs, docs/findings.md); further keywords (``pbeta``, …) go to
    :func:`.simulation.simulate`.

    Returns an :class:`xarray.Dataset`: ``correlation`` (mode, lag, x), ``origins``, and
    in the attributes the theory's speed c and λ_s, the run's collisions, collisions
    per second and wall time.
    """
    times = warmup + np.arange(0.0, t_max + 0.5 * spacing, spacing)
    kwargs = dict(simulate_kwargs)
    if n_modes is not None:
        kwargs["n_modes"] = n_modes
    wall0 = time.perf_counter()
    ds = simulate(n_particles, rule=rule, epsilon=epsilon if rule == "constant" else None,
                  gamma=gamma, t_max=float(times[-1]), seed=seed, initial="equilibrium",
                  snapshot_times=times, n_log_times=2, n_linear_times=2, **kwargs)  # fmt: skip
    if ds.attrs["status"] != "completed":
        raise RuntimeError(f"the run stopped early: {ds.attrs['status']}")
    mass = rod_masses(n_particles, gamma)
    elastic = rule == "constant"
    internal = None if elastic else ds.attrs["n_modes"] * ds.bath_temperature.values
    fields = np.array([
        conserved_fields(ds.position.values[i], ds.velocity.values[i], mass, n_particles,
                         n_bins, None if internal is None else internal[i])
        for i in range(times.size)])  # fmt: skip
    heat_capacity = 0.5 if elastic else 0.5 + ds.attrs["n_modes"]
    measured = measured_susceptibility(fields, times, float(n_particles), susceptibility_reach)
    gibbs = gibbs_susceptibility(float(mass.mean()), 1.0, 1.0, heat_capacity)
    if susceptibility not in ("gibbs", "measured"):
        raise ValueError(f"susceptibility must be 'gibbs' or 'measured' (got {susceptibility!r})")
    chosen = gibbs if susceptibility == "gibbs" else measured
    modes = normal_modes(float(mass.mean()), 1.0, 1.0, heat_capacity, susceptibility=chosen)
    out = mode_correlations(fields, times, lags, modes, float(n_particles))
    # A C is symmetric for a thermodynamically consistent C; for a measured C its
    # asymmetry says how far the stationary state is from one the Euler currents fit.
    ac = euler_jacobian(float(mass.mean()), 1.0, 1.0, heat_capacity) @ chosen
    asymmetry = float(np.abs(ac - ac.T).max() / np.abs(ac).max())
    unit = {"units": "1"}
    out["susceptibility"] = (("field", "field_"), measured, unit | {"long_name":
                             "measured C = cov(u_a, u_b) x bin width"})  # fmt: skip
    out["susceptibility_gibbs"] = (("field", "field_"), gibbs, unit | {"long_name":
                                   "C of the Gibbs state"})  # fmt: skip
    out.attrs.update({
        "speed": float(modes.speeds[2]), "kpz_coupling": kpz_coupling(modes),
        "kpz_coupling_gibbs": kpz_coupling(normal_modes(float(mass.mean()), 1.0, 1.0,
                                                        heat_capacity)),
        "heat_capacity": heat_capacity, "mean_mass": float(mass.mean()),
        "collisions": int(ds.attrs["n_collisions"]),
        "collisions_per_second": float(ds.attrs["collisions_per_second"]),
        "wall_time_s": time.perf_counter() - wall0, "energy_drift": ds.attrs["energy_drift"],
        "rule": rule, "gamma": str(gamma), "n_particles": int(n_particles),
        "t_max": float(t_max), "warmup": float(warmup), "spacing": float(spacing),
        "susceptibility_reach": float(susceptibility_reach),
        "susceptibility_used": susceptibility, "susceptibility_asymmetry": asymmetry})  # fmt: skip
    return out


#: ∫ y² f_KPZ(y) dy (Prähofer & Spohn 2004).
KPZ_VARIANCE = 0.510523


def _mirror(values):
    """values(−x) on the grid x_m = (m − B/2) Δ of :func:`mode_correlations` (B even)."""
    return np.roll(values[..., ::-1], 1, axis=-1)


def _peak_fit(x, s, err, lag, shape, guess):
    """Least-squares (λ, c) of s ≈ (λτ)^{−2/3} shape((x − cτ)/(λτ)^{2/3}), weights 1/err."""

    def residual(p):
        scale = (p[0] * lag) ** (2 / 3)
        return (s - shape((x - p[1] * lag) / scale) / scale) / err

    fit = optimize.least_squares(residual, guess, bounds=([1e-6, 0.0], [np.inf, np.inf]))
    dof = max(x.size - 2, 1)
    return fit.x, float(np.sum(fit.fun**2) / dof)


def _kpz_half_wavenumber():
    """q_½ with ∫ f_KPZ(y) cos(q y) dy = ½ (f_KPZ is even, so its transform is real)."""
    y = np.linspace(-9.0, 9.0, 18001)
    f = kpz_scaling_function(y)

    def transform(q):
        return np.trapezoid(f * np.cos(q * y), y) - 0.5

    return optimize.brentq(transform, 0.1, 5.0)


def half_decay_times(x, correlation, lags, centres, half_widths, wavenumbers):
    """τ_½(k): the lag at which |Ŝ(k, τ)| = |Σ_x S(x, τ) e^{−ikx} Δ| (over each lag's
    window |x − centre| ≤ half_width) falls to ½, by linear interpolation in log τ
    between the lags that bracket it; NaN where no pair of lags brackets it.

    For a peak of scaling form S = w^{−1} F((x − cτ)/w), w ∝ τ^{1/z}, the modulus is
    a function of k w alone, so τ_½ ∝ k^{−z}: the k-space width Γ(k) ∝ k^z.
    """
    dx = x[1] - x[0]
    amplitude = np.empty((len(lags), len(wavenumbers)))
    for i, (centre, half) in enumerate(zip(centres, half_widths, strict=True)):
        inside = np.abs(x - centre) <= half
        phase = np.exp(-1j * np.outer(wavenumbers, x[inside] - centre))
        amplitude[i] = np.abs(phase @ correlation[i, inside]) * dx
    log_lag = np.log(lags)
    out = np.full(len(wavenumbers), np.nan)
    for j in range(len(wavenumbers)):
        a = amplitude[:, j]
        below = np.flatnonzero((a[:-1] > 0.5) & (a[1:] <= 0.5))
        if below.size:
            i = below[0]
            frac = (a[i] - 0.5) / (a[i] - a[i + 1])
            out[j] = np.exp(log_lag[i] + frac * (log_lag[i + 1] - log_lag[i]))
    return out, amplitude


def _width_models(lags, width, width_err, lam):
    """Three one-parameter laws for the variance σ²(τ) of the sound peak, by weighted
    least squares (σ² errors 2σ δσ): NFH plus diffusion, σ² = 0.510523 (λ_s τ)^{4/3} + 2Dτ
    (the real-space form of Γ(k) = B k^{3/2} + D k² with B from NFH); pure diffusion,
    σ² = 2D'τ; KPZ with a free λ, σ² = 0.510523 (λτ)^{4/3}. Returns D, D', λ with
    errors, each law's χ² per degree of freedom, and the crossover lag τ_× at which the
    diffusive term equals NFH's (σ²/σ²_KPZ − 1 = (τ_×/τ)^{1/3})."""
    var, err = width**2, 2 * width * width_err
    if not np.all(np.isfinite(err)) or np.any(err <= 0) or lags.size < 2:
        return {}
    w = 1 / err**2
    out = {}
    for name, design, offset in (
        ("crossover", 2 * lags, KPZ_VARIANCE * (lam * lags) ** (4 / 3)),
        ("diffusive", 2 * lags, 0.0 * lags),
        ("kpz_free", KPZ_VARIANCE * lags ** (4 / 3), 0.0 * lags),
    ):
        y = var - offset
        coefficient = np.sum(w * design * y) / np.sum(w * design**2)
        coefficient_err = 1 / np.sqrt(np.sum(w * design**2))
        chi2 = float(np.sum(w * (y - coefficient * design) ** 2) / (lags.size - 1))
        if name == "kpz_free":  # the coefficient is λ^{4/3}
            coefficient_err = 0.75 * coefficient ** (-1 / 4) * coefficient_err
            coefficient = coefficient ** (3 / 4)
        out[f"{name}_coefficient"] = float(coefficient)
        out[f"{name}_coefficient_err"] = float(coefficient_err)
        out[f"{name}_chi2"] = chi2
    # σ²/σ²_KPZ − 1 = 2Dτ/(0.510523 (λ_s τ)^{4/3}) = (τ_×/τ)^{1/3}: the lag at which the
    # diffusive term equals NFH's, and past which it fades only like τ^{−1/3}
    d = out["crossover_coefficient"]
    out["crossover_time"] = float((2 * d / (KPZ_VARIANCE * lam ** (4 / 3))) ** 3) if d > 0 else 0.0
    return out


def collapse(runs, *, window=5.0, y_max=4.0, n_y=161, n_k=24):
    """Combine realisations of :func:`sound_peak_run` and hold the sound peak against KPZ.

    The right-moving peak S_+(x, τ) and the mirrored left one S_−(−x, τ) are averaged
    (parity), then over realisations (errors: their scatter over √M). In the window
    |x − cτ| ≤ ``window`` σ_KPZ(τ), σ_KPZ² = 0.510523 (λ_s τ)^{4/3}, each lag gives
    the peak's weight, centre and variance, a least-squares (λ, c) of the KPZ form and
    of a Gaussian of unit weight (its χ² per degree of freedom against the KPZ one's), and
    the collapse (λ_s τ)^{2/3} S_+ against y = (x − cτ)/(λ_s τ)^{2/3} with λ_s and c of
    the theory (no free parameter). The growth of the least-squares width gives the
    dynamic exponent z, width ∝ τ^{1/z} (KPZ z = 3/2, diffusion z = 2), the exponent of
    the peak's width in k, Γ ∝ k^z, for a peak of scaling form; and in k directly,
    :func:`half_decay_times` gives τ_½(k) ∝ k^{−z} against NFH's τ_½ = (q_½/k)^{3/2}/λ_s
    (q_½: the half point of f_KPZ's transform). :func:`_width_models` holds the widths
    against NFH plus a diffusive term, pure diffusion and KPZ with a free λ.
    """
    first = runs[0]
    lam, speed = first.attrs["kpz_coupling"], first.attrs["speed"]
    x = first.x.values
    lags = first.lag.values
    correlations = [r.correlation.values for r in runs]
    extra = {}
    if first.attrs.get("susceptibility_used") == "measured":
        # One run's C is noisy (its large-scale heat-mode fluctuations hardly change over
        # a run); normalise every run's modes by the mean over the runs instead.
        susceptibility = np.mean([r.susceptibility.values for r in runs], axis=0)
        modes = normal_modes(first.attrs["mean_mass"], 1.0, 1.0, first.attrs["heat_capacity"],
                             susceptibility=susceptibility)  # fmt: skip
        lam = kpz_coupling(modes)
        length = float(first.attrs["n_particles"])
        correlations = [project_modes(r.field_correlation.values, modes, length) for r in runs]
        spread = np.std([r.susceptibility.values for r in runs], axis=0, ddof=1)
        extra = {"susceptibility": (("field", "field_"), susceptibility, {"units": "1",
                     "long_name": "measured C, mean over the realisations"}),
                 "susceptibility_err": (("field", "field_"), spread / np.sqrt(len(runs)),
                     {"units": "1", "long_name": "its standard error"})}  # fmt: skip
    index = {name: k for k, name in enumerate(MODES)}
    peaks = np.array([0.5 * (c[index["sound_right"]] + _mirror(c[index["sound_left"]]))
                      for c in correlations])  # fmt: skip
    m = len(runs)
    mean = peaks.mean(axis=0)
    error = peaks.std(axis=0, ddof=1) / np.sqrt(m) if m > 1 else np.full_like(mean, np.nan)
    y = np.linspace(-y_max, y_max, n_y)

    def gaussian(u):
        return np.exp(-0.5 * u**2 / KPZ_VARIANCE) / np.sqrt(2 * np.pi * KPZ_VARIANCE)

    length, time_unit = "L/N", "L sqrt(mu/T0)/N"
    columns = {  # per lag: name -> (units, long name)
        "peak_weight": ("1", "weight of the sound peak in the window"),
        "peak_weight_err": ("1", "its standard error"),
        "peak_centre": (length, "centre of the sound peak"),
        "peak_centre_err": (length, "its standard error"),
        "peak_variance": (f"({length})^2", "variance of the sound peak in the window"),
        "peak_variance_err": (f"({length})^2", "its standard error"),
        "fitted_coupling": (f"(L/N)^(3/2) / ({time_unit})", "lambda of the least-squares KPZ form"),
        "fitted_speed": ("sqrt(T0/mu)", "c of the least-squares KPZ form"),
        "chi2_kpz": ("1", "chi2 per degree of freedom of the KPZ form"),
        "chi2_gaussian": ("1", "chi2 per degree of freedom of a Gaussian of unit weight"),
        "kpz_width": (length, "KPZ width sqrt(0.510523) (lambda_s tau)^(2/3)"),
        "window_bins": ("1", "bins in the window"),
        "fitted_width": (length, "standard deviation of the least-squares KPZ form"),
        "gaussian_width": (length, "standard deviation of the least-squares Gaussian"),
        "fitted_width_err": (length, "its standard error (scatter of the realisations' fits)"),
    }
    per_lag = {name: np.full(lags.size, np.nan) for name in columns}
    positive = lags > 0
    scaled, scaled_err = np.full((2, lags.size, n_y), np.nan)

    def kpz_width(coupling, lag):
        return np.sqrt(KPZ_VARIANCE) * (coupling * lag) ** (2 / 3)

    for i in np.flatnonzero(positive):
        lag = lags[i]
        sigma = kpz_width(lam, lag)
        inside = np.abs(x - speed * lag) <= window * sigma
        moments = np.array([peak_moments(p[i], x, speed * lag, window * sigma) for p in peaks])
        moment_err = moments.std(axis=0, ddof=1) / np.sqrt(m) if m > 1 else [np.nan] * 3
        err = error[i, inside] if m > 1 else np.full(inside.sum(), 1.0)
        err = np.where(err > 0, err, np.nanmedian(err))
        (lam_fit, c_fit), chi2 = _peak_fit(x[inside], mean[i, inside], err, lag,
                                           kpz_scaling_function, [lam, speed])  # fmt: skip
        (lam_gauss, _), chi2_gauss = _peak_fit(x[inside], mean[i, inside], err, lag, gaussian,
                                               [lam, speed])  # fmt: skip
        if m > 1:  # each realisation's own least-squares width, for the width's error
            guess = [lam_fit, c_fit]
            each = [_peak_fit(x[inside], p[i, inside], err * np.sqrt(m), lag,
                              kpz_scaling_function, guess)[0][0] for p in peaks]  # fmt: skip
            per_lag["fitted_width_err"][i] = kpz_width(np.array(each), lag).std(ddof=1) / np.sqrt(m)
        values = dict(zip(("peak_weight", "peak_centre", "peak_variance"), moments.mean(axis=0),
                          strict=True))  # fmt: skip
        values |= dict(zip(("peak_weight_err", "peak_centre_err", "peak_variance_err"),
                           moment_err, strict=True))  # fmt: skip
        values |= {"fitted_coupling": lam_fit, "fitted_speed": c_fit, "chi2_kpz": chi2,
                   "chi2_gaussian": chi2_gauss, "kpz_width": sigma, "window_bins": inside.sum(),
                   "fitted_width": kpz_width(lam_fit, lag),
                   "gaussian_width": kpz_width(lam_gauss, lag)}  # fmt: skip
        for name, value in values.items():
            per_lag[name][i] = value
        scale = (lam * lag) ** (2 / 3)
        u = (x - speed * lag) / scale
        scaled[i] = np.interp(y, u, scale * mean[i])
        scaled_err[i] = np.interp(y, u, scale * error[i])
    # z from the least-squares widths: the window's variance weights the noisy tails by x²
    fit = stats.linregress(np.log(lags[positive]), np.log(per_lag["fitted_width"][positive]))
    sigma = per_lag["kpz_width"][positive]
    crossover = _width_models(lags[positive], per_lag["fitted_width"][positive],
                              per_lag["fitted_width_err"][positive], lam)  # fmt: skip
    q_half = _kpz_half_wavenumber()
    k = np.geomspace(0.5 * q_half / (sigma[-1] / np.sqrt(KPZ_VARIANCE)),
                     2.0 * q_half / (sigma[0] / np.sqrt(KPZ_VARIANCE)), n_k)  # fmt: skip
    tau_half, amplitude = half_decay_times(x, mean[positive], lags[positive],
                                           speed * lags[positive], window * sigma, k)  # fmt: skip
    found = np.isfinite(tau_half)
    k_fit = stats.linregress(np.log(k[found]), np.log(tau_half[found])) if found.sum() > 2 else None
    kpz = kpz_scaling_function(y)
    deviation = np.full(lags.size, np.nan)
    deviation[positive] = np.nanmax(np.abs(scaled[positive] - kpz), axis=1)
    data = {name: ("lag", per_lag[name], {"units": units, "long_name": long_name})
            for name, (units, long_name) in columns.items()}  # fmt: skip
    data.update({
        "correlation": (("lag", "x"), mean, {"units": "N/L", "long_name":
            "S_+(x, tau), parity- and realisation-averaged"}),
        "correlation_err": (("lag", "x"), error, {"units": "N/L", "long_name":
            "its standard error over realisations"}),
        "scaled": (("lag", "y"), scaled, {"units": "1", "long_name":
            "(lambda_s tau)^(2/3) S_+ at y = (x - c tau)/(lambda_s tau)^(2/3)"}),
        "scaled_err": (("lag", "y"), scaled_err, {"units": "1", "long_name":
            "its standard error"}),
        "kpz": ("y", kpz, {"units": "1", "long_name": "f_KPZ(y) (Praehofer-Spohn)"}),
        "half_decay_time": ("k", tau_half, {"units": time_unit, "long_name":
            "lag at which |S_+(k, tau)| falls to 1/2"}),
        "half_decay_time_kpz": ("k", (q_half / k) ** 1.5 / lam, {"units": time_unit,
            "long_name": "NFH: (q_half/k)^(3/2)/lambda_s"}),
        "amplitude": (("lag_positive", "k"), amplitude, {"units": "1", "long_name":
            "|S_+(k, tau)| over the peak's window"}),
        **extra,
        "max_deviation": ("lag", deviation, {"units": "1",
            "long_name": "max |scaled - f_KPZ| over |y| <= y_max"}),
    })  # fmt: skip
    return xr.Dataset(
        data,
        coords={**({"field": first.field, "field_": first.field_} if extra else {}),
                "lag": first.lag, "x": first.x, "y": ("y", y, {"units": "1",
                "long_name": "y = (x - c tau)/(lambda_s tau)^(2/3)"}),
                "k": ("k", k, {"units": "N/L", "long_name": "wavenumber k"}),
                "lag_positive": ("lag_positive", lags[positive], {"units": time_unit,
                    "long_name": "lag tau > 0"})},
        attrs={
            "kpz_coupling": lam, "speed": speed, "realisations": m,
            "kpz_coupling_gibbs": first.attrs.get("kpz_coupling_gibbs", lam),
            "width_exponent": float(fit.slope), "width_exponent_err": float(fit.stderr),
            "dynamic_exponent": float(1 / fit.slope),
            "dynamic_exponent_err": float(fit.stderr / fit.slope**2),
            "k_exponent": float(-k_fit.slope) if k_fit else np.nan,
            "k_exponent_err": float(k_fit.stderr) if k_fit else np.nan,
            "kpz_half_wavenumber": float(q_half),
            **crossover,
            "collisions": int(sum(r.attrs["collisions"] for r in runs)),
            "wall_time_s": float(sum(r.attrs["wall_time_s"] for r in runs)),
            "collisions_per_second": float(np.mean([r.attrs["collisions_per_second"]
                                                    for r in runs])),
            "n_particles": int(first.attrs["n_particles"]), "t_max": first.attrs["t_max"],
            "window": window,
        },
    )  # fmt: skip
