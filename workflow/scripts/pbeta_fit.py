"""Rule pbeta_fit: maximum-likelihood a, b of the analytic p_beta(epsilon)."""

from restitution.io import read_dataset, write_dataset
from restitution.rods.analytic import FORMS
from restitution.rods.fit import fit_dataset
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
mc = read_dataset(snakemake.input[0])  # noqa: F821
ds = fit_dataset(mc, forms=FORMS)
for form in ds.form.values:
    values = ds.value.sel(form=form).values
    errors = ds.stderr.sel(form=form).values
    ks = ds.ks_distance.sel(form=form).values
    log.info("%s: a = %.5g +- %.2g, b = %.5g +- %.2g; KS per beta from %.4f to %.4f",
             form, values[0], errors[0], values[1], errors[1], ks.min(), ks.max())  # fmt: skip
# No random numbers here (seed=[]); the Monte-Carlo input's seeds are recorded.
write_dataset(ds, snakemake.output[0], config=snakemake.config["pbeta"], seed=[],  # noqa: F821
              workflow_rule="pbeta_fit", input_seed=mc.attrs["seed"])  # fmt: skip
