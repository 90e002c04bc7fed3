"""Fig. 5.1: the surface of a sphere with one spheroidal mode strongly excited."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib import cm  # noqa: E402

from restitution.io import read_dataset, save_figure  # noqa: E402
from restitution.spheres import mode_set  # noqa: E402

modes_file = read_dataset(snakemake.input[0])  # noqa: F821
fig_cfg = snakemake.config["spheres"]["fig_5_1"]  # noqa: F821
sigma = float(modes_file.attrs["sigma"])
n, m, overtone, amplitude = fig_cfg["n"], fig_cfg["m"], fig_cfg["l"], fig_cfg["amplitude"]
# The mode's k from the spectrum file; a mode set just large enough to hold it.
spec = modes_file.where((modes_file.n == n) & (modes_file.l == overtone), drop=True)
k = float(spec.k.values[0])
ms = mode_set(k + 1e-9, sigma=sigma, n_max=n)
q = np.where((ms.n == n) & (ms.m == m) & (ms.l == overtone), amplitude, 0.0)
theta = np.linspace(1e-3, np.pi - 1e-3, 121)
phi = np.linspace(0, 2 * np.pi, 241)
tt, pp = np.meshgrid(theta, phi, indexing="ij")
points, _, _ = ms.surface(q, tt.ravel(), pp.ravel())
points = points.reshape(*tt.shape, 3)
radial = np.linalg.norm(points, axis=-1) - 1.0
fig = plt.figure(figsize=(6, 6), layout="constrained")
ax = fig.add_subplot(projection="3d")
span = np.abs(radial).max() or 1.0
ax.plot_surface(*np.moveaxis(points, -1, 0), facecolors=cm.coolwarm(0.5 + 0.5 * radial / span),
                rstride=1, cstride=1, linewidth=0, antialiased=False, shade=True)  # fmt: skip
ax.set_box_aspect((1, 1, 1))
ax.set_axis_off()
ax.set_title(f"Fig. 5.1: mode (n, m, l) = ({n}, {m}, {overtone}), k = {k:.4f}, "
             f"sigma = {sigma:.3g}\n"
             f"amplitude {amplitude:g} R (colour: radial displacement)", fontsize=9)  # fmt: skip
save_figure(fig, snakemake.output[0])  # noqa: F821
