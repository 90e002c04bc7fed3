"""Rule spheres_quasi_static: the quasi-static contact of finite spheres (ch. 5.3.2)."""

from restitution.io import write_dataset
from restitution.spheres import quasi_static
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
cfg = dict(snakemake.params.quasi_static)  # noqa: F821
sigma = snakemake.params.sigma  # noqa: F821
ds = quasi_static.convergence(cfg["v"], cfg["omega_max"], sigma=sigma, log=log.info)
for v in ds.v.values:
    r = ds.sel(v=v)
    log.info("v = %g: deficit -> %.4f (p = %.2f; p = 1: %.4f), a/R = %.3f", v,
             float(r.deficit_limit), float(r.deficit_exponent), float(r.deficit_limit_p1),
             float(r.hertz_contact_radius))  # fmt: skip
write_dataset(ds, snakemake.output[0], config=cfg | {"sigma": sigma}, seed=[],  # noqa: F821
              workflow_rule="spheres_quasi_static")  # fmt: skip
