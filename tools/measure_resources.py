"""Write workflow/resources.yaml: each rule's memory and runtime, from a run's benchmark files.

Every rule writes ``results/<run>/benchmarks/jobs/<rule>/<job>.tsv`` (Snakemake's
``benchmark:``: wall time ``s`` and peak resident memory ``max_rss`` in MB). This tool
takes, per rule, the largest of each over its jobs and requests, with headroom for a
slower node,

    mem_mb  = max(256, 1.5 · max_rss, rounded up to 100 MB)
    runtime = max(5, 3 · s) minutes, rounded up,

and records the measurement beside the request. ``workflow/rules/common.smk`` reads the
file (``measured_resources``), so every rule's ``resources:`` come from a measured run.
The measurement is of the configuration that was run: a larger overlay (e.g.
``config/thesis_full.yaml``) needs larger requests, given on the command line with
``--set-resources RULE:runtime=MINUTES``.

Usage::

    python tools/measure_resources.py results/thesis [more result directories ...]

Rules measured in several directories take the largest values.
"""

import argparse
import csv
import math
import sys
from datetime import date
from pathlib import Path

import yaml

OUT = Path(__file__).resolve().parents[1] / "workflow" / "resources.yaml"


def measure(results):
    """{rule: (largest wall time in s, largest max_rss in MB, jobs)} of one results dir."""
    found = {}
    for directory in sorted((Path(results) / "benchmarks" / "jobs").iterdir()):
        if not directory.is_dir():
            continue
        times, memory = [], []
        for tsv in directory.glob("*.tsv"):
            with tsv.open() as handle:
                for row in csv.DictReader(handle, delimiter="\t"):
                    times.append(float(row["s"]))
                    # "NA" where the job ended before the first memory sample
                    memory.append(float(row["max_rss"]) if row["max_rss"] != "NA" else 0.0)
        if times:
            found[directory.name] = (max(times), max(memory), len(times))
    return found


def request(seconds, rss_mb):
    """(mem_mb, runtime in minutes) for a job measured at ``seconds`` and ``rss_mb``."""
    mem_mb = max(256, 100 * math.ceil(1.5 * rss_mb / 100))
    runtime = max(5, math.ceil(3 * seconds / 60))
    return mem_mb, runtime


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("results", nargs="+", help="results/<run> directories")
    args = parser.parse_args(argv)
    merged = {}
    for results in args.results:
        for rule, (seconds, rss, jobs) in measure(results).items():
            old = merged.get(rule, (0.0, 0.0, 0, []))
            merged[rule] = (max(old[0], seconds), max(old[1], rss), old[2] + jobs,
                            old[3] + [str(results)])  # fmt: skip
    if not merged:
        sys.exit("no benchmark files found under <results>/benchmarks/jobs/<rule>/")
    rules = {}
    for rule, (seconds, rss, jobs, where) in sorted(merged.items()):
        mem_mb, runtime = request(seconds, rss)
        rules[rule] = {"mem_mb": mem_mb, "runtime": runtime,
                       "measured": {"max_s": round(seconds, 1), "max_rss_mb": round(rss, 1),
                                    "jobs": jobs, "in": where}}  # fmt: skip
    header = (f"# Written by tools/measure_resources.py on {date.today()} from\n"
              f"# {', '.join(args.results)}: per rule, the request (mem_mb, runtime in\n"
              "# minutes) and what it was derived from (the largest wall time and\n"
              "# resident memory over the rule's jobs). Rerun the tool after a measured\n"
              "# run to update.\n")  # fmt: skip
    OUT.write_text(header + yaml.safe_dump(rules, sort_keys=True, allow_unicode=True))
    print(f"{len(rules)} rules -> {OUT}")


if __name__ == "__main__":
    main()
