"""Rule pbeta_bench_samplers: cost against accuracy of the samplers of epsilon."""

from restitution.io import read_dataset, write_dataset
from restitution.rods.benchmark import benchmark_samplers
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
config = snakemake.config  # noqa: F821
mc = read_dataset(snakemake.input.mc)  # noqa: F821
fit = read_dataset(snakemake.input.fit)  # noqa: F821
seed = job_seed_sequence(config["base_seed"], "pbeta_bench_samplers", mc.attrs["gamma"])
ds = benchmark_samplers(mc, fit, samples=config["pbeta"]["benchmark"]["sampler_samples"],
                        seed=seed, log=log.info)  # fmt: skip
write_dataset(ds, snakemake.output[0], config=config["pbeta"]["benchmark"], seed=seed,  # noqa: F821
              workflow_rule="pbeta_bench_samplers")  # fmt: skip
