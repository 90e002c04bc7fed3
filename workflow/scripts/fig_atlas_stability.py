"""Rule atlas_stability: where each method fails, one panel per failure.

(a) inelastic collapse of the constant-ε gas against N and ε; (b) contacts the fixed-step
search misses against its step (rods and spheres); (c) harmonic against Hertzian contact
in (ω_max, v): the exponent a of E_tot − E_kin ∝ δ^a (2: harmonic, 5/2: Hertz); (d) where
the thesis' analytic p_β (2.68) turns negative in its parameters (a, b), with the fit;
(e) the grid atom of the memory equation at small β against the steps per β.
"""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402

from restitution.gas.collapse import END_STATES  # noqa: E402
from restitution.io import read_dataset, save_figure  # noqa: E402

inputs = snakemake.input  # noqa: F821
fig, axes = plt.subplots(2, 3, figsize=(15, 8.5), layout="constrained")
ax_collapse, ax_missed, ax_regime, ax_positive, ax_atom, ax_spare = axes.flat
ax_spare.set_visible(False)

# (a) Collapse map: fraction of the realisations that collapsed; hatched where a run
# stopped at its collision budget (undecided).
ds = read_dataset(inputs.collapse)
n, eps = ds.n_particles.values, ds.epsilon.values
mesh = ax_collapse.pcolormesh(np.arange(eps.size + 1), np.arange(n.size + 1),
                              ds.collapse_fraction.values, cmap="Reds", vmin=0, vmax=1)  # fmt: skip
undecided = (ds.end_state.values == END_STATES.index("collision_limit")).any(axis=2)
for i, j in zip(*np.nonzero(undecided), strict=True):
    ax_collapse.add_patch(plt.Rectangle((j, i), 1, 1, fill=False, hatch="//", lw=0,
                                        color="0.4"))  # fmt: skip
ax_collapse.set_xticks(np.arange(eps.size) + 0.5, [f"{e:g}" for e in eps], fontsize=7)
ax_collapse.set_yticks(np.arange(n.size) + 0.5, [f"{k}" for k in n], fontsize=7)
ax_collapse.set_xlabel("constant ε")
ax_collapse.set_ylabel("N")
ax_collapse.set_title(f"(a) constant rule: collapsed by t = {ds.attrs['t_max']:g} "
                      "(hatched: budget hit)", fontsize=9)  # fmt: skip
fig.colorbar(mesh, ax=ax_collapse, label="fraction collapsed")

# (b) Missed contacts against the step of the fixed-step search.
rods = read_dataset(inputs.rods_fixed_step)
spheres = read_dataset(inputs.spheres_fixed_step)
ax_missed.plot(
    rods.step, rods.missed_fraction, "o-", label="rods: collisions with a missed contact"
)
found = spheres.fixed_contacts.mean("seed") / spheres.bounded_contacts.mean("seed")
ax_missed.plot(spheres.step, 1 - found, "s-", label="spheres: 1 − δ-collisions found / bounded")
ax_missed.axhline(0, color="0.6", lw=0.8)
ax_missed.set_xscale("log")
ax_missed.set_xlabel("fixed step / period of the fastest mode")
ax_missed.set_ylabel("fraction missed")
ax_missed.set_title("(b) fixed-step contact search: what it misses", fontsize=9)
ax_missed.legend(fontsize=7, frameon=False)

# (c) Harmonic against Hertzian contact: the exponent of the potential energy.
summary = read_dataset(inputs.spheres_summary)
keep = np.isfinite(summary.potential_exponent.values) & (summary.b.values == 0)
exponent = summary.potential_exponent.values[keep]
# Symmetric about 9/4, the midpoint of the two regimes, and wide enough for both.
reach = max(0.5, float(np.max(np.abs(exponent - 2.25), initial=0.0)))
points = ax_regime.scatter(summary.omega_max.values[keep], summary.v.values[keep],
                           c=exponent, cmap="coolwarm", vmin=2.25 - reach, vmax=2.25 + reach,
                           s=40, edgecolors="k", linewidths=0.3)  # fmt: skip
ax_regime.set_yscale("log")
ax_regime.set_xlabel(r"$\omega_{max}$ of the mode set")
ax_regime.set_ylabel("approach speed v")
ax_regime.set_title(r"(c) contact regime: $E_{tot}-E_{kin}\propto\delta^a$ "
                    "(2: harmonic, 5/2: Hertz)", fontsize=9)  # fmt: skip
fig.colorbar(points, ax=ax_regime, label="exponent a")

# (d) Positivity of the analytic p_beta (2.68) over (a, b), with the fitted point.
stability = read_dataset(inputs.pbeta_stability)
a, b = stability.a.values, stability.b.values
negative = (stability.min_pdf.values < 0).astype(float)
ax_positive.pcolormesh(np.arange(b.size + 1), np.arange(a.size + 1), negative,
                       cmap=ListedColormap(["#dfeedd", "#d9534f"]),
                       norm=BoundaryNorm([-0.5, 0.5, 1.5], 2))  # fmt: skip
ax_positive.set_xticks(np.arange(b.size) + 0.5, [f"{x:.3g}" for x in b], fontsize=6,
                       rotation=90)  # fmt: skip
ax_positive.set_yticks(np.arange(a.size) + 0.5, [f"{x:.3g}" for x in a], fontsize=6)
# The fit on the index axes, interpolated in log a and log b.
fit_b = np.interp(np.log(stability.attrs["b_fit"]), np.log(b), np.arange(b.size)) + 0.5
fit_a = np.interp(np.log(stability.attrs["a_fit"]), np.log(a), np.arange(a.size)) + 0.5
ax_positive.plot([fit_b], [fit_a], "k*", ms=12, label="fit")
ax_positive.set_xlabel("b")
ax_positive.set_ylabel("a")
ax_positive.set_title(rf"(d) analytic $p_\beta$ (2.68), $\gamma$ = {stability.attrs['gamma']}: "
                      "red where it is negative somewhere", fontsize=9)  # fmt: skip
ax_positive.legend(fontsize=7, loc="lower right")

# (e) The grid atom at small beta.
atom = read_dataset(inputs.small_beta)
for beta in atom.beta.values:
    at = atom.sel(beta=beta)
    ax_atom.plot(at.steps_per_beta, at.atom, "o-", label=rf"$\beta$ = {beta:g}")
ax_atom.set_xscale("log")
# log where every run left draws on the atom; symlog keeps an atom-free run (0) visible
if (atom.atom.values > 0).all():
    ax_atom.set_yscale("log")
else:
    ax_atom.set_yscale("symlog", linthresh=1e-4)
ax_atom.set_xlabel(r"steps per $\beta$ ($\beta/\Delta\tau$)")
ax_atom.set_ylabel(r"fraction of draws at $\varepsilon = 1/\xi$")
ax_atom.set_title("(e) memory equation at small β: the grid atom", fontsize=9)
ax_atom.legend(fontsize=7, frameon=False)

fig.suptitle("Stability map: where each method fails")
save_figure(fig, snakemake.output[0])  # noqa: F821
