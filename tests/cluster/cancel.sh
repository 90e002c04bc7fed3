#!/usr/bin/env bash
# The cancel command of the local stand-in cluster (submit.sh), as scancel: stops each
# given job, its job script and every process the script started.
# Usage (by Snakemake): cancel.sh <job id> [<job id> ...]
kill_tree() {
    local child
    for child in $(pgrep -P "$1"); do kill_tree "$child"; done
    kill -TERM "$1" 2> /dev/null
}
for job in "$@"; do kill_tree "$job"; done
exit 0
