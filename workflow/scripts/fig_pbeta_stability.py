"""Where the analytic construction stays a probability density: maps over (a, b) and (z, y)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])  # noqa: F821
a_fit, b_fit = ds.attrs["a_fit"], ds.attrs["b_fit"]
fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), layout="constrained")
for ax, var, title in (
    (axes[0], "min_pdf", r"positivity: $\min p_\beta(\epsilon) \geq 0$"),
    (axes[1], "max_cross_derivative", r"App. A.1: $\max \partial^2 f/\partial x\partial y \leq 0$"),
):
    ok = (ds[var] >= 0 if var == "min_pdf" else ds[var] <= 1e-12).values.astype(float)
    ax.pcolormesh(ds.b, ds.a, ok, cmap="RdYlGn", vmin=0, vmax=1, shading="nearest")
    ax.plot(b_fit, a_fit, "k*", ms=12, label="fit")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("b")
    ax.set_ylabel("a")
    ax.set_title(title + "  (green: holds)", fontsize=9)
    ax.legend(fontsize=8)
cross = ds.cross_derivative_at_fit.values
mesh = axes[2].pcolormesh(ds.y, ds.z, np.sign(cross) * np.log10(1 + np.abs(cross) / 1e-12),
                          cmap="coolwarm", shading="nearest")  # fmt: skip
axes[2].set_xscale("log")
axes[2].set_yscale("log")
axes[2].set_xlabel(r"$y=\beta/2$")
axes[2].set_ylabel(r"$z=\epsilon^2$")
axes[2].set_title(rf"sign $\partial^2 f/\partial x\partial y$ at the fit (max {cross.max():.2g})",
                  fontsize=9)  # fmt: skip
fig.colorbar(mesh, ax=axes[2], label=r"sign$\cdot\log_{10}(1+|f_{xy}|/10^{-12})$")
fig.suptitle(f"gamma = {ds.attrs['gamma']}")
save_figure(fig, snakemake.output[0])  # noqa: F821
