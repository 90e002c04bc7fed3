"""Rule dsf_spectra: S(k, omega), S(k), Brillouin fits and the sound speed."""

import numpy as np
import xarray as xr

from restitution.gas import dynamic_structure_factor, static_structure_factor
from restitution.gas.brillouin import adiabatic_sound_speed, fit_brillouin, fit_sound_speed
from restitution.io import read_dataset, write_dataset
from restitution.rods.ratios import parse_gamma
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
segments = snakemake.config["dsf"]["segments"]  # noqa: F821
parts = {}
for path in snakemake.input:  # noqa: F821
    run = read_dataset(path)
    name = "vibrating" if run.attrs["gamma"] != "1/1" else "elastic"
    skw = dynamic_structure_factor(run, segments=segments)
    sk = static_structure_factor(run)
    fits = fit_brillouin(skw, segments=segments)
    temperature = 2 * float(run.kinetic_energy.mean()) / run.attrs["n_particles"]
    dw = float(skw.omega[1] - skw.omega[0])
    c, c_err, used, alpha, alpha_err = fit_sound_speed(fits, omega_step=dw)
    # The ideal gas' baths never couple (epsilon = 1): a monatomic gas, no internal modes.
    modes = 0 if name == "elastic" else run.attrs["n_modes"]
    c_ad, c_iso = adiabatic_sound_speed(temperature, modes,
                                        parse_gamma(run.attrs["gamma"]).gamma)  # fmt: skip
    masses = np.array([1 + parse_gamma(run.attrs["gamma"]).gamma,
                       1 + 1 / parse_gamma(run.attrs["gamma"]).gamma])  # fmt: skip
    f_sum = (skw * skw.omega**2).sum("omega") * dw / (2 * np.pi)
    f_sum_expected = skw.k**2 * temperature * np.mean(1 / masses)
    log.info("%s: T = %.4f, c_s = %.4f +- %.4f (adiabatic %.4f, isothermal %.4f) from %d k; "
             "width ~ k^%.3f +- %.3f", name, temperature, c, c_err, c_ad, c_iso, used.sum(),
             alpha, alpha_err)  # fmt: skip
    one = {"units": "1"}
    parts[name] = xr.Dataset(
        {
            "structure_factor": skw,
            "static_structure_factor": sk,
            "f_sum_ratio": (("k",), (f_sum / f_sum_expected).values, one | {"long_name":
                "int omega^2 S dω/2π over k^2 T <1/m> (f-sum rule, 1 exact)"}),
            "used_for_sound_speed": (("k",), used.astype(np.int8), one | {"long_name":
                "k used in the sound-speed fit (resolved Brillouin line)"}),
            **{v: fits[v] for v in fits.data_vars},
        },
        attrs={f"{name}_temperature": temperature, f"{name}_sound_speed": c,
               f"{name}_sound_speed_err": c_err, f"{name}_adiabatic_sound_speed": c_ad,
               f"{name}_isothermal_sound_speed": c_iso, f"{name}_width_exponent": alpha,
               f"{name}_width_exponent_err": alpha_err},
    )  # fmt: skip
merged = xr.concat([parts[n] for n in ("vibrating", "elastic")], dim="system",
                   combine_attrs="drop_conflicts")  # fmt: skip
merged = merged.assign_coords(system=("system", ["vibrating", "elastic"], {"units": "1",
                              "long_name": "vibrating rods or the ideal gas"}))  # fmt: skip
for p in parts.values():
    merged.attrs.update(p.attrs)
write_dataset(merged, snakemake.output[0], config=snakemake.config["dsf"], seed=[],  # noqa: F821
              workflow_rule="dsf_spectra")  # fmt: skip
