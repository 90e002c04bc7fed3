"""Cost per collision of the event loop against N: tree and the thesis' O(N) scan."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402

ds = read_dataset(snakemake.input[0])  # noqa: F821
fig, ax = plt.subplots(figsize=(6, 4), layout="constrained")
for algorithm in ds.algorithm.values:
    ax.loglog(ds.n_particles, ds.cost_per_collision.sel(algorithm=algorithm), "o-",
              label=str(algorithm))  # fmt: skip
ratio = ds.collisions_per_second.sel(algorithm="tree") / ds.collisions_per_second.sel(
    algorithm="scan"
)
for n, r, c in zip(ds.n_particles.values, ratio.values,
                   ds.cost_per_collision.sel(algorithm="tree").values, strict=True):  # fmt: skip
    ax.annotate(f"×{r:.3g}", (n, c), textcoords="offset points", xytext=(4, -12), fontsize=7)
ax.set_xlabel("N")
ax.set_ylabel("ns per collision (approximate rule, sampling included)")
ax.legend(frameon=False)
save_figure(fig, snakemake.output[0])  # noqa: F821
