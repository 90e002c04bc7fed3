$schema: "https://json-schema.org/draft/2020-12/schema"
title: restitution pipeline configuration
description: >
  Configuration of the reproduction of T. Aspelmeier (2000). Every key is
  required and unknown keys are rejected at every level, so a misspelled key
  stops the run before any job starts. A stage that needs new keys adds them
  here together with its rules file.
type: object
additionalProperties: false
required: [run_name, base_seed, pbeta, gas, dsf, rod_modes, spheres, sound_peaks]
properties:
  run_name:
    type: string
    pattern: "^[A-Za-z0-9_-]+$"
    description: Name of the run; outputs go to results/<run_name>/.
  base_seed:
    type: integer
    minimum: 0
    description: >
      Base seed of all random streams. Each job derives its own stream from it
      and the job's name (restitution.seeds.job_seed_sequence).
  pbeta:
    type: object
    description: "Ch. 2: Monte-Carlo distribution p_beta(epsilon) of the coefficient of restitution."
    additionalProperties: false
    required: [gammas, beta, samples_per_beta, resolution, bins, trajectory, benchmark,
               stability_grid]
    properties:
      gammas:
        type: array
        minItems: 1
        uniqueItems: true
        items:
          type: string
          pattern: "^[0-9]+(/[0-9]+)?$"
        description: Length ratios gamma = l1/l2 = p/s of the two rods, as strings "p/s" or "p".
      beta:
        type: object
        description: Grid of beta = E_tr / T_B (dimensionless) at which histograms are taken.
        additionalProperties: false
        required: [min, max, count]
        properties:
          min:
            type: number
            exclusiveMinimum: 0
            description: Smallest beta.
          max:
            type: number
            exclusiveMinimum: 0
            description: Largest beta.
          count:
            type: integer
            minimum: 1
            description: Number of beta values from min to max.
      samples_per_beta:
        type: integer
        minimum: 1
        description: Number of independent bath realisations (collisions) per beta value.
      resolution:
        type: [integer, "null"]
        minimum: 1
        description: >
          Grid points per unit time for solving the memory equation (2.18), at
          least: rounded up to a multiple of p*s for each gamma (3200 is 3201 at
          gamma 1/3), and at each beta the finer of this and the solver's default
          grid (restitution.rods.grid.default_resolution) is used; the mc file
          records the grid of every beta. null: the solver's default everywhere.
      bins:
        type: integer
        minimum: 2
        description: Number of histogram bins in epsilon.
      stability_grid:
        type: integer
        minimum: 2
        description: >
          Points per parameter (a and b, log-spaced) of the positivity / App. A.1
          condition map of the analytic form.
      trajectory:
        type: object
        description: A single example collision whose trajectory is stored for plotting.
        additionalProperties: false
        required: [gamma, beta, resolution]
        properties:
          gamma:
            type: string
            pattern: "^[0-9]+(/[0-9]+)?$"
            description: Length ratio p/s of the example collision.
          beta:
            type: number
            exclusiveMinimum: 0
            description: beta = E_tr / T_B of the example collision.
          resolution:
            type: integer
            minimum: 1
            description: Grid points per unit time for the example trajectory.
      benchmark:
        type: object
        description: Cost and discretisation error of the memory-equation solver.
        additionalProperties: false
        required: [gamma, betas, resolutions, samples, reference_resolution, target_bias,
                   sampler_samples, small_beta]
        properties:
          gamma:
            type: string
            pattern: "^[0-9]+(/[0-9]+)?$"
            description: Length ratio p/s at which the solver is benchmarked.
          betas:
            type: array
            minItems: 1
            items:
              type: number
              exclusiveMinimum: 0
            description: beta values at which the solver is benchmarked.
          resolutions:
            type: array
            minItems: 1
            items:
              type: integer
              minimum: 1
            description: Grid points per unit time to benchmark.
          samples:
            type: integer
            minimum: 1
            description: Bath realisations per (beta, resolution) point.
          sampler_samples:
            type: integer
            minimum: 100
            description: >
              Draws per beta with which the three samplers of epsilon (inversion,
              table, exact solver) are compared for cost and KS distance.
          reference_resolution:
            type: integer
            minimum: 1
            description: Resolution of the reference solution the errors are measured against.
          target_bias:
            type: number
            exclusiveMinimum: 0
            description: >
              |bias of <eps>| to reach; the benchmark reports the
              coarsest resolution whose extrapolated bias (+ 2 sigma) stays below it.
          small_beta:
            type: object
            description: >
              Cost against the grid atom at epsilon = 1/xi where the noise is large
              (beta -> 0), on grids delta tau = beta / steps_per_beta.
            additionalProperties: false
            required: [gamma, betas, steps_per_beta, samples]
            properties:
              gamma:
                type: string
                pattern: "^[0-9]+(/[0-9]+)?$"
                description: Length ratio p/s (1/2 reaches the beta -> 0 limit soonest).
              betas:
                type: array
                minItems: 1
                items:
                  type: number
                  exclusiveMinimum: 0
                description: beta values.
              steps_per_beta:
                type: array
                minItems: 1
                items:
                  type: number
                  minimum: 1
                description: beta / delta tau of each grid.
              samples:
                type: integer
                minimum: 1
                description: Collisions per (beta, grid) point.
  gas:
    type: object
    description: "Ch. 3: the one-dimensional granular gas of vibrating rods on a ring."
    additionalProperties: false
    required: [gamma, n_modes, exact_resolution, pbeta_form, pbeta_ks_threshold, runs,
               n_modes_sweep, ensemble, collapse_map, benchmark_sizes]
    properties:
      pbeta_form:
        type: string
        enum: [thesis, generalised]
        description: >-
          Form of the analytic p_beta(epsilon) the approximate rule draws from (its
          parameters come from the ch. 2 fit). thesis: eq. (2.68); generalised: the
          form with a 1/sqrt(beta) width at large beta (docs/analytic-pbeta.md).
      pbeta_ks_threshold:
        type: number
        exclusiveMinimum: 0
        maximum: 1
        description: >-
          KS distance to the Monte-Carlo above which a collision's beta counts as poorly
          fit (recorded per approximate run).
      gamma:
        type: string
        pattern: "^[0-9]+(/[0-9]+)?$"
        description: Length ratio p/s of neighbouring rods.
      n_modes:
        type: integer
        minimum: 1
        description: Vibrational modes per rod, N_mod (bath energy N_mod T_B).
      exact_resolution:
        type: integer
        minimum: 1
        description: Grid points per unit time of the exact rule's memory-equation solver.
      benchmark_sizes:
        type: array
        minItems: 1
        items: {type: integer, minimum: 4}
        description: N at which the event loop (tree vs the thesis' O(N) scan) is benchmarked.
      runs:
        type: object
        description: Named runs; each becomes one job and one file results/<run>/gas/<name>.nc.
        minProperties: 1
        additionalProperties:
          $ref: "#/$defs/gas_run"
      n_modes_sweep:
        type: object
        description: Runs that differ only in N_mod (how cooling depends on it).
        additionalProperties: false
        required: [values, rule, n_particles, t_max]
        properties:
          values: {type: array, minItems: 1, items: {type: integer, minimum: 1},
                   description: N_mod values.}
          rule: {type: string, enum: [exact, approximate, constant], description: Collision rule.}
          n_particles: {type: integer, minimum: 2, description: Number of rods (even).}
          t_max: {type: number, exclusiveMinimum: 0, description: End time.}
      ensemble:
        type: object
        description: Independent runs of two rules, to compare mean E_kin(t) and cost.
        additionalProperties: false
        required: [rules, seeds, n_particles, t_max]
        properties:
          rules: {type: array, minItems: 1, items: {type: string, enum: [exact, approximate, constant]},
                  description: Rules to compare.}
          seeds: {type: integer, minimum: 1, description: Runs per rule.}
          n_particles: {type: integer, minimum: 2, description: Number of rods (even).}
          t_max: {type: number, exclusiveMinimum: 0, description: End time.}
      collapse_map:
        type: object
        description: >-
          Where the constant-epsilon gas collapses (ch. 3.3.2): cold-start runs of the
          constant rule over a grid of N and epsilon (restitution.gas.collapse_map).
        additionalProperties: false
        required: [n_particles, epsilon, t_max, seeds, max_collisions]
        properties:
          n_particles: {type: array, minItems: 1, items: {type: integer, minimum: 2, multipleOf: 2},
                        description: "N of the rows (even: the rod types alternate)."}
          epsilon: {type: array, minItems: 1,
                    items: {type: number, exclusiveMinimum: 0, maximum: 1},
                    description: "Constant restitution coefficients of the columns, 0 < eps <= 1."}
          t_max: {type: number, exclusiveMinimum: 0, description: End time of every run.}
          seeds: {type: integer, minimum: 1, description: Realisations per (N, epsilon).}
          max_collisions: {type: integer, minimum: 1,
                           description: "Collision budget of a run (beyond it: undecided)."}
  dsf:
    type: object
    description: "Ch. 3.5.1: dynamic structure factor of the equilibrium gas and of the ideal gas."
    additionalProperties: false
    required: [n_particles, t_max, density_modes, sample_interval, segments, sound]
    properties:
      n_particles: {type: integer, minimum: 2, description: Number of rods (even).}
      t_max: {type: number, exclusiveMinimum: 0, description: Length of each run.}
      density_modes: {type: integer, minimum: 1, description: "Modes k = 2 pi n / N, n = 1 ... this."}
      sample_interval: {type: number, exclusiveMinimum: 0, description: Time between samples of rho_k.}
      segments: {type: integer, minimum: 1, description: Segments averaged in the Welch estimate.}
      sound:
        type: object
        description: Time-domain hydrodynamic fit of F(k, t) and the sound speed.
        additionalProperties: false
        required: [k_max, fit_periods, min_periods, blocks]
        properties:
          k_max: {type: number, exclusiveMinimum: 0, description: Largest k used for the sound speed.}
          fit_periods: {type: number, exclusiveMinimum: 0, description: Fitted lag window in sound periods.}
          min_periods: {type: number, minimum: 0, description: Sound periods a run must span for a mode to count.}
          blocks: {type: integer, minimum: 2, description: Blocks of the run for batch-means errors per k.}
  sound_peaks:
    type: object
    description: >
      Equilibrium correlations of the gas' normal modes against nonlinear fluctuating
      hydrodynamics (restitution.gas.sound_peaks): one job per system and realisation.
    additionalProperties: false
    required: [systems, n_particles, t_max, spacing, lags, bin_width, realisations, window]
    properties:
      systems:
        type: object
        minProperties: 1
        propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
        additionalProperties:
          type: object
          additionalProperties: false
          required: [rule, gamma]
          properties:
            rule: {enum: [constant, approximate, exact]}
            gamma: {type: string, pattern: "^[0-9]+(/[0-9]+)?$"}
            epsilon:
              type: number
              description: The constant rule's epsilon; only 1 (elastic) is an equilibrium.
            n_modes: {type: integer, minimum: 0}
            bath_mixing:
              type: number
              minimum: 0
              maximum: 1
              description: >
                Weight of the pair's mean bath temperature in each rod's new one after a
                collision: 1 (default) is the thesis' eq. (3.5), 0 keeps each rod's own
                bath (restitution.gas.simulate's bath_mixing).
            susceptibility:
              enum: [gibbs, measured]
              description: >
                C that normalises the normal modes: the Gibbs state's (default) or the
                one each run measures (the rods' stationary state is not Gibbs).
            susceptibility_reach:
              type: number
              exclusiveMinimum: 0
              description: Half-width (units L/N) over which the measured C is summed.
            warmup:
              type: number
              minimum: 0
              description: Time run before the first observation (the rods relax to their
                stationary state, which is not the Gibbs start).
      n_particles: {type: integer, minimum: 2, description: "N, even; the ring's length is N."}
      t_max: {type: number, exclusiveMinimum: 0, description: Length of each run.}
      spacing: {type: number, exclusiveMinimum: 0, description: Time between observations.}
      lags:
        type: array
        minItems: 2
        uniqueItems: true
        items: {type: number, exclusiveMinimum: 0}
        description: Lags tau, multiples of spacing, at most t_max.
      bin_width: {type: number, exclusiveMinimum: 0, description: "Field bins, units L/N."}
      realisations: {type: integer, minimum: 2, description: Independent runs per system.}
      window:
        type: number
        exclusiveMinimum: 0
        description: Half-width of the peak's window in KPZ widths.
      compare:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string}
        description: >
          Systems the comparison figure shows, in order (default: every system);
          each must be a key of systems.
  rod_modes:
    type: object
    description: >
      Ch. 4.1-4.3: two rods with N_mod free-free longitudinal modes each, colliding as
      sequences of delta-collisions (restitution.rods.collide_modes).
    additionalProperties: false
    required: [quiet, conjecture, benchmark, fixed_step]
    properties:
      quiet:
        type: object
        description: Rods at rest inside (beta = inf), one collision per N_mod.
        additionalProperties: false
        required: [gammas, n_modes]
        properties:
          gammas: {$ref: "#/$defs/gammas"}
          n_modes: {$ref: "#/$defs/n_modes_list"}
      conjecture:
        type: object
        description: >
          The law of epsilon of finite-mode rods against the memory equation (2.18),
          per (gamma, beta, N_mod): one job per point.
        additionalProperties: false
        required: [gammas, betas, n_modes, samples, reference_samples, reference_resolution]
        properties:
          gammas: {$ref: "#/$defs/gammas"}
          betas:
            type: array
            minItems: 1
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
            description: beta = E_tr / T_B (dimensionless).
          n_modes: {$ref: "#/$defs/n_modes_list"}
          samples:
            type: array
            minItems: 1
            items: {type: integer, minimum: 2}
            description: Collisions per N_mod, one entry per entry of n_modes.
          reference_samples:
            type: integer
            minimum: 2
            description: Samples of eq. (2.18) per (gamma, beta).
          reference_resolution:
            type: integer
            minimum: 1
            description: >
              Grid points per unit tau of the eq. (2.18) reference (a multiple of p*s for
              every gamma; its bias: docs/memory-equation.md).
      benchmark:
        type: object
        description: Collisions per second of the bounded contact search against N_mod.
        additionalProperties: false
        required: [gamma, beta, n_modes, min_seconds]
        properties:
          gamma: {type: string, pattern: "^[0-9]+(/[0-9]+)?$"}
          beta: {type: number, exclusiveMinimum: 0}
          n_modes: {$ref: "#/$defs/n_modes_list"}
          min_seconds:
            type: number
            exclusiveMinimum: 0
            description: Timing per N_mod at least this long (seconds).
      fixed_step:
        type: object
        description: >
          The fixed-step contact search against its step, paired with the bounded one.
        additionalProperties: false
        required: [gamma, beta, n_modes, samples, steps]
        properties:
          gamma: {type: string, pattern: "^[0-9]+(/[0-9]+)?$"}
          beta: {type: number, exclusiveMinimum: 0}
          n_modes: {type: integer, minimum: 1}
          samples: {type: integer, minimum: 1}
          steps:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0}
            description: Fixed steps in units of the period of the fastest mode.
  spheres:
    type: object
    description: "Ch. 5: elastic spheres with Lamb's vibrational modes (restitution.spheres)."
    additionalProperties: false
    required: [sigma, modes, fig_5_1, collisions, fig_5_6, fixed_step, sweeps, quasi_static, first_order]
    properties:
      sigma:
        type: number
        exclusiveMinimum: -1
        exclusiveMaximum: 0.5
        description: Poisson number of both spheres.
      modes:
        type: object
        description: The mode sets whose sizes the thesis gives, and the unequal pair.
        additionalProperties: false
        required: [omega_max, radius_ratio]
        properties:
          omega_max:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0}
            description: omega_max of the mode sets Omega_omega_max, in units of c_t/R.
          radius_ratio:
            type: number
            minimum: 1
            description: R2/R1 of the unequal pair, whose larger sphere's lowest period is reported.
      fig_5_1:
        type: object
        description: The mode drawn on the surface in Fig. 5.1.
        additionalProperties: false
        required: [n, m, l, amplitude]
        properties:
          n: {type: integer, minimum: 0}
          m: {type: integer}
          l: {type: integer, minimum: 1}
          amplitude:
            type: number
            exclusiveMinimum: 0
            description: Mode amplitude drawn, in units of the radius (exaggerated).
      collisions:
        type: object
        description: >
          Head-on collisions of identical unit spheres (restitution.spheres.collide), one
          job each; the figures use the scenes harmonic (Figs. 5.3-5.5), harmonic_slow
          (Fig. 5.5), closest (Fig. 5.6) and contact_face (Fig. 5.10).
        required: [harmonic, harmonic_slow, closest, contact_face]
        additionalProperties: {$ref: "#/$defs/sphere_collision"}
      fig_5_6:
        type: object
        additionalProperties: false
        required: [exaggeration]
        properties:
          exaggeration:
            type: number
            exclusiveMinimum: 0
            description: Factor by which Fig. 5.6 draws the radial displacement.
      fixed_step:
        type: object
        description: The thesis' fixed-step contact search against its step (benchmark).
        additionalProperties: false
        required: [omega_max, v, steps, seeds, initial_excitation]
        properties:
          omega_max: {type: number, exclusiveMinimum: 0, description: "omega_max of the mode set, units c_t/R."}
          v: {type: number, exclusiveMinimum: 0, description: Approach speed.}
          steps:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0}
            description: Fixed steps, in units of the period of the fastest mode.
          seeds:
            type: array
            minItems: 1
            items: {type: integer, minimum: 0}
            description: One collision per seed, run with both searches.
          initial_excitation: {type: number, minimum: 0, description: RMS initial mode coordinate.}
      sweeps:
        type: object
        description: >
          Named sweeps of sphere collisions (restitution.spheres.sweep.grid): every
          combination of the listed values is one job; points shared by two sweeps run
          once. The figures of ch. 5.3 read the sweeps table_5_1 (Figs. 5.7-5.9, Table
          5.1), velocity and velocity_axisymmetric (Figs. 5.11-5.14), impact (Figs. 5.15, 5.16), size_ratio (Figs.
          5.17, 5.18), size_ratio_axisymmetric (the loss against R2/R1), models (cost
          against accuracy), convergence and regime.
        required: [table_5_1, velocity, velocity_axisymmetric, impact, size_ratio, size_ratio_axisymmetric, models, convergence, regime]
        additionalProperties: {$ref: "#/$defs/sphere_sweep"}
      quasi_static:
        type: object
        description: The quasi-static contact of finite spheres on a grid of v and omega_max (one job), and its limit omega_max -> infinity.
        additionalProperties: false
        required: [v, omega_max]
        properties:
          v:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0, maximum: 0.5}
            description: Approach speeds in units of c_t (the Hertz overlap must stay well inside the sphere).
          omega_max:
            type: array
            minItems: 3
            uniqueItems: true
            items: {type: number, exclusiveMinimum: 0}
            description: Mode sets; the extrapolation fits the three largest.
      first_order:
        type: object
        description: The first-order (Rayleigh) model on a grid of v and omega_max (one job).
        additionalProperties: false
        required: [v, omega_max, points, stiffness, stiffness_omega_max, size_ratio]
        properties:
          size_ratio:
            type: object
            additionalProperties: false
            required: [v, omega_max, ratios]
            description: The first-order 1 - eps^2 against R2/R1 (one material, head-on).
            properties:
              v: {type: number, exclusiveMinimum: 0}
              omega_max: {type: number, exclusiveMinimum: 0}
              ratios:
                type: array
                minItems: 1
                items: {type: number, minimum: 1}
          stiffness_omega_max: {type: number, exclusiveMinimum: 0, description: "omega_max of the stiffened runs."}
          stiffness:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0}
            description: "Factors k on Hertz' force for the first-order loss of a shorter pulse (1: Hertz)."
          v:
            type: array
            minItems: 2
            items: {type: number, exclusiveMinimum: 0}
            description: Approach speeds.
          omega_max:
            type: array
            minItems: 1
            items: {type: number, exclusiveMinimum: 0}
            description: omega_max of the mode sets.
          points: {type: integer, minimum: 101, description: Time points of the Hertz pulse.}
$defs:
  sphere_sweep:
    type: object
    additionalProperties: false
    required: [model, omega_max, v, seeds]
    properties:
      model:
        oneOf:
          - {type: string, enum: [full, axisymmetric]}
          - {type: array, minItems: 1, items: {type: string, enum: [full, axisymmetric]}}
        description: "Model(s): full (every mode) or axisymmetric (head-on only, m = 0 modes)."
      omega_max:
        type: array
        minItems: 1
        items: {type: number, minimum: 0}
        description: omega_max of the mode sets (5.3), units c_t/L.
      v:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0}
        description: Approach speeds, units c_t.
      b:
        type: array
        minItems: 1
        items: {type: number, minimum: 0, exclusiveMaximum: 2}
        description: Impact parameters, units L (R1 + R2 = 2); default [0].
      radius_ratio:
        type: array
        minItems: 1
        items: {type: number, minimum: 1}
        description: R2/R1 of one material; default [1].
      n_max: {type: [integer, "null"], minimum: 0, description: "n_max of the mode sets; null: none."}
      seeds:
        type: array
        minItems: 1
        items: {type: integer, minimum: 0}
        description: Seeds of the initial noise; every value is quoted as a mean over them.
      initial_excitation: {type: number, minimum: 0, description: "RMS initial mode coordinate (default 1e-6)."}
  sphere_collision:
    type: object
    additionalProperties: false
    required: [v, omega_max, n_max, noise, seed]
    properties:
      v: {type: number, exclusiveMinimum: 0, description: "Approach speed (units c_t of the spheres' material)."}
      omega_max: {type: number, minimum: 0, description: "omega_max of the mode set (5.3), units c_t/R; 0: rigid."}
      n_max: {type: [integer, "null"], minimum: 0, description: "n_max of Omega_omega_max,n_max; null: none."}
      noise: {type: number, minimum: 0, description: "RMS initial mode coordinate (a length) that breaks the symmetry."}
      seed: {type: integer, minimum: 0, description: Seed of that noise.}
  gas_run:
    type: object
    additionalProperties: false
    required: [rule, n_particles, t_max, initial]
    properties:
      rule: {type: string, enum: [exact, approximate, constant], description: Collision rule.}
      n_particles: {type: integer, minimum: 2, description: Number of rods (even).}
      t_max: {type: number, exclusiveMinimum: 0, description: End time (thesis units).}
      initial: {type: string, enum: [cold, equilibrium], description: Initial state.}
      n_modes: {type: integer, minimum: 1, description: "N_mod of this run (default gas.n_modes)."}
      damping_time: {type: [number, "null"], exclusiveMinimum: 0,
                     description: Bath relaxation time (ch. 3.5.2); null for undamped.}
      epsilon: {type: [number, "null"], exclusiveMinimum: 0,
                description: The constant rule's epsilon (default gamma).}
      snapshot_times:
        type: array
        items: {type: number, minimum: 0}
        description: Times at which the full state is stored.
      state:
        type: string
        enum: [positions, gaps]
        description: >
          What the event loop holds per rod (restitution.gas.simulate): positions (default),
          or gaps, which follow contracting clusters below the float spacing of the
          positions, so that a collapse is told from round-off.
  gammas:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: string, pattern: "^[0-9]+(/[0-9]+)?$"}
    description: Length ratios gamma = l1/l2 = p/s, as strings "p/s" or "p".
  n_modes_list:
    type: array
    minItems: 1
    uniqueItems: true
    items: {type: integer, minimum: 0}
    description: N_mod, free-free modes per rod (0 - rigid rods).
