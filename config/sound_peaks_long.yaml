# Longer runs of the sound-peak stage (docs/sound-peaks.md): applied on top of
# config/config.yaml,
#   snakemake --cores all results/sound_peaks_long/figures/sound_peaks_hard_point.png \
#       --configfile config/sound_peaks_long.yaml
# 16 runs of 1.6e9 collisions, about 6 min each on one core (50 min on two).
run_name: sound_peaks_long
sound_peaks:   # merged into config/config.yaml's (its systems stay)
  n_particles: 100000
  t_max: 4.0e+4
  spacing: 500.0
  lags: [500.0, 1000.0, 2000.0, 4000.0, 8000.0, 16000.0, 32000.0]
  bin_width: 4.0
  realisations: 16
  window: 5.0
