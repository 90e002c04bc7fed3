"""Fit quality: analytic curves on Monte-Carlo histograms, moments and KS distance per beta."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402
from restitution.rods.analytic import FORMS, analytic_pdf, keywords  # noqa: E402
from restitution.rods.fit import fitted_parameters  # noqa: E402
from restitution.rods.ratios import parse_gamma  # noqa: E402

fit = read_dataset(snakemake.input.fit)  # noqa: F821
mc = read_dataset(snakemake.input.mc)  # noqa: F821
gamma = fit.attrs["gamma"]
forms = list(fit.form.values)
fig, axes = plt.subplots(2, 2, figsize=(11, 8), layout="constrained")
ax = axes[0, 0]
picks = np.unique(np.linspace(0, mc.beta.size - 1, 5).round().astype(int))
eps = np.linspace(float(mc.epsilon_edges[0]), float(mc.epsilon_edges[-1]), 3000)
for i in picks:
    beta = float(mc.beta[i])
    line = ax.step(mc.epsilon, mc.pdf[i], where="mid", lw=0.8, label=rf"MC $\beta={beta:.3g}$")
    for form in forms:
        a, b, extra = keywords(form, fitted_parameters(fit, form))
        style = "-" if form == "thesis" else "--"
        ax.plot(eps, analytic_pdf(eps, beta, gamma, a, b, form=form, **extra),
                color=line[0].get_color(), lw=1.4, ls=style)  # fmt: skip
ax.set_xlim(float(mc.epsilon_edges[0]), min(float(mc.epsilon_edges[-1]),
                                             1.1 * float(mc.max_epsilon.max())))  # fmt: skip
ax.set_yscale("log")
ax.set_ylim(1e-3, 2 * float(mc.pdf.max()))
ax.set_xlabel(r"$\epsilon$")
ax.set_ylabel(r"$p_\beta(\epsilon)$")
ax.set_title("histograms (steps), fitted forms (solid: thesis, dashed: generalised)",
             fontsize=10)  # fmt: skip
ax.legend(fontsize=7, frameon=False)
beta = fit.beta.values
for ax, var, mcvar, label in (
    (axes[0, 1], "mean_epsilon", "mc_mean_epsilon", r"$\langle\epsilon\rangle$"),
    (axes[1, 0], "var_epsilon", "mc_var_epsilon", r"Var $\epsilon$"),
):
    ax.plot(beta, fit[mcvar], "ko", ms=3, label="Monte-Carlo")
    for form in forms:
        ax.plot(beta, fit[var].sel(form=form), label=f"analytic ({form})")
    ax.set_xscale("log")
    ax.set_xlabel(r"$\beta$")
    ax.set_ylabel(label)
    ax.legend(fontsize=8, frameon=False)
axes[0, 1].axhline(parse_gamma(gamma).gamma, color="0.5", lw=0.6, ls=":")
axes[1, 0].set_yscale("log")
ax = axes[1, 1]
for form in forms:
    ax.plot(beta, fit.ks_distance.sel(form=form), "o-", ms=3, label=form)
ax.axhline(0.01, color="k", lw=0.6, ls="--")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlabel(r"$\beta$")
ax.set_ylabel("KS distance to the Monte-Carlo sample")
ax.legend(fontsize=8, frameon=False)
values = "\n".join(
    f"{f}: "
    + ", ".join(
        f"{n}={float(fit.value.sel(form=f, parameter=n)):.4g}"
        f"±{float(fit.stderr.sel(form=f, parameter=n)):.2g}"
        for n in FORMS[f]
    )
    for f in forms
)
fig.suptitle(rf"$\gamma={gamma}$" + "\n" + values, fontsize=9)
save_figure(fig, snakemake.output[0])  # noqa: F821
