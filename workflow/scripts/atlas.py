"""Rule atlas: cost and error of every method pair, from the other stages' benchmark files."""

from restitution.atlas import atlas, to_dataset
from restitution.io import read_dataset, write_dataset, write_text
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
inputs = snakemake.input  # noqa: F821
sources = {role: read_dataset(inputs[role]) for role in
           ("exact", "ensemble", "spheres_summary", "quasi_static", "rods_fixed_step",
            "rods_bench", "spheres_fixed_step")}  # fmt: skip
sources["samplers"] = {tag: read_dataset(path) for tag, path in
                       zip(snakemake.params.sampler_tags, inputs.samplers, strict=True)}  # noqa: F821  # fmt: skip
table = atlas(sources, rod_fixed_step_n_modes=snakemake.params.rod_fixed_step_n_modes)  # noqa: F821
for pair, rows in table.groupby("pair", sort=False):
    log.info("%s: %d entries, cost %.3g-%.3g s, error %.3g-%.3g", pair, len(rows),
             rows.cost.min(), rows.cost.max(), rows.error.min(), rows.error.max())  # fmt: skip
write_dataset(to_dataset(table), snakemake.output.table, config=dict(snakemake.params),  # noqa: F821
              seed=[], workflow_rule=snakemake.rule)  # noqa: F821  # fmt: skip
write_text(table.to_csv(index=False, float_format="%.6g"), snakemake.output.csv)  # noqa: F821
