"""Rule rod_modes_fixed_step: the fixed-step contact search against its step."""

from restitution.io import write_dataset
from restitution.rods.modes_benchmark import benchmark_fixed_step
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
fixed = snakemake.config["rod_modes"]["fixed_step"]  # noqa: F821
seed = int(job_seed_sequence(snakemake.config["base_seed"], "rod_modes_fixed_step")  # noqa: F821
           .generate_state(1)[0])  # fmt: skip
ds = benchmark_fixed_step(fixed["gamma"], fixed["beta"], fixed["n_modes"], fixed["samples"],
                          fixed["steps"], seed=seed, log=log.info)  # fmt: skip
write_dataset(ds, snakemake.output[0], config=fixed, seed=seed,  # noqa: F821
              workflow_rule="rod_modes_fixed_step")  # fmt: skip
