"""Rule spheres_modes: Lamb's spectrum and the mode sets of thesis ch. 5.1."""

from restitution.io import write_dataset
from restitution.spheres.lamb_modes import spectrum_dataset
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
spheres = snakemake.config["spheres"]  # noqa: F821
ds = spectrum_dataset(spheres["sigma"], spheres["modes"]["omega_max"],
                      spheres["modes"]["radius_ratio"])  # fmt: skip
for w, c in zip(ds.omega_max.values, ds.mode_count.values, strict=True):
    log.info("|Omega_%g| = %d", w, c)
log.info("lowest k = %.6f; period of the lowest mode of the larger sphere %.4f",
         ds.attrs["lowest_k"], ds.attrs["lowest_period_larger_sphere"])  # fmt: skip
write_dataset(ds, snakemake.output[0], config=spheres, seed=[], workflow_rule="spheres_modes")  # noqa: F821
