"""Rule gas_ensemble_summary: mean E_kin(t) per rule, its standard error, and the cost."""

import numpy as np
import xarray as xr

from restitution.io import read_dataset, write_dataset
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
runs = [read_dataset(p) for p in snakemake.input]  # noqa: F821
rules = sorted({r.attrs["rule"] for r in runs})
time = runs[0].time.values
mean, stderr, wall, members = [], [], [], []
for rule in rules:
    mine = [r for r in runs if r.attrs["rule"] == rule]
    e = np.array([r.kinetic_energy.interp(time=time).values / r.attrs["n_particles"]
                  for r in mine])  # fmt: skip
    mean.append(e.mean(axis=0))
    stderr.append(e.std(axis=0, ddof=1) / np.sqrt(len(mine)) if len(mine) > 1 else np.nan * e[0])
    wall.append(np.mean([r.attrs["wall_time_s"] for r in mine]))
    members.append(len(mine))
mean, stderr = np.array(mean), np.array(stderr)
# Agreement: |difference of means| / combined standard error, per time.
z = (np.abs(mean[0] - mean[-1]) / np.hypot(stderr[0], stderr[-1])) if len(rules) > 1 else None
one = {"units": "1"}
ds = xr.Dataset(
    {
        "mean_kinetic_energy": (("rule", "time"), mean, one | {
            "long_name": "ensemble mean of E_kin / N"}),
        "stderr_kinetic_energy": (("rule", "time"), stderr, one | {
            "long_name": "standard error of the ensemble mean of E_kin / N"}),
        "wall_time_s": (("rule",), np.array(wall), {"units": "s",
                        "long_name": "mean wall time of one run"}),
        "members": (("rule",), np.array(members), one | {"long_name": "runs per rule"}),
    },
    coords={
        "rule": ("rule", rules, one | {"long_name": "collision rule"}),
        "time": ("time", time, {"units": "L sqrt(mu/T0)/N", "long_name": "time"}),
    },
)  # fmt: skip
if z is not None:
    ds["difference_in_stderr"] = (("time",), z, one | {"long_name":
        f"|<E_kin>_{rules[0]} - <E_kin>_{rules[-1]}| / combined standard error"})  # fmt: skip
    finite = np.isfinite(z)
    ds.attrs["fraction_within_2_sigma"] = float(np.mean(z[finite] < 2)) if finite.any() else np.nan
    ds.attrs["wall_time_ratio"] = float(wall[0] / wall[-1])
    log.info("rules %s: %.0f %% of times within 2 sigma; wall time ratio %s/%s = %.3g", rules,
             100 * ds.attrs["fraction_within_2_sigma"], rules[0], rules[-1],
             ds.attrs["wall_time_ratio"])  # fmt: skip
write_dataset(ds, snakemake.output[0], config=snakemake.config["gas"]["ensemble"],  # noqa: F821
              seed=[], members=[str(p) for p in snakemake.input])  # noqa: F821  # fmt: skip
