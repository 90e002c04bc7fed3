"""What a rerun of the smoke workflow does after one config value changed: only the jobs
that read it, and what depends on their outputs (that a rerun with nothing changed does
nothing is ``test_workflow.py::test_second_dry_run_has_nothing_to_do``; a run killed
midway and rerun is ``test_cluster.py``).

Every rule declares the config values it reads as ``params``, so Snakemake's params
trigger reruns exactly the jobs that read a changed value (and, through their outputs,
what depends on them).
"""

import re

import pytest
import yaml

from conftest import output_of, snakemake

pytestmark = pytest.mark.workflow


def planned_jobs(completed):
    """{rule: count} from the job statistics of a dry run (empty: nothing to do)."""
    counts = {}
    for line in completed.stdout.splitlines():
        match = re.fullmatch(r"(\w+)\s+(\d+)", line.strip())
        if match and match[1] != "total":
            counts[match[1]] = int(match[2])
    return counts


def dry_run_with(workdir, tmp_path, overlay):
    path = tmp_path / "overlay.yaml"
    path.write_text(yaml.safe_dump(overlay))
    completed = snakemake("-n", "--cores", "2", "--configfile", str(path), workdir=workdir)
    assert completed.returncode == 0, output_of(completed)
    return planned_jobs(completed)


def test_one_changed_value_reruns_only_what_reads_it(smoke_run, tmp_path):
    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    smoke = yaml.safe_load((workdir / "config" / "config.yaml").read_text())
    peaks = smoke["sound_peaks"]
    # the peak's window is read by the collapse alone: each system's collapse reruns, and
    # its figures and what else reads the collapse follow; no simulation reruns
    jobs = dry_run_with(workdir, tmp_path, {"sound_peaks": {"window": peaks["window"] + 1}})
    systems = len(peaks["systems"])
    assert jobs.get("sound_peaks_collapse") == systems, jobs
    assert "sound_peaks_run" not in jobs and "gas_run" not in jobs and "pbeta_mc" not in jobs
    # one system's warm-up is read by that system's runs only
    name, spec = next((n, s) for n, s in peaks["systems"].items() if s["rule"] != "constant")
    changed = {"sound_peaks": {"systems": {name: spec | {"warmup": spec.get("warmup", 0) + 10}}}}
    jobs = dry_run_with(workdir, tmp_path, changed)
    assert jobs.get("sound_peaks_run") == peaks["realisations"], jobs
    assert jobs.get("sound_peaks_collapse") == 1, jobs
    # the Monte-Carlo's histogram bins: every gamma's histograms and what reads them (the
    # fits, and through them the gas), none of the rods of ch. 4 or the spheres of ch. 5
    bins = smoke["pbeta"]["bins"]
    jobs = dry_run_with(workdir, tmp_path, {"pbeta": {"bins": bins + 2}})
    assert jobs.get("pbeta_mc") == len(smoke["pbeta"]["gammas"]), jobs
    assert not {rule for rule in jobs if rule.startswith(("rod_modes", "spheres"))}, jobs
