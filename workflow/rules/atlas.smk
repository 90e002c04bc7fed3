# The speed-against-accuracy atlas: every pair of methods for one task, its cost against
# its error, read from the benchmark files of the other stages (restitution.atlas;
# docs/atlas.md), and the stability map of where each method fails. Included after the
# stages whose files it reads.

from restitution.atlas import PAIRS as ATLAS_PAIRS

# The files come from the rules that write them (rules.<name>.output), not written again.
ATLAS_SOURCES = {
    "exact": rules.pbeta_bench_exact.output[0],
    "ensemble": rules.gas_ensemble_summary.output[0],
    "spheres_summary": rules.spheres_summary.output[0],
    "quasi_static": rules.spheres_quasi_static.output[0],
    "rods_fixed_step": rules.rod_modes_fixed_step.output[0],
    "rods_bench": rules.rod_modes_bench.output[0],
    "spheres_fixed_step": rules.spheres_fixed_step.output[0],
    "samplers": [f"{RESULTS}/benchmarks/samplers_{t}.nc" for t in PBETA_FIG_TAGS],
}
#: The stability map's p_beta panel: the form fitted at the gas' gamma (else the first).
ATLAS_STABILITY_TAG = GAS_TAG if GAS_TAG in PBETA_FIG_TAGS else PBETA_FIG_TAGS[0]
ATLAS_FIGURES = [f"atlas_{pair}" for pair in ATLAS_PAIRS] + ["atlas_summary"]


rule atlas:
    """The atlas table: method, setting, cost and error of every entry (netCDF and CSV)."""
    input:
        **ATLAS_SOURCES,
    output:
        table=f"{RESULTS}/atlas/atlas.nc",
        csv=f"{RESULTS}/atlas/atlas.csv",
    log:
        f"{RESULTS}/logs/atlas.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/atlas/atlas.tsv",
    params:
        rod_fixed_step_n_modes=config["rod_modes"]["fixed_step"]["n_modes"],
        sampler_tags=PBETA_FIG_TAGS,
    threads: 1
    resources:
        **measured_resources("atlas"),
    script:
        "../scripts/atlas.py"


rule atlas_figures:
    """One chart of cost against error per pair of methods, and all of them on one page."""
    input:
        f"{RESULTS}/atlas/atlas.nc",
    output:
        [report(f"{RESULTS}/figures/{f}.png", caption="../report/atlas.rst", category="Atlas",
                subcategory="cost against error") for f in ATLAS_FIGURES],
        [f"{RESULTS}/figures/{f}.pdf" for f in ATLAS_FIGURES],
    log:
        f"{RESULTS}/logs/atlas_figures.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/atlas_figures/atlas_figures.tsv",
    threads: 1
    resources:
        **measured_resources("atlas_figures"),
    script:
        "../scripts/fig_atlas.py"


rule atlas_stability:
    """Where each method fails: collapse, missed contacts, contact regime, p_beta < 0, grid atom."""
    input:
        collapse=rules.gas_collapse_map.output[0],
        rods_fixed_step=ATLAS_SOURCES["rods_fixed_step"],
        spheres_fixed_step=ATLAS_SOURCES["spheres_fixed_step"],
        spheres_summary=ATLAS_SOURCES["spheres_summary"],
        pbeta_stability=f"{RESULTS}/pbeta/stability_{ATLAS_STABILITY_TAG}.nc",
        small_beta=rules.pbeta_bench_small_beta.output[0],
    output:
        report(f"{RESULTS}/figures/atlas_stability.png", caption="../report/atlas_stability.rst",
               category="Atlas", subcategory="stability map"),
        f"{RESULTS}/figures/atlas_stability.pdf",
    log:
        f"{RESULTS}/logs/atlas_stability.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/atlas_stability/atlas_stability.tsv",
    threads: 1
    resources:
        **measured_resources("atlas_stability"),
    script:
        "../scripts/fig_atlas_stability.py"


register_targets(
    [f"{RESULTS}/atlas/atlas.nc", f"{RESULTS}/atlas/atlas.csv"]
    + [figure_pair(f) for f in ATLAS_FIGURES]
    + [figure_pair("atlas_stability")]
)
