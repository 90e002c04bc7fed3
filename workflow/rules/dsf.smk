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
    wildcard_constraints:
        name="|".join(DSF_RUNS),
    threads: 1
    priority: 5
    resources:
        mem_mb=3000,
        runtime=120,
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
    threads: 1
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
    threads: 1
    resources:
        mem_mb=4000,
    script:
        "../scripts/dsf_sound.py"


DSF_FIGURES = ["fig_3_10", "fig_3_11", "fig_3_12", "dsf_width", "dsf_static", "dsf_fkt",
               "dsf_convergence"]  # fmt: skip


rule dsf_figure:
    input:
        runs=[f"{RESULTS}/dsf/{name}.nc" for name in DSF_RUNS],
        spectra=f"{RESULTS}/dsf/spectra.nc",
        sound=f"{RESULTS}/dsf/sound.nc",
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
    wildcard_constraints:
        figure="|".join(DSF_FIGURES),
    threads: 1
    script:
        "../scripts/fig_dsf.py"


register_targets([f"{RESULTS}/figures/{f}.{ext}" for f in DSF_FIGURES for ext in ("png", "pdf")])
