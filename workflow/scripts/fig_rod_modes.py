"""Figures of ch. 4.1-4.3: quiet rods against Saint-Venant, the conjecture, the searches."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402

from restitution.io import finish_axes, read_dataset, save_figure  # noqa: E402

FIGURE = snakemake.wildcards.figure  # noqa: F821
DATA = [read_dataset(p) for p in snakemake.input]  # noqa: F821


def rod_modes_quiet(fig):
    ax = fig.subplots()
    for ds in DATA:
        dev = np.abs(ds.deviation_from_gamma.values)
        ax.loglog(ds.n_modes, np.where(dev > 0, dev, np.nan), "o-", ms=3,
                  label=f"gamma = {ds.attrs['gamma']}")  # fmt: skip
    n = DATA[0].n_modes.values.astype(float)
    ax.loglog(n, 0.1 / n, "k:", lw=0.8, label=r"$\propto 1/N_{mod}$")
    finish_axes(ax, r"$N_{mod}$", r"$|\epsilon - \gamma|$",
                "Quiet rods (beta = inf): epsilon against Saint-Venant's gamma")  # fmt: skip


def rod_modes_conjecture(fig):
    (ax1, ax2) = fig.subplots(1, 2)
    ds = DATA[0]
    for g in ds.gamma.values:
        for b in ds.beta.values:
            row = ds.sel(gamma=g, beta=b)
            line = ax1.loglog(row.n_modes, row.ks_distance, "o-", ms=3,
                              label=f"gamma = {g}, beta = {b:g}")  # fmt: skip
            ax1.loglog(row.n_modes, row.ks_floor, ":", color=line[0].get_color(), lw=0.8)
            ax2.errorbar(row.n_modes, row.mean_difference, yerr=row.mean_difference_err,
                         fmt="o-", ms=3, color=line[0].get_color())  # fmt: skip
    ax2.axhline(0, color="k", lw=0.6)
    ax2.set_xscale("log")
    ax2.set_yscale("symlog", linthresh=1e-3)
    finish_axes(ax1, r"$N_{mod}$", "KS distance to eq. (2.18)",
                "law of epsilon (dotted: 5 % sampling floor)", fontsize=9)  # fmt: skip
    finish_axes(ax2, r"$N_{mod}$", r"$\langle\epsilon\rangle - \langle\epsilon\rangle_{2.18}$",
                "mean (2 sigma bars)", legend=False, fontsize=9)  # fmt: skip


def bench_rod_modes(fig):
    (ax1, ax2) = fig.subplots(1, 2)
    bench, fixed = DATA
    ax1.loglog(bench.n_modes, bench.collisions_per_second, "o-", ms=3,
               label="collisions/s (best of 5 batches)")  # fmt: skip
    if "collisions_per_second_median" in bench:
        ax1.loglog(bench.n_modes, bench.collisions_per_second_median, "-", color="C0", lw=0.6,
                   alpha=0.6, label="collisions/s (median)")  # fmt: skip
    ax1.plot([256], [1000], "*", color="k", ms=8, label="target: 1000/s at N_mod = 256")
    ax1.loglog(bench.n_modes, bench.evaluations, "s--", ms=3, label="gap evaluations/collision")
    ax1.loglog(bench.n_modes, bench.n_contacts, "^:", ms=3, label="delta-collisions/collision")
    exponent = bench.attrs.get("cost_exponent", np.nan)
    cost = f": cost ~ N^{exponent:.2f} (N >= 64)" if np.isfinite(exponent) else ""
    finish_axes(ax1, r"$N_{mod}$", "", f"bounded search, beta = {bench.attrs['beta']:g}{cost}",
                fontsize=9)  # fmt: skip
    good = fixed.mean_epsilon_error.values
    ax2.loglog(fixed.step, np.where(good > 0, good, np.nan), "o-", ms=3,
               label=r"mean $|\epsilon_{fixed}-\epsilon_{bounded}|$")  # fmt: skip
    frac = fixed.missed_fraction.values
    ax2.loglog(fixed.step, np.where(frac > 0, frac, np.nan), "s--", ms=3,
               label="collisions with a missed contact")  # fmt: skip
    twin = ax2.twinx()
    twin.loglog(fixed.step, fixed.collisions_per_second, "^:", color="C3", ms=3)
    twin.axhline(fixed.attrs["bounded_collisions_per_second"], color="C3", lw=0.8)
    twin.set_ylabel("collisions/s (line: bounded search)", color="C3")
    finish_axes(ax2, "fixed step / period of the fastest mode", "",
                f"fixed-step search, N_mod = {fixed.attrs['n_modes']}", fontsize=9)  # fmt: skip


fig = plt.figure(figsize=(7, 4.5) if FIGURE == "rod_modes_quiet" else (11, 4.5),
                 layout="constrained")  # fmt: skip
globals()[FIGURE](fig)
for ax in fig.axes:  # log axes: decade labels only, so the minor ones cannot collide
    ax.xaxis.set_minor_formatter(NullFormatter())
save_figure(fig, snakemake.output[0])  # noqa: F821
