# The sound peaks of the rods at mass ratio 2 (gamma 1/2) against N_mod, the modes per
# rod (docs/sound-peaks.md#the-crossover-against-n_mod): applied on top of
# config/config.yaml,
#   snakemake --cores all results/sound_peaks_modes/figures/sound_peaks_compare.png \
#       --configfile config/sound_peaks_modes.yaml
# The default's sizes; 24 runs of 4-5e8 collisions, about 2.5 min each on one core
# (30 min on two).
run_name: sound_peaks_modes
sound_peaks:   # merged into config/config.yaml's (its systems stay, and are not run)
  systems:
    rods_1_2_m2: {rule: approximate, gamma: "1/2", n_modes: 2, susceptibility: measured,
                  warmup: 2000.0}
    rods_1_2_m100: {rule: approximate, gamma: "1/2", n_modes: 100, susceptibility: measured,
                    warmup: 2000.0}
  compare: [rods_1_2_m2, rods_1_2, rods_1_2_m100]
