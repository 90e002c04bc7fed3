#!/usr/bin/env bash
# A local stand-in for a cluster's submit command (sbatch, qsub), for Snakemake's generic
# cluster executor: it starts the job script Snakemake wrote as its own background process,
# detached from Snakemake, records its exit status when it ends, and prints the job id (the
# process id), as sbatch --parsable would. status.sh reads the status back.
# Usage (by Snakemake): submit.sh <jobscript>
set -euo pipefail
jobscript="$1"
spool="${RESTITUTION_CLUSTER_SPOOL:?set RESTITUTION_CLUSTER_SPOOL to a directory}"
# The job must not hold this script's stdout open: Snakemake reads it to its end for the
# job id, and would wait for the job (one job at a time).
(
    bash "$jobscript" < /dev/null
    echo $? > "$spool/$BASHPID.status"
) > "$jobscript.out" 2>&1 < /dev/null &
echo "$!"
