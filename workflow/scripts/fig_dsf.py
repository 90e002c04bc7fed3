"""Figures of ch. 3.5.1: space-time density, S(k, omega), Brillouin peak, width, S(k)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402

runs = {("elastic" if r.attrs["gamma"] == "1/1" else "vibrating"): r
        for r in (read_dataset(p) for p in snakemake.input.runs)}  # noqa: F821  # fmt: skip
sp = read_dataset(snakemake.input.spectra)  # noqa: F821
FIGURE = snakemake.wildcards.figure  # noqa: F821
A = sp.attrs


def fig_3_10(fig):
    ax = fig.subplots()
    ds = runs["vibrating"]
    lin = ds.time.values
    mesh = ax.pcolormesh(ds.x, lin, ds.density, cmap="gray_r", shading="auto")
    fig.colorbar(mesh, ax=ax, label="coarse-grained density")
    ax.set_xlabel("x")
    ax.set_ylabel("t")
    ax.set_title("Fig. 3.10: equilibrium gas of vibrating rods (sound stripes)", fontsize=10)


def fig_3_11(fig):
    axes = fig.subplots(1, 2, sharey=True)
    s = sp.structure_factor
    positive = s.where(s > 0)
    vmax = float(positive.max())
    norm = LogNorm(vmin=vmax * 1e-4, vmax=vmax)
    for ax, system, tag in zip(axes, ("elastic", "vibrating"), ("(a)", "(b)"), strict=True):
        mesh = ax.pcolormesh(sp.omega, sp.k, positive.sel(system=system), norm=norm,
                             cmap="viridis", shading="auto")  # fmt: skip
        ax.set_xlabel(r"$\omega$")
        ax.set_title(f"Fig. 3.11{tag}: {system}", fontsize=10)
    axes[0].set_ylabel("k")
    fig.colorbar(mesh, ax=axes, label=r"$S(k,\omega)$ (same scale)")


def fig_3_12(fig):
    ax = fig.subplots()
    v = sp.sel(system="vibrating")
    used = v.used_for_sound_speed.values.astype(bool)
    k = sp.k.values
    ax.errorbar(k[used], v.omega_peak[used], yerr=v.omega_peak_err[used], fmt="o", ms=3,
                label="Brillouin peak (fit)")  # fmt: skip
    ax.plot(k[~used], v.omega_peak[~used], "x", color="0.6", label="not resolved")
    kk = np.linspace(0, k.max(), 50)
    ax.plot(kk, A["vibrating_adiabatic_sound_speed"] * kk, "k-", lw=0.8, label="adiabatic")
    ax.plot(kk, A["vibrating_isothermal_sound_speed"] * kk, "k--", lw=0.8, label="isothermal")
    ax.plot(kk, np.sqrt(0.5) * kk, ":", color="C3", lw=0.8, label=r"thesis $\sqrt{1/2}$")
    ax.set_xlabel("k")
    ax.set_ylabel(r"$\omega_{max}$")
    ax.set_title(f"Fig. 3.12: c_s = {A['vibrating_sound_speed']:.4f} ± "
                 f"{A['vibrating_sound_speed_err']:.4f}", fontsize=10)  # fmt: skip
    ax.legend(fontsize=8, frameon=False)


def dsf_width(fig):
    ax = fig.subplots()
    v = sp.sel(system="vibrating")
    used = v.used_for_sound_speed.values.astype(bool)
    k = sp.k.values
    ax.errorbar(k[used], v.width[used], yerr=v.width_err[used], fmt="o", ms=3, label="width Γ")
    if used.any():
        k0, g0 = k[used][0], float(v.width[used][0])
        ax.loglog(k[used], g0 * (k[used] / k0) ** 2, "k--", lw=0.8, label=r"$\propto k^2$")
        ax.loglog(k[used], g0 * (k[used] / k0) ** 1.5, "k:", lw=0.8, label=r"$\propto k^{3/2}$")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("k")
    ax.set_ylabel(r"$\Gamma$")
    ax.set_title(f"Brillouin width: exponent {A['vibrating_width_exponent']:.3f} ± "
                 f"{A['vibrating_width_exponent_err']:.3f}", fontsize=10)  # fmt: skip
    ax.legend(fontsize=8, frameon=False)


def dsf_static(fig):
    ax = fig.subplots()
    for system in ("elastic", "vibrating"):
        ax.plot(sp.k, sp.static_structure_factor.sel(system=system), "o-", ms=3, label=system)
    ax.axhline(1, color="k", lw=0.6)
    ax.set_xlabel("k")
    ax.set_ylabel("S(k)")
    ax.set_title("static structure factor", fontsize=10)
    ax.legend(fontsize=8, frameon=False)


fig = plt.figure(figsize=(11 if FIGURE == "fig_3_11" else 7, 4.5), layout="constrained")
globals()[FIGURE](fig)
save_figure(fig, snakemake.output[0])  # noqa: F821
