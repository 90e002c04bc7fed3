"""Rule gas_collapse_map: where the constant-epsilon gas collapses, over N and epsilon."""

from restitution.gas import collapse_map
from restitution.io import write_dataset
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
config = snakemake.config  # noqa: F821
settings = config["gas"]["collapse_map"]
seed = job_seed_sequence(config["base_seed"], "gas", "collapse_map")
ds = collapse_map(settings["n_particles"], settings["epsilon"], t_max=settings["t_max"],
                  seed=seed, seeds=settings["seeds"], max_collisions=settings["max_collisions"],
                  gamma=config["gas"]["gamma"], n_modes=config["gas"]["n_modes"])  # fmt: skip
for n in ds.n_particles.values:
    row = ds.collapse_fraction.sel(n_particles=n).values
    log.info("N = %d: collapsed fraction %s over epsilon %s", n, row.round(2).tolist(),
             ds.epsilon.values.tolist())  # fmt: skip
log.info("%d runs, %.3g s", ds.end_state.size, float(ds.wall_time.sum()))
write_dataset(ds, snakemake.output[0], config=settings, seed=seed,  # noqa: F821
              workflow_rule=snakemake.rule)  # noqa: F821  # fmt: skip
