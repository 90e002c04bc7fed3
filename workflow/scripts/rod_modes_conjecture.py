"""Rule rod_modes_conjecture: finite-mode epsilon against eq. (2.18) as N_mod grows."""

from restitution.io import read_dataset, write_dataset
from restitution.rods.conjecture import conjecture_dataset
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
samples = [read_dataset(p) for p in snakemake.input.samples]  # noqa: F821
exact = {}
for path in snakemake.input.exact:  # noqa: F821
    ds = read_dataset(path)
    exact[(ds.attrs["gamma"], float(ds.attrs["beta"]))] = ds.restitution_coefficient.values
ds = conjecture_dataset(samples, exact)
for g in ds.gamma.values:
    for b in ds.beta.values:
        row = ds.sel(gamma=g, beta=b)
        log.info("gamma = %s, beta = %g: KS %s (floor %s), mean decay exponent %.3g", g, b,
                 " ".join(f"{x:.4f}" for x in row.ks_distance.values),
                 " ".join(f"{x:.4f}" for x in row.ks_floor.values),
                 float(row.mean_decay_exponent))  # fmt: skip
write_dataset(ds, snakemake.output[0], config=snakemake.config["rod_modes"]["conjecture"],  # noqa: F821
              seed=[], workflow_rule="rod_modes_conjecture")  # fmt: skip
