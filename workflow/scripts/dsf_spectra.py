"""Rule dsf_spectra: S(k, omega), S(k) and the f-sum rule of both equilibrium runs."""

import numpy as np
import xarray as xr

from restitution.gas import dynamic_structure_factor, static_structure_factor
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
    temperature = 2 * float(run.kinetic_energy.mean()) / run.attrs["n_particles"]
    ratio = parse_gamma(run.attrs["gamma"]).gamma
    inverse_mass = np.mean([1 / (1 + ratio), 1 / (1 + 1 / ratio)])
    dw = float(skw.omega[1] - skw.omega[0])
    f_sum = (skw * skw.omega**2).sum("omega") * dw / (2 * np.pi)
    f_ratio = (f_sum / (skw.k**2 * temperature * inverse_mass)).values
    # Distinct k are independent: the pooled ratio's error is the scatter over k / sqrt(n).
    pooled, pooled_err = f_ratio.mean(), f_ratio.std(ddof=1) / np.sqrt(f_ratio.size)
    # Sampling-rate convergence: every second sample gives the same omega bins up to half
    # the Nyquist frequency; compare where S is within 1e-3 of each k's peak.
    coarse = dynamic_structure_factor(run.isel(time_sample=slice(None, None, 2)),
                                      segments=segments)  # fmt: skip
    fine = skw.sel(omega=coarse.omega, method="nearest")
    inner = np.abs(coarse.omega) < 0.5 * float(coarse.omega.max())
    strong = (fine > 1e-3 * fine.max("omega")) & inner
    change = float(np.abs(coarse / fine - 1).where(strong).max())
    log.info("%s: T = %.4f, f-sum ratio %.4f +- %.4f over %d k; halving the sampling rate "
             "changes S(k, omega) by at most %.2g", name, temperature, pooled, pooled_err,
             f_ratio.size, change)  # fmt: skip
    one = {"units": "1"}
    parts[name] = xr.Dataset(
        {
            "structure_factor": skw,
            "static_structure_factor": static_structure_factor(run),
            "f_sum_ratio": (("k",), f_ratio, one | {"long_name":
                "int omega^2 S domega/2pi over k^2 T <1/m> (f-sum rule, 1 exact)"}),
        },
        attrs={f"{name}_temperature": temperature, f"{name}_f_sum_ratio": pooled,
               f"{name}_f_sum_ratio_err": pooled_err,
               f"{name}_sampling_change": change},
    )  # fmt: skip
merged = xr.concat([parts[n] for n in ("vibrating", "elastic")], dim="system",
                   combine_attrs="drop_conflicts")  # fmt: skip
merged = merged.assign_coords(system=("system", ["vibrating", "elastic"], {"units": "1",
                              "long_name": "vibrating rods or the ideal gas"}))  # fmt: skip
for p in parts.values():
    merged.attrs.update(p.attrs)
write_dataset(merged, snakemake.output[0], config=snakemake.config["dsf"], seed=[],  # noqa: F821
              workflow_rule="dsf_spectra")  # fmt: skip
