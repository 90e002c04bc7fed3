"""Cost per collision of the event loop against N: tree and the thesis' O(N) scan."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from restitution.io import finish_axes, read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])  # noqa: F821
fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
ax.margins(x=0.08)
for algorithm in ds.algorithm.values:
    ax.loglog(ds.n_particles, ds.cost_per_collision.sel(algorithm=algorithm), "o-",
              label=str(algorithm))  # fmt: skip
ratio = ds.collisions_per_second.sel(algorithm="tree") / ds.collisions_per_second.sel(
    algorithm="scan"
)
for n, r, c in zip(ds.n_particles.values, ratio.values,
                   ds.cost_per_collision.sel(algorithm="tree").values, strict=True):  # fmt: skip
    ax.annotate(f"×{r:.3g}", (n, c), textcoords="offset points", xytext=(-8, 8), fontsize=7)
finish_axes(ax, "N", "ns per collision",
            "Event loop: tournament tree against the thesis' O(N) scan\n"
            "(approximate rule, sampling included; ×: speed-up)")  # fmt: skip
save_figure(fig, snakemake.output[0])  # noqa: F821
