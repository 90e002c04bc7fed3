"""Rule rod_modes_sample: collisions of finite-mode rods at one (gamma, beta, N_mod)."""

from restitution.io import write_dataset
from restitution.rods.conjecture import mode_samples
from restitution.seeds import job_seed_sequence
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
wc, params = snakemake.wildcards, snakemake.params  # noqa: F821
beta, n_modes = float(wc.beta), int(wc.n)
seed = job_seed_sequence(snakemake.config["base_seed"], "rod_modes", params.gamma, repr(beta),  # noqa: F821
                         n_modes)  # fmt: skip
ds = mode_samples(params.gamma, n_modes, beta, int(params.samples), seed=seed)
log.info("gamma = %s, beta = %g, N_mod = %d: <eps> = %.5f, %.4g collisions/s, max |energy "
         "error| %.2g", params.gamma, beta, n_modes, float(ds.restitution_coefficient.mean()),
         ds.attrs["collisions_per_second"], float(abs(ds.energy_error).max()))  # fmt: skip
config = dict(snakemake.config["rod_modes"]["conjecture"], gamma=params.gamma, beta=beta,  # noqa: F821
              n_modes=n_modes)  # fmt: skip
write_dataset(ds, snakemake.output[0], config=config, seed=seed,  # noqa: F821
              workflow_rule="rod_modes_sample")  # fmt: skip
