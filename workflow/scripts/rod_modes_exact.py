"""Rule rod_modes_exact: samples of eq. (2.18), the reference of the conjecture (ch. 4.2)."""

import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.rods import sample_exact
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
conjecture = snakemake.config["rod_modes"]["conjecture"]  # noqa: F821
gamma, beta = snakemake.params.gamma, float(snakemake.wildcards.beta)  # noqa: F821
seed = job_seed_sequence(snakemake.config["base_seed"], "rod_modes_exact", gamma, repr(beta))  # noqa: F821
n, resolution = conjecture["reference_samples"], conjecture["reference_resolution"]
eps = sample_exact(gamma, beta, n, seed=seed, resolution=resolution,
                   threads=snakemake.threads)  # noqa: F821  # fmt: skip
log.info("gamma = %s, beta = %g: <eps> = %.5f +- %.5f", gamma, beta, eps.mean(),
         eps.std() / np.sqrt(n))  # fmt: skip
ds = xr.Dataset(
    {"restitution_coefficient": ("sample", eps, {"units": "1", "long_name":
     "epsilon from the memory equation (2.18)"})},
    coords={"sample": ("sample", np.arange(n), {"units": "1", "long_name": "sample"})},
    attrs={"gamma": gamma, "beta": beta, "resolution": resolution},
)  # fmt: skip
write_dataset(ds, snakemake.output[0], config=dict(conjecture, gamma=gamma, beta=beta),  # noqa: F821
              seed=seed, workflow_rule="rod_modes_exact")  # fmt: skip
