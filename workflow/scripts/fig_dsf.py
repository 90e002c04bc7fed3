"""Figures of ch. 3.5.1: space-time density, S(k, omega), Brillouin peak, width, S(k)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402

from restitution.gas.brillouin import adiabatic_sound_speed, sound_mode_model  # noqa: E402
from restitution.io import finish_axes, read_dataset, save_figure  # noqa: E402
from restitution.rods.ratios import parse_gamma  # noqa: E402

# The rule passes each figure the one file it draws (dsf.smk: DSF_FIGURE_INPUT).
FIGURE = snakemake.wildcards.figure  # noqa: F821
INPUT = dict(snakemake.input.items())  # noqa: F821
vibrating = read_dataset(INPUT["vibrating"]) if "vibrating" in INPUT else None
sp = read_dataset(INPUT["spectra"]) if "spectra" in INPUT else None
snd = read_dataset(INPUT["sound"]) if "sound" in INPUT else None
S = snd.attrs if snd is not None else {}


def _sound_speed(temperature):
    """The vibrating gas' adiabatic c_s (gas.brillouin) at the run's temperature."""
    gas = snakemake.config["gas"]  # noqa: F821
    return adiabatic_sound_speed(temperature, gas["n_modes"], parse_gamma(gas["gamma"]).gamma)[0]


def fig_3_10(fig):
    ds = vibrating
    ax1, ax2 = fig.subplots(1, 2)
    mesh = ax1.pcolormesh(ds.x, ds.time, ds.density, cmap="gray_r", shading="auto")
    fig.colorbar(mesh, ax=ax1, label="coarse-grained density")
    finish_axes(ax1, "x", "t", f"(a) the whole run ({ds.sizes['time']} snapshots)", legend=False)
    # The snapshots are too far apart for a sound stripe (it moves c_s Δt between two);
    # the density modes, sampled every sample_interval, draw the long-wave density
    # δρ(x, t) = (2/L) Re Σ_k ρ_k(t) e^{−ikx} over a window a sound front crosses in full.
    length = float(ds.attrs["n_particles"])
    temperature = 2 * float(ds.kinetic_energy.mean()) / length
    c_s = _sound_speed(temperature)
    t = ds.time_sample.values
    window = t <= t[0] + min(t[-1] - t[0], length / c_s)
    x = np.linspace(0.0, length, 4 * ds.sizes["k"], endpoint=False)
    phase = np.exp(-1j * np.outer(ds.k.values, x))
    delta = 2.0 / length * np.real(ds.density_modes.values[window] @ phase)
    limit = np.percentile(np.abs(delta), 99)
    mesh = ax2.pcolormesh(x, t[window], delta, cmap="RdBu_r", vmin=-limit, vmax=limit,
                          shading="auto", rasterized=True)  # fmt: skip
    fig.colorbar(mesh, ax=ax2, label=r"$\delta\rho$ from the density modes")
    x0 = 0.5 * length
    for sign in (1, -1):
        ax2.plot([x0, x0 + sign * c_s * (t[window][-1] - t[0])], [t[0], t[window][-1]], "k--",
                 lw=0.8)  # fmt: skip
    ax2.set_xlim(0, length)
    finish_axes(ax2, "x", "t", f"(b) first {t[window][-1] - t[0]:.4g} of it, {ds.sizes['k']} "
                f"modes (dashed: ±c_s = ±{c_s:.3f})", legend=False)  # fmt: skip
    fig.suptitle("Fig. 3.10: equilibrium gas of vibrating rods (sound stripes)", fontsize=11)


def fig_3_11(fig):
    axes = fig.subplots(1, 2, sharey=True)
    s = sp.structure_factor
    positive = s.where(s > 0)
    vmax = float(positive.max())
    norm = LogNorm(vmin=vmax * 1e-4, vmax=vmax)
    # Both spectra lie at |ω| ≲ c_s k_max: zoom there, and mark the Brillouin lines ±c_s k.
    c_s = _sound_speed(float(sp.attrs["vibrating_temperature"]))
    k_max = float(sp.k.max())
    zoom = np.abs(sp.omega) <= 2 * c_s * k_max
    for ax, system, tag in zip(axes, ("elastic", "vibrating"), ("(a)", "(b)"), strict=True):
        shown = positive.sel(system=system).isel(omega=zoom.values).transpose("k", "omega")
        mesh = ax.pcolormesh(sp.omega[zoom], sp.k, shown, norm=norm, cmap="viridis",
                             shading="auto")  # fmt: skip
        for sign in (1, -1):
            ax.plot(sign * c_s * sp.k, sp.k, "w--", lw=0.7)
        ax.set_xlabel(r"$\omega$")
        ax.set_title(f"Fig. 3.11{tag}: {system} (dashed: $\\omega = \\pm c_s k$, "
                     f"$c_s$ = {c_s:.3f})", fontsize=10)  # fmt: skip
    axes[0].set_ylabel("k")
    fig.colorbar(mesh, ax=axes, label=r"$S(k,\omega)$ (same scale)")


def fig_3_12(fig):
    ax = fig.subplots()
    used = snd.used_for_sound_speed.values.astype(bool)
    k = snd.k.values
    ax.errorbar(k[used], snd.sound_frequency[used], yerr=snd.sound_frequency_err[used],
                fmt="o", ms=3, label=r"$\omega_s$ from F(k, t)")  # fmt: skip
    ax.plot(k[~used], snd.sound_frequency[~used], "x", color="0.6", label="not used")
    kk = np.linspace(0, k.max(), 50)
    ax.plot(kk, S["adiabatic_sound_speed"] * kk, "k-", lw=0.8, label="adiabatic")
    ax.plot(kk, S["isothermal_sound_speed"] * kk, "k--", lw=0.8, label="isothermal")
    ax.plot(kk, np.sqrt(0.5) * kk, ":", color="C3", lw=0.8, label=r"thesis $\sqrt{1/2}$")
    finish_axes(
        ax,
        "k",
        r"$\omega_{max}$",
        f"Fig. 3.12: c_s = {S['sound_speed']:.4f} ± "
        f"{S['sound_speed_err']:.4f} (adiabatic {S['adiabatic_sound_speed']:.4f})",
    )


def dsf_width(fig):
    ax = fig.subplots()
    used = snd.used_for_sound_speed.values.astype(bool)
    k = snd.k.values
    ax.errorbar(k, snd.attenuation, yerr=snd.attenuation_err, fmt="o", ms=3, color="0.6",
                label="Γ, all k")  # fmt: skip
    ax.errorbar(k[used], snd.attenuation[used], yerr=snd.attenuation_err[used], fmt="o", ms=3,
                label="Γ, k used")  # fmt: skip
    good = used & (snd.attenuation.values > 0)
    if good.any():
        # Both guides through the geometric mean of the used points.
        k0, g0 = np.exp(np.log(k[good]).mean()), np.exp(np.log(snd.attenuation.values[good]).mean())
        ax.plot(k, g0 * (k / k0) ** 2, "k--", lw=0.8, label=r"$\propto k^2$ (linear)")
        ax.plot(k, g0 * (k / k0) ** 1.5, "k:", lw=0.8, label=r"$\propto k^{3/2}$ (KPZ)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    finish_axes(
        ax,
        "k",
        r"$\Gamma$",
        f"Brillouin width: exponent {S['width_exponent']:.3f} ± "
        f"{S['width_exponent_err']:.3f} over the k used",
    )


def dsf_fkt(fig):
    ax = fig.subplots()
    f = snd.intermediate_scattering_function
    lag = f.lag.values
    model = sound_mode_model(lag, snd).values
    picks = sorted({1, max(1, snd.sizes["k"] // 8), max(1, snd.sizes["k"] // 3)})
    for n in picks:
        i = n - 1
        line = ax.plot(lag, f[i] / f[i, 0], lw=0.6, label=f"k = {float(f.k[i]):.4g}")
        ax.plot(lag, model[i], "--", lw=0.8, color=line[0].get_color())
    ax.set_xlim(0, min(lag[-1], 6 * 2 * np.pi / float(snd.sound_frequency[picks[0] - 1])))
    finish_axes(
        ax, "t", "F(k, t) / S(k)", "intermediate scattering function (dashed: hydrodynamic fit)"
    )


def dsf_convergence(fig):
    ax1, ax2 = fig.subplots(1, 2)
    c_ad = S["adiabatic_sound_speed"]
    cost = snd.cost_by_length.values
    rel_err = snd.speed_err_by_length.values / c_ad
    dev = np.abs(snd.speed_by_length.values / c_ad - 1)
    ax1.loglog(cost, rel_err, "o-", label="statistical error of c_s")
    ax1.loglog(cost, dev, "s--", label="|c_s / adiabatic − 1|")
    ax1.axhline(0.01, color="k", lw=0.6, ls=":", label="1 %")
    ax1.axhline(1 - S["isothermal_sound_speed"] / c_ad, color="C3", lw=0.6, ls=":",
                label="isothermal offset")  # fmt: skip
    top = ax1.secondary_xaxis("top", functions=(lambda c: c / cost[0] * float(
        snd.run_length[0]), lambda t: t / float(snd.run_length[0]) * cost[0]))  # fmt: skip
    top.set_xlabel("run length t")
    # Log axes spanning less than a decade label their minor ticks too, and they collide.
    for axis in (ax1.xaxis, top.xaxis):
        axis.set_minor_formatter(NullFormatter())
    ax1.set_xlabel("cost (s, one core)")
    ax1.legend(fontsize=7, frameon=False)
    ax2.errorbar(snd.run_length, snd.speed_by_length, yerr=snd.speed_err_by_length, fmt="o-",
                 ms=3, label="run length")  # fmt: skip
    ax2.axhline(c_ad, color="k", lw=0.8, label="adiabatic")
    ax2.axhline(S["isothermal_sound_speed"], color="k", lw=0.8, ls="--", label="isothermal")
    ax2.set_xscale("log")
    ax2.set_xlabel("run length t")
    ax2.set_ylabel("c_s")
    pairs = zip(snd.sample_stride.values, snd.speed_by_stride.values, strict=True)
    strides = ", ".join(f"{int(s)}: {float(c):.4f}" for s, c in pairs)
    ax2.set_title(f"sampling stride → c_s: {strides}", fontsize=8)
    ax2.legend(fontsize=7, frameon=False)


def dsf_static(fig):
    ax = fig.subplots()
    for system in ("elastic", "vibrating"):
        ax.plot(sp.k, sp.static_structure_factor.sel(system=system), "o-", ms=3, label=system)
    ax.axhline(1, color="k", lw=0.6)
    finish_axes(ax, "k", "S(k)", "static structure factor")


fig = plt.figure(figsize=(11 if FIGURE in ("fig_3_10", "fig_3_11", "dsf_convergence") else 7, 4.5),
                 layout="constrained")  # fmt: skip
globals()[FIGURE](fig)
save_figure(fig, snakemake.output[0])  # noqa: F821
