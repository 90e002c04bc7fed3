"""Figures of ch. 5.2-5.3.1: head-on collisions of identical spheres (Figs. 5.3-5.6)."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from restitution.io import finish_axes, read_dataset, save_figure  # noqa: E402
from restitution.spheres import closest_approach, surface_at, timeline  # noqa: E402

FIGURE = snakemake.wildcards.figure  # noqa: F821
RECORDS = [read_dataset(p) for p in snakemake.input]  # noqa: F821


def mode_set_name(record):
    a = record.attrs
    n_max = "" if a["n_max"] < 0 else f",{a['n_max']}"
    return rf"$\Omega_{{{a['omega_max']:g}{n_max}}}$"


def window(record, margin=0.15):
    """A time grid around the collision, dense enough for the δ-collisions' steps."""
    first, last = record.contact_time.values[0], record.contact_time.values[-1]
    pad = margin * (last - first)
    grid = np.linspace(max(0.0, first - pad), last + pad, 4000)
    return np.union1d(grid, record.contact_time.values)


def fig_5_3(fig):
    record = RECORDS[0]
    tl = timeline(record, window(record))
    ax = fig.subplots()
    ax.plot(tl.time, tl.velocity, "C0-", lw=1.0, label="relative velocity (left)")
    ax2 = ax.twinx()
    ax2.plot(tl.time, tl.distance, "C1--", lw=1.0, label="centre distance |R| (right)")
    ax2.set_ylabel("|R|")
    a = record.attrs
    title = (f"Fig. 5.3: head-on, {mode_set_name(record)}, v = {a['v']:g}: "
             f"{a['n_contacts']} δ-collisions, ε = {a['restitution_coefficient']:.4f}")  # fmt: skip
    finish_axes(ax, "t", "relative velocity", title, legend=False)
    lines = ax.get_lines() + ax2.get_lines()
    ax.legend(lines, [line.get_label() for line in lines], fontsize=8, frameon=False,
              loc="center right")  # fmt: skip


def fig_5_4(fig):
    record = RECORDS[0]
    tl = timeline(record, window(record))
    inside = tl.overlap.values > 0
    delta2 = tl.overlap.values[inside] ** 2
    e0 = 0.5 * np.prod(record.attrs["masses"]) / np.sum(record.attrs["masses"])
    e0 *= record.attrs["v"] ** 2
    potential = tl.potential.values[inside] / e0
    slope, intercept = np.polyfit(delta2, potential, 1)
    resid = potential - (slope * delta2 + intercept)
    ax = fig.subplots()
    ax.plot(delta2, potential, "C0.", ms=2, label="simulation")
    x = np.linspace(0, delta2.max(), 50)
    rms = np.sqrt(np.mean(resid**2))
    ax.plot(x, slope * x + intercept, "k-", lw=0.8, label=f"fit: slope {slope:.4g}, rms {rms:.2g}")
    finish_axes(ax, r"$\delta^2 = (R_1 + R_2 - |R|)^2$", r"$(E_{tot} - E_{kin}) / E_{kin}(0)$",
                f"Fig. 5.4: the 'potential' energy is harmonic ({mode_set_name(record)}, "
                f"v = {record.attrs['v']:g})")  # fmt: skip


def fig_5_5(fig):
    ax = fig.subplots()
    for record, style in zip(RECORDS, ("C0-", "C1--"), strict=True):
        tl = timeline(record, window(record))
        v0 = record.attrs["v"]
        t0 = record.contact_time.values[0]
        ax.plot(tl.time - t0, tl.velocity / v0, style, lw=1.0,
                label=f"v(0) = {v0:g}: duration {record.attrs['contact_duration']:.4f}, "
                      f"ε = {record.attrs['restitution_coefficient']:.4f}")  # fmt: skip
    finish_axes(ax, "t − t(first δ-collision)", "relative velocity / v(0)",
                f"Fig. 5.5: the duration does not depend on v ({mode_set_name(RECORDS[0])}); "
                r"Hertz: $\propto v^{-1/5}$")  # fmt: skip


def fig_5_6(fig, number="5.6"):
    record = RECORDS[0]
    exaggeration = snakemake.params.fig_5_6["exaggeration"]  # noqa: F821
    t_c = closest_approach(record)
    phi = np.linspace(0.0, 2 * np.pi, 721)
    points, radial = surface_at(record, 1, t_c, np.full_like(phi, np.pi / 2), phi)
    direction = points[:, :2] / np.linalg.norm(points[:, :2], axis=1, keepdims=True)
    radius = record.attrs["radii"][0]
    drawn = (radius + exaggeration * radial)[:, None] * direction
    ax1, ax2 = fig.subplots(1, 2, width_ratios=(1, 1.4))
    ax1.plot(np.cos(phi) * radius, np.sin(phi) * radius, "k:", lw=0.8, label="undeformed")
    ax1.plot(drawn[:, 0], drawn[:, 1], "C0-", lw=1.2,
             label=f"deformed (radial × {exaggeration:g})")  # fmt: skip
    ax1.set_aspect("equal")
    finish_axes(ax1, "x", "y", "equator of sphere 1; sphere 2 to the right", fontsize=9)
    angle = np.degrees(np.arctan2(direction[:, 1], direction[:, 0]))
    order = np.argsort(angle)
    ax2.plot(angle[order], radial[order], "C0-", lw=1.0)
    finish_axes(ax2, "angle from the line of centres (degrees)", "radial displacement",
                f"t = {t_c:.4f} (closest approach), {mode_set_name(record)}, "
                f"v = {record.attrs['v']:g}", legend=False, fontsize=9)  # fmt: skip
    fig.suptitle(f"Fig. {number}: deformation at the closest approach", fontsize=10)


def fig_5_10(fig):
    fig_5_6(fig, number="5.10")


def bench_spheres_fixed_step(fig):
    ds = RECORDS[0]
    step = ds.step.values
    missed = (ds.bounded_contacts - ds.fixed_contacts).clip(min=0)
    ax1, ax2 = fig.subplots(1, 2)
    ax1.semilogx(step, (missed > 0).mean("seed"), "C3o-",
                 label="collisions with fewer δ-collisions")  # fmt: skip
    ax1.semilogx(step, (missed / ds.bounded_contacts).mean("seed"), "C0s--",
                 label="fraction of δ-collisions missed")  # fmt: skip
    if "fixed_overlap" in ds:
        ax1.semilogx(step, (ds.fixed_overlap > 0).mean("seed"), "C2^-.",
                     label="collisions stepping through an overlap")  # fmt: skip
    ax1.axvline(0.1, color="k", lw=0.6, ls=":")
    finish_axes(ax1, "fixed step / fastest period", "fraction",
                f"Ω{ds.attrs['omega_max']:g}, v = {ds.attrs['v']:g}, "
                f"{ds.sizes['seed']} seeds (dotted: the thesis' step)", fontsize=9)  # fmt: skip
    floor = 1e-16
    ax2.loglog(step, ds.epsilon_error.mean("seed") + floor, "C3o-", label="mean |Δε|")
    ax2.loglog(step, abs(ds.energy_error).mean("seed") + floor, "C0s--",
               label="mean |Δ(E_tr,after/E_tr,before)|")  # fmt: skip
    ax3 = ax2.twinx()
    ax3.loglog(step, ds.fixed_wall_time.mean("seed"), "k^:", label="wall time")
    ax3.axhline(float(ds.bounded_wall_time.mean()), color="k", lw=0.6)
    ax3.set_ylabel("wall time per collision (s); line: bounded search")
    finish_axes(ax2, "fixed step / fastest period", "error against the bounded search",
                "errors and cost", fontsize=9)  # fmt: skip
    fig.suptitle("The thesis' fixed-step contact search against its step", fontsize=10)


wide = FIGURE in ("fig_5_6", "fig_5_10", "bench_spheres_fixed_step")
fig = plt.figure(figsize=(10 if wide else 7, 4.5), layout="constrained")
globals()[FIGURE](fig)
save_figure(fig, snakemake.output[0])  # noqa: F821
