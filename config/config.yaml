# The thesis' sizes. Every key is documented in workflow/schemas/config.schema.yaml.
run_name: thesis
base_seed: 2000

pbeta:
  # Length ratios l1/l2 = p/s. 4/5 is the thesis' case (Fig. 2.2); 1/2 is Fig. 2.1's;
  # 1 is the exactly solvable check p_beta = delta(eps - 1) (eq. 2.38).
  gammas: ["4/5", "1/2", "1"]
  beta: {min: 0.1, max: 100.0, count: 16}   # log-spaced
  samples_per_beta: 100000
  resolution: null                          # default_resolution(gamma, beta)
  bins: 140
  stability_grid: 25                         # (a, b) map of the analytic form
  trajectory: {gamma: "1/2", beta: 10.0, resolution: 2000}
  benchmark:
    gamma: "4/5"
    betas: [0.1, 1.0, 10.0, 100.0]
    resolutions: [40, 100, 200, 400, 800, 1600, 3200]
    samples: 2000
    sampler_samples: 20000
    reference_resolution: 16000
