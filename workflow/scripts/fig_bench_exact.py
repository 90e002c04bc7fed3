"""Cost against accuracy of the memory-equation solver (bias of <eps>; atom at small beta)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])  # noqa: F821
small = read_dataset(snakemake.input[1])  # noqa: F821
fig, (ax1, ax2, ax3) = plt.subplots(1, 3, figsize=(14, 4), layout="constrained")
res = ds.resolution.values.astype(float)
fine = np.geomspace(ds.attrs["fit_min_resolution"], ds.attrs["reference_resolution"], 50)
for b, beta in enumerate(ds.beta.values):
    # Against the continuum: a r^-1/2 + b r^-1 fitted to the paired differences (solid);
    # against the reference grid itself (faint).
    bias = np.abs(ds.continuum_bias_mean_epsilon[b].values)
    err = ds.stderr_continuum_bias_mean_epsilon[b].values
    rate = ds.samples_per_second[b].values
    line = ax1.errorbar(rate, bias, yerr=err, marker="o", ms=3, capsize=2,
                        label=rf"$\beta={beta:g}$")  # fmt: skip
    color = line[0].get_color()
    ax1.plot(ds.samples_per_second_grid[b], bias, ls="--", marker=".", ms=3, lw=0.8,
             color=color)  # fmt: skip
    if np.isfinite(ds.resolution_at_target[b]):
        ax1.plot(ds.samples_per_second_at_target[b], ds.attrs["target_bias"], marker="*",
                 ms=10, color=color, ls="none")  # fmt: skip
    ax2.errorbar(res, bias, yerr=err, marker="o", ms=3, capsize=2, ls="none", color=color)
    ax2.plot(res, np.abs(ds.bias_mean_epsilon[b]), marker=".", ms=2, lw=0.5, alpha=0.4,
             color=color)  # fmt: skip
    a, c = ds.bias_coefficient_sqrt[b].item(), ds.bias_coefficient_linear[b].item()
    ax2.plot(fine, np.abs(a / np.sqrt(fine) + c / fine), lw=0.8, color=color)
for ax in (ax1, ax2):
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_ylim(bottom=2e-5)  # a bias through zero (beta = 0.1) would set the scale otherwise
    ax.axhline(ds.attrs["target_bias"], color="k", lw=0.6, ls="--")
ax1.axvline(1e5, color="k", lw=0.6, ls=":")
ax1.set_xlabel("collisions per second (one core); solid: refined, dashed: plain grid")
ax1.set_ylabel(r"$|\mathrm{bias}\ \langle\epsilon\rangle|$ against the continuum")
ax1.legend(fontsize=8, frameon=False, title="star: coarsest grid at target", title_fontsize=7)
ax2.set_xlabel(r"resolution $r$ [grid points per unit $\tau$]")
ax2.set_title(rf"$\gamma={ds.attrs['gamma']}$: fit $a r^{{-1/2}} + b r^{{-1}}$ (lines); "
              f"faint: against r = {ds.attrs['reference_resolution']}", fontsize=9)  # fmt: skip

# Small beta: the grid atom at 1/xi, ~0.2 sqrt(dtau/beta), against cost.
n = small.attrs["samples"]
for b, beta in enumerate(small.beta.values):
    atom = small.atom[b].values
    err = np.sqrt(np.maximum(atom, 1 / n) * (1 - atom) / n)
    rate = small.samples_per_second[b].values
    line = ax3.errorbar(rate, np.maximum(atom, 0.5 / n), yerr=err, marker="o", ms=3, capsize=2,
                        label=rf"$\beta={beta:g}$")  # fmt: skip
    ax3.plot(small.samples_per_second_grid[b], np.maximum(atom, 0.5 / n), ls="--", marker=".",
             ms=3, lw=0.8, color=line[0].get_color())  # fmt: skip
    for k, st in enumerate(small.steps_per_beta.values):
        ax3.annotate(f"{st:g}", (rate[k], max(atom[k], 0.5 / n)), fontsize=6,
                     textcoords="offset points", xytext=(3, 3))  # fmt: skip
ax3.set_xscale("log")
ax3.set_yscale("log")
ax3.axhline(0.01, color="k", lw=0.6, ls="--")
ax3.set_xlabel(r"collisions per second (one core); labels: $\beta/\Delta\tau$")
ax3.set_ylabel(r"grid atom: fraction of samples at $\epsilon = 1/\xi$")
ax3.set_title(rf"$\gamma={small.attrs['gamma']}$, small $\beta$ ({n} samples)", fontsize=9)
ax3.legend(fontsize=8, frameon=False)
fig.suptitle("memory-equation solver: cost vs error")
save_figure(fig, snakemake.output[0])  # noqa: F821
