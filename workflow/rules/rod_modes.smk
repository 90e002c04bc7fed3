# Ch. 4.1-4.3: finite-mode rods colliding as sequences of delta-collisions. Quiet rods
# against Saint-Venant, the law of epsilon against eq. (2.18) as N_mod grows (one job
# per point), and the cost of the contact searches.


rule rod_modes_quiet:
    """epsilon(N_mod) of rods at rest inside, one gamma."""
    output:
        f"{RESULTS}/rod_modes/quiet_{{p}}-{{s}}.nc",
    log:
        f"{RESULTS}/logs/rod_modes_quiet_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/rod_modes_quiet/rod_modes_quiet_{{p}}-{{s}}.tsv",
    params:
        settings=config_values("rod_modes.quiet"),  # a change reruns the job
        gamma=lambda wc: gamma_from_tag(wc.p, wc.s),
    threads: 1
    resources:
        **measured_resources("rod_modes_quiet"),
    script:
        "../scripts/rod_modes_quiet.py"


rule rod_modes_sample:
    """Collisions of finite-mode rods at one (gamma, beta, N_mod)."""
    output:
        f"{RESULTS}/rod_modes/samples/{{p}}-{{s}}_beta{{beta}}_n{{n}}.nc",
    log:
        f"{RESULTS}/logs/rod_modes_sample_{{p}}-{{s}}_beta{{beta}}_n{{n}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/rod_modes_sample/rod_modes_sample_{{p}}-{{s}}_beta{{beta}}_n{{n}}.tsv",
    params:
        settings=config_values("rod_modes.conjecture"),  # a change reruns the job
        gamma=lambda wc: gamma_from_tag(wc.p, wc.s),
        samples=lambda wc: rod_modes_samples(wc.n),
    wildcard_constraints:
        beta=r"[0-9.e+-]+",
        n=r"\d+",
    threads: 1
    resources:
        **measured_resources("rod_modes_sample"),
    script:
        "../scripts/rod_modes_sample.py"


rule rod_modes_exact:
    """Samples of eq. (2.18) at one (gamma, beta): the reference of the conjecture."""
    output:
        f"{RESULTS}/rod_modes/exact_{{p}}-{{s}}_beta{{beta}}.nc",
    log:
        f"{RESULTS}/logs/rod_modes_exact_{{p}}-{{s}}_beta{{beta}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/rod_modes_exact/rod_modes_exact_{{p}}-{{s}}_beta{{beta}}.tsv",
    params:
        settings=config_values("rod_modes.conjecture"),  # a change reruns the job
        gamma=lambda wc: gamma_from_tag(wc.p, wc.s),
    wildcard_constraints:
        beta=r"[0-9.e+-]+",
    threads: 1
    resources:
        **measured_resources("rod_modes_exact"),
    script:
        "../scripts/rod_modes_exact.py"


rule rod_modes_conjecture:
    """KS distance and moment differences to eq. (2.18) over (gamma, beta, N_mod)."""
    input:
        samples=ROD_MODES_SAMPLES,
        exact=ROD_MODES_EXACT,
    output:
        f"{RESULTS}/rod_modes/conjecture.nc",
    log:
        f"{RESULTS}/logs/rod_modes_conjecture.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/rod_modes_conjecture/rod_modes_conjecture.tsv",
    params:
        settings=config_values("rod_modes.conjecture"),  # a change reruns the job
    threads: 1
    resources:
        **measured_resources("rod_modes_conjecture"),
    script:
        "../scripts/rod_modes_conjecture.py"


rule rod_modes_bench:
    """Collisions/s of the bounded contact search against N_mod."""
    output:
        f"{RESULTS}/benchmarks/rod_modes.nc",
    log:
        f"{RESULTS}/logs/rod_modes_bench.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/rod_modes_bench/rod_modes_bench.tsv",
    params:
        settings=config_values("rod_modes.benchmark"),  # a change reruns the job
    threads: 1  # single-core throughput
    resources:
        **measured_resources("rod_modes_bench"),
    script:
        "../scripts/rod_modes_bench.py"


rule rod_modes_fixed_step:
    """Missed contacts and epsilon error of the fixed-step search against its step."""
    output:
        f"{RESULTS}/benchmarks/rod_modes_fixed_step.nc",
    log:
        f"{RESULTS}/logs/rod_modes_fixed_step.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/rod_modes_fixed_step/rod_modes_fixed_step.tsv",
    params:
        settings=config_values("rod_modes.fixed_step"),  # a change reruns the job
    threads: 1  # single-core throughput
    resources:
        **measured_resources("rod_modes_fixed_step"),
    script:
        "../scripts/rod_modes_fixed_step.py"


ROD_MODES_FIGURE_INPUT = {
    "rod_modes_quiet": [f"{RESULTS}/rod_modes/quiet_{gamma_tag(g)}.nc"
                        for g in ROD_MODES["quiet"]["gammas"]],
    "rod_modes_conjecture": [f"{RESULTS}/rod_modes/conjecture.nc"],
    "bench_rod_modes": [f"{RESULTS}/benchmarks/rod_modes.nc",
                        f"{RESULTS}/benchmarks/rod_modes_fixed_step.nc"],
}  # fmt: skip


rule rod_modes_figure:
    input:
        lambda wc: ROD_MODES_FIGURE_INPUT[wc.figure],
    output:
        report(
            f"{RESULTS}/figures/{{figure}}.png",
            caption="../report/rod_modes_figures.rst",
            category="Ch. 4",
            subcategory="{figure}",
        ),
        f"{RESULTS}/figures/{{figure}}.pdf",
    log:
        f"{RESULTS}/logs/figure_{{figure}}.log",  # rod_modes_conjecture.log is the rule's
    benchmark:
        f"{RESULTS}/benchmarks/jobs/rod_modes_figure/{{figure}}.tsv",
    wildcard_constraints:
        figure="|".join(ROD_MODES_FIGURE_INPUT),
    threads: 1
    resources:
        **measured_resources("rod_modes_figure"),
    script:
        "../scripts/fig_rod_modes.py"


register_targets(
    [f"{RESULTS}/figures/{f}.{ext}" for f in ROD_MODES_FIGURE_INPUT for ext in ("png", "pdf")]
)
