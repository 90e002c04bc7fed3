# Ch. 2: the two-rod collision. Monte-Carlo histograms of p_beta(epsilon) from the
# memory equation (2.18), one example trajectory (Fig. 2.1), and the solver's
# cost-vs-error benchmark.

PBETA = config["pbeta"]
PBETA_TAGS = [gamma_tag(g) for g in PBETA["gammas"]]
# Fig. 2.2a is drawn for every gamma except 1, whose p_beta is a delta (eq. 2.38).
PBETA_FIG_TAGS = [t for t in PBETA_TAGS if t != "1-1"]


rule pbeta_mc:
    """Histograms of epsilon over the beta grid for one gamma = p/s."""
    output:
        f"{RESULTS}/pbeta/mc_{{p}}-{{s}}.nc",
    log:
        f"{RESULTS}/logs/pbeta_mc_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/pbeta_mc/pbeta_mc_{{p}}-{{s}}.tsv",
    params:
        settings=config_values("pbeta", "beta", "samples_per_beta", "resolution", "bins"),  # a change reruns the job
        gamma=lambda wc: gamma_from_tag(wc.p, wc.s),
    # One thread per gamma: the gammas run side by side, and no job waits for two
    # free cores while a long single-threaded gas run holds one.
    threads: 1
    resources:
        **measured_resources("pbeta_mc"),
    # The ch. 2 results feed the fits and the approximate gas runs: start them first.
    priority: 10
    script:
        "../scripts/pbeta_mc.py"


rule pbeta_trajectory:
    """One collision's w(tau), q(tau) and memory terms (Fig. 2.1)."""
    output:
        f"{RESULTS}/pbeta/trajectory.nc",
    log:
        f"{RESULTS}/logs/pbeta_trajectory.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/pbeta_trajectory/pbeta_trajectory.tsv",
    params:
        settings=config_values("pbeta.trajectory"),  # a change reruns the job
    threads: 1
    resources:
        **measured_resources("pbeta_trajectory"),
    script:
        "../scripts/pbeta_trajectory.py"


rule pbeta_bench_exact:
    """Cost (samples/s per core) and bias of <eps> against a fine reference, per resolution."""
    output:
        f"{RESULTS}/benchmarks/exact.nc",
    log:
        f"{RESULTS}/logs/pbeta_bench_exact.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/pbeta_bench_exact/pbeta_bench_exact.tsv",
    params:
        settings=config_values("pbeta.benchmark", "gamma", "betas", "resolutions", "samples", "reference_resolution", "target_bias"),  # a change reruns the job
    threads: 1  # measures single-core throughput
    resources:
        **measured_resources("pbeta_bench_exact"),
    script:
        "../scripts/pbeta_bench_exact.py"


rule pbeta_bench_small_beta:
    """Cost (samples/s per core) against the grid atom at 1/xi where the noise is large."""
    output:
        f"{RESULTS}/benchmarks/exact_small_beta.nc",
    log:
        f"{RESULTS}/logs/pbeta_bench_small_beta.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/pbeta_bench_small_beta/pbeta_bench_small_beta.tsv",
    params:
        settings=config_values("pbeta.benchmark.small_beta"),  # a change reruns the job
    threads: 1  # measures single-core throughput
    resources:
        **measured_resources("pbeta_bench_small_beta"),
    script:
        "../scripts/pbeta_bench_small_beta.py"


rule fig_2_1:
    input:
        f"{RESULTS}/pbeta/trajectory.nc",
    output:
        report(figure_pair("fig_2_1")[0], caption="../report/fig_2_1.rst", category="Ch. 2"),
        figure_pair("fig_2_1")[1],
    log:
        f"{RESULTS}/logs/fig_2_1.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/fig_2_1/fig_2_1.tsv",
    threads: 1
    resources:
        **measured_resources("fig_2_1"),
    script:
        "../scripts/fig_2_1.py"


rule fig_2_2a:
    input:
        f"{RESULTS}/pbeta/mc_{{p}}-{{s}}.nc",
    output:
        report(
            f"{RESULTS}/figures/fig_2_2a_{{p}}-{{s}}.png",
            caption="../report/fig_2_2a.rst",
            category="Ch. 2",
        ),
        f"{RESULTS}/figures/fig_2_2a_{{p}}-{{s}}.pdf",
    log:
        f"{RESULTS}/logs/fig_2_2a_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/fig_2_2a/fig_2_2a_{{p}}-{{s}}.tsv",
    threads: 1
    resources:
        **measured_resources("fig_2_2a"),
    script:
        "../scripts/fig_2_2a.py"


rule fig_bench_exact:
    input:
        f"{RESULTS}/benchmarks/exact.nc",
        f"{RESULTS}/benchmarks/exact_small_beta.nc",
    output:
        report(
            figure_pair("bench_exact")[0],
            caption="../report/bench_exact.rst",
            category="Benchmarks",
        ),
        figure_pair("bench_exact")[1],
    log:
        f"{RESULTS}/logs/fig_bench_exact.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/fig_bench_exact/fig_bench_exact.tsv",
    threads: 1
    resources:
        **measured_resources("fig_bench_exact"),
    script:
        "../scripts/fig_bench_exact.py"


register_targets(
    [f"{RESULTS}/pbeta/mc_{t}.nc" for t in PBETA_TAGS]
    + figure_pair("fig_2_1")
    + [f"{RESULTS}/figures/fig_2_2a_{t}.{ext}" for t in PBETA_FIG_TAGS for ext in ("png", "pdf")]
    + figure_pair("bench_exact")
)


# Ch. 2.3 / 3.2.3: the analytic p_beta(epsilon), fitted to the Monte-Carlo data.


rule pbeta_fit:
    """Maximum-likelihood a, b of eq. (2.68) over all beta jointly; per-beta quality."""
    input:
        f"{RESULTS}/pbeta/mc_{{p}}-{{s}}.nc",
    output:
        f"{RESULTS}/pbeta/fit_{{p}}-{{s}}.nc",
    log:
        f"{RESULTS}/logs/pbeta_fit_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/pbeta_fit/pbeta_fit_{{p}}-{{s}}.tsv",
    threads: 1
    resources:
        **measured_resources("pbeta_fit"),
    priority: 10
    script:
        "../scripts/pbeta_fit.py"


rule pbeta_stability:
    """Positivity (2.40) and App. A.1's condition over a grid of (a, b)."""
    input:
        f"{RESULTS}/pbeta/fit_{{p}}-{{s}}.nc",
    output:
        f"{RESULTS}/pbeta/stability_{{p}}-{{s}}.nc",
    log:
        f"{RESULTS}/logs/pbeta_stability_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/pbeta_stability/pbeta_stability_{{p}}-{{s}}.tsv",
    params:
        settings=config_values("pbeta", "stability_grid"),  # a change reruns the job
    threads: 1
    resources:
        **measured_resources("pbeta_stability"),
    script:
        "../scripts/pbeta_stability.py"


rule fig_2_2b:
    input:
        fit=f"{RESULTS}/pbeta/fit_{{p}}-{{s}}.nc",
        mc=f"{RESULTS}/pbeta/mc_{{p}}-{{s}}.nc",
    output:
        report(
            f"{RESULTS}/figures/fig_2_2b_{{p}}-{{s}}.png",
            caption="../report/fig_2_2b.rst",
            category="Ch. 2",
        ),
        f"{RESULTS}/figures/fig_2_2b_{{p}}-{{s}}.pdf",
    log:
        f"{RESULTS}/logs/fig_2_2b_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/fig_2_2b/fig_2_2b_{{p}}-{{s}}.tsv",
    threads: 1
    resources:
        **measured_resources("fig_2_2b"),
    script:
        "../scripts/fig_2_2b.py"


rule fig_pbeta_fit:
    input:
        fit=f"{RESULTS}/pbeta/fit_{{p}}-{{s}}.nc",
        mc=f"{RESULTS}/pbeta/mc_{{p}}-{{s}}.nc",
    output:
        report(
            f"{RESULTS}/figures/pbeta_fit_{{p}}-{{s}}.png",
            caption="../report/pbeta_fit.rst",
            category="Ch. 2",
        ),
        f"{RESULTS}/figures/pbeta_fit_{{p}}-{{s}}.pdf",
    log:
        f"{RESULTS}/logs/fig_pbeta_fit_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/fig_pbeta_fit/fig_pbeta_fit_{{p}}-{{s}}.tsv",
    threads: 1
    resources:
        **measured_resources("fig_pbeta_fit"),
    script:
        "../scripts/fig_pbeta_fit.py"


rule fig_pbeta_stability:
    input:
        f"{RESULTS}/pbeta/stability_{{p}}-{{s}}.nc",
    output:
        report(
            f"{RESULTS}/figures/pbeta_stability_{{p}}-{{s}}.png",
            caption="../report/pbeta_stability.rst",
            category="Ch. 2",
        ),
        f"{RESULTS}/figures/pbeta_stability_{{p}}-{{s}}.pdf",
    log:
        f"{RESULTS}/logs/fig_pbeta_stability_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/fig_pbeta_stability/fig_pbeta_stability_{{p}}-{{s}}.tsv",
    threads: 1
    resources:
        **measured_resources("fig_pbeta_stability"),
    script:
        "../scripts/fig_pbeta_stability.py"


register_targets(
    [
        f"{RESULTS}/{kind}_{t}.{ext}"
        for t in PBETA_FIG_TAGS
        for kind in (
            "figures/fig_2_2b",
            "figures/pbeta_fit",
            "figures/pbeta_stability",
        )
        for ext in ("png", "pdf")
    ]
    + [f"{RESULTS}/pbeta/fit_{t}.nc" for t in PBETA_FIG_TAGS]
)


rule pbeta_bench_samplers:
    """Draws/s and KS distance of the three samplers: inversion, table, exact solver."""
    input:
        mc=f"{RESULTS}/pbeta/mc_{{p}}-{{s}}.nc",
        fit=f"{RESULTS}/pbeta/fit_{{p}}-{{s}}.nc",
    output:
        f"{RESULTS}/benchmarks/samplers_{{p}}-{{s}}.nc",
    log:
        f"{RESULTS}/logs/pbeta_bench_samplers_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/pbeta_bench_samplers/pbeta_bench_samplers_{{p}}-{{s}}.tsv",
    params:
        settings=config_values("pbeta.benchmark", "sampler_samples"),  # a change reruns the job
    threads: 1  # measures single-core throughput
    resources:
        **measured_resources("pbeta_bench_samplers"),
    script:
        "../scripts/pbeta_bench_samplers.py"


rule fig_bench_samplers:
    input:
        f"{RESULTS}/benchmarks/samplers_{{p}}-{{s}}.nc",
    output:
        report(
            f"{RESULTS}/figures/bench_samplers_{{p}}-{{s}}.png",
            caption="../report/bench_samplers.rst",
            category="Benchmarks",
        ),
        f"{RESULTS}/figures/bench_samplers_{{p}}-{{s}}.pdf",
    log:
        f"{RESULTS}/logs/fig_bench_samplers_{{p}}-{{s}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/fig_bench_samplers/fig_bench_samplers_{{p}}-{{s}}.tsv",
    threads: 1
    resources:
        **measured_resources("fig_bench_samplers"),
    script:
        "../scripts/fig_bench_samplers.py"


register_targets(
    [f"{RESULTS}/figures/bench_samplers_{t}.{ext}" for t in PBETA_FIG_TAGS for ext in ("png", "pdf")]
)
