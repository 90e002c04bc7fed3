"""Rule sound_peaks_run: normal-mode correlations of one equilibrium run of one system."""

from restitution.gas.sound_peaks import sound_peak_run
from restitution.io import read_dataset, write_dataset
from restitution.rods.fit import pbeta_spec
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)
peaks = snakemake.config["sound_peaks"]
system, k = snakemake.wildcards.system, int(snakemake.wildcards.k)
spec = peaks["systems"][system]
seed = job_seed_sequence(snakemake.config["base_seed"], "sound_peaks", system, k)
n_bins = int(round(peaks["n_particles"] / peaks["bin_width"]))
extra = {}
if spec["rule"] == "approximate":
    extra["pbeta"] = pbeta_spec(read_dataset(snakemake.input[0]),
                                snakemake.config["gas"]["pbeta_form"])  # fmt: skip
ds = sound_peak_run(peaks["n_particles"], gamma=spec["gamma"], rule=spec["rule"],
                    epsilon=spec.get("epsilon", 1.0),
                    n_modes=spec.get("n_modes", snakemake.config["gas"]["n_modes"]),
                    susceptibility=spec.get("susceptibility", "gibbs"),
                    susceptibility_reach=spec.get("susceptibility_reach", 50.0),
                    warmup=spec.get("warmup", 0.0), bath_mixing=spec.get("bath_mixing", 1.0),
                    t_max=peaks["t_max"], spacing=peaks["spacing"], lags=[0.0, *peaks["lags"]],
                    n_bins=n_bins, seed=seed, **extra)  # fmt: skip
log.info("%s, realisation %d: %d collisions, %.3g collisions/s, %.1f s, energy drift %.2g",
         system, k, ds.attrs["collisions"], ds.attrs["collisions_per_second"],
         ds.attrs["wall_time_s"], ds.attrs["energy_drift"])  # fmt: skip
config = {key: value for key, value in peaks.items() if key != "systems"} | {"system": spec}
write_dataset(ds, snakemake.output[0], config=config, seed=seed, workflow_rule="sound_peaks_run")
