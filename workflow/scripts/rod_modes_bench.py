"""Rule rod_modes_bench: collisions/s of the bounded contact search against N_mod."""

from restitution.io import write_dataset
from restitution.rods.modes_benchmark import benchmark_modes
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
bench = snakemake.config["rod_modes"]["benchmark"]  # noqa: F821
ds = benchmark_modes(bench["gamma"], bench["beta"], bench["n_modes"],
                     min_seconds=bench["min_seconds"], log=log.info)  # fmt: skip
write_dataset(ds, snakemake.output[0], config=bench, seed=0, workflow_rule="rod_modes_bench")  # noqa: F821
