"""Rule pbeta_fit: maximum-likelihood parameters of every form of the analytic p_beta(epsilon)."""

from restitution.io import read_dataset, write_dataset
from restitution.rods.analytic import FORMS
from restitution.rods.fit import fit_dataset
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
mc = read_dataset(snakemake.input[0])  # noqa: F821
ds = fit_dataset(mc, forms=FORMS)
for form in ds.form.values:
    row = ds.sel(form=form)
    text = ", ".join(
        f"{name} = {float(row.value.sel(parameter=name)):.5g} "
        f"+- {float(row.stderr.sel(parameter=name)):.2g}"
        for name in FORMS[form]
    )
    ks = row.ks_distance.values
    log.info("%s: %s; KS per beta from %.4f to %.4f", form, text, ks.min(), ks.max())
# No random numbers here (seed=[]); the Monte-Carlo input's seeds are recorded.
write_dataset(ds, snakemake.output[0], config=snakemake.config["pbeta"], seed=[],  # noqa: F821
              workflow_rule="pbeta_fit", input_seed=mc.attrs["seed"])  # fmt: skip
