"""The Brillouin line: sound speed, attenuation, Rayleigh weight (thesis ch. 3.5.1).

:func:`fit_sound_modes` fits linear hydrodynamics to the intermediate scattering
function F(k, t) in the time domain; its Fourier transform is the standard
three-line S(k, ω) (two Brillouin Lorentzians at ±ω_s of full width Γ with their
asymmetric correction, and a Rayleigh line; Hansen & McDonald, ch. 8). The time
domain needs no window and no frequency grid, so it resolves the smallest k,
whose Brillouin line spans only a few bins of a Welch spectrum; a single damped
oscillator fitted to Welch spectra instead puts ω₀ low, because it has to absorb
the Rayleigh weight and the asymmetric term (docs/findings.md).
:func:`sound_speed` turns the fits into c_s, with an error from the scatter over
independent modes, and the exponent of Γ ∝ k^α; :func:`block_fits` repeats the
fit on consecutive blocks of the run for per-k errors (batch means).

The adiabatic sound speed of the run's mixture (per particle c_v = 1/2 + N_mod,
c_p = c_v + 1, mean mass ⟨m⟩ = (Γ₁ + Γ₂)/2, p = ρ T):

    c_s = √(γ_ad T / ⟨m⟩),  γ_ad = (N_mod + 3/2)/(N_mod + 1/2).

The thesis' value √(1/2) is the limit γ_ad → 1 at T = 1 and ⟨m⟩ = 2 (γ = 1;
⟨m⟩ = 2.025 at γ = 4/5).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from scipy import optimize

__all__ = ["adiabatic_sound_speed", "block_fits", "fit_sound_modes", "sound_mode_model",
           "sound_speed"]  # fmt: skip


def adiabatic_sound_speed(temperature, n_modes, gamma_value):
    """c_s = √(γ_ad T/⟨m⟩) (module docstring); also returns the isothermal √(T/⟨m⟩)."""
    mean_mass = 0.5 * ((1 + gamma_value) + (1 + 1 / gamma_value))
    gamma_ad = (n_modes + 1.5) / (n_modes + 0.5)
    return np.sqrt(gamma_ad * temperature / mean_mass), np.sqrt(temperature / mean_mass)


def _sound_mode(t, amplitude, omega, width, asymmetry, heat_rate):
    """F(k, t)/S(k) of linear hydrodynamics: sound pair plus heat (Rayleigh) mode."""
    decay = np.exp(-0.5 * width * t)
    return (amplitude * decay * np.cos(omega * t) + asymmetry * decay * np.sin(omega * t)
            + (1 - amplitude) * np.exp(-heat_rate * t))  # fmt: skip


def fit_sound_modes(fkt, *, speed_guess, periods=6.0):
    """Fit linear hydrodynamics to F(k, t) at every k (time domain, no window).

    F(k, t)/S(k) = A e^{−Γt/2} [cos ω_s t + B sin ω_s t] + (1 − A) e^{−D t}: the
    sound pair at ±ω_s with attenuation Γ (the Brillouin line's full width), and
    the heat mode (Rayleigh line) of weight 1 − A, which hydrodynamics puts at
    (c_p − c_v)/c_p = 1/(N_mod + 3/2). The fit uses lags up to ``periods``
    sound periods (at most the lags in ``fkt``).

    Parameters
    ----------
    fkt : xarray.DataArray
        :func:`~restitution.gas.intermediate_scattering_function`.
    speed_guess : float
        Starting value of ω_s/k (e.g. :func:`adiabatic_sound_speed`).
    periods : float
        Length of the fitted lag window in sound periods.

    Returns
    -------
    xarray.Dataset
        Over ``k``: ``sound_frequency`` ω_s, ``attenuation`` Γ,
        ``rayleigh_fraction`` 1 − A, ``asymmetry`` B, ``heat_rate`` D and ``periods_in_run`` (how
        many sound periods the run spans); NaN where the fit fails.
    """
    lag = fkt.lag.values
    run = float(fkt.attrs.get("run_length", lag[-1]))
    rows = []
    for i, k in enumerate(fkt.k.values):
        y = fkt.values[i] / fkt.values[i, 0]
        omega = speed_guess * k
        keep = lag <= periods * 2 * np.pi / omega
        guess = (0.95, omega, 0.1 * omega, 0.05, 0.1 * omega)
        try:
            p, _ = optimize.curve_fit(_sound_mode, lag[keep], y[keep], p0=guess,
                                      bounds=([0, 0, 0, -np.inf, 0],
                                              [np.inf, np.inf, np.inf, np.inf, np.inf]),
                                      maxfev=20000)  # fmt: skip
        except (RuntimeError, ValueError):
            p = np.full(5, np.nan)
        rows.append(p)
    p = np.array(rows).T
    wunits = {"units": "N/(L sqrt(mu/T0))"}
    return xr.Dataset(
        {
            "sound_frequency": ("k", p[1], wunits | {"long_name": "sound frequency omega_s"}),
            "attenuation": ("k", p[2], wunits | {
                "long_name": "sound attenuation Gamma (full width of the Brillouin line)"}),
            "rayleigh_fraction": ("k", 1 - p[0], {"units": "1", "long_name":
                                                  "weight of the heat (Rayleigh) mode"}),
            "asymmetry": ("k", p[3], {"units": "1", "long_name":
                          "amplitude B of the e^(-Gamma t/2) sin(omega_s t) term"}),
            "heat_rate": ("k", p[4], wunits | {"long_name": "decay rate of the heat mode"}),
            "periods_in_run": ("k", run * p[1] / (2 * np.pi), {"units": "1", "long_name":
                               "sound periods spanned by the run"}),
        },
        coords={"k": fkt.k},
    )  # fmt: skip


def sound_mode_model(lag, fits):
    """The fitted F(k, t)/S(k) of :func:`fit_sound_modes` at the given lags."""
    lag = np.asarray(lag, dtype=float)
    cols = [fits[v].values[:, None] for v in ("rayleigh_fraction", "sound_frequency",
                                              "attenuation", "asymmetry", "heat_rate")]  # fmt: skip
    cols[0] = 1 - cols[0]
    return xr.DataArray(_sound_mode(lag[None, :], *cols), dims=("k", "lag"),
                        coords={"k": fits.k, "lag": lag})  # fmt: skip


def block_fits(ds, *, blocks, speed_guess, periods=6.0):
    """:func:`fit_sound_modes` on ``blocks`` consecutive parts of one run.

    Returns the fits stacked over a ``block`` dimension; their standard
    deviation over blocks divided by √blocks is the batch-means error of the
    whole run's fit (approximate at the smallest k, whose period is not short
    compared with a block).
    """
    from .structure_factor import intermediate_scattering_function

    n = ds.sizes["time_sample"]
    parts = []
    for b in range(blocks):
        part = ds.isel(time_sample=slice(b * n // blocks, (b + 1) * n // blocks))
        fkt = intermediate_scattering_function(part)
        parts.append(fit_sound_modes(fkt, speed_guess=speed_guess, periods=periods))
    return xr.concat(parts, dim="block")


def sound_speed(fits, *, k_max=None, min_periods=10.0):
    """c_s = ⟨ω_s/k⟩ over the resolved small-k modes, and the width's power law.

    A mode counts if its fit succeeded, it is underdamped (Γ < ω_s), the run
    spans at least ``min_periods`` of its periods, and k ≤ ``k_max``. Distinct
    Fourier modes of a homogeneous gas are statistically independent, so the
    error of c_s is the scatter of ω_s/k over the modes used, divided by √n;
    ``fits`` may carry further dimensions (e.g. seeds), pooled the same way.
    The exponent α of Γ ∝ k^α is a least-squares line in log-log over the same
    modes, its error scaled by the residuals.

    Returns
    -------
    dict
        ``speed``, ``speed_err``, ``n_modes_used``, ``used`` (boolean DataArray
        shaped like ``fits``), ``width_exponent``, ``width_exponent_err``.
    """
    k = fits.k.broadcast_like(fits.sound_frequency)
    w, g = fits.sound_frequency, fits.attenuation
    used = np.isfinite(w) & np.isfinite(g) & (g < w) & (fits.periods_in_run >= min_periods)
    if k_max is not None:
        used &= k <= k_max
    m = used.values
    n = int(m.sum())
    out = {"used": used, "n_modes_used": n, "speed": np.nan, "speed_err": np.nan,
           "width_exponent": np.nan, "width_exponent_err": np.nan}  # fmt: skip
    if n < 3:
        return out
    c = (w / k).values[m]
    out["speed"] = float(c.mean())
    out["speed_err"] = float(c.std(ddof=1) / np.sqrt(n))
    gm, km = g.values[m], k.values[m]
    pos = gm > 0
    if pos.sum() >= 3 and np.unique(km[pos]).size >= 3:
        coef, cov = np.polyfit(np.log(km[pos]), np.log(gm[pos]), 1, cov=True)
        out["width_exponent"] = float(coef[0])
        out["width_exponent_err"] = float(np.sqrt(cov[0, 0]))
    return out
