"""What a rerun of the smoke workflow does: only the dependents of a changed value, and,
after a run killed midway, the rest, with the same numbers (that a rerun with nothing
changed does nothing is ``test_workflow.py::test_second_dry_run_has_nothing_to_do``).

Every rule declares the config values it reads as ``params``, so Snakemake's params
trigger reruns exactly the jobs that read a changed value (and, through their outputs,
what depends on them). Outputs are written atomically (a temporary sibling, renamed when
complete), so a killed job leaves nothing that looks finished.
"""

import re
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

from restitution.io import read_dataset

from conftest import SNAKEFILE, is_timing, output_of, smoke_workdir, snakemake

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


def _numbers(results):
    """Every data variable of every netCDF file under ``results`` but the timings."""
    out = {}
    for path in sorted(results.rglob("*.nc")):
        if "benchmarks" in path.parts:
            continue  # timings by design
        ds = read_dataset(path)
        for name, variable in ds.data_vars.items():
            if not is_timing(name, variable):
                out[(str(path.relative_to(results)), name)] = variable.values
    return out


def test_a_run_killed_midway_reruns_to_the_same_numbers(smoke_run, tmp_path):
    workdir = smoke_workdir(tmp_path / "killed")
    argv = [sys.executable, "-m", "snakemake", "-s", str(SNAKEFILE), "--directory",
            str(workdir), "--cores", "2", "--quiet"]  # fmt: skip
    run = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    results = workdir / "results" / "smoke"
    # kill it once a few jobs have finished and others are under way
    deadline = time.monotonic() + 600
    while len(list(results.rglob("*.nc"))) < 8 and run.poll() is None:
        assert time.monotonic() < deadline, "the smoke run wrote too little in 10 minutes"
        time.sleep(0.5)
    assert run.poll() is None, "the smoke run ended before it could be killed"
    run.send_signal(signal.SIGTERM)
    _, stderr = run.communicate(timeout=300)
    assert run.returncode != 0, "a killed run must not report success"
    # nothing half-written is left under a final name: every file present reads back (a
    # job killed while writing leaves at most a temporary sibling, which no rule reads)
    for path in results.rglob("*.nc"):
        read_dataset(path)
    rerun = snakemake("--cores", "2", "--quiet", workdir=workdir)
    assert rerun.returncode == 0, output_of(rerun) + stderr
    local_dir, local = smoke_run
    assert local.returncode == 0, output_of(local)
    ours, theirs = _numbers(results), _numbers(local_dir / "results" / "smoke")
    assert ours.keys() == theirs.keys()
    different = [key for key in ours if not np.array_equal(ours[key], theirs[key], equal_nan=True)]
    assert different == []
