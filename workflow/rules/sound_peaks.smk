# Beyond the thesis (ch. 3.5): the gas' sound peaks against nonlinear fluctuating
# hydrodynamics (KPZ). One job per realisation of each system, then their collapse.

SOUND_PEAKS = config["sound_peaks"]
SOUND_PEAK_SYSTEMS = list(SOUND_PEAKS["systems"])
# The comparison figure's systems, in its order (default: all).
SOUND_PEAK_COMPARED = SOUND_PEAKS.get("compare") or SOUND_PEAK_SYSTEMS


rule sound_peaks_run:
    """Normal-mode correlations S_alpha(x, tau) of one equilibrium run."""
    input:
        sound_peak_fit,
    output:
        f"{RESULTS}/sound_peaks/{{system}}/r{{k}}.nc",
    log:
        f"{RESULTS}/logs/sound_peaks_run_{{system}}_r{{k}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/sound_peaks_run/sound_peaks_run_{{system}}_r{{k}}.tsv",
    params:
        settings=sound_peak_settings,  # a change to one of them reruns the run
    wildcard_constraints:
        system="|".join(SOUND_PEAK_SYSTEMS),
        k=r"\d+",
    threads: 1
    resources:
        **measured_resources("sound_peaks_run"),
    script:
        "../scripts/sound_peaks_run.py"


rule sound_peaks_collapse:
    """The sound peak over realisations against f_KPZ: collapse, fitted lambda, z."""
    input:
        lambda wc: sound_peak_realisations(wc.system),
    output:
        f"{RESULTS}/sound_peaks/{{system}}.nc",
    log:
        f"{RESULTS}/logs/sound_peaks_collapse_{{system}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/sound_peaks_collapse/sound_peaks_collapse_{{system}}.tsv",
    params:
        window=SOUND_PEAKS["window"],
    wildcard_constraints:
        system="|".join(SOUND_PEAK_SYSTEMS),
    threads: 1
    resources:
        **measured_resources("sound_peaks_collapse"),
    script:
        "../scripts/sound_peaks_collapse.py"


rule sound_peaks_figure:
    input:
        lambda wc: f"{RESULTS}/sound_peaks/{wc.system}.nc",
    output:
        report(
            f"{RESULTS}/figures/sound_peaks_{{system}}.png",
            caption="../report/sound_peaks_figures.rst",
            category="Sound peaks (KPZ)",
            subcategory="{system}",
        ),
        f"{RESULTS}/figures/sound_peaks_{{system}}.pdf",
    log:
        f"{RESULTS}/logs/sound_peaks_figure_{{system}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/sound_peaks_figure/sound_peaks_figure_{{system}}.tsv",
    wildcard_constraints:
        system="|".join(SOUND_PEAK_SYSTEMS),
    threads: 1
    resources:
        **measured_resources("sound_peaks_figure"),
    script:
        "../scripts/fig_sound_peaks.py"


rule sound_peaks_compare:
    """The systems side by side: widths over NFH's, z, the diffusive correction."""
    input:
        [f"{RESULTS}/sound_peaks/{system}.nc" for system in SOUND_PEAK_COMPARED],
    output:
        report(
            f"{RESULTS}/figures/sound_peaks_compare.png",
            caption="../report/sound_peaks_compare.rst",
            category="Sound peaks (KPZ)",
            subcategory="comparison",
        ),
        f"{RESULTS}/figures/sound_peaks_compare.pdf",
    log:
        f"{RESULTS}/logs/sound_peaks_compare.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/sound_peaks_compare/sound_peaks_compare.tsv",
    threads: 1
    resources:
        **measured_resources("sound_peaks_compare"),
    script:
        "../scripts/fig_sound_peaks_compare.py"


register_targets(
    [figure_pair(f"sound_peaks_{system}") for system in SOUND_PEAK_SYSTEMS]
    + [figure_pair("sound_peaks_compare")]
)
