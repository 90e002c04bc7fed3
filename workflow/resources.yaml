# Written by tools/measure_resources.py on 2026-12-24 from
# results/thesis: per rule, the request (mem_mb, runtime in
# minutes) and what it was derived from (the largest wall time and
# resident memory over the rule's jobs). Rerun the tool after a measured
# run to update.
atlas:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 149.2
    max_s: 1.0
  mem_mb: 300
  runtime: 5
atlas_figures:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 285.2
    max_s: 7.1
  mem_mb: 500
  runtime: 5
atlas_stability:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 295.1
    max_s: 3.5
  mem_mb: 500
  runtime: 5
dsf_figure:
  measured:
    in:
    - results/thesis
    jobs: 7
    max_rss_mb: 628.5
    max_s: 6.9
  mem_mb: 1000
  runtime: 5
dsf_run:
  measured:
    in:
    - results/thesis
    jobs: 2
    max_rss_mb: 389.8
    max_s: 109.8
  mem_mb: 600
  runtime: 6
dsf_sound:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 1149.7
    max_s: 15.6
  mem_mb: 1800
  runtime: 5
dsf_spectra:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 460.0
    max_s: 2.8
  mem_mb: 700
  runtime: 5
fig_2_1:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 148.2
    max_s: 1.1
  mem_mb: 300
  runtime: 5
fig_2_2a:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 156.5
    max_s: 2.2
  mem_mb: 300
  runtime: 5
fig_2_2b:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 557.8
    max_s: 12.1
  mem_mb: 900
  runtime: 5
fig_5_1:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 327.7
    max_s: 4.2
  mem_mb: 500
  runtime: 5
fig_bench_event_loop:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 145.8
    max_s: 1.4
  mem_mb: 300
  runtime: 5
fig_bench_exact:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 157.6
    max_s: 2.6
  mem_mb: 300
  runtime: 5
fig_bench_samplers:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 150.5
    max_s: 1.8
  mem_mb: 300
  runtime: 5
fig_pbeta_fit:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 301.9
    max_s: 3.1
  mem_mb: 500
  runtime: 5
fig_pbeta_stability:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 181.0
    max_s: 4.4
  mem_mb: 300
  runtime: 5
gas_bench_event_loop:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 318.2
    max_s: 22.8
  mem_mb: 500
  runtime: 5
gas_collapse_map:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 250.4
    max_s: 49.2
  mem_mb: 400
  runtime: 5
gas_ensemble_member:
  measured:
    in:
    - results/thesis
    jobs: 20
    max_rss_mb: 279.4
    max_s: 6.2
  mem_mb: 500
  runtime: 5
gas_ensemble_summary:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 196.1
    max_s: 1.1
  mem_mb: 300
  runtime: 5
gas_figure:
  measured:
    in:
    - results/thesis
    jobs: 14
    max_rss_mb: 165.5
    max_s: 2.4
  mem_mb: 300
  runtime: 5
gas_run:
  measured:
    in:
    - results/thesis
    jobs: 9
    max_rss_mb: 366.9
    max_s: 338.0
  mem_mb: 600
  runtime: 17
pbeta_bench_exact:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 387.1
    max_s: 440.7
  mem_mb: 600
  runtime: 23
pbeta_bench_samplers:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 300.7
    max_s: 19.8
  mem_mb: 500
  runtime: 5
pbeta_bench_small_beta:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 265.9
    max_s: 45.2
  mem_mb: 400
  runtime: 5
pbeta_fit:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 286.2
    max_s: 18.1
  mem_mb: 500
  runtime: 5
pbeta_mc:
  measured:
    in:
    - results/thesis
    jobs: 4
    max_rss_mb: 246.7
    max_s: 133.2
  mem_mb: 400
  runtime: 7
pbeta_stability:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 242.6
    max_s: 9.2
  mem_mb: 400
  runtime: 5
pbeta_trajectory:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 178.2
    max_s: 0.9
  mem_mb: 300
  runtime: 5
rod_modes_bench:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 258.3
    max_s: 25.9
  mem_mb: 400
  runtime: 5
rod_modes_conjecture:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 243.6
    max_s: 1.7
  mem_mb: 400
  runtime: 5
rod_modes_exact:
  measured:
    in:
    - results/thesis
    jobs: 4
    max_rss_mb: 243.0
    max_s: 9.3
  mem_mb: 400
  runtime: 5
rod_modes_figure:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 155.6
    max_s: 2.2
  mem_mb: 300
  runtime: 5
rod_modes_fixed_step:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 248.2
    max_s: 6.1
  mem_mb: 400
  runtime: 5
rod_modes_quiet:
  measured:
    in:
    - results/thesis
    jobs: 3
    max_rss_mb: 267.7
    max_s: 2.4
  mem_mb: 500
  runtime: 5
rod_modes_sample:
  measured:
    in:
    - results/thesis
    jobs: 20
    max_rss_mb: 266.4
    max_s: 10.7
  mem_mb: 400
  runtime: 5
scorecard:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 226.7
    max_s: 1.2
  mem_mb: 400
  runtime: 5
sound_peaks_collapse:
  measured:
    in:
    - results/thesis
    jobs: 4
    max_rss_mb: 342.8
    max_s: 2.2
  mem_mb: 600
  runtime: 5
sound_peaks_compare:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 165.2
    max_s: 1.4
  mem_mb: 300
  runtime: 5
sound_peaks_figure:
  measured:
    in:
    - results/thesis
    jobs: 4
    max_rss_mb: 293.6
    max_s: 4.2
  mem_mb: 500
  runtime: 5
sound_peaks_run:
  measured:
    in:
    - results/thesis
    jobs: 16
    max_rss_mb: 606.1
    max_s: 165.5
  mem_mb: 1000
  runtime: 9
spheres_collision:
  measured:
    in:
    - results/thesis
    jobs: 4
    max_rss_mb: 284.4
    max_s: 3.9
  mem_mb: 500
  runtime: 5
spheres_figure:
  measured:
    in:
    - results/thesis
    jobs: 6
    max_rss_mb: 313.8
    max_s: 3.0
  mem_mb: 500
  runtime: 5
spheres_first_order:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 251.3
    max_s: 26.4
  mem_mb: 400
  runtime: 5
spheres_fixed_step:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 363.1
    max_s: 75.8
  mem_mb: 600
  runtime: 5
spheres_modes:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 199.3
    max_s: 1.2
  mem_mb: 300
  runtime: 5
spheres_point:
  measured:
    in:
    - results/thesis
    jobs: 90
    max_rss_mb: 468.6
    max_s: 31.6
  mem_mb: 800
  runtime: 5
spheres_quasi_static:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 267.4
    max_s: 65.3
  mem_mb: 500
  runtime: 5
spheres_summary:
  measured:
    in:
    - results/thesis
    jobs: 1
    max_rss_mb: 248.2
    max_s: 2.0
  mem_mb: 400
  runtime: 5
spheres_sweep_figure:
  measured:
    in:
    - results/thesis
    jobs: 15
    max_rss_mb: 259.2
    max_s: 2.7
  mem_mb: 400
  runtime: 5
