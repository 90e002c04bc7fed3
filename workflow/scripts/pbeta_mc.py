"""Rule pbeta_mc: Monte-Carlo p_beta(epsilon) for one gamma (thesis sec. 2.4.1)."""

from restitution.config import beta_grid
from restitution.io import write_dataset
from restitution.rods.monte_carlo import pbeta_histograms
from restitution.seeds import seed_sequences_per_beta
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821 (injected by Snakemake)
config = snakemake.config  # noqa: F821
pbeta = config["pbeta"]
gamma = snakemake.params.gamma  # noqa: F821
betas = beta_grid(pbeta["beta"])
# One stream per (gamma, beta), keyed by value: adding a beta leaves the others unchanged.
seeds = seed_sequences_per_beta(config["base_seed"], betas, "pbeta_mc", gamma)
ds = pbeta_histograms(
    gamma,
    betas,
    pbeta["samples_per_beta"],
    seeds=seeds,
    bins=pbeta["bins"],
    resolution=pbeta["resolution"],
    threads=snakemake.threads,  # noqa: F821
    log=log.info,
)
write_dataset(ds, snakemake.output[0], config=pbeta, seed=seeds, workflow_rule="pbeta_mc")  # noqa: F821
