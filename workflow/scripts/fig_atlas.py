"""Rule atlas_figures: cost against error, one chart per pair of methods and a summary page."""

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import NullFormatter  # noqa: E402

from restitution.atlas import PAIRS, from_dataset  # noqa: E402
from restitution.io import read_dataset, save_figure  # noqa: E402

table = from_dataset(read_dataset(snakemake.input[0]))  # noqa: F821


def draw_pair(ax, pair, *, annotate=True):
    """Cost (y) against error (x) of every method of ``pair``; a reference (error 0) is a
    dashed line at its cost."""
    title, cost_unit, error_measure, _ = PAIRS[pair]
    rows = table[table.pair == pair]
    measured = rows[rows.error > 0]
    for k, (method, entries) in enumerate(rows.groupby("method", sort=False)):
        color = f"C{k % 10}"
        if (entries.error == 0).all():  # the reference: exact by construction
            cost = float(entries.cost.mean())
            ax.axhline(cost, ls="--", lw=1, color=color, label=f"{method} (reference, error 0)")
            continue
        entries = entries[entries.error > 0].sort_values("knob")
        style = "o-" if entries.knob.notna().all() and len(entries) > 1 else "o"
        ax.plot(entries.error, entries.cost, style, ms=4, lw=1, color=color, label=method)
        if annotate and entries.knob.notna().all():
            for end in {0, len(entries) - 1}:
                row = entries.iloc[end]
                ax.annotate(row.setting, (row.error, row.cost), fontsize=6, color=color,
                            xytext=(3, 3), textcoords="offset points")  # fmt: skip
    ax.set_xscale("log")
    ax.set_yscale("log")
    if len(measured):
        lo, hi = measured.error.min(), measured.error.max()
        ax.set_xlim(lo / 3, hi * 3)
    # At least a decade of cost, so that nearly equal costs do not fill the panel.
    lo, hi = rows.cost.min(), rows.cost.max()
    middle = (lo * hi) ** 0.5
    ax.set_ylim(min(lo / 1.5, middle / 10**0.5), max(hi * 1.5, middle * 10**0.5))
    for axis in (ax.xaxis, ax.yaxis):  # minor labels overlap on short log axes
        axis.set_minor_formatter(NullFormatter())
    ax.set_xlabel(f"error: {error_measure}")
    ax.set_ylabel(f"cost: {cost_unit} (one core)")
    ax.set_title(title, fontsize=9)
    ax.legend(fontsize=6, frameon=False, loc="best")


pairs = [p for p in PAIRS if (table.pair == p).any()]
figures = {f"atlas_{p}": p for p in PAIRS}
outputs = [str(path) for path in snakemake.output if str(path).endswith(".png")]  # noqa: F821
for path in outputs:
    stem = path.rsplit("/", 1)[-1][: -len(".png")]
    if stem == "atlas_summary":
        columns = 3
        rows = math.ceil(len(pairs) / columns)
        fig, axes = plt.subplots(rows, columns, figsize=(5 * columns, 4 * rows),
                                 layout="constrained", squeeze=False)  # fmt: skip
        for ax, pair in zip(axes.flat, pairs, strict=False):
            draw_pair(ax, pair, annotate=False)
        for ax in axes.flat[len(pairs) :]:
            ax.set_visible(False)
        fig.suptitle("Speed against accuracy: every pair of methods (lower left is better)")
    else:
        pair = figures[stem]
        if pair not in pairs:
            raise ValueError(f"the atlas table has no entry of {pair!r}")
        fig, ax = plt.subplots(figsize=(7, 5), layout="constrained")
        draw_pair(ax, pair)
    save_figure(fig, path)
