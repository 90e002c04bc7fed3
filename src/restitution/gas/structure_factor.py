"""Dynamic and static structure factors from the density modes ρ_k(t) (thesis ch. 3.5.1).

S(k, ω) = (1/N) ⟨|ρ̃_k(ω)|²⟩ / T with ρ̃_k(ω) = Δt Σ_m w_m ρ_k(t_m) e^{iωt_m} over a
segment of length T, the window's power divided out (w ← w/√⟨w²⟩) and the
periodogram averaged over segments (Welch). With this normalisation
∫ S(k, ω) dω/2π = ⟨|ρ_k|²⟩/N = S(k) by Parseval, which is 1 for an ideal gas.
The sign convention e^{+iωt} puts a density wave travelling to +x at ω > 0.

The intermediate scattering function F(k, t) = ⟨ρ_k(t + s) ρ_k*(s)⟩_s / N is the
same information in the time domain, without a window or a frequency grid: its
hydrodynamic fit (:mod:`.brillouin`) measures the sound speed from modes whose
Brillouin line is only a few frequency bins wide in a Welch spectrum.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import numpy as np
import xarray as xr
from scipy import signal

__all__ = ["dynamic_structure_factor", "intermediate_scattering_function",
           "static_structure_factor"]  # fmt: skip


def static_structure_factor(ds):
    """S(k) = ⟨|ρ_k(t)|²⟩ / N, averaged over the recorded times."""
    rho = ds["density_modes"]
    s = (np.abs(rho) ** 2).mean("time_sample") / ds.attrs["n_particles"]
    return s.assign_attrs(units="1", long_name="static structure factor S(k)")


def intermediate_scattering_function(ds, *, max_lag=None):
    """F(k, t) = ⟨ρ_k(t + s) ρ_k*(s)⟩_s / N, with F(k, 0) = S(k).

    The average runs over every pair of samples a lag t apart (the unbiased
    estimator: the sum of n − m products divided by n − m), computed by FFT with
    zero padding, so it is exact, not circular. The imaginary part, zero for a
    parity-symmetric gas, is dropped.

    Parameters
    ----------
    ds : xarray.Dataset
        Output of :func:`restitution.gas.simulate` with ``density_modes``.
    max_lag : float, optional
        Longest lag kept (time units); default: a third of the run, beyond which
        fewer than two thirds of the samples contribute.

    Returns
    -------
    xarray.DataArray
        F(k, lag) with coordinates ``k`` and ``lag``.
    """
    rho = ds["density_modes"].values
    t = ds["time_sample"].values
    dt = float(t[1] - t[0])
    n = rho.shape[0]
    m = n // 3 if max_lag is None else min(n, int(round(max_lag / dt)) + 1)
    size = 1 << int(np.ceil(np.log2(2 * n)))
    spectrum = np.fft.fft(rho, n=size, axis=0)
    products = np.fft.ifft(np.abs(spectrum) ** 2, axis=0)[:m].real
    f = products / (n - np.arange(m))[:, None] / ds.attrs["n_particles"]
    return xr.DataArray(
        f.T,
        dims=("k", "lag"),
        coords={
            "k": ("k", ds["k"].values, {"units": "N/L", "long_name": "wave number"}),
            "lag": ("lag", dt * np.arange(m), {"units": "L sqrt(mu/T0)/N",
                                               "long_name": "time lag"}),
        },
        attrs={"units": "1", "long_name": "intermediate scattering function F(k, t)",
               "run_length": float(t[-1] - t[0])},
    )  # fmt: skip


def dynamic_structure_factor(ds, *, segments=8, window="hann", detrend=False):
    """S(k, ω) by windowed, segment-averaged FFTs of ρ_k(t) in time.

    Parameters
    ----------
    ds : xarray.Dataset
        Output of :func:`restitution.gas.simulate` with ``density_modes``.
    segments : int
        Number of non-overlapping segments averaged (more: less noise, coarser ω).
    window : str
        Any window of :func:`scipy.signal.get_window`; "hann" keeps the leakage
        of the strong low-ω power into neighbouring bins small (docs/structure-factor.md).
    detrend : bool
        Subtract each segment's mean of ρ_k. Off by default: for a continuous
        spectrum the segment mean is real power at ω = 0, which detrending
        would remove.

    Returns
    -------
    xarray.DataArray
        S(k, ω) with coordinates ``k`` and ``omega`` (ω ascending).
    """
    rho = ds["density_modes"].values  # (time, k)
    t = ds["time_sample"].values
    dt = float(t[1] - t[0])
    n_seg = rho.shape[0] // int(segments)
    if n_seg < 4:
        raise ValueError(f"{rho.shape[0]} samples are too few for {segments} segments")
    w = signal.get_window(window, n_seg, fftbins=True)
    w = w / np.sqrt(np.mean(w**2))
    power = np.zeros((n_seg, rho.shape[1]))
    for s in range(int(segments)):
        block = rho[s * n_seg : (s + 1) * n_seg]
        if detrend:
            block = block - block.mean(axis=0)
        # e^{+iωt}: numpy's inverse transform times the length.
        ft = np.fft.ifft(block * w[:, None], axis=0) * n_seg * dt
        power += np.abs(ft) ** 2
    length = n_seg * dt
    power /= segments * length * ds.attrs["n_particles"]
    omega = 2 * np.pi * np.fft.fftfreq(n_seg, d=dt)
    order = np.argsort(omega)
    return xr.DataArray(
        power[order].T,
        dims=("k", "omega"),
        coords={
            "k": ("k", ds["k"].values, {"units": "N/L", "long_name": "wave number"}),
            "omega": ("omega", omega[order], {"units": "N/(L sqrt(mu/T0))",
                                              "long_name": "angular frequency"}),
        },
        attrs={"units": "L sqrt(mu/T0)/N", "long_name": "dynamic structure factor S(k, omega)",
               "segments": int(segments), "window": window},
    )  # fmt: skip
