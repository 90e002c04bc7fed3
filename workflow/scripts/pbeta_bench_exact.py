"""Rule pbeta_bench_exact: cost against discretisation bias of the memory-equation solver."""

from restitution.io import write_dataset
from restitution.rods.benchmark import benchmark_exact
from restitution.seeds import seed_sequences_per_beta
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
config = snakemake.config  # noqa: F821
bench = config["pbeta"]["benchmark"]
seeds = seed_sequences_per_beta(config["base_seed"], bench["betas"], "pbeta_bench_exact")
ds = benchmark_exact(
    bench["gamma"],
    bench["betas"],
    bench["resolutions"],
    samples=bench["samples"],
    reference_resolution=bench["reference_resolution"],
    seeds=seeds,
    target_bias=bench["target_bias"],
    log=log.info,
)
write_dataset(ds, snakemake.output[0], config=bench, seed=seeds, workflow_rule="pbeta_bench_exact")  # noqa: F821
