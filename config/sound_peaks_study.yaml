# The sound-peak study of docs/sound-peaks.md: the default's systems and sizes with eight
# realisations each instead of four (the default's four are the first four of these, same
# seeds). Applied on top of config/config.yaml,
#   snakemake --cores all results/sound_peaks_study/figures/sound_peaks_compare.png \
#       --configfile config/sound_peaks_study.yaml
# 32 runs of 4-5e8 collisions, 2.5-4 min each on one core: about 45 min on two cores.
run_name: sound_peaks_study
sound_peaks:   # merged into config/config.yaml's
  realisations: 8
