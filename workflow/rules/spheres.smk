# Ch. 5: elastic spheres. Lamb's spectrum and the mode sets of the thesis (5.1), and the
# surface of Fig. 5.1.


rule spheres_modes:
    """The spheroidal spectrum, the sizes of the mode sets, the larger sphere's period."""
    output:
        f"{RESULTS}/spheres/modes.nc",
    log:
        f"{RESULTS}/logs/spheres_modes.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/spheres_modes/spheres_modes.tsv",
    threads: 1
    resources:
        **measured_resources("spheres_modes"),
    script:
        "../scripts/spheres_modes.py"


rule fig_5_1:
    input:
        f"{RESULTS}/spheres/modes.nc",
    output:
        report(figure_pair("fig_5_1")[0], caption="../report/fig_5_1.rst", category="Ch. 5"),
        figure_pair("fig_5_1")[1],
    log:
        f"{RESULTS}/logs/fig_5_1.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/fig_5_1/fig_5_1.tsv",
    threads: 1
    resources:
        **measured_resources("fig_5_1"),
    script:
        "../scripts/fig_5_1.py"


register_targets(figure_pair("fig_5_1") + [f"{RESULTS}/spheres/modes.nc"])


# --------------------------------------------------------------------------------------
# Ch. 5.2-5.3.1: head-on collisions as sequences of δ-collisions (Figs. 5.3-5.6)
# --------------------------------------------------------------------------------------

SPHERE_SCENES = config["spheres"]["collisions"]


rule spheres_collision:
    """One collision of two identical unit spheres (restitution.spheres.collide)."""
    output:
        f"{RESULTS}/spheres/collision_{{scene}}.nc",
    log:
        f"{RESULTS}/logs/spheres_collision_{{scene}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/spheres_collision/spheres_collision_{{scene}}.tsv",
    wildcard_constraints:
        scene="|".join(SPHERE_SCENES),
    params:
        scene=lambda wc: SPHERE_SCENES[wc.scene],
    threads: 1  # the simulator is serial
    resources:
        **measured_resources("spheres_collision"),
    script:
        "../scripts/spheres_collision.py"


rule spheres_fixed_step:
    """Missed δ-collisions and errors of the fixed-step search against its step."""
    output:
        f"{RESULTS}/benchmarks/spheres_fixed_step.nc",
    log:
        f"{RESULTS}/logs/spheres_fixed_step.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/spheres_fixed_step/spheres_fixed_step.tsv",
    params:
        fixed_step=config["spheres"]["fixed_step"],  # a change reruns the rule
    threads: 1  # single-core timings
    resources:
        **measured_resources("spheres_fixed_step"),
    script:
        "../scripts/spheres_fixed_step.py"


SPHERES_FIGURE_INPUT = {
    "fig_5_3": [scene_file("harmonic")],
    "fig_5_4": [scene_file("harmonic")],
    "fig_5_5": [scene_file("harmonic"), scene_file("harmonic_slow")],
    "fig_5_6": [scene_file("closest")],
    "fig_5_10": [scene_file("contact_face")],
    "bench_spheres_fixed_step": [f"{RESULTS}/benchmarks/spheres_fixed_step.nc"],
}


rule spheres_figure:
    input:
        lambda wc: SPHERES_FIGURE_INPUT[wc.figure],
    output:
        report(
            f"{RESULTS}/figures/{{figure}}.png",
            caption="../report/spheres_figures.rst",
            category="Ch. 5",
            subcategory="{figure}",
        ),
        f"{RESULTS}/figures/{{figure}}.pdf",
    log:
        f"{RESULTS}/logs/{{figure}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/spheres_figure/{{figure}}.tsv",
    wildcard_constraints:
        figure="|".join(SPHERES_FIGURE_INPUT),
    params:
        fig_5_6=config["spheres"]["fig_5_6"],
    threads: 1
    resources:
        **measured_resources("spheres_figure"),
    script:
        "../scripts/fig_spheres.py"


register_targets(
    [f"{RESULTS}/figures/{f}.{ext}" for f in SPHERES_FIGURE_INPUT for ext in ("png", "pdf")]
)


# --------------------------------------------------------------------------------------
# Ch. 5.3: sweeps in v, b and R2/R1 over three models (restitution.spheres.sweep);
# one job per point and seed, points shared between sweeps run once
# --------------------------------------------------------------------------------------

rule spheres_point:
    """One collision of a sweep, summarised (restitution.spheres.sweep.summarise)."""
    output:
        f"{RESULTS}/spheres/points/{{point}}.nc",
    log:
        f"{RESULTS}/logs/spheres_point_{{point}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/spheres_point/spheres_point_{{point}}.tsv",
    wildcard_constraints:
        point="|".join(re.escape(name) for name in SPHERE_POINTS),
    params:
        point=lambda wc: asdict(SPHERE_POINTS[wc.point]),
        sigma=config["spheres"]["sigma"],
    threads: 1  # the simulator is serial: sweeps parallelise over points
    resources:
        **measured_resources("spheres_point"),
    script:
        "../scripts/spheres_point.py"


rule spheres_first_order:
    """The first-order (Rayleigh) model's 1 - eps^2 on a grid of v and omega_max."""
    output:
        f"{RESULTS}/spheres/first_order.nc",
    log:
        f"{RESULTS}/logs/spheres_first_order.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/spheres_first_order/spheres_first_order.tsv",
    params:
        first_order=config["spheres"]["first_order"],
        sigma=config["spheres"]["sigma"],
    threads: 1
    resources:
        **measured_resources("spheres_first_order"),
    script:
        "../scripts/spheres_first_order.py"


rule spheres_quasi_static:
    """The quasi-static contact of finite spheres: durations against omega_max and v,
    and their limit omega_max -> infinity."""
    output:
        f"{RESULTS}/spheres/quasi_static.nc",
    log:
        f"{RESULTS}/logs/spheres_quasi_static.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/spheres_quasi_static/spheres_quasi_static.tsv",
    params:
        quasi_static=config["spheres"]["quasi_static"],
        sigma=config["spheres"]["sigma"],
    threads: 1
    resources:
        **measured_resources("spheres_quasi_static"),
    script:
        "../scripts/spheres_quasi_static.py"


rule spheres_summary:
    """Every point's scalars, the first-order grid, the quasi-static limit, the thesis'
    numbers against ours."""
    input:
        points=sphere_point_files(),
        first_order=f"{RESULTS}/spheres/first_order.nc",
        quasi_static=f"{RESULTS}/spheres/quasi_static.nc",
    output:
        f"{RESULTS}/spheres/summary.nc",
    log:
        f"{RESULTS}/logs/spheres_summary.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/spheres_summary/spheres_summary.tsv",
    params:
        points=[asdict(p) for p in SPHERE_POINTS.values()],
        sweeps=config["spheres"]["sweeps"],
    threads: 1
    resources:
        **measured_resources("spheres_summary"),
    script:
        "../scripts/spheres_summary.py"


register_targets([f"{RESULTS}/spheres/summary.nc"])


rule spheres_sweep_figure:
    input:
        summary=f"{RESULTS}/spheres/summary.nc",
        points=lambda wc: sweep_figure_points(wc.figure),
    output:
        report(
            f"{RESULTS}/figures/{{figure}}.png",
            caption="../report/spheres_sweeps.rst",
            category="Ch. 5",
            subcategory="{figure}",
        ),
        f"{RESULTS}/figures/{{figure}}.pdf",
    log:
        f"{RESULTS}/logs/{{figure}}.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/spheres_sweep_figure/{{figure}}.tsv",
    wildcard_constraints:
        figure="|".join(SWEEP_FIGURES),
    params:
        sweep=lambda wc: [p.name for p in SPHERE_SWEEPS[SWEEP_FIGURES[wc.figure][0]]],
    threads: 1
    resources:
        **measured_resources("spheres_sweep_figure"),
    script:
        "../scripts/fig_spheres_sweeps.py"


register_targets(
    [f"{RESULTS}/figures/{f}.{ext}" for f in SWEEP_FIGURES for ext in ("png", "pdf")]
)
