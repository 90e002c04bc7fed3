# The thesis' own size where the default is smaller: the exact-rule gas of Figs. 3.1-3.7
# to t = 1e5 with its snapshot there (the default stops at 2e4 to keep the whole run
# within 60 minutes on two cores). Applied on top of config/config.yaml,
#   snakemake --cores all --configfile config/thesis_full.yaml
# The exact run alone is 8.7e7 collisions, 40-66 min of one core (docs/gas.md).
run_name: thesis_full
gas:   # merged into config/config.yaml's (its other runs stay)
  runs:
    exact_10k: {t_max: 1.0e+5, snapshot_times: [14000, 20000, 100000]}
