# Ch. 3: the granular gas of vibrating rods. One job per configured run; the
# approximate rule reads a, b from the ch. 2 fit of the same gamma.

rule gas_run:
    """One gas simulation: results/<run>/gas/<name>.nc (time series and snapshots)."""
    input:
        lambda wc: gas_inputs(gas_run_spec(wc.name)),
    output:
        f"{RESULTS}/gas/{{name}}.nc",
    log:
        f"{RESULTS}/logs/gas_{{name}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/gas_run/gas_{{name}}.tsv",
    params:
        spec=lambda wc: gas_run_spec(wc.name),
    wildcard_constraints:
        name="|".join(list(GAS["runs"]) + GAS_SWEEP),
    threads: 1
    resources:
        **measured_resources("gas_run"),
    # The exact N = 10^4 run is the longest job of the default reproduction and needs no
    # input: starting it first keeps the whole run close to its length.
    priority: 20
    script:
        "../scripts/gas_run.py"


rule gas_ensemble_member:
    """One member of the exact-vs-approximate ensemble (ch. 3.4)."""
    input:
        lambda wc: gas_inputs(gas_ensemble_spec(wc.rule, wc.seed)),
    output:
        f"{RESULTS}/gas/ensemble/{{rule}}_{{seed}}.nc",
    log:
        f"{RESULTS}/logs/gas_ensemble_{{rule}}_{{seed}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/gas_ensemble_member/gas_ensemble_{{rule}}_{{seed}}.tsv",
    params:
        spec=lambda wc: gas_ensemble_spec(wc.rule, wc.seed),
    wildcard_constraints:
        rule="exact|approximate|constant",
        seed=r"\d+",
    threads: 1
    resources:
        **measured_resources("gas_ensemble_member"),
    script:
        "../scripts/gas_run.py"


rule gas_ensemble_summary:
    """Mean E_kin(t) per rule over the ensemble, its error, and the cost of each rule."""
    input:
        GAS_ENSEMBLE,
    output:
        f"{RESULTS}/gas/ensemble_summary.nc",
    log:
        f"{RESULTS}/logs/gas_ensemble_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/gas_ensemble_summary/gas_ensemble_summary.tsv",
    threads: 1
    resources:
        **measured_resources("gas_ensemble_summary"),
    script:
        "../scripts/gas_ensemble_summary.py"


rule gas_collapse_map:
    """Cold-start runs of the constant rule over N and epsilon: which collapse (ch. 3.3.2)."""
    output:
        f"{RESULTS}/gas/collapse_map.nc",
    log:
        f"{RESULTS}/logs/gas_collapse_map.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/gas_collapse_map/gas_collapse_map.tsv",
    params:
        settings=config_values("gas", "collapse_map", "gamma", "n_modes"),  # a change reruns it
    threads: 1
    resources:
        **measured_resources("gas_collapse_map"),
    script:
        "../scripts/gas_collapse_map.py"


rule gas_figure:
    input:
        unpack(gas_figure_inputs),
    output:
        report(
            f"{RESULTS}/figures/{{figure}}.png",
            caption="../report/gas_figures.rst",
            category="Ch. 3",
            subcategory="{figure}",
        ),
        f"{RESULTS}/figures/{{figure}}.pdf",
    log:
        f"{RESULTS}/logs/{{figure}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/gas_figure/{{figure}}.tsv",
    wildcard_constraints:
        figure="|".join(GAS_FIGURES),
    threads: 1
    resources:
        **measured_resources("gas_figure"),
    script:
        "../scripts/fig_gas.py"


register_targets(
    [f"{RESULTS}/figures/{f}.{ext}" for f in GAS_FIGURES for ext in ("png", "pdf")]
)


rule gas_bench_event_loop:
    """Collisions/s of the tournament tree and of the thesis' O(N) scan, per N."""
    input:
        GAS_FIT,
    output:
        f"{RESULTS}/benchmarks/event_loop.nc",
    log:
        f"{RESULTS}/logs/gas_bench_event_loop.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/gas_bench_event_loop/gas_bench_event_loop.tsv",
    params:
        settings=config_values("gas", "benchmark_sizes", "gamma", "pbeta_form"),  # a change reruns the job
    threads: 1  # single-core throughput
    resources:
        **measured_resources("gas_bench_event_loop"),
    script:
        "../scripts/gas_bench_event_loop.py"


rule fig_bench_event_loop:
    input:
        f"{RESULTS}/benchmarks/event_loop.nc",
    output:
        report(
            f"{RESULTS}/figures/bench_event_loop.png",
            caption="../report/bench_event_loop.rst",
            category="Benchmarks",
        ),
        f"{RESULTS}/figures/bench_event_loop.pdf",
    log:
        f"{RESULTS}/logs/fig_bench_event_loop.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/fig_bench_event_loop/fig_bench_event_loop.tsv",
    threads: 1
    resources:
        **measured_resources("fig_bench_event_loop"),
    script:
        "../scripts/fig_bench_event_loop.py"


register_targets([f"{RESULTS}/figures/bench_event_loop.{ext}" for ext in ("png", "pdf")])
