# Ch. 5: elastic spheres. Lamb's spectrum and the mode sets of the thesis (5.1), and the
# surface of Fig. 5.1.


rule spheres_modes:
    """The spheroidal spectrum, the sizes of the mode sets, the larger sphere's period."""
    output:
        f"{RESULTS}/spheres/modes.nc",
    log:
        f"{RESULTS}/logs/spheres_modes.log",
    threads: 1
    resources:
        mem_mb=500,
        runtime=5,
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
    threads: 1
    script:
        "../scripts/fig_5_1.py"


register_targets(figure_pair("fig_5_1") + [f"{RESULTS}/spheres/modes.nc"])
