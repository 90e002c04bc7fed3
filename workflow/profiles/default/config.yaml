# Local runs. Snakemake does not find this profile on its own when started
# through the top-level ./Snakefile (it only looks in profiles/default next to
# the Snakefile or the working directory); pass it explicitly:
#   snakemake --workflow-profile workflow/profiles/default
cores: all
printshellcmds: true
rerun-incomplete: true
keep-going: false
latency-wait: 5
