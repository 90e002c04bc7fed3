"""Cost against accuracy of the samplers of epsilon (inversion and table per form, exact)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])  # noqa: F821
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4), layout="constrained")
# The dimension is "sampler": .sel(method=...) would be xarray's own keyword.
for method in ds.sampler.values:
    ks = ds.ks_distance.sel(sampler=method)
    rate = float(ds.draws_per_second.sel(sampler=method))
    ax1.scatter([rate], [float(ks.mean())], s=40, label=f"{method}: {rate:.2g}/s")
    ax1.vlines(rate, float(ks.min()), float(ks.max()), lw=1)
    ax2.plot(ds.beta, ks, "o-", ms=3, label=method)
ax1.set_xscale("log")
ax1.set_yscale("log")
ax1.set_xlabel("draws per second (one core)")
ax1.set_ylabel("KS distance to Monte-Carlo (mean; bar: range over β)")
ax1.legend(fontsize=8, frameon=False)
ax2.set_xscale("log")
ax2.set_yscale("log")
ax2.set_xlabel(r"$\beta$")
ax2.set_ylabel("KS distance")
ax2.legend(fontsize=8, frameon=False)
fig.suptitle(
    rf"$\gamma={ds.attrs['gamma']}$, {ds.attrs['samples_per_beta']} draws per $\beta$; "
    "table CDF error "
    + ", ".join(
        f"{f} {float(e):.1e}"
        for f, e in zip(ds.form.values, ds.table_max_cdf_error.values, strict=True)
    ),
    fontsize=10,
)
save_figure(fig, snakemake.output[0])  # noqa: F821
