# Tiny sizes that walk every rule of the workflow in CI (seconds, not minutes).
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
    resolutions: [40, 200]
    samples: 20
    sampler_samples: 300
    reference_resolution: 800
