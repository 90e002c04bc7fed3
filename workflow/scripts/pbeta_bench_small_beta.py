"""Rule pbeta_bench_small_beta: cost against the grid atom of the solver at small beta."""

from restitution.io import write_dataset
from restitution.rods.benchmark import benchmark_small_beta
from restitution.seeds import seed_sequences_per_beta
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
config = snakemake.config  # noqa: F821
bench = config["pbeta"]["benchmark"]["small_beta"]
seeds = seed_sequences_per_beta(config["base_seed"], bench["betas"], "pbeta_bench_small_beta")
ds = benchmark_small_beta(
    bench["gamma"],
    bench["betas"],
    bench["steps_per_beta"],
    samples=bench["samples"],
    seeds=seeds,
    log=log.info,
)
write_dataset(ds, snakemake.output[0], config=bench, seed=seeds,  # noqa: F821
              workflow_rule="pbeta_bench_small_beta")  # fmt: skip
