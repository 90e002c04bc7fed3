# SLURM clusters, through snakemake-executor-plugin-slurm. Before first use:
#   pip install snakemake-executor-plugin-slurm
# and replace the partition below by one of your cluster's (`sinfo -s` lists
# them); if your cluster requires an account, uncomment slurm_account and set it
# (`sacctmgr show associations user=$USER` lists yours). Then, from the
# repository root on a login node:
#   snakemake --profile workflow/profiles/slurm
# Every job becomes one sbatch job; per-rule needs can be raised with e.g.
#   --set-resources pbeta_mc:runtime=240
executor: slurm
jobs: 100
printshellcmds: true
rerun-incomplete: true
# Shared file systems on clusters can show a finished job's output late.
latency-wait: 60
default-resources:
  slurm_partition: "CHANGE_ME"
  # slurm_account: "CHANGE_ME"
  runtime: 60      # minutes of wall time per job
  mem_mb: 2000     # memory per job
