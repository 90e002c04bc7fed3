"""Fig. 2.2b: the analytic p_beta(epsilon) over beta with the fitted a, b."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402
from restitution.rods.analytic import analytic_pdf  # noqa: E402
from restitution.rods.fit import fitted_parameters  # noqa: E402

fit = read_dataset(snakemake.input.fit)  # noqa: F821
mc = read_dataset(snakemake.input.mc)  # noqa: F821
gamma = fit.attrs["gamma"]
a, b = fitted_parameters(fit, "thesis")
edges = mc.epsilon_edges.values
eps = np.linspace(edges[0], edges[-1], 2000)
betas = np.concatenate([[0.0], mc.beta.values])
pdf = analytic_pdf(eps[None, :], betas[:, None], gamma, a, b)
right = min(edges[-1], 1.1 * float(mc.max_epsilon.max()))

fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.3), layout="constrained")
colors = plt.cm.viridis(np.linspace(0, 1, betas.size))
for row, beta, color in zip(pdf, betas, colors, strict=True):
    ax1.plot(eps, row, color=color, lw=1, label=f"{beta:.3g}")
ax1.set_yscale("log")
ax1.set_ylim(1e-3, None)
ax1.set_xlim(edges[0], right)
ax1.set_xlabel(r"coefficient of restitution $\epsilon$")
ax1.set_ylabel(r"$p_\beta(\epsilon)$")
ax1.set_title(rf"analytic $p_\beta(\epsilon)$, $\gamma={gamma}$, $a={a:.3g}$, $b={b:.3g}$"
              " (cf. Fig. 2.2b)", fontsize=10)  # fmt: skip
ax1.legend(title=r"$\beta$", fontsize=6, ncol=2, frameon=False)
grid_beta = np.geomspace(mc.beta.values[0], mc.beta.values[-1], 200)
dens = analytic_pdf(eps[None, :], grid_beta[:, None], gamma, a, b)
mesh = ax2.pcolormesh(eps, grid_beta, np.ma.masked_less_equal(dens, 1e-4), norm=LogNorm(),
                      cmap="magma", shading="auto")  # fmt: skip
ax2.plot(fit.mean_epsilon.sel(form="thesis"), fit.beta, color="c", lw=1.2,
         label=r"$\langle\epsilon\rangle$ analytic")  # fmt: skip
ax2.plot(fit.mc_mean_epsilon, fit.beta, "w--", lw=1, label=r"$\langle\epsilon\rangle$ Monte-Carlo")
ax2.set_yscale("log")
ax2.set_xlim(edges[0], right)
ax2.set_xlabel(r"$\epsilon$")
ax2.set_ylabel(r"$\beta$")
ax2.legend(fontsize=8, loc="upper right")
fig.colorbar(mesh, ax=ax2, label=r"$p_\beta(\epsilon)$")
save_figure(fig, snakemake.output[0])  # noqa: F821
