"""Rule pbeta_stability: positivity and App. A.1's sufficient condition over (a, b)."""

import numpy as np

from restitution.io import read_dataset, write_dataset
from restitution.rods.fit import fitted_parameters, stability_dataset
from restitution.rods.ratios import parse_gamma
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
fit = read_dataset(snakemake.input[0])  # noqa: F821
gamma = fit.attrs["gamma"]
ratio = parse_gamma(gamma)
a_fit, b_fit = fitted_parameters(fit, "thesis")
generalised = fitted_parameters(fit, "generalised") if "generalised" in fit.form else None
n_grid = snakemake.config["pbeta"]["stability_grid"]  # noqa: F821
ds = stability_dataset(
    gamma, a_fit, b_fit,
    a_grid=np.geomspace(0.05, 50, n_grid), b_grid=np.geomspace(0.05, 500, n_grid),
    eps_grid=np.linspace(ratio.xi, 1 / ratio.xi, 600), beta_grid=np.geomspace(1e-3, 1e4, 60),
    z_grid=np.geomspace(ratio.xi**2 * 1.001, ratio.xi**-2 / 1.001, 120),
    y_grid=np.geomspace(5e-4, 5e3, 60), generalised=generalised,
)  # fmt: skip
log.info("fitted (a, b) = (%.4g, %.4g): max d2f/dxdy = %.3g; (a, b) with p < 0: %d of %d",
         a_fit, b_fit, float(ds.cross_derivative_at_fit.max()),
         int((ds.min_pdf < 0).sum()), ds.min_pdf.size)  # fmt: skip
if generalised is not None:
    log.info("generalised form at its fit: min p / max p = %.3g; max d2f/dxdy = %.3g",
             float(ds.generalised_min_relative_pdf.min()),
             float(ds.generalised_cross_derivative_at_fit.max()))  # fmt: skip
write_dataset(ds, snakemake.output[0], config=snakemake.config["pbeta"], seed=[],  # noqa: F821
              workflow_rule="pbeta_stability", input_seed=fit.attrs["input_seed"])  # fmt: skip
