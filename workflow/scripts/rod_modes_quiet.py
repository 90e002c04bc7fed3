"""Rule rod_modes_quiet: epsilon(N_mod) of finite-mode rods at rest inside (ch. 4, 2.2.2)."""

from restitution.io import write_dataset
from restitution.rods.conjecture import quiet_table
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
quiet = snakemake.config["rod_modes"]["quiet"]  # noqa: F821
ds = quiet_table(snakemake.params.gamma, quiet["n_modes"])  # noqa: F821
for n, e in zip(ds.n_modes.values, ds.deviation_from_gamma.values, strict=True):
    log.info("N_mod = %d: epsilon - gamma = %.3e", n, e)
write_dataset(ds, snakemake.output[0], config=quiet, seed=[],  # noqa: F821
              workflow_rule="rod_modes_quiet")  # fmt: skip
