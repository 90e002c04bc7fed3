"""Rule sound_peaks_run: normal-mode correlations of one equilibrium run of one system."""

from restitution.gas.sound_peaks import sound_peak_run
from restitution.io import read_dataset, write_dataset
from restitution.rods.fit import pbeta_spec
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)
peaks = snakemake.config["sound_peaks"]
system, k = snakemake.wildcards.system, int(snakemake.wildcards.k)
# The rule's params hold every config value the run reads (common.smk: sound_peak_settings).
settings = snakemake.params.settings
spec = settings["system"]
seed = job_seed_sequence(snakemake.config["base_seed"], "sound_peaks", system, k)
n_bins = int(round(settings["n_particles"] / settings["bin_width"]))
extra = {}
if spec["rule"] == "approximate":
    extra["pbeta"] = pbeta_spec(read_dataset(snakemake.input[0]), settings["pbeta_form"])
ds = sound_peak_run(settings["n_particles"], gamma=spec["gamma"], rule=spec["rule"],
                    epsilon=spec.get("epsilon", 1.0),
                    n_modes=settings.get("n_modes"),
                    susceptibility=spec.get("susceptibility", "gibbs"),
                    susceptibility_reach=spec.get("susceptibility_reach", 50.0),
                    warmup=spec.get("warmup", 0.0), bath_mixing=spec.get("bath_mixing", 1.0),
                    t_max=settings["t_max"], spacing=settings["spacing"],
                    lags=[0.0, *settings["lags"]],
                    n_bins=n_bins, seed=seed, **extra)  # fmt: skip
log.info("%s, realisation %d: %d collisions, %.3g collisions/s, %.1f s, energy drift %.2g",
         system, k, ds.attrs["collisions"], ds.attrs["collisions_per_second"],
         ds.attrs["wall_time_s"], ds.attrs["energy_drift"])  # fmt: skip
config = {key: value for key, value in peaks.items() if key != "systems"} | {"system": spec}
write_dataset(ds, snakemake.output[0], config=config, seed=seed, workflow_rule="sound_peaks_run")
