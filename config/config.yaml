# The default reproduction: the thesis' sizes, except where a run would not fit the whole
# run into 60 minutes on two cores (gas.runs.exact_10k; config/thesis_full.yaml restores
# it). Every key is documented in workflow/schemas/config.schema.yaml.
run_name: thesis
base_seed: 2000

pbeta:
  # Length ratios l1/l2 = p/s. 4/5 is the thesis' case (Fig. 2.2); 1/2 is Fig. 2.1's;
  # 1 is the exactly solvable check p_beta = delta(eps - 1) (eq. 2.38); 1/3 (mass
  # ratio 3) feeds the sound peaks' rods at the Mendl-Spohn ratio (beyond the thesis).
  gammas: ["4/5", "1/2", "1", "1/3"]
  beta: {min: 0.1, max: 100.0, count: 16}   # log-spaced
  samples_per_beta: 100000
  # Grid points per unit tau, at least: where the solver's default grid is finer (small
  # beta) that is used (resolutions: restitution.rods.grid; bias: docs/memory-equation.md).
  resolution: 3200
  bins: 140
  stability_grid: 25                         # (a, b) map of the analytic form
  trajectory: {gamma: "1/2", beta: 10.0, resolution: 2000}
  benchmark:
    gamma: "4/5"
    betas: [0.1, 0.3, 1.0, 2.0, 3.0, 10.0, 100.0]
    # Paired with the reference (same noise); the bias against the continuum is fitted as
    # a r^-1/2 + b r^-1 on r >= 200 (docs/memory-equation.md).
    resolutions: [40, 100, 200, 400, 600, 800, 1600, 3200]
    samples: 30000
    sampler_samples: 20000
    reference_resolution: 9600
    target_bias: 1.0e-3
    # Where the noise is large: the grid atom at 1/xi against cost, delta tau = beta/steps.
    small_beta: {gamma: "1/2", betas: [0.1, 0.01, 0.001], steps_per_beta: [25, 100, 400, 1600, 6400],
                 samples: 4000}

gas:
  # Ch. 3: N rods on a ring, types alternating (length ratio gamma, masses 1+gamma, 1+1/gamma).
  gamma: "4/5"
  n_modes: 10             # N_mod, not stated in the thesis (docs/findings.md)
  exact_resolution: 400   # points per unit tau of the exact rule (its bias: docs/memory-equation.md)
  pbeta_form: thesis      # analytic p_beta of the approximate rule: thesis (2.68) or generalised
  pbeta_ks_threshold: 0.05  # record the collisions at beta where the form's KS exceeds this
  benchmark_sizes: [100, 1000, 10000, 100000]   # event loop: tree vs O(N) scan
  runs:
    # The thesis runs to t = 1e5 (config/thesis_full.yaml: 8.7e7 collisions, 40-66 min of
    # one core); at N_mod = 10 the gas is stationary from t ~ 1e3 (docs/gas.md), so the
    # default stops at 2e4, its last snapshot.
    exact_10k:       {rule: exact, n_particles: 10000, t_max: 2.0e+4, initial: cold,
                      snapshot_times: [14000, 20000]}
    exact_50:        {rule: exact, n_particles: 50, t_max: 1.0e+4, initial: cold}
    constant_10k:    {rule: constant, n_particles: 10000, t_max: 1.0e+5, initial: cold, state: gaps}
    approximate_10k: {rule: approximate, n_particles: 10000, t_max: 1.0e+6, initial: cold,
                      snapshot_times: [14000, 20000]}
    # The cluster scenes of Figs. 3.3-3.7 at N_mod = 100, with the approximate rule (why:
    # docs/findings.md, N_mod; the ensemble compares the two rules, docs/gas.md).
    clusters_10k:    {rule: approximate, n_particles: 10000, t_max: 1.0e+5, initial: cold,
                      n_modes: 100, snapshot_times: [14000, 20000, 100000]}
    # Damping time, not stated in the thesis (docs/gas.md).
    # Gaps as the state: with positions the run stops at the float spacing of its
    # clusters' gaps, round-off that is not a collapse (docs/gas.md, damped gas).
    damped_1k:       {rule: approximate, n_particles: 1000, t_max: 1.0e+6, initial: cold,
                      damping_time: 100.0, state: gaps}
  n_modes_sweep: {values: [1, 10, 100], rule: approximate, n_particles: 1000, t_max: 1.0e+4}
  ensemble: {rules: [exact, approximate], seeds: 10, n_particles: 1000, t_max: 2000.0}
  # Where the constant rule collapses (cold start; the atlas' stability map, docs/atlas.md).
  collapse_map: {n_particles: [10, 20, 50, 100, 200, 500, 1000, 2000],
                 epsilon: [0.3, 0.5, 0.7, 0.8, 0.85, 0.9, 0.95, 0.98, 0.99],
                 t_max: 1000.0, seeds: 3, max_collisions: 20000000}

dsf:
  # Ch. 3.5.1: equilibrium gas (approximate rule, baths at equipartition) and the ideal gas
  # (epsilon = 1, equal masses) at the same temperature and density.
  n_particles: 10000
  t_max: 1.0e+5
  density_modes: 64      # k = 2 pi n / N, n = 1 ... 64
  sample_interval: 1.0
  segments: 10
  sound:
    # Time-domain fit of F(k, t) (gas/brillouin.py): modes up to k_max (units N/L), each
    # only if the run spans >= min_periods of its periods; fit window fit_periods periods;
    # blocks: batch means for the per-k errors (docs/structure-factor.md).
    k_max: 0.016
    fit_periods: 6
    min_periods: 10
    blocks: 4

rod_modes:
  # Ch. 4.1-4.3: two rods with N_mod free-free modes each, colliding as sequences of
  # delta-collisions (restitution.rods.collide_modes; docs/rod-modes.md).
  quiet:        # rods at rest inside (beta = inf): epsilon -> gamma (Saint-Venant)
    gammas: ["4/5", "1/2", "1"]
    n_modes: [1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256, 384, 512, 768,
              1024, 1536, 2048, 3072, 4096]
  conjecture:   # the law of epsilon against eq. (2.18) as N_mod grows (ch. 4.2)
    gammas: ["4/5", "1/2"]
    betas: [1.0, 10.0]
    n_modes: [4, 16, 64, 256, 1024]
    samples: [20000, 20000, 20000, 10000, 2000]  # per entry of n_modes
    reference_samples: 100000                     # of eq. (2.18), per (gamma, beta)
    reference_resolution: 3200                    # points per unit tau (restitution.rods.grid)
  benchmark:    # collisions/s against N_mod, bounded search
    gamma: "4/5"
    beta: 10.0
    n_modes: [4, 16, 64, 256, 1024]
    min_seconds: 2.0
  fixed_step:   # the fixed-step search against its step (units: fastest mode's period)
    gamma: "4/5"
    beta: 10.0
    n_modes: 64
    samples: 200
    steps: [0.01, 0.03, 0.1, 0.3, 1.0, 3.0]

spheres:
  # Ch. 5: elastic spheres (restitution.spheres; docs/spheres.md).
  sigma: 0.3333333333333333     # Poisson number (the thesis' 1/3)
  modes:
    omega_max: [15.0, 20.0, 25.0]   # mode sets Omega_omega_max, units c_t/R
    radius_ratio: 2.0               # R2/R1 of the unequal pair (lowest mode's period)
  fig_5_1: {n: 5, m: 2, l: 1, amplitude: 0.15}   # the mode shown, amplitude in units of R
  # Head-on collisions of identical unit spheres (units of 5.4-5.6), one job each;
  # v the approach speed, the mode set Omega_omega_max(,n_max) of (5.3), seed of the
  # initial noise (rms noise, a length) that breaks the symmetry.
  collisions:
    harmonic:      {v: 0.01, omega_max: 25.0, n_max: 10, noise: 1.0e-7, seed: 1}    # Figs. 5.3-5.5
    harmonic_slow: {v: 0.001, omega_max: 25.0, n_max: 10, noise: 1.0e-7, seed: 1}   # Fig. 5.5
    closest:       {v: 0.01, omega_max: 20.0, n_max: null, noise: 1.0e-7, seed: 1}  # Fig. 5.6
    contact_face:  {v: 0.1, omega_max: 15.0, n_max: null, noise: 1.0e-6, seed: 1}  # Fig. 5.10
  fig_5_6: {exaggeration: 20.0}   # radial displacement drawn this many times larger
  fixed_step:   # the thesis' fixed-step search against its step, paired with the bounded one
    omega_max: 15.0
    v: 0.02
    steps: [0.03, 0.1, 0.3, 1.0, 3.0]   # units: period of the fastest mode (thesis: 0.1)
    seeds: [1, 2, 3]
    initial_excitation: 1.0e-6
  # Ch. 5.3: sweeps of collisions (restitution.spheres.sweep), one job per point and
  # seed; values over seeds are quoted as mean and spread. Cost on one core at the
  # defaults: docs/hertz.md. Larger sets are a change of these lists: omega_max up to
  # 100 for the axisymmetric convergence runs (3 min each), [15, 20] for size_ratio.
  sweeps:
    table_5_1:   {model: full, omega_max: [15, 20, 25], v: [0.02], seeds: [1, 2, 3], initial_excitation: 1.0e-7}
    velocity:    {model: full, omega_max: [15], v: [0.02, 0.04, 0.08, 0.1, 0.16], seeds: [1, 2, 3], initial_excitation: 1.0e-7}
    impact:      {model: full, omega_max: [15], v: [0.1], b: [0.0, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75], seeds: [1, 2], initial_excitation: 1.0e-7}
    size_ratio:  {model: full, omega_max: [20], v: [0.1], radius_ratio: [2.0], seeds: [1, 2], initial_excitation: 1.0e-7}
    size_ratio_axisymmetric: {model: axisymmetric, omega_max: [10, 20, 30], v: [0.1], radius_ratio: [1.0, 2.0, 3.0, 5.0], seeds: [1], initial_excitation: 1.0e-9}
    models:      {model: [full, axisymmetric], omega_max: [15, 20, 25], v: [0.02, 0.1], seeds: [1], initial_excitation: 1.0e-7}
    convergence: {model: axisymmetric, omega_max: [15, 20, 30, 40, 60], v: [0.02, 0.1], seeds: [1], initial_excitation: 1.0e-9}
    velocity_axisymmetric: {model: axisymmetric, omega_max: [40], v: [0.01, 0.02, 0.04, 0.08, 0.1, 0.16], seeds: [1], initial_excitation: 1.0e-9}
    regime:      {model: axisymmetric, omega_max: [5, 10, 15, 20, 30], v: [0.001, 0.003, 0.01, 0.03, 0.1], seeds: [1], initial_excitation: 1.0e-9}
  # the quasi-static contact of the same m = 0 modes: what the delta-collision durations
  # converge to; three or more omega_max for the extrapolation (40: 5 s, 150: 85 s,
  # 200: 3 min for all six v)
  quasi_static:
    v: [0.005, 0.01, 0.02, 0.05, 0.1, 0.2]
    omega_max: [40, 60, 100, 150]
  first_order:   # the first-order (Rayleigh) model: 20-50 ms a point once its mode set is built
    v: [0.005, 0.01, 0.02, 0.04, 0.08, 0.1, 0.16, 0.2]
    omega_max: [15, 20, 25, 40, 60]   # converged to 1e-3 from 20 on; the mode set of 100 takes 21 s
    points: 4001
    stiffness: [1.0, 1.1, 1.2, 1.35, 1.5, 1.75, 2.0]   # factors on Hertz' force (pulse shorter by k^-2/5)
    stiffness_omega_max: 25   # the mode set of those runs
    # 1 - eps^2 against R2/R1 (one material, head-on); the larger sphere's modes up to
    # omega_max (R2/R1 + 1)/2 in its own units: its mode set takes 24 s at R2/R1 = 20
    size_ratio: {v: 0.1, omega_max: 10.0, ratios: [1.0, 1.5, 2.0, 3.0, 5.0, 7.0, 10.0, 20.0]}

sound_peaks:
  # Beyond the thesis (ch. 3.5): equilibrium correlations of the normal modes against
  # nonlinear fluctuating hydrodynamics (KPZ; restitution.gas.sound_peaks,
  # docs/sound-peaks.md). Each system is a gas rule and length ratio: the elastic
  # alternating-mass hard-point gas ("constant" with epsilon 1; masses 4/3 and 4 at
  # gamma 1/3, the Mendl-Spohn testbed), and the vibrating rods (approximate rule,
  # gas.n_modes modes, p_beta fitted for their gamma) at mass ratios 3 (gamma 1/3), 2
  # (1/2) and 1.25 (the thesis' 4/5), their modes normalised by the susceptibility each run
  # measures (their stationary state is not Gibbs) after a warm-up from the Gibbs start.
  # One job per realisation: at these sizes 4-5e8 collisions, 2.5-4 min on one core.
  systems:
    hard_point: {rule: constant, gamma: "1/3", epsilon: 1.0}
    rods_1_3: {rule: approximate, gamma: "1/3", susceptibility: measured, warmup: 2000.0}
    rods_1_2: {rule: approximate, gamma: "1/2", susceptibility: measured, warmup: 2000.0}
    rods_4_5: {rule: approximate, gamma: "4/5", susceptibility: measured, warmup: 2000.0}
  n_particles: 100000
  t_max: 1.0e+4          # each run; every pair of observations a lag apart is an origin
  spacing: 250.0         # between observations; lags are multiples of it
  lags: [250.0, 500.0, 1000.0, 2000.0, 4000.0, 8000.0]
  bin_width: 4.0         # of the fields, units L/N
  # Four per system (16 runs, about 45 min of one core): fewer make the errors, which are
  # the realisations' scatter, erratic. The study in docs/sound-peaks.md has eight
  # (config/sound_peaks_study.yaml; same seeds, so its first four runs are these).
  realisations: 4
  window: 5.0            # the peak's window, in KPZ widths sqrt(0.510523) (lambda_s tau)^(2/3)
