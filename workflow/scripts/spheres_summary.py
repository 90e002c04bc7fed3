"""Rule spheres_summary: every sweep point's scalars, the first-order grid and the
thesis' numbers against ours, in one file (ch. 5.3)."""

import xarray as xr

from restitution.io import read_dataset, write_dataset
from restitution.spheres.comparison import compare
from restitution.spheres.sweep import Point, combine
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
points = [Point(**p) for p in snakemake.params.points]  # noqa: F821
summaries = [read_dataset(path) for path in snakemake.input.points]  # noqa: F821
summary = combine(summaries, points)
claims = compare(summary)
for name in claims.claim.values:
    c = claims.sel(claim=name)
    log.info("%s: thesis %.5g, ours %.5g +- %.2g (%d values)", name, float(c.thesis),
             float(c.ours), float(c.spread), int(c.n_values))  # fmt: skip
first = read_dataset(snakemake.input.first_order).rename(  # noqa: F821
    {"omega_max": "first_order_omega_max", "v": "first_order_v",
     "dissipation": "first_order_dissipation", "wall_time_s": "first_order_wall_time_s",
     "hertz_duration": "hertz_duration_v", "stiffness": "first_order_stiffness",
     "stiffened_dissipation": "first_order_stiffened_dissipation",
     "stiffened_duration": "first_order_stiffened_duration",
     "radius_ratio": "first_order_radius_ratio",
     "ratio_dissipation": "first_order_ratio_dissipation",
     "ratio_point_dissipation": "first_order_ratio_point_dissipation",
     "ratio_half_space_dissipation": "first_order_ratio_half_space_dissipation",
     "sphere": "first_order_sphere",
     "hertz_overlap": "hertz_overlap_v"})  # fmt: skip
static = read_dataset(snakemake.input.quasi_static)  # noqa: F821
static = static.rename({name: f"quasi_static_{name}" for name in static.variables})
out = xr.merge([summary, claims, first, static], combine_attrs="override")
out.attrs = {}
write_dataset(out, snakemake.output[0], config=dict(snakemake.params.sweeps),  # noqa: F821
              seed=sorted({p.seed for p in points}), workflow_rule="spheres_summary")  # fmt: skip
