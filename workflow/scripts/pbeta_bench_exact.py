"""Rule pbeta_bench_exact: cost against discretisation bias of the memory-equation solver."""

from restitution.io import write_dataset
from restitution.rods.benchmark import benchmark_exact
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
config = snakemake.config  # noqa: F821
bench = config["pbeta"]["benchmark"]
seeds = [job_seed_sequence(config["base_seed"], "pbeta_bench_exact", repr(float(b)))
         for b in bench["betas"]]  # fmt: skip
ds = benchmark_exact(
    bench["gamma"],
    bench["betas"],
    bench["resolutions"],
    samples=bench["samples"],
    reference_resolution=bench["reference_resolution"],
    seeds=seeds,
    log=log.info,
)
write_dataset(ds, snakemake.output[0], config=bench, seed=seeds, workflow_rule="pbeta_bench_exact")  # noqa: F821
