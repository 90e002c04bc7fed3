"""Fig. 2.2a: Monte-Carlo p_beta(epsilon) over beta, as curves and as a heat map."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])  # noqa: F821
beta, eps = ds.beta.values, ds.epsilon.values
fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.3), layout="constrained")
# Left: the thesis' view, one histogram per beta, offset for readability.
colors = plt.cm.viridis(np.linspace(0, 1, beta.size))
for b, c in zip(range(beta.size), colors, strict=True):
    ax1.step(eps, ds.pdf[b], where="mid", color=c, lw=1, label=f"{beta[b]:.3g}")
ax1.set_yscale("log")
ax1.set_ylim(bottom=max(1e-3, ds.pdf.values[ds.pdf.values > 0].min()))
ax1.axvline(float(ds.attrs["gamma_value"]), color="k", lw=0.5, ls=":")
ax1.set_xlabel(r"coefficient of restitution $\epsilon$")
ax1.set_ylabel(r"$p_\beta(\epsilon)$")
ax1.set_title(rf"Monte-Carlo $p_\beta(\epsilon)$, $\gamma={ds.attrs['gamma']}$ (cf. Fig. 2.2a)")
ax1.legend(title=r"$\beta$", fontsize=6, ncol=2, frameon=False)
# Right: heat map over (epsilon, log beta).
edges_b = np.sqrt(beta[1:] * beta[:-1]) if beta.size > 1 else np.array([])
lo = beta[0] ** 2 / edges_b[0] if beta.size > 1 else beta[0] / 1.5
hi = beta[-1] ** 2 / edges_b[-1] if beta.size > 1 else beta[0] * 1.5
beta_edges = np.concatenate([[lo], edges_b, [hi]])
pdf = np.ma.masked_less_equal(ds.pdf.values, 0)
mesh = ax2.pcolormesh(ds.epsilon_edges.values, beta_edges, pdf, norm=LogNorm(), cmap="magma")
ax2.set_yscale("log")
ax2.axvline(float(ds.attrs["gamma_value"]), color="w", lw=0.6, ls=":")
ax2.plot(ds.mean_epsilon, beta, color="c", lw=1.2, label=r"$\langle\epsilon\rangle$")
ax2.set_xlabel(r"$\epsilon$")
ax2.set_ylabel(r"$\beta=E_{tr}/T_B$")
ax2.legend(loc="upper right", fontsize=8)
fig.colorbar(mesh, ax=ax2, label=r"$p_\beta(\epsilon)$")
# Show the occupied part of [xi, 1/xi]: at beta >= 0.1 the tail stops far below 1/xi.
right = min(float(ds.epsilon_edges[-1]), 1.1 * float(ds.max_epsilon.max()))
for ax in (ax1, ax2):
    ax.set_xlim(float(ds.epsilon_edges[0]), right)
save_figure(fig, snakemake.output[0])  # noqa: F821
