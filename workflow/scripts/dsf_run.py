"""Rule dsf_run: an equilibrium run recording the density modes rho_k(t)."""

from restitution.gas import simulate
from restitution.io import read_dataset, write_dataset
from restitution.rods.fit import pbeta_spec
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
config = snakemake.config  # noqa: F821
dsf, gas = config["dsf"], config["gas"]
name = snakemake.wildcards.name  # noqa: F821
seed = job_seed_sequence(config["base_seed"], "dsf", name)
common = dict(t_max=float(dsf["t_max"]), seed=seed, initial="equilibrium",
              density_modes=dsf["density_modes"], sample_interval=float(dsf["sample_interval"]),
              n_modes=gas["n_modes"], n_log_times=50, n_linear_times=200)  # fmt: skip
if name == "vibrating":
    pbeta = pbeta_spec(read_dataset(snakemake.input[0]), gas["pbeta_form"])  # noqa: F821
    ds = simulate(dsf["n_particles"], rule="approximate", gamma=gas["gamma"], pbeta=pbeta,
                  **common)  # fmt: skip
else:  # the ideal gas: elastic, equal masses
    ds = simulate(dsf["n_particles"], rule="constant", epsilon=1.0, gamma="1", **common)
log.info("%s: %s, %d collisions, %.3g s", name, ds.attrs["status"], ds.attrs["n_collisions"],
         ds.attrs["wall_time_s"])  # fmt: skip
write_dataset(ds, snakemake.output[0], config=dsf, seed=seed, workflow_rule="dsf_run")  # noqa: F821
