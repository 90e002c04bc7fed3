"""Where the analytic construction stays a probability density: maps over (a, b) and (z, y)."""

import ast

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])  # noqa: F821
a_fit, b_fit = ds.attrs["a_fit"], ds.attrs["b_fit"]
generalised = "generalised_min_relative_pdf_map" in ds
fig, axes = plt.subplots(2 if generalised else 1, 3, figsize=(14, 8.4 if generalised else 4.2),
                         layout="constrained", squeeze=False)  # fmt: skip
top = axes[0]
for ax, var, title in (
    (top[0], "min_pdf", r"thesis form, positivity: $\min p_\beta(\epsilon) \geq 0$"),
    (top[1], "max_cross_derivative", r"App. A.1: $\max \partial^2 f/\partial x\partial y \leq 0$"),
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


def cross_map(ax, cross, title):
    mesh = ax.pcolormesh(ds.y, ds.z, np.sign(cross) * np.log10(1 + np.abs(cross) / 1e-12),
                         cmap="coolwarm", shading="nearest")  # fmt: skip
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$y=\beta/2$")
    ax.set_ylabel(r"$z=\epsilon^2$")
    ax.set_title(rf"{title}: sign $\partial^2 f/\partial x\partial y$ at the fit "
                 f"(max {cross.max():.2g})", fontsize=9)  # fmt: skip
    fig.colorbar(mesh, ax=ax, label=r"sign$\cdot\log_{10}(1+|f_{xy}|/10^{-12})$")


cross_map(top[2], ds.cross_derivative_at_fit.values, "thesis")
if generalised:
    row = axes[1]
    rel = ds.generalised_min_relative_pdf_map
    # Negative beyond rounding (1e-12 of the peak) counts as a failure of positivity.
    row[0].pcolormesh(ds.k, ds.nu, (rel >= -1e-12).values.astype(float), cmap="RdYlGn",
                      vmin=0, vmax=1, shading="nearest")  # fmt: skip
    fitted = ast.literal_eval(ds.attrs["generalised_fit"])
    row[0].plot(fitted["k"], fitted["nu"], "k*", ms=12, label="fit")
    row[0].set_xscale("log")
    row[0].set_xlabel("k")
    row[0].set_ylabel(r"$\nu$")
    row[0].set_title(r"generalised form, positivity over $(k, \nu)$ (green: holds)", fontsize=9)
    row[0].legend(fontsize=8)
    row[1].semilogx(ds.beta, ds.generalised_min_relative_pdf, "o-", ms=3)
    row[1].axhline(0, color="k", lw=0.6)
    row[1].set_xlabel(r"$\beta$")
    row[1].set_ylabel(r"$\min_\epsilon p_\beta / \max_\epsilon p_\beta$")
    row[1].set_title("generalised form at its fit: most negative density (rounding)",
                     fontsize=9)  # fmt: skip
    cross_map(row[2], ds.generalised_cross_derivative_at_fit.values, "generalised")
fig.suptitle(f"gamma = {ds.attrs['gamma']}")
save_figure(fig, snakemake.output[0])  # noqa: F821
