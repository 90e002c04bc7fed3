"""Figures of ch. 5.3: the sweeps in v, b and R2/R1, the models' cost against their
accuracy, the convergence to Hertz and the harmonic and Hertzian regimes."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from restitution.io import finish_axes, read_dataset, save_figure  # noqa: E402
from restitution.spheres import hertz  # noqa: E402
from restitution.spheres.sweep import where  # noqa: E402

FIGURE = snakemake.wildcards.figure  # noqa: F821
SUMMARY = read_dataset(snakemake.input.summary)  # noqa: F821
POINTS = [read_dataset(p) for p in snakemake.input.points]  # noqa: F821
#: The summary's rows of the figure's sweep (every seed).
SWEEP = SUMMARY.sel(point=list(snakemake.params.sweep))  # noqa: F821


def kinetic(ds):
    """μv²/2 of the approach: the unit of every energy of the sweeps."""
    m = np.asarray(ds.attrs["masses"], dtype=float)
    return 0.5 * m.prod() / m.sum() * ds.attrs["v"] ** 2


def hertz_keys(ds):
    return dict(radii=tuple(ds.attrs["radii"]), masses=tuple(ds.attrs["masses"]),
                c_t=tuple(ds.attrs["c_t"]), sigma=tuple(ds.attrs["sigma"]))  # fmt: skip


def approach(ds):
    """Time indices up to the closest approach where the spheres overlap."""
    overlap = ds.overlap.values
    top = int(np.argmax(overlap))
    return np.flatnonzero((np.arange(overlap.size) <= top) & (overlap > 0))


def gains(ds):
    """Vibrational kinetic and potential energy (both spheres) gained, over μv²/2."""
    vib = ds.energy.sel(part=["vibration_kinetic", "vibration_potential"]).sum("sphere")
    vib = (vib - vib.isel(time=0)) / kinetic(ds)
    return vib.sel(part="vibration_kinetic").values, vib.sel(part="vibration_potential").values


def label(ds):
    a = ds.attrs
    n_max = "" if a["n_max"] < 0 else f",{a['n_max']}"
    return rf"$\Omega_{{{a['omega_max']:g}{n_max}}}$"


def over_seeds(points, variable, x):
    """Mean and standard deviation over the seeds of ``variable`` at each value of ``x``."""
    xs = np.unique(points[x].values)
    mean, std = [], []
    for value in xs:
        vals = points[variable].values[points[x].values == value]
        mean.append(vals.mean())
        std.append(vals.std(ddof=1) if vals.size > 1 else 0.0)
    return xs, np.array(mean), np.array(std)


def pick(**coords):
    """Summary rows at ``coords`` (:func:`restitution.spheres.sweep.where`)."""
    return where(SUMMARY, **coords)


def fig_5_7(fig):
    ax = fig.subplots()
    for i, ds in enumerate(POINTS):
        k = approach(ds)
        ax.plot(ds.overlap.values[k], ds.potential.values[k] / kinetic(ds), f"C{i}-", lw=1.0,
                label=f"{label(ds)} ({ds.attrs['n_modes'][0]} modes)")  # fmt: skip
    ds = POINTS[0]
    delta = np.linspace(0, hertz.max_overlap(ds.attrs["v"], **hertz_keys(ds)), 200)
    ax.plot(delta, hertz.potential_energy(delta, **hertz_keys(ds)) / kinetic(ds), "k--",
            lw=1.0, label="Hertz (C.4)")  # fmt: skip
    finish_axes(
        ax,
        "overlap δ",
        r"$(E_{tot} - E_{kin}) / (\mu v^2/2)$",
        f"Fig. 5.7: 'potential' energy on the approach, head-on, v = {ds.attrs['v']:g}",
    )


def fig_5_8(fig):
    ax1, ax2 = fig.subplots(1, 2)
    for i, ds in enumerate(POINTS):
        k = approach(ds)
        x, y = ds.overlap.values[k], ds.potential.values[k] / kinetic(ds)
        keep = y > 0
        ax1.loglog(x[keep], y[keep], f"C{i}-", lw=1.0, label=label(ds))
        if i == len(POINTS) - 1:
            ax2.loglog(x[keep], y[keep], f"C{i}-", lw=1.0, label=label(ds))
            x0, y0 = x[keep][-1], y[keep][-1]
            grid = np.geomspace(x0 / 10, x0, 20)
            for slope, style in ((2.0, "k:"), (2.5, "k--")):
                ax2.loglog(grid, y0 * (grid / x0) ** slope, style, lw=0.8, label=f"slope {slope:g}")
            rows = SWEEP.isel(point=np.flatnonzero(SWEEP.omega_max.values
                                                   == ds.attrs["omega_max"]))  # fmt: skip
            a = float(rows.potential_exponent.mean())
            ax2.set_title(f"(b) {label(ds)}: fitted exponent {a:.2f} (30-90 % of δ_max)",
                          fontsize=9)  # fmt: skip
    ds = POINTS[0]
    delta = np.geomspace(1e-4, hertz.max_overlap(ds.attrs["v"], **hertz_keys(ds)), 100)
    ax1.loglog(delta, hertz.potential_energy(delta, **hertz_keys(ds)) / kinetic(ds), "k--",
               lw=0.8, label="Hertz")  # fmt: skip
    finish_axes(ax1, "δ", r"$(E_{tot} - E_{kin}) / (\mu v^2/2)$",
                "(a) Fig. 5.8: log-log, head-on, v = 0.02", fontsize=9)  # fmt: skip
    ax2.set_xlabel("δ")
    ax2.legend(fontsize=8, frameon=False)


def fig_5_9(fig):
    ds = POINTS[-1]
    k = approach(ds)
    kin, pot = gains(ds)
    ax = fig.subplots()
    ax.plot(ds.overlap.values[k], kin[k], "C3-", lw=0.8, label="vibrational kinetic")
    ax.plot(ds.overlap.values[k], pot[k], "C0-", lw=1.0, label="vibrational potential")
    ax.axhline(0, color="k", lw=0.5)
    finish_axes(
        ax,
        "overlap δ",
        "energy gained / (μv²/2)",
        f"Fig. 5.9: {label(ds)}, v = {ds.attrs['v']:g}: kinetic gain ≈ 0 (quasistatic)",
    )


def fig_5_11(fig):
    shown = POINTS[-4:]  # the thesis' four panels, or as many points as the sweep has
    axes = np.atleast_1d(fig.subplots(-(-len(shown) // 2), min(2, len(shown)))).ravel()
    for ax in axes[len(shown) :]:
        ax.remove()  # an odd number of points leaves one cell of the grid unused
    for ax, ds in zip(axes, shown, strict=False):
        ax.xaxis.set_major_locator(MaxNLocator(5))  # the overlaps' digits collide otherwise
        k = approach(ds)
        kin, pot = gains(ds)
        ax.plot(ds.overlap.values[k], kin[k], "C3-", lw=0.8, label="kinetic")
        ax.plot(ds.overlap.values[k], pot[k], "C0-", lw=1.0, label="potential")
        finish_axes(ax, "δ", "vibrational energy / (μv²/2)",
                    f"v = {ds.attrs['v']:g}, {label(ds)}", fontsize=9)  # fmt: skip
    fig.suptitle("Fig. 5.11: vibrational energy on the approach", fontsize=10)


def fig_5_12(fig):
    ds = POINTS[-1]
    overlap = ds.overlap.values
    top = int(np.argmax(overlap))
    kin, pot = gains(ds)
    total = kin + pot
    ax = fig.subplots()
    inside = overlap > 0
    idx = np.arange(overlap.size)
    for part, style, name in ((idx <= top, "C0-", "approach"), (idx > top, "C3--", "recession")):
        k = np.flatnonzero(part & inside)
        ax.plot(overlap[k], total[k], style, lw=1.0, label=name)
    finish_axes(
        ax,
        "overlap δ",
        "vibrational energy gained / (μv²/2)",
        f"Fig. 5.12: v = {ds.attrs['v']:g}, {label(ds)}: approach and recession differ",
    )


def fig_5_13(fig):
    v, tau, err = over_seeds(SWEEP, "contact_duration", "v")
    ax = fig.subplots()
    ax.errorbar(v, tau, yerr=err, fmt="C0o", ms=4, capsize=2, label="simulation (mean ± sd)")
    fit = v >= 0.04
    if fit.sum() >= 2:
        coef, cov = np.polyfit(np.log(v[fit]), np.log(tau[fit]), 1, cov=fit.sum() > 2)
        slope_err = np.sqrt(cov[0, 0]) if fit.sum() > 2 else np.nan
        grid = np.geomspace(v.min(), v.max(), 50)
        ax.loglog(grid, np.exp(coef[1]) * grid ** coef[0], "C0-", lw=0.8,
                  label=f"fit v ≥ 0.04: exponent {coef[0]:.3f} ± {slope_err:.3f}")  # fmt: skip
    grid = np.geomspace(v.min(), v.max(), 50)
    ax.loglog(grid, hertz.contact_duration(grid), "k--", lw=0.8, label="Hertz (C.5): −1/5")
    finish_axes(
        ax, "v", "contact duration", f"Fig. 5.13: duration against v, head-on, {label(POINTS[0])}"
    )


def fig_5_14(fig):
    ax = fig.subplots()
    w_full = float(SWEEP.omega_max.values[0])
    v, eps, err = over_seeds(SWEEP, "epsilon", "v")
    ax.errorbar(v, eps, yerr=err, fmt="C0o-", ms=4, capsize=2,
                label=f"full, Ω{w_full:g} (mean ± sd over seeds)")  # fmt: skip
    axi = pick(model="axisymmetric", seed=None, noise=None)
    if axi.sizes["point"]:  # at each v the largest omega_max run there
        best = [
            int(
                np.flatnonzero(axi.v.values == speed)[
                    np.argmax(axi.omega_max.values[axi.v.values == speed])
                ]
            )
            for speed in np.unique(axi.v.values)
        ]
        axi = axi.isel(point=best)
        ax.plot(
            axi.v.values,
            axi.epsilon.values,
            "C2s--",
            ms=4,
            label=f"axisymmetric, largest ω_max at each v (Ω{axi.omega_max.min():g}"
            f"–Ω{axi.omega_max.max():g})",
        )
    first = SUMMARY.first_order_dissipation
    w_first = float(first.first_order_omega_max.max())
    eps_first = np.sqrt(1 - first.sel(first_order_omega_max=w_first).values)
    ax.plot(SUMMARY.first_order_v.values, eps_first, "k-", lw=0.8,
            label=f"first-order (Rayleigh), Ω{w_first:g}")  # fmt: skip
    ax.plot([0.02, 0.1], [0.9925, 0.9848], "C3*", ms=9, label="thesis (Ω₂₀ at 0.02, Ω₁₅ at 0.1)")
    ax.set_xscale("log")
    finish_axes(ax, "v", "ε", "Fig. 5.14: coefficient of restitution against v, head-on")


def fig_5_15(fig):
    ds = POINTS[0]
    rot = ds.energy.sel(part="rotation").sum("sphere") / kinetic(ds)
    ax = fig.subplots()
    ax.plot(ds.time, rot, "C0-", lw=1.0)
    finish_axes(ax, "t", "rotational energy / (μv²/2)",
                f"Fig. 5.15: b = {ds.attrs['b']:g}, v = {ds.attrs['v']:g}, {label(ds)}: "
                f"{float(ds.rotation_kept):.2g} left of a peak {float(ds.rotation_peak):.2g}",
                legend=False)  # fmt: skip


def fig_5_16(fig):
    ds = POINTS[0]
    points = SWEEP
    ax = fig.subplots()
    for variable, style, name in (
        ("epsilon", "C0o-", "ε (normal restitution)"),
        ("energy_ratio", "C3s--", "translational energy after / before"),
    ):
        b, mean, err = over_seeds(points, variable, "b")
        ax.errorbar(b, mean, yerr=err, fmt=style, ms=4, capsize=2, label=name)
    beta = points.beta.values[points.b.values > 0]
    finish_axes(ax, "impact parameter b", "ratio",
                f"Fig. 5.16: v = {ds.attrs['v']:g}, {label(ds)}; β = {beta.mean():.4f} "
                f"± {beta.std():.1g} over b > 0")  # fmt: skip


def _unequal(fig, against_overlap):
    ds = POINTS[0]
    e = ds.energy.sel(part=["vibration_kinetic", "vibration_potential"])
    e = (e - e.isel(time=0)) / kinetic(ds)
    ax = fig.subplots()
    x = ds.overlap.values if against_overlap else ds.time.values
    k = np.flatnonzero(ds.overlap.values > 0) if against_overlap else slice(None)
    radii = ds.attrs["radii"]
    for sphere, colour in ((1, "C0"), (2, "C3")):
        for part, style in (("vibration_kinetic", "--"), ("vibration_potential", "-")):
            ax.plot(x[k], e.sel(sphere=sphere, part=part).values[k], colour + style, lw=0.9,
                    label=f"sphere {sphere} (R = {radii[sphere - 1]:g}), "
                          f"{part.split('_')[1]}")  # fmt: skip
    period = float(ds.dominant_period.sel(sphere=2))
    title = ("Fig. 5.18: against the overlap" if against_overlap else
             f"Fig. 5.17: against time; sphere 2 rings with period {period:.3f}")  # fmt: skip
    finish_axes(ax, "overlap δ" if against_overlap else "t", "vibrational energy / (μv²/2)",
                f"{title} (R₂/R₁ = {radii[1] / radii[0]:g}, {label(ds)}, v = {ds.attrs['v']:g}, "
                f"ε = {float(ds.epsilon):.4f})", fontsize=9)  # fmt: skip


def fig_5_17(fig):
    _unequal(fig, against_overlap=False)


def fig_5_18(fig):
    _unequal(fig, against_overlap=True)


def _reference_epsilon(v):
    """The converged ε: the axisymmetric model at the largest ω_max run at v."""
    axi = pick(model="axisymmetric", v=v, seed=None, noise=None)
    if not axi.sizes["point"]:
        return np.nan, np.nan
    k = int(np.argmax(axi.omega_max.values))
    return float(axi.epsilon.values[k]), float(axi.omega_max.values[k])


def quasi_static_at(v):
    """The summary's quasi-static grid at approach speed v, or None if it did not run v."""
    speeds = SUMMARY.quasi_static_v.values
    k = int(np.argmin(np.abs(speeds - v)))
    return SUMMARY.isel(quasi_static_v=k) if abs(speeds[k] - v) < 1e-12 else None


def bench_spheres_models(fig):
    axes = fig.subplots(1, 2)
    speeds = sorted(set(SWEEP.v.values))
    for ax, target in zip(axes, ("duration", "epsilon"), strict=True):
        for j, v in enumerate(speeds):
            ref, w_ref = _reference_epsilon(v)
            tau_h = float(hertz.contact_duration(v))
            for model, marker in (("full", "o"), ("axisymmetric", "s")):
                rows = SWEEP.isel(point=np.flatnonzero((SWEEP.model.values == model)
                                                       & (SWEEP.v.values == v)))  # fmt: skip
                if not rows.sizes["point"]:
                    continue
                err = (abs(rows.contact_duration.values / tau_h - 1) if target == "duration"
                       else abs(rows.epsilon.values - ref))  # fmt: skip
                ax.loglog(rows.wall_time_s.values, err + 1e-7, f"C{j}{marker}", ms=5,
                          mfc="none" if model == "axisymmetric" else None,
                          label=f"{model}, v = {v:g}")  # fmt: skip
            first = SUMMARY.first_order_dissipation.sel(first_order_v=v, method="nearest")
            wall = SUMMARY.first_order_wall_time_s.sel(first_order_v=v, method="nearest")
            if target == "epsilon":
                ax.loglog(wall.values, abs(np.sqrt(1 - first.values) - ref) + 1e-7, f"C{j}^",
                          ms=6, label=f"first-order, v = {v:g}")  # fmt: skip
            static = quasi_static_at(v)
            if target == "epsilon" and static is not None:
                err = abs(np.sqrt(1 - static.quasi_static_dissipation.values) - ref)
                ax.loglog(static.quasi_static_dissipation_wall_time.values, err + 1e-7,
                          f"C{j}D", ms=5, label=f"quasi-static, 1st order, v = {v:g}")  # fmt: skip
            if target == "duration" and static is not None:
                ax.loglog(static.quasi_static_wall_time.values, static.quasi_static_deficit.values,
                          f"C{j}D", ms=5, label=f"quasi-static, v = {v:g}")  # fmt: skip
                limit = float(static.quasi_static_deficit_limit)
                if np.isfinite(limit):
                    ax.axhline(limit, color=f"C{j}", lw=0.8, ls=":",
                               label=f"finite spheres' limit, v = {v:g}")  # fmt: skip
        what = ("|τ/τ_Hertz − 1|" if target == "duration" else
                "|ε − ε(axisymmetric, largest ω_max)|")  # fmt: skip
        finish_axes(ax, "wall time per collision (s)", what,
                    "duration against Hertz" if target == "duration" else
                    "ε against the converged value", fontsize=9)  # fmt: skip
    fig.suptitle("Cost against accuracy of the sphere models (each point one ω_max)",
                 fontsize=10)  # fmt: skip


def spheres_convergence(fig):
    ax1, ax2, ax3 = fig.subplots(1, 3)
    static_w = SUMMARY.quasi_static_omega_max.values
    for j, v in enumerate(sorted(set(SWEEP.v.values))):
        tau_h = float(hertz.contact_duration(v))
        delta_h = float(hertz.max_overlap(v))
        a_h = float(hertz.contact_radius(delta_h))
        # the quasi-static contact of the same modes at this v, if it ran, and its limit
        row = quasi_static_at(v)
        limit = np.nan
        if row is not None:
            static = row.quasi_static_deficit.values
            limit = float(row.quasi_static_deficit_limit)
            ax1.loglog(static_w, static, f"C{j}--", lw=1.0,
                       label=f"quasi-static, v = {v:g}")  # fmt: skip
            ax3.semilogy(row.quasi_static_contact_duration.values / tau_h,
                         row.quasi_static_dissipation.values, f"C{j}D--", ms=4, lw=0.8,
                         label=f"first order in the quasi-static pulse, v = {v:g}")  # fmt: skip
            if np.isfinite(limit):  # NaN: the mode sets do not determine a limit
                ax1.axhline(limit, color=f"C{j}", lw=0.8, ls=":",
                            label=f"its limit ω_max → ∞: {limit:.3f} = "
                            f"{limit / a_h:.2f} a/R")  # fmt: skip
                ax2.loglog(static_w * a_h, static - limit, f"C{j}--", lw=1.0,
                           label=f"quasi-static, v = {v:g}")  # fmt: skip
        for model, marker in (("axisymmetric", "s"), ("full", "o")):
            rows = pick(model=model, v=v, seed=None, noise=None)
            if not rows.sizes["point"]:
                continue
            rows = rows.assign(dev=1 - rows.contact_duration / tau_h,
                               dev_delta=1 - rows.max_overlap / delta_h)  # fmt: skip
            w, dev, _ = over_seeds(rows, "dev", "omega_max")
            _, dev_delta, _ = over_seeds(rows, "dev_delta", "omega_max")
            kw = dict(ms=4, mfc="none" if model == "full" else None)
            name = f"{model}, v = {v:g}"
            ax1.loglog(w, dev, f"C{j}{marker}-", label=f"{name}: τ", **kw)
            ax1.loglog(w, dev_delta, f"C{j}{marker}:", label=f"{name}: δ_max", **kw)
            if np.isfinite(limit):
                above = dev - limit
                good = above > 0
                ax2.loglog((w * a_h)[good], above[good], f"C{j}{marker}", label=name, **kw)
            ax3.semilogy(rows.contact_duration.values / tau_h, rows.dissipation.values,
                         f"C{j}{marker}", label=name, **kw)  # fmt: skip
        first = SUMMARY.sel(first_order_v=v, method="nearest")
        ax3.semilogy(first.first_order_stiffened_duration.values / tau_h,
                     first.first_order_stiffened_dissipation.values, f"C{j}:", lw=1.0,
                     label=f"first-order, k × Hertz' force, v = {v:g}")  # fmt: skip
    x = np.geomspace(1.0, 100.0, 20)
    ax2.loglog(x, 0.2 / x, "k:", lw=0.8, label="0.2 / (ω_max a)")
    finish_axes(ax1, "ω_max", "1 − τ/τ_Hertz (solid, dashed), 1 − δ_max/δ_Hertz (dotted)",
                "duration and largest overlap against ω_max", fontsize=8)  # fmt: skip
    finish_axes(ax2, "ω_max · a_Hertz / c_t", "1 − τ/τ_Hertz − its quasi-static limit",
                "above the finite-sphere limit", fontsize=8)  # fmt: skip
    finish_axes(ax3, "τ / τ_Hertz", "1 − ε²", "loss against duration", fontsize=8)
    fig.suptitle("Convergence with the number of modes: to finite spheres, not to Hertz",
                 fontsize=10)  # fmt: skip


#: Hunter (1957), as quoted by K. L. Johnson, Contact Mechanics (1985), sec. 11.4: a
#: sphere striking an elastic half-space at v loses the fraction 1.04 (v/c₀)^{3/5} of its
#: energy to elastic waves, c₀ = √(E/ρ) the bar velocity (σ = 0.3). Shown beside the
#: limit derived in restitution.spheres.half_space (1.15 (v/c₀)^{3/5} at σ = 1/3).
HUNTER = 1.04


def spheres_size_ratio(fig):
    ax = fig.subplots()
    ratio = SUMMARY.first_order_radius_ratio.values
    shares = SUMMARY.first_order_ratio_dissipation
    ax.plot(ratio, shares.sum("first_order_sphere"), "k-", lw=1.0, label="first-order, total")
    ax.plot(ratio, shares.sel(first_order_sphere=2), "k--", lw=0.8,
            label="first-order, the larger sphere")  # fmt: skip
    ax.plot(ratio, SUMMARY.first_order_ratio_point_dissipation, "C2.--", lw=0.8,
            label="first-order, the larger sphere, pulse at its pole")  # fmt: skip
    ax.plot(ratio, SUMMARY.first_order_ratio_half_space_dissipation, "C2-", lw=0.8,
            label="a half-space under the same pulse")  # fmt: skip
    for j, w in enumerate(np.unique(SWEEP.omega_max.values)):
        rows = SWEEP.isel(point=np.flatnonzero(SWEEP.omega_max.values == w))
        order = np.argsort(rows.radius_ratio.values)
        ax.plot(rows.radius_ratio.values[order], rows.dissipation.values[order], f"C{j}s:",
                ms=5, label=f"axisymmetric, Ω{w:g}")  # fmt: skip
    full = pick(model="full", radius_ratio=None, seed=None, noise=None)
    full = full.isel(point=np.flatnonzero((full.radius_ratio.values > 1)
                                          & (full.v.values == SWEEP.v.values[0])))  # fmt: skip
    for w in np.unique(full.omega_max.values):
        rows = full.isel(point=np.flatnonzero(full.omega_max.values == w))
        r, mean, err = over_seeds(rows, "dissipation", "radius_ratio")
        ax.errorbar(r, mean, yerr=err, fmt="C3o", ms=5, capsize=2, label=f"full, Ω{w:g}")
    v = float(SWEEP.v.values[0])
    sigma = float(SUMMARY.attrs.get("sigma", 1 / 3)) if "sigma" in SUMMARY.attrs else 1 / 3
    c0 = np.sqrt(2 * (1 + sigma))  # bar velocity over c_t
    limit = float(SUMMARY.half_space_limit)
    ax.axhline(limit, color="C2", lw=1.5,
               label=f"R₂/R₁ → ∞: half-space, {limit / (v / c0) ** 0.6:.3f} (v/c₀)^(3/5) "
               f"= {limit:.3f}")  # fmt: skip
    ax.axhline(HUNTER * (v / c0) ** 0.6, color="C2", lw=0.8, ls=":",
               label=f"Hunter as quoted by Johnson: 1.04 (v/c₀)^(3/5) = "
               f"{HUNTER * (v / c0) ** 0.6:.3f}")  # fmt: skip
    ax.plot([2.0], [1 - 0.9645**2], "C3*", ms=10, label="thesis, Ω₂₀")
    ax.set_xscale("log")
    ax.set_yscale("log")
    finish_axes(
        ax, "R₂ / R₁ (one material)", "1 − ε²", f"Loss against the size ratio, head-on, v = {v:g}"
    )


def spheres_regime(fig):
    rows = SWEEP
    ax = fig.subplots()
    sc = ax.scatter(rows.v.values, rows.omega_max.values, c=rows.potential_exponent.values,
                    cmap="coolwarm", vmin=1.5, vmax=3.0, s=80)  # fmt: skip
    for x, y, a in zip(rows.v.values, rows.omega_max.values, rows.potential_exponent.values,
                       strict=True):  # fmt: skip
        ax.annotate(f"{a:.2f}", (x, y), textcoords="offset points", xytext=(6, 4), fontsize=7)
    ax.set_xscale("log")
    fig.colorbar(sc, ax=ax, label="exponent a of E_tot − E_kin ∝ δ^a (2 harmonic, 5/2 Hertz)")
    finish_axes(ax, "v", "ω_max", "Harmonic and Hertzian regimes (axisymmetric model)",
                legend=False)  # fmt: skip


wide = FIGURE in ("fig_5_8", "fig_5_11", "bench_spheres_models", "spheres_convergence")
fig = plt.figure(figsize=(14 if FIGURE == "spheres_convergence" else 10 if wide else 7,
                          6 if FIGURE == "fig_5_11" else 4.5),
                 layout="constrained")  # fmt: skip
globals()[FIGURE](fig)
save_figure(fig, snakemake.output[0])  # noqa: F821
