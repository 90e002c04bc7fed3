"""Rules gas_run / gas_ensemble_member: one simulation of the ring gas."""

from restitution.gas import simulate
from restitution.io import read_dataset, write_dataset
from restitution.rods.fit import fit_coverage, pbeta_spec
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
config = snakemake.config  # noqa: F821
gas = config["gas"]
spec = dict(snakemake.params.spec)  # noqa: F821
seed = job_seed_sequence(config["base_seed"], "gas", spec.pop("seed_key"))
pbeta = None
if spec["rule"] == "approximate":
    fit = read_dataset(snakemake.input[0])  # noqa: F821
    pbeta = pbeta_spec(fit, gas["pbeta_form"])
    log.info("approximate rule with the fitted p_beta: %s", pbeta)
ds = simulate(
    spec["n_particles"], rule=spec["rule"], t_max=float(spec["t_max"]), seed=seed,
    gamma=gas["gamma"], n_modes=spec["n_modes"], epsilon=spec.get("epsilon"), pbeta=pbeta,
    damping_time=spec.get("damping_time"), initial=spec["initial"],
    snapshot_times=spec.get("snapshot_times", ()), exact_resolution=gas["exact_resolution"],
    state=spec.get("state", "positions"),
)  # fmt: skip
if pbeta is not None:
    # Where in beta the collisions happened, against where the form fits the Monte-Carlo.
    coverage = fit_coverage(ds.beta_histogram.values, ds.log10_beta.values, fit, pbeta["form"],
                            gas["pbeta_ks_threshold"])  # fmt: skip
    ds.attrs.update({f"pbeta_{k}": v for k, v in coverage.items()})
    log.info("collisions in the fitted beta range: %.3g (KS > %.3g there: %.3g; mean KS %.3g); "
             "below: %.3g, above: %.3g", coverage["fraction_in_fit_range"],
             coverage["ks_threshold"], coverage["fraction_poorly_fit"],
             coverage["mean_ks_in_fit_range"], coverage["fraction_below_fit_range"],
             coverage["fraction_above_fit_range"])  # fmt: skip
log.info("%s: %d collisions, %.3g s, %.3g collisions/s, energy drift %.2g", ds.attrs["status"],
         ds.attrs["n_collisions"], ds.attrs["wall_time_s"], ds.attrs["collisions_per_second"],
         ds.attrs["energy_drift"])  # fmt: skip
write_dataset(ds, snakemake.output[0], config=dict(gas, run=spec), seed=seed,  # noqa: F821
              workflow_rule=snakemake.rule)  # noqa: F821  # fmt: skip
