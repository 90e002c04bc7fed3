"""Rule sound_peaks_collapse: the sound peak of one system against f_KPZ."""

from restitution.gas.sound_peaks import collapse
from restitution.io import read_dataset, write_dataset
from restitution.workflow_support import setup_script

log = setup_script(snakemake)
peaks = snakemake.config["sound_peaks"]
system = snakemake.wildcards.system
ds = collapse([read_dataset(p) for p in snakemake.input], window=peaks["window"])
for lag in ds.lag.values[ds.lag.values > 0]:
    row = ds.sel(lag=lag)
    log.info("tau = %g: weight %.3f, centre %.1f (c tau %.1f), fitted lambda %.3f (theory "
             "%.3f), chi2 KPZ %.2f, Gaussian %.2f, max |scaled - f_KPZ| %.3f", lag,
             row.peak_weight, row.peak_centre, ds.attrs["speed"] * lag, row.fitted_coupling,
             ds.attrs["kpz_coupling"], row.chi2_kpz, row.chi2_gaussian,
             row.max_deviation)  # fmt: skip
log.info("z = %.3f +- %.3f (KPZ 3/2, diffusive 2)", ds.attrs["dynamic_exponent"],
         ds.attrs["dynamic_exponent_err"])  # fmt: skip
config = {key: value for key, value in peaks.items() if key != "systems"}
config["system"] = peaks["systems"][system]
write_dataset(ds, snakemake.output[0], config=config, seed=snakemake.config["base_seed"],
              workflow_rule="sound_peaks_collapse")  # fmt: skip
