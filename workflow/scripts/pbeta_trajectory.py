"""Rule pbeta_trajectory: one collision for Fig. 2.1."""

import xarray as xr

from restitution.io import write_dataset
from restitution.rods import collision_trajectory
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
config = snakemake.config  # noqa: F821
spec = config["pbeta"]["trajectory"]
seed = job_seed_sequence(config["base_seed"], "pbeta_trajectory")
traj = collision_trajectory(spec["gamma"], spec["beta"], seed=seed, resolution=spec["resolution"])
log.info("epsilon = %.6f, tau* = %.4f", traj["epsilon"], traj["tau_star"])


def var(key, long_name):
    return ("tau", traj[key], {"units": "1", "long_name": long_name})


ds = xr.Dataset(
    {
        "approach": var("approach", "free approach tau - tau_0 + q(tau), zero at first contact"),
        "q": var("q", "bath noise q(tau) - q(tau*)"),
        "w": var("w", "normalised velocity gain w(tau), eq. (2.18)"),
        "memory_short": var("memory_short", "memory term sum_nu w(tau - nu Gamma_1), shorter rod"),
        "memory_long": var("memory_long", "memory term sum_nu w(tau - nu Gamma_2), longer rod"),
    },
    coords={"tau": ("tau", traj["tau"], {"units": "l/c", "long_name": "time since first contact"})},
    attrs={
        "gamma": spec["gamma"],
        "beta": spec["beta"],
        "epsilon": traj["epsilon"],
        "tau_star": traj["tau_star"],
        "resolution": traj["resolution"],
    },
)
write_dataset(ds, snakemake.output[0], config=spec, seed=seed, workflow_rule="pbeta_trajectory")  # noqa: F821
