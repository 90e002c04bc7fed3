"""Rule dsf_sound: sound speed, attenuation and Rayleigh weight from F(k, t), and their
convergence in run length and sampling rate."""

import numpy as np
import xarray as xr

from restitution.gas import intermediate_scattering_function
from restitution.gas.brillouin import (
    adiabatic_sound_speed,
    block_fits,
    fit_sound_modes,
    sound_speed,
)
from restitution.io import read_dataset, write_dataset
from restitution.rods.ratios import parse_gamma
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
dsf = snakemake.config["dsf"]  # noqa: F821
opts = dsf["sound"]
run = read_dataset(snakemake.input[0])  # noqa: F821
n_modes = int(run.attrs["n_modes"])
temperature = 2 * float(run.kinetic_energy.mean()) / run.attrs["n_particles"]
c_ad, c_iso = adiabatic_sound_speed(temperature, n_modes, parse_gamma(run.attrs["gamma"]).gamma)


def measure(part, fkt=None):
    """Fits of F(k, t) of ``part`` and the sound speed from them (fkt: if already known)."""
    fkt = intermediate_scattering_function(part) if fkt is None else fkt
    fits = fit_sound_modes(fkt, speed_guess=c_ad, periods=opts["fit_periods"])
    return fits, sound_speed(fits, k_max=opts["k_max"], min_periods=opts["min_periods"])


fkt = intermediate_scattering_function(run)
fits, result = measure(run, fkt)
blocks = block_fits(run, blocks=opts["blocks"], speed_guess=c_ad, periods=opts["fit_periods"])
batch_err = blocks.std("block", ddof=1) / np.sqrt(opts["blocks"])
log.info("c_s = %.4f +- %.4f from %d modes (adiabatic %.4f, isothermal %.4f); "
         "width ~ k^%.3f +- %.3f", result["speed"], result["speed_err"], result["n_modes_used"],
         c_ad, c_iso, result["width_exponent"], result["width_exponent_err"])  # fmt: skip

# Convergence: the first 1/2^j of the run, and every stride-th sample of the whole run
# (j = 0 and stride 1 are the whole run, measured above).
samples = run.sizes["time_sample"]
fractions = [2.0**-j for j in range(6) if samples * 2.0**-j >= 64]
by_length = [result] + [measure(run.isel(time_sample=slice(0, int(samples * f))))[1]
                        for f in fractions[1:]]  # fmt: skip
strides = [1, 2, 4]
by_stride = [result] + [measure(run.isel(time_sample=slice(None, None, s)))[1]
                        for s in strides[1:]]  # fmt: skip
run_time = float(run.time_sample[-1] - run.time_sample[0])


def column(results, key):
    return np.array([r[key] for r in results], dtype=float)


stride_lag = max(1, fkt.sizes["lag"] // 2000)
wunits = {"units": "N/(L sqrt(mu/T0))"}
speed_units = {"units": "L/N / (L sqrt(mu/T0)/N)"}
ds = xr.Dataset(
    {
        "intermediate_scattering_function": fkt.isel(lag=slice(None, None, stride_lag)),
        **{v: fits[v] for v in fits.data_vars},
        "sound_frequency_err": batch_err.sound_frequency.assign_attrs(
            wunits | {"long_name": "batch-means error of omega_s"}),
        "attenuation_err": batch_err.attenuation.assign_attrs(
            wunits | {"long_name": "batch-means error of Gamma"}),
        "used_for_sound_speed": result["used"].astype(np.int8).assign_attrs(
            units="1", long_name="mode used for the sound speed"),
        "speed_by_length": ("run_length", column(by_length, "speed"), speed_units | {
            "long_name": "sound speed from the first part of the run"}),
        "speed_err_by_length": ("run_length", column(by_length, "speed_err"), speed_units | {
            "long_name": "its statistical error"}),
        "modes_by_length": ("run_length", column(by_length, "n_modes_used"), {"units": "1",
                            "long_name": "modes used"}),
        "cost_by_length": ("run_length", run.attrs["wall_time_s"] * np.array(fractions), {
            "units": "s", "long_name": "wall time of a run of this length (one core)"}),
        "width_exponent_by_length": ("run_length", column(by_length, "width_exponent"), {
            "units": "1", "long_name": "exponent of Gamma ~ k^alpha"}),
        "speed_by_stride": ("sample_stride", column(by_stride, "speed"), speed_units | {
            "long_name": "sound speed from every stride-th sample"}),
        "speed_err_by_stride": ("sample_stride", column(by_stride, "speed_err"), speed_units | {
            "long_name": "its statistical error"}),
    },
    coords={
        "run_length": ("run_length", run_time * np.array(fractions), {
            "units": "L sqrt(mu/T0)/N", "long_name": "length of the analysed run"}),
        "sample_stride": ("sample_stride", strides, {"units": "1",
                          "long_name": "samples skipped (sampling interval / recorded one)"}),
    },
    attrs={"temperature": temperature, "sound_speed": result["speed"],
           "sound_speed_err": result["speed_err"], "modes_used": result["n_modes_used"],
           "adiabatic_sound_speed": c_ad, "isothermal_sound_speed": c_iso,
           "thesis_sound_speed": np.sqrt(0.5),
           "width_exponent": result["width_exponent"],
           "width_exponent_err": result["width_exponent_err"],
           "rayleigh_fraction": float(fits.rayleigh_fraction.where(result["used"]).mean()),
           "rayleigh_fraction_hydrodynamic": 1 / (n_modes + 1.5)},
)  # fmt: skip
write_dataset(ds, snakemake.output[0], config=dsf, seed=[],  # noqa: F821
              workflow_rule="dsf_sound")  # fmt: skip
