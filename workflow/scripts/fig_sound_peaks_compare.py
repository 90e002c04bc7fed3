"""Figure: the sound peaks of every system against NFH, side by side."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402

from restitution.io import finish_axes, read_dataset, save_figure  # noqa: E402

data = {path.split("/")[-1].removesuffix(".nc"): read_dataset(path) for path in snakemake.input}

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(12, 4.5), constrained_layout=True)
for name, ds in data.items():
    lags = ds.lag.values[ds.lag.values > 0]
    row = ds.sel(lag=lags)
    label = (f"{name}: z = {ds.attrs['dynamic_exponent']:.2f} (x), "
             f"{ds.attrs['k_exponent']:.2f} (k)")  # fmt: skip
    line = ax1.errorbar(lags, row.fitted_width / row.kpz_width,
                        yerr=row.fitted_width_err / row.kpz_width, fmt="o-", ms=3,
                        label=label)  # fmt: skip
    ax2.semilogx(lags, row.fitted_coupling / ds.attrs["kpz_coupling"], "o-", ms=3,
                 color=line[0].get_color(), label=name)  # fmt: skip
for ax in (ax1, ax2):
    ax.axhline(1.0, color="k", lw=0.6)
    ax.set_xscale("log")
    ax.xaxis.set_minor_formatter(NullFormatter())
finish_axes(ax1, r"$\tau$", r"width / $0.7145\,(\lambda_s\tau)^{2/3}$",
            "Sound-peak width over NFH's prediction")  # fmt: skip
finish_axes(ax2, r"$\tau$", r"$\lambda_{fit}/\lambda_s$", "Fitted coupling over NFH's")
save_figure(fig, snakemake.output[0])
