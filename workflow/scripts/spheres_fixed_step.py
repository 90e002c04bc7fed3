"""Rule spheres_fixed_step: the thesis' fixed-step search against its step (ch. 5.2)."""

from restitution.io import write_dataset
from restitution.spheres.benchmark import fixed_step_sweep
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
cfg = dict(snakemake.params.fixed_step)  # noqa: F821
ds = fixed_step_sweep(cfg["omega_max"], cfg["v"], cfg["steps"], seeds=cfg["seeds"],
                      initial_excitation=cfg["initial_excitation"], log=log.info)  # fmt: skip
write_dataset(ds, snakemake.output[0], config=cfg, seed=list(cfg["seeds"]),  # noqa: F821
              workflow_rule="spheres_fixed_step")  # fmt: skip
