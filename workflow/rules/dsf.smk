# Ch. 3.5.1: the equilibrium gas of vibrating rods and the ideal gas, their S(k, omega).

DSF = config["dsf"]
DSF_RUNS = ["vibrating", "elastic"]


rule dsf_run:
    """rho_k(t) recorded in-run: vibrating rods (approximate rule) or the ideal gas."""
    input:
        lambda wc: [GAS_FIT] if wc.name == "vibrating" else [],
    output:
        f"{RESULTS}/dsf/{{name}}.nc",
    log:
        f"{RESULTS}/logs/dsf_{{name}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/dsf_run/dsf_{{name}}.tsv",
    params:
        settings=config_values("dsf", "n_particles", "t_max", "density_modes", "sample_interval") | config_values("gas", "n_modes", "gamma", "pbeta_form"),  # a change reruns the job
    wildcard_constraints:
        name="|".join(DSF_RUNS),
    threads: 1
    resources:
        **measured_resources("dsf_run"),
    priority: 5
    script:
        "../scripts/dsf_run.py"


rule dsf_spectra:
    """S(k, omega), S(k) and the f-sum rule of both systems."""
    input:
        [f"{RESULTS}/dsf/{name}.nc" for name in DSF_RUNS],
    output:
        f"{RESULTS}/dsf/spectra.nc",
    log:
        f"{RESULTS}/logs/dsf_spectra.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/dsf_spectra/dsf_spectra.tsv",
    params:
        settings=config_values("dsf", "segments"),  # a change reruns the job
    threads: 1
    resources:
        **measured_resources("dsf_spectra"),
    script:
        "../scripts/dsf_spectra.py"


rule dsf_sound:
    """Sound speed, attenuation, Rayleigh weight from F(k, t); convergence and cost."""
    input:
        f"{RESULTS}/dsf/vibrating.nc",
    output:
        f"{RESULTS}/dsf/sound.nc",
    log:
        f"{RESULTS}/logs/dsf_sound.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/dsf_sound/dsf_sound.tsv",
    params:
        settings=config_values("dsf", "sound"),  # a change reruns the job
    threads: 1
    resources:
        **measured_resources("dsf_sound"),
    script:
        "../scripts/dsf_sound.py"


#: The file each figure draws: the vibrating run's density, the spectra, or the sound fit.
DSF_FIGURE_INPUT = {
    "fig_3_10": ("vibrating", f"{RESULTS}/dsf/vibrating.nc"),
    "fig_3_11": ("spectra", f"{RESULTS}/dsf/spectra.nc"),
    "dsf_static": ("spectra", f"{RESULTS}/dsf/spectra.nc"),
    "fig_3_12": ("sound", f"{RESULTS}/dsf/sound.nc"),
    "dsf_width": ("sound", f"{RESULTS}/dsf/sound.nc"),
    "dsf_fkt": ("sound", f"{RESULTS}/dsf/sound.nc"),
    "dsf_convergence": ("sound", f"{RESULTS}/dsf/sound.nc"),
}
DSF_FIGURES = list(DSF_FIGURE_INPUT)


rule dsf_figure:
    input:
        unpack(lambda wc: dict([DSF_FIGURE_INPUT[wc.figure]])),
    output:
        report(
            f"{RESULTS}/figures/{{figure}}.png",
            caption="../report/dsf_figures.rst",
            category="Ch. 3.5",
            subcategory="{figure}",
        ),
        f"{RESULTS}/figures/{{figure}}.pdf",
    log:
        f"{RESULTS}/logs/{{figure}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/dsf_figure/{{figure}}.tsv",
    wildcard_constraints:
        figure="|".join(DSF_FIGURES),
    threads: 1
    resources:
        **measured_resources("dsf_figure"),
    script:
        "../scripts/fig_dsf.py"


register_targets([f"{RESULTS}/figures/{f}.{ext}" for f in DSF_FIGURES for ext in ("png", "pdf")])
