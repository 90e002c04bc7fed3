# The sound peaks and S(k -> 0) of the rods at mass ratio 2 (gamma 1/2) against their
# baths: N_mod, the modes per rod, and the bath update (rods_1_2_own keeps each rod's own
# bath instead of eq. (3.5)'s mean; docs/sound-peaks.md#the-rods-baths): applied on top of
# config/config.yaml,
#   snakemake --cores all results/sound_peaks_modes/figures/sound_peaks_compare.png \
#       --configfile config/sound_peaks_modes.yaml
# The default's sizes; 32 runs of 4-5e8 collisions, about 2.5 min each on one core
# (45 min on two).
run_name: sound_peaks_modes
sound_peaks:   # merged into config/config.yaml's (its systems stay, and are not run)
  systems:
    rods_1_2_m2: {rule: approximate, gamma: "1/2", n_modes: 2, susceptibility: measured,
                  warmup: 2000.0}
    rods_1_2_m100: {rule: approximate, gamma: "1/2", n_modes: 100, susceptibility: measured,
                    warmup: 2000.0}
    rods_1_2_own: {rule: approximate, gamma: "1/2", bath_mixing: 0.0, susceptibility: measured,
                   warmup: 2000.0}
  compare: [rods_1_2_m2, rods_1_2, rods_1_2_m100, rods_1_2_own]
  realisations: 8
