"""Cost against accuracy of the memory-equation solver."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])  # noqa: F821
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
for b, beta in enumerate(ds.beta.values):
    bias = np.abs(ds.bias_mean_epsilon[b].values)
    err = ds.stderr_bias_mean_epsilon[b].values
    rate = ds.samples_per_second[b].values
    line = ax1.errorbar(rate, bias, yerr=err, marker="o", ms=3, capsize=2,
                        label=rf"$\beta={beta:g}$")  # fmt: skip
    ax1.plot(ds.samples_per_second_grid[b], bias, ls="--", marker=".", ms=3, lw=0.8,
             color=line[0].get_color())  # fmt: skip
    ax2.errorbar(ds.resolution, bias, yerr=err, marker="o", ms=3, capsize=2)
for ax in (ax1, ax2):
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.axhline(1e-3, color="k", lw=0.6, ls="--")
ax1.axvline(1e5, color="k", lw=0.6, ls=":")
ax1.set_xlabel("collisions per second (one core); solid: refined, dashed: plain grid")
ax1.set_ylabel(r"$|\langle\epsilon\rangle_r-\langle\epsilon\rangle_{ref}|$")
ax1.legend(fontsize=8, frameon=False)
ax2.set_xlabel(r"resolution $r$ [grid points per unit $\tau$]")
ax2.set_title(f"reference r = {ds.attrs['reference_resolution']}", fontsize=9)
fig.suptitle(rf"memory-equation solver, $\gamma={ds.attrs['gamma']}$: cost vs bias")
save_figure(fig, snakemake.output[0])  # noqa: F821
