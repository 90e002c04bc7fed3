"""Fig. 2.1: one collision for gamma = 1/2 — w(tau), the memory terms, tau*."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])  # noqa: F821
tau = ds.tau.values
fig, ax = plt.subplots(figsize=(7, 4.2), layout="constrained")
ax.plot(tau, ds.approach, color="0.55", lw=0.8, label=r"$\tau-\tau_0+q(\tau)$")
ax.plot(tau, ds.w, color="k", lw=1.8, label=r"$w(\tau)$")
ax.plot(tau, ds.w + ds.memory_short, ":", color="C0", lw=1.4,
        label=r"$w+\sum_\nu w(\tau-\nu\Gamma_1)$")  # fmt: skip
ax.plot(tau, ds.w + ds.memory_short + ds.memory_long, "--", color="C3", lw=1.2,
        label=r"$w+\sum_{i,\nu} w(\tau-\nu\Gamma_i)$")  # fmt: skip
ax.axvline(0.0, color="k", lw=0.6)
ax.annotate(r"$\tau^*$", (0.0, ax.get_ylim()[0]), xytext=(4, 6), textcoords="offset points")
ax.set_xlabel(r"time since first contact $\tau-\tau^*$  [$l/c$]")
ax.set_ylabel("normalised velocity gain / distance")
ax.set_title(
    rf"$\gamma={ds.attrs['gamma']}$, $\beta={float(ds.attrs['beta']):g}$: "
    rf"$\epsilon=w(\tau^*+p+s)-1={float(ds.attrs['epsilon']):.4f}$"
)
ax.legend(loc="upper left", fontsize=8, frameon=False)
save_figure(fig, snakemake.output[0])  # noqa: F821
