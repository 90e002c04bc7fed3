"""The Brillouin line of S(k, ω): peak position, width, sound speed (thesis ch. 3.5.1).

Linear hydrodynamics gives, for c_p/c_v → 1 (no Rayleigh line), a damped sound
mode: S(k, ω) ∝ Γ ω₀² / ((ω² − ω₀²)² + Γ² ω²), a damped harmonic oscillator
(DHO) with ω₀ = c_s k and width Γ. Each k's spectrum is symmetrised,
(S(k, ω) + S(k, −ω))/2, and fitted for ω > 0 by weighted least squares, the
Welch estimate's relative error being 1/√(segments).

The adiabatic sound speed of the run's mixture (per particle c_v = 1/2 + N_mod,
c_p = c_v + 1, mean mass ⟨m⟩ = (Γ₁ + Γ₂)/2, p = ρ T):

    c_s = √(γ_ad T / ⟨m⟩),  γ_ad = (N_mod + 3/2)/(N_mod + 1/2).

The thesis' value √(1/2) is the limit γ_ad → 1 at T = 1 and ⟨m⟩ = 2 (γ = 1;
⟨m⟩ = 2.025 at γ = 4/5).
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from scipy import optimize

__all__ = ["adiabatic_sound_speed", "fit_brillouin", "fit_sound_speed"]


def adiabatic_sound_speed(temperature, n_modes, gamma_value):
    """c_s = √(γ_ad T/⟨m⟩) (module docstring); also returns the isothermal √(T/⟨m⟩)."""
    mean_mass = 0.5 * ((1 + gamma_value) + (1 + 1 / gamma_value))
    gamma_ad = (n_modes + 1.5) / (n_modes + 0.5)
    return np.sqrt(gamma_ad * temperature / mean_mass), np.sqrt(temperature / mean_mass)


def _dho(omega, amplitude, omega0, width):
    return amplitude * width * omega0**2 / ((omega**2 - omega0**2) ** 2 + (width * omega) ** 2)


def fit_brillouin(skw, *, segments):
    """DHO fit of every k: peak ω₀, width Γ, amplitude, with standard errors.

    Returns an :class:`xarray.Dataset` over ``k``; rows whose fit fails are NaN.
    """
    omega = skw.omega.values
    positive = omega > 0
    om = omega[positive]
    rows = []
    for i in range(skw.sizes["k"]):
        s = skw.values[i]
        mirrored = np.interp(-om, omega, s)
        sym = 0.5 * (s[positive] + mirrored)
        sigma = np.maximum(sym, 1e-300) / np.sqrt(2 * segments)
        j = int(np.argmax(sym))
        guess = (
            sym[j] * om[j] / 4 if om[j] > 0 else sym[j],
            max(om[j], om[0]),
            2 * om[0] + om[j] / 5,
        )
        try:
            popt, pcov = optimize.curve_fit(_dho, om, sym, p0=guess, sigma=sigma,
                                            bounds=([0, 0, 0], [np.inf, np.inf, np.inf]),
                                            maxfev=20000)  # fmt: skip
            err = np.sqrt(np.diag(pcov))
            chi2 = float(np.sum(((sym - _dho(om, *popt)) / sigma) ** 2) / max(1, om.size - 3))
        except (RuntimeError, ValueError):
            popt, err, chi2 = np.full(3, np.nan), np.full(3, np.nan), np.nan
        rows.append((popt, err, chi2))
    one = {"units": "1"}
    wunits = {"units": "N/(L sqrt(mu/T0))"}

    def col(a, b):
        return np.array([r[a][b] for r in rows])

    return xr.Dataset(
        {
            "omega_peak": (("k",), col(0, 1), wunits | {"long_name": "DHO frequency omega_0"}),
            "omega_peak_err": (("k",), col(1, 1), wunits | {"long_name": "error of omega_0"}),
            "width": (("k",), col(0, 2), wunits | {"long_name": "DHO width Gamma"}),
            "width_err": (("k",), col(1, 2), wunits | {"long_name": "error of Gamma"}),
            "amplitude": (("k",), col(0, 0), one | {"long_name": "DHO amplitude"}),
            "reduced_chi_square": (("k",), np.array([r[2] for r in rows]), one | {
                "long_name": "reduced chi^2 of the DHO fit"}),
        },
        coords={"k": skw.k},
    )  # fmt: skip


def fit_sound_speed(fits, *, k_max=None, resolved_factor=2.0, omega_step):
    """c_s from ω₀ = c_s k through the origin over the resolved small-k range.

    A k counts as resolved if its line is narrower than its frequency (Γ < ω₀)
    and ω₀ exceeds ``resolved_factor`` frequency bins. Returns (c_s, error,
    mask of k used) and the width exponent α of Γ ∝ k^α (with its error)
    over the same k.
    """
    k = fits.k.values
    w0, dw0 = fits.omega_peak.values, fits.omega_peak_err.values
    gam, dgam = fits.width.values, fits.width_err.values
    ok = np.isfinite(w0) & np.isfinite(dw0) & (dw0 > 0) & (gam < w0)
    ok &= w0 > resolved_factor * omega_step
    if k_max is not None:
        ok &= k <= k_max
    if ok.sum() < 2:
        return np.nan, np.nan, ok, np.nan, np.nan
    wts = 1 / dw0[ok] ** 2
    c = np.sum(wts * k[ok] * w0[ok]) / np.sum(wts * k[ok] ** 2)
    c_err = 1 / np.sqrt(np.sum(wts * k[ok] ** 2))
    good = ok & np.isfinite(dgam) & (dgam > 0) & (gam > 0)
    if good.sum() >= 2:
        x, y = np.log(k[good]), np.log(gam[good])
        sy = dgam[good] / gam[good]
        coef, cov = np.polyfit(x, y, 1, w=1 / sy, cov="unscaled")
        alpha, alpha_err = coef[0], float(np.sqrt(cov[0, 0]))
    else:
        alpha, alpha_err = np.nan, np.nan
    return float(c), float(c_err), ok, float(alpha), alpha_err
