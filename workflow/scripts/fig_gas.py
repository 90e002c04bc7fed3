"""Figures of ch. 3 (one script, one function per figure; the rule passes the runs by role)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from restitution.io import finish_axes, read_dataset, save_figure  # noqa: E402

# The rule hands each figure the runs it draws, by role (gas.smk: gas_figure_inputs).
INPUT = dict(snakemake.input.items())  # noqa: F821
FIGURE = snakemake.wildcards.figure  # noqa: F821
_LOADED = {}


def _load(path):
    """Each file once, so that two roles played by one run are one dataset."""
    if path not in _LOADED:
        _LOADED[path] = read_dataset(path)
    return _LOADED[path]


def run(role):
    """The run that plays ``role`` (exact, exact_small, constant, approximate, damped), or None."""
    return _load(INPUT[role]) if role in INPUT else None


def runs(name):
    """The list of runs under ``name`` (clusters, sweep)."""
    paths = INPUT.get(name, [])
    return [_load(p) for p in ([paths] if isinstance(paths, str) else paths)]


def per_particle(ds, var="kinetic_energy"):
    t = ds.time.values
    keep = t > 0
    return t[keep], ds[var].values[keep] / ds.attrs["n_particles"]


def label(ds):
    return f"{ds.attrs['rule']}, N = {ds.attrs['n_particles']}"


ENERGY = r"$E_{kin}/N$"


def distinct(*runs):
    seen, out = set(), []
    for ds in runs:
        if ds is not None and id(ds) not in seen:
            seen.add(id(ds))
            out.append(ds)
    return out


def fig_3_1(fig):
    ax = fig.subplots()
    for ds in distinct(run("exact"), run("constant"), run("exact_small")):
        if ds is not None:
            t, e = per_particle(ds)
            ax.loglog(t, e, label=label(ds) + ("" if ds.attrs["status"] == "completed"
                                               else f" ({ds.attrs['status']})"))  # fmt: skip
    small = run("exact_small")
    if small is not None:
        t, b = per_particle(small, "bath_temperature_mean")
        # T_B is the energy of a mode (two quadratic degrees of freedom); T_B/2 is what
        # equipartition sets equal to E_kin/N (one quadratic degree of freedom).
        ax.loglog(t, 0.5 * b * small.attrs["n_particles"], "-.",
                  label=r"$T_B/2$ (per quadratic d.o.f.), " + label(small))  # fmt: skip
        ax.axhline(small.attrs["stationary_kinetic_energy"] / small.attrs["n_particles"],
                   color="0.5", lw=0.6, ls=":", label="equipartition")  # fmt: skip
    finish_axes(ax, "t", ENERGY, "Fig. 3.1: kinetic energy per particle")


def fig_3_2(fig):
    ax = fig.subplots()
    for ds in distinct(run("exact"), run("exact_small")):
        if ds is not None:
            t = ds.time.values[1:]
            ax.loglog(t, ds.collisions.values[1:], label=label(ds))
            temp = 2 * ds.attrs["stationary_kinetic_energy"] / ds.attrs["n_particles"]
            rate = ds.attrs["n_particles"] * np.sqrt(temp / (2 * np.pi))
            ax.loglog(t, rate * t, ":", color="0.4", lw=0.8)
    inset = ax.inset_axes([0.55, 0.1, 0.4, 0.35])
    for ds, style in ((run("constant"), "--"), (run("exact"), "-")):
        if ds is not None:
            inset.plot(ds.time[1:], ds.collisions[1:], style, label=ds.attrs["rule"])
    inset.set_yscale("log")
    inset.legend(fontsize=6)
    title = r"Fig. 3.2: collisions; dotted: stationary rate $N\sqrt{T/2\pi}$"
    finish_axes(ax, "t", "collisions", title, legend=False)
    ax.legend(fontsize=8, frameon=False, loc="upper left")


def space_time(fig, ds, title, ax=None):
    ax = fig.subplots() if ax is None else ax
    t = ds.time.values
    lin = np.linspace(0, t[-1], 200)
    rho = np.array([ds.density.values[np.searchsorted(t, s)] for s in lin])
    mesh = ax.pcolormesh(ds.x, lin, rho, cmap="gray_r", vmin=0, vmax=min(5, rho.max()),
                         shading="auto")  # fmt: skip
    fig.colorbar(mesh, ax=ax, label="coarse-grained density")
    finish_axes(ax, "x", "t", f"{title}: {label(ds)}", legend=False)


def fig_3_3(fig):
    space_time(fig, run("exact"), "Fig. 3.3")


def fig_3_13(fig):
    space_time(fig, run("damped"), "Fig. 3.13 (damped)")


def fig_3_4(fig):
    # The rule passes the exact run if it has snapshots, else the approximate one.
    ds = run("exact") if "exact" in INPUT else run("approximate")
    axes = fig.subplots(1, max(1, ds.snapshot_time.size), squeeze=False)[0]
    for ax, k in zip(axes, range(ds.snapshot_time.size), strict=False):
        phase_space(ax, ds, k, f"Fig. 3.4: t = {float(ds.snapshot_time[k]):g}, {label(ds)}")


def phase_space(ax, ds, k, title):
    ax.plot(ds.position[k], ds.velocity[k], ",", color="k")
    finish_axes(ax, "x", "v", title, legend=False, fontsize=9)


def density_and_energy(ax, ds, k):
    """Density (solid) and local kinetic energy (dashed) at snapshot k; returns their
    correlation coefficient over the bins."""
    ax.plot(ds.x, ds.snapshot_density[k], "-", color="k", label="density")
    twin = ax.twinx()
    twin.plot(ds.x, ds.local_kinetic_energy[k], "--", color="C3", label="local kinetic energy")
    twin.set_ylabel("kinetic energy per particle", color="C3")
    rho = ds.snapshot_density[k].values
    e = ds.local_kinetic_energy[k].values
    ok = np.isfinite(e) & (rho > 0)
    return np.corrcoef(rho[ok], e[ok])[0, 1]


def fig_3_5(fig):
    ds = run("exact")
    ax = fig.subplots()
    k = ds.snapshot_time.size - 1  # the thesis shows a late, strongly clustered state
    r = density_and_energy(ax, ds, k)
    finish_axes(
        ax,
        "x",
        "particles per unit length",
        f"Fig. 3.5: t = {float(ds.snapshot_time[k]):g}, "
        f"{label(ds)}; correlation coefficient {r:.2f}",
        legend=False,
    )


def velocity_distributions(ax, ds, k):
    """All rods and the largest cluster at snapshot k, each with a Gaussian of its variance."""
    v = ds.velocity_bin.values
    cluster = f"largest cluster ({int(ds.cluster_size[k])} particles)"
    for var, marker, what in (("velocity_distribution", "o", "all particles"),
                              ("cluster_velocity_distribution", "^", cluster)):  # fmt: skip
        p = ds[var][k].values
        ax.semilogy(v, np.where(p > 0, p, np.nan), marker, ms=3, ls="none", label=what)
        var_v = np.sum(p * v**2) / np.sum(p)
        ax.semilogy(v, np.exp(-(v**2) / (2 * var_v)) / np.sqrt(2 * np.pi * var_v), "-",
                    lw=0.7, color=ax.lines[-1].get_color())  # fmt: skip


def fig_3_6(fig):
    ds = run("exact")
    ax = fig.subplots()
    k = 0  # the thesis' t = 14 000
    velocity_distributions(ax, ds, k)
    finish_axes(
        ax,
        "v",
        "probability density",
        f"Fig. 3.6: t = {float(ds.snapshot_time[k]):g}, "
        f"{label(ds)}; lines: Gaussians of the same variance",
    )


def fig_3_7(fig):
    ax = fig.subplots()
    for ds in [run("exact"), *runs("clusters")]:
        ax.loglog(ds.distance, ds.pair_correlation[0], "o-", ms=2,
                  label=f"{label(ds)}, N_mod = {ds.attrs['n_modes']}, "
                        f"t = {float(ds.snapshot_time[0]):g}")  # fmt: skip
    ax.axhline(1, color="k", lw=0.6)
    finish_axes(ax, "x", "g(x)", "Fig. 3.7: pair correlation g(x) (1 for an ideal gas)")


def gas_clusters(fig):
    """Figs. 3.3, 3.4, 3.6 and 3.5 again, for the run with a non-default N_mod."""
    ds = runs("clusters")[0]
    (a, b), (c, d) = fig.subplots(2, 2)
    space_time(fig, ds, f"N_mod = {ds.attrs['n_modes']}", ax=a)
    t0, t1 = float(ds.snapshot_time[0]), float(ds.snapshot_time[-1])
    phase_space(b, ds, 0, f"phase space, t = {t0:g}")
    velocity_distributions(c, ds, 0)
    finish_axes(c, "v", "probability density", f"velocities, t = {t0:g}", fontsize=9)
    r = density_and_energy(d, ds, ds.snapshot_time.size - 1)
    finish_axes(
        d,
        "x",
        "particles per unit length",
        f"density (solid), local energy (dashed), t = {t1:g}; correlation {r:.2f}",
        legend=False,
        fontsize=9,
    )


def fig_3_9(fig):
    space_time(fig, run("approximate"), "Fig. 3.9")


def fig_3_8(fig):
    ax = fig.subplots()
    for ds, lw in ((run("exact"), 0.8), (run("approximate"), 2.0)):
        if ds is not None:
            t, e = per_particle(ds)
            ax.loglog(t, e, lw=lw, label=label(ds))
            eq = ds.attrs["stationary_kinetic_energy"] / ds.attrs["n_particles"]
    ax.axhline(eq, color="k", lw=0.6, label="equilibrium")
    finish_axes(ax, "t", ENERGY, "Fig. 3.8: exact vs approximate rule")


def fig_3_14(fig):
    ax = fig.subplots()
    ds = run("damped")
    t, e = per_particle(ds)
    ax.loglog(t, e)
    if "clusters" in ds:
        twin = ax.twinx()
        twin.step(ds.time[1:], ds.clusters[1:], where="post", color="C1", lw=0.8)
        twin.set_ylabel("clusters (density > 2)", color="C1")
        one = ds.time.values[(ds.clusters.values == 1) & (ds.time.values > 0)]
        if one.size and (ds.clusters.values[ds.time.values >= one[0]] == 1).all():
            ax.axvline(one[0], color="C1", lw=0.6, ls=":")
    finish_axes(
        ax,
        "t",
        ENERGY,
        f"Fig. 3.14: damped, tau = {ds.attrs['damping_time']:g}, {label(ds)}",
        legend=False,
    )


def gas_n_modes(fig):
    ax = fig.subplots()
    for ds in sorted(runs("sweep"), key=lambda r: r.attrs["n_modes"]):
        t, e = per_particle(ds)
        line = ax.loglog(t, e, label=rf"$N_{{mod}}={ds.attrs['n_modes']}$")
        ax.axhline(ds.attrs["stationary_kinetic_energy"] / ds.attrs["n_particles"],
                   color=line[0].get_color(), lw=0.6, ls=":")  # fmt: skip
    finish_axes(ax, "t", ENERGY, "cooling for several N_mod (dotted: equipartition)")


def gas_ensemble(fig):
    ensemble = read_dataset(INPUT["ensemble"])
    ax1, ax2 = fig.subplots(1, 2)
    t = ensemble.time.values
    keep = t > 0
    for rule in ensemble.rule.values:
        m = ensemble.mean_kinetic_energy.sel(rule=rule).values[keep]
        s = ensemble.stderr_kinetic_energy.sel(rule=rule).values[keep]
        wall = float(ensemble.wall_time_s.sel(rule=rule))
        ax1.loglog(t[keep], m, label=f"{rule} ({wall:.3g} s per run)")
        ax1.fill_between(t[keep], m - 2 * s, m + 2 * s, alpha=0.3)
    finish_axes(ax1, "t", r"ensemble mean $E_{kin}/N$ ($\pm 2\sigma$)", "")
    if "difference_in_stderr" in ensemble:
        ax2.semilogx(t[keep], ensemble.difference_in_stderr.values[keep])
        ax2.axhline(2, color="k", lw=0.6, ls="--")
        ax2.set_ylabel("|difference| / combined standard error")
        ax2.set_title(
            f"wall-time ratio {ensemble.attrs['wall_time_ratio']:.3g}; within 2σ: "
            f"{100 * ensemble.attrs['fraction_within_2_sigma']:.0f} %",
            fontsize=9,
        )
    ax2.set_xlabel("t")


size = {"fig_3_4": (11, 4.5), "gas_ensemble": (11, 4.5), "gas_clusters": (11, 8)}
fig = plt.figure(figsize=size.get(FIGURE, (7, 4.5)), layout="constrained")
globals()[FIGURE](fig)
save_figure(fig, snakemake.output[0])  # noqa: F821
