# Tiny sizes that walk every rule of the workflow in CI. Run from the repository root:
#   snakemake --cores all --directory .test
# (outputs in .test/results/smoke/). Every key is documented in
# workflow/schemas/config.schema.yaml.
run_name: smoke
base_seed: 7

pbeta:
  gammas: ["4/5", "1"]
  beta: {min: 0.3, max: 30.0, count: 3}
  samples_per_beta: 300
  resolution: 200
  bins: 24
  stability_grid: 4                         # (a, b) map of the analytic form
  trajectory: {gamma: "1/2", beta: 10.0, resolution: 200}
  benchmark:
    gamma: "4/5"
    betas: [1.0]
    resolutions: [40, 200, 400, 800]
    samples: 20
    sampler_samples: 300
    reference_resolution: 1600
    target_bias: 1.0e-3
    small_beta: {gamma: "1/2", betas: [0.01], steps_per_beta: [100, 400], samples: 200}

gas:
  gamma: "4/5"
  n_modes: 10
  exact_resolution: 200
  pbeta_form: thesis      # analytic p_beta of the approximate rule: thesis (2.68) or generalised
  pbeta_ks_threshold: 0.05  # record the collisions at beta where the form's KS exceeds this
  benchmark_sizes: [100, 1000]   # event loop: tree vs O(N) scan
  runs:
    exact_small:       {rule: exact, n_particles: 20, t_max: 20.0, initial: cold,
                        snapshot_times: [10.0]}
    constant_small:    {rule: constant, n_particles: 200, t_max: 200.0, initial: cold, state: gaps}
    approximate_small: {rule: approximate, n_particles: 200, t_max: 200.0, initial: cold,
                        snapshot_times: [100.0]}
    damped_small:      {rule: approximate, n_particles: 100, t_max: 100.0, initial: cold,
                        damping_time: 20.0}
    clusters_small:    {rule: approximate, n_particles: 200, t_max: 100.0, initial: cold,
                        n_modes: 100, snapshot_times: [50.0, 100.0]}
  n_modes_sweep: {values: [1, 10], rule: approximate, n_particles: 50, t_max: 50.0}
  ensemble: {rules: [exact, approximate], seeds: 2, n_particles: 40, t_max: 20.0}
  collapse_map: {n_particles: [10, 100], epsilon: [0.5, 0.9], t_max: 100.0, seeds: 1, max_collisions: 1000000}

dsf:
  n_particles: 200
  t_max: 400.0
  density_modes: 8
  sample_interval: 0.5
  segments: 4
  sound: {k_max: 1.0, fit_periods: 6, min_periods: 1, blocks: 2}

rod_modes:
  quiet: {gammas: ["4/5", "1"], n_modes: [1, 4, 16, 64]}
  conjecture: {gammas: ["4/5"], betas: [10.0], n_modes: [4, 16, 64], samples: [200, 200, 100],
               reference_samples: 2000, reference_resolution: 400}
  benchmark: {gamma: "4/5", beta: 10.0, n_modes: [4, 16, 64], min_seconds: 0.2}
  fixed_step: {gamma: "4/5", beta: 10.0, n_modes: 16, samples: 20, steps: [0.1, 1.0]}

spheres:
  sigma: 0.3333333333333333
  modes: {omega_max: [6.0, 10.0], radius_ratio: 2.0}
  fig_5_1: {n: 5, m: 2, l: 1, amplitude: 0.15}
  collisions:
    harmonic:      {v: 0.01, omega_max: 8.0, n_max: 4, noise: 1.0e-7, seed: 1}
    harmonic_slow: {v: 0.001, omega_max: 8.0, n_max: 4, noise: 1.0e-7, seed: 1}
    closest:       {v: 0.01, omega_max: 8.0, n_max: null, noise: 1.0e-7, seed: 1}
    contact_face:  {v: 0.1, omega_max: 6.0, n_max: null, noise: 1.0e-6, seed: 1}
  fig_5_6: {exaggeration: 20.0}
  fixed_step: {omega_max: 6.0, v: 0.02, steps: [0.1, 1.0], seeds: [1], initial_excitation: 1.0e-6}
  sweeps:
    table_5_1:   {model: full, omega_max: [6, 8], v: [0.02], seeds: [1, 2]}
    velocity:    {model: full, omega_max: [6], v: [0.02, 0.1], seeds: [1]}
    impact:      {model: full, omega_max: [6], v: [0.1], b: [0.0, 1.0], seeds: [1]}
    size_ratio:  {model: full, omega_max: [6], v: [0.1], radius_ratio: [2.0], seeds: [1]}
    size_ratio_axisymmetric: {model: axisymmetric, omega_max: [6], v: [0.1], radius_ratio: [1.0, 2.0], seeds: [1]}
    models:      {model: [full, axisymmetric], omega_max: [6, 8], v: [0.02, 0.1], seeds: [1]}
    convergence: {model: axisymmetric, omega_max: [6, 8, 10], v: [0.02], seeds: [1]}
    velocity_axisymmetric: {model: axisymmetric, omega_max: [8], v: [0.02, 0.1], seeds: [1]}
    regime:      {model: axisymmetric, omega_max: [6, 10], v: [0.003, 0.03], seeds: [1], initial_excitation: 1.0e-9}
  quasi_static: {v: [0.02, 0.1], omega_max: [8, 10, 12]}
  first_order: {v: [0.01, 0.1], omega_max: [6, 10], points: 501, stiffness: [1.0, 1.5], stiffness_omega_max: 6,
                size_ratio: {v: 0.1, omega_max: 5.0, ratios: [1.0, 2.0, 3.0]}}

sound_peaks:
  systems:
    hard_point: {rule: constant, gamma: "1/3", epsilon: 1.0}
    rods_4_5: {rule: approximate, gamma: "4/5", susceptibility: measured, warmup: 50.0}
  n_particles: 2000
  t_max: 200.0
  spacing: 10.0
  lags: [20.0, 50.0, 100.0]
  bin_width: 2.0
  realisations: 2
  window: 5.0
