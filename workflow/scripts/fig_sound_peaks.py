"""Figure of one system's sound peak against KPZ: the peaks, their collapse, the widths."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402

from restitution.gas.kpz import kpz_scaling_function  # noqa: E402
from restitution.gas.sound_peaks import KPZ_VARIANCE  # noqa: E402
from restitution.io import finish_axes, read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])
system = snakemake.wildcards.system
lam, speed = ds.attrs["kpz_coupling"], ds.attrs["speed"]
lags = ds.lag.values[ds.lag.values > 0]
colours = plt.cm.viridis(np.linspace(0.0, 0.9, lags.size))

fig, axes = plt.subplots(2, 3, figsize=(16, 8), constrained_layout=True)
ax = axes[0, 0]
for lag, colour in zip(lags, colours, strict=True):
    row = ds.sel(lag=lag)
    u = ds.x.values - speed * lag
    near = np.abs(u) <= 5 * row.kpz_width.values
    ax.plot(u[near], row.correlation.values[near], color=colour, lw=0.9, label=f"tau = {lag:g}")
    ax.fill_between(u[near], (row.correlation - row.correlation_err).values[near],
                    (row.correlation + row.correlation_err).values[near], color=colour,
                    alpha=0.25, lw=0)  # fmt: skip
finish_axes(ax, r"$x - c\tau$", r"$S_+(x, \tau)$",
            f"Right-moving sound peak ({ds.attrs['realisations']} realisations, "
            f"N = {ds.attrs['n_particles']})")  # fmt: skip

ax = axes[0, 1]
for lag, colour in zip(lags, colours, strict=True):
    row = ds.sel(lag=lag)
    ax.plot(ds.y, row.scaled, color=colour, lw=0.9, label=f"tau = {lag:g}")
ax.plot(ds.y, ds.kpz, "k-", lw=1.6, label=r"$f_{KPZ}$")
gauss = np.exp(-0.5 * ds.y**2 / KPZ_VARIANCE) / np.sqrt(2 * np.pi * KPZ_VARIANCE)
ax.plot(ds.y, gauss, "k--", lw=0.9, label="Gaussian, same variance")
finish_axes(ax, r"$y = (x - c\tau)/(\lambda_s \tau)^{2/3}$", r"$(\lambda_s\tau)^{2/3} S_+$",
            f"Collapse, theory's lambda_s = {lam:.4f}, c = {speed:.4f} (no fit)")  # fmt: skip

ax = axes[1, 0]
ax.loglog(lags, ds.fitted_width.sel(lag=lags), "o", label="least-squares KPZ form")
ax.loglog(lags, ds.gaussian_width.sel(lag=lags), "s", mfc="none", label="least-squares Gaussian")
t = np.geomspace(lags.min(), lags.max(), 50)
ax.loglog(t, np.sqrt(KPZ_VARIANCE) * (lam * t) ** (2 / 3), "k-", lw=1,
          label=r"NFH: $0.7145\,(\lambda_s\tau)^{2/3}$")  # fmt: skip
w0 = float(ds.fitted_width.sel(lag=lags[0]))
ax.loglog(t, w0 * np.sqrt(t / lags[0]), "k:", lw=1, label=r"$\propto \tau^{1/2}$ (diffusive)")
finish_axes(ax, r"$\tau$", "width of the sound peak",
            f"Width: z = {ds.attrs['dynamic_exponent']:.3f} ± "
            f"{ds.attrs['dynamic_exponent_err']:.3f} (KPZ 3/2, diffusive 2)")  # fmt: skip

ax = axes[1, 1]
ax.semilogx(lags, ds.fitted_coupling.sel(lag=lags) / lam, "o-", label=r"$\lambda_{fit}/\lambda_s$")
ax.semilogx(lags, ds.fitted_speed.sel(lag=lags) / speed, "^-", label=r"$c_{fit}/c$")
ax.semilogx(lags, ds.peak_weight.sel(lag=lags), "s-", mfc="none", label="weight in the window")
ax.axhline(1.0, color="k", lw=0.6)
finish_axes(ax, r"$\tau$", "ratio", "Least-squares KPZ form against the theory")

ax = axes[0, 2]
for lag, colour, amp in zip(lags, colours, ds.amplitude.values, strict=True):
    ax.semilogx(ds.k * (lam * lag) ** (2 / 3), amp, color=colour, lw=0.9, label=f"tau = {lag:g}")
q = np.geomspace(0.05, 20, 200)
y = np.linspace(-9, 9, 9001)
f = kpz_scaling_function(y)
ax.semilogx(q, [np.trapezoid(f * np.cos(qq * y), y) for qq in q], "k-", lw=1.6,
            label=r"$\hat f_{KPZ}(q)$")  # fmt: skip
ax.set_ylim(-0.1, 1.1)
finish_axes(ax, r"$q = k(\lambda_s\tau)^{2/3}$", r"$|\hat S_+(k, \tau)|$",
            "In k: the same collapse (no fit)")  # fmt: skip

ax = axes[1, 2]
ax.loglog(ds.k, ds.half_decay_time, "o", label="measured")
ax.loglog(ds.k, ds.half_decay_time_kpz, "k-", lw=1,
          label=r"NFH: $(q_{1/2}/k)^{3/2}/\lambda_s$")  # fmt: skip
finish_axes(ax, "k", r"$\tau_{1/2}(k)$: $|\hat S_+|$ falls to 1/2",
            f"Width in k: z = {ds.attrs['k_exponent']:.3f} "
            f"± {ds.attrs['k_exponent_err']:.3f}")  # fmt: skip
for ax in (axes[1, 0], axes[1, 1], axes[1, 2]):  # decade labels only: the minor ones collide
    ax.xaxis.set_minor_formatter(NullFormatter())
    ax.yaxis.set_minor_formatter(NullFormatter())
save_figure(fig, snakemake.output[0])
