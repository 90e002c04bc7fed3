#!/usr/bin/env bash
# The status command of the local stand-in cluster (submit.sh): "running" until the job has
# recorded its exit status, then "success" or "failed".
# Usage (by Snakemake): status.sh <job id>
set -uo pipefail
status="${RESTITUTION_CLUSTER_SPOOL:?}/$1.status"
if [[ ! -f "$status" ]]; then
    echo running
elif [[ "$(cat "$status")" == 0 ]]; then
    echo success
else
    echo failed
fi
