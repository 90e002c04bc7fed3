"""The smoke workflow through Snakemake's generic cluster executor, killed midway and rerun.

``tests/cluster/submit.sh`` stands in for a cluster's ``sbatch``: it runs each job script
that Snakemake writes as a separate background process and reports its id;
``status.sh`` reports the job's state from the exit status the job leaves, and
``cancel.sh`` stops a job as ``scancel`` would. So every rule runs the way it would on a
cluster, from its own job script, with only the files on disk in common.

The run is killed (SIGTERM to Snakemake, as a login node's session would end) once a few
jobs have finished: nothing half-written may remain under a final name, and a rerun
through the same executor must complete the workflow with the numbers of the
uninterrupted local run (``smoke_run``).

Snakemake 9.27 answers SIGTERM by finishing the running jobs, but its handler takes the
scheduler's lock (``JobScheduler.exit_gracefully``), a non-reentrant ``threading.Lock``
that the main thread, where Python runs signal handlers, also holds while it selects jobs.
A signal in that moment leaves Snakemake waiting for itself: one CI run hung there, its
log ending at "Select jobs to execute...", and the stacks dumped in a later one show the
main thread in ``exit_gracefully`` called from inside ``run_selector`` while the ILP
solver ran. So, as a session manager ends a process that
outlives its grace period, the test then dumps Snakemake's stacks into the log, kills it
(SIGKILL), cancels the jobs it had submitted and unlocks the directory: the rerun faces
the harder case, jobs killed mid-write and Snakemake's own records cut off.
"""

import math
import os
import re
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import numpy as np
import pytest

from restitution.io import read_dataset

from conftest import SNAKEFILE, is_timing, output_of, smoke_workdir, snakemake

pytestmark = pytest.mark.workflow

CLUSTER = Path(__file__).resolve().parent / "cluster"


def _executor_args():
    return ["--executor", "cluster-generic",
            "--cluster-generic-submit-cmd", str(CLUSTER / "submit.sh"),
            "--cluster-generic-status-cmd", str(CLUSTER / "status.sh"),
            "--cluster-generic-cancel-cmd", str(CLUSTER / "cancel.sh"),
            "--jobs", "6", "--latency-wait", "10", "--seconds-between-status-checks", "1",
            "--quiet"]  # fmt: skip


#: Snakemake's command line, with its stacks dumped to stderr on SIGUSR1.
_SNAKEMAKE_WITH_STACKS = (
    "import faulthandler, signal, sys; faulthandler.register(signal.SIGUSR1, all_threads=True);"
    " from snakemake.cli import main; sys.argv[0] = 'snakemake'; main()"
)
#: What Snakemake logs once its SIGTERM handler has run (the graceful shutdown has begun).
_SHUTTING_DOWN = "Will exit after finishing currently running jobs"


def _terminate(run, log, spool, workdir):
    """SIGTERM to Snakemake; if its handler has not run within a minute, stacks, SIGKILL,
    the submitted jobs cancelled and the directory unlocked. Returns whether it was forced."""
    run.send_signal(signal.SIGTERM)
    deadline = time.monotonic() + 60
    while run.poll() is None and _SHUTTING_DOWN not in log.read_text():
        if time.monotonic() > deadline:
            break
        time.sleep(0.5)
    if run.poll() is not None or _SHUTTING_DOWN in log.read_text():
        run.wait(timeout=600)  # the running jobs finish first
        return False
    run.send_signal(signal.SIGUSR1)
    time.sleep(2)
    run.kill()
    run.wait(timeout=60)
    submitted = re.findall(r"external jobid '(\d+)'", log.read_text())
    unfinished = [job for job in submitted if not (spool / f"{job}.status").exists()]
    subprocess.run([str(CLUSTER / "cancel.sh"), *unfinished], check=True)
    unlocked = snakemake("--unlock", workdir=workdir)
    assert unlocked.returncode == 0, output_of(unlocked)
    stacks = log.read_text().rpartition("Select jobs to execute...")[2]
    warnings.warn(f"Snakemake did not start its shutdown within 60 s of SIGTERM; killed:\n"
                  f"{stacks[-3000:]}", stacklevel=2)  # fmt: skip
    return True


#: Absolute tolerance of the finite-mode rods' collisions (rod_modes/samples): a contact
#: is accepted anywhere the gap is within CONTACT_TOLERANCE = 1e-12 and closing, so a
#: δ-collision at a closing speed ṙ is placed only to 1e-12/|ṙ|, and ε, after many of
#: them, some closing slowly, is set by the method to well below 1e-9 but not to 1e-12.
#: Two runs of one job were seen to differ by up to 8.4e-11 in 11 of 200 collisions
#: (N_mod = 16), while 189 agreed to the last digit.
ROD_COLLISION_ATOL = 1e-9


def _assert_equal_to_rounding(actual, desired, where):
    if np.issubdtype(np.asarray(actual).dtype, np.floating):
        # relative 1e-12, and absolute 1e-12 for differences of nearly equal numbers
        # (rod_modes/quiet's ε − γ carries the 6e-14 of ε at 0.008)
        atol = ROD_COLLISION_ATOL if "rod_modes/samples/" in where else 1e-12
        np.testing.assert_allclose(actual, desired, rtol=1e-12, atol=atol, err_msg=where)
    else:
        np.testing.assert_array_equal(actual, desired, err_msg=where)


@pytest.fixture(scope="module")
def cluster_run(tmp_path_factory):
    """(workdir, spool of the rerun, what the kill left, the rerun's process)."""
    workdir = smoke_workdir(tmp_path_factory.mktemp("cluster"))
    killed_spool, spool = workdir / "spool_killed", workdir / "spool"
    killed_spool.mkdir()
    spool.mkdir()
    results = workdir / "results" / "smoke"
    argv = [sys.executable, "-c", _SNAKEMAKE_WITH_STACKS, "-s", str(SNAKEFILE),
            "--directory", str(workdir), *_executor_args()]  # fmt: skip
    env = os.environ | {"RESTITUTION_CLUSTER_SPOOL": str(killed_spool)}
    log = workdir / "killed_run.log"
    with log.open("w") as stderr:
        run = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=stderr, text=True,
                               env=env)  # fmt: skip
        deadline = time.monotonic() + 600
        while len(list(results.rglob("*.nc"))) < 8 and run.poll() is None:
            assert time.monotonic() < deadline, "the cluster run wrote too little in 10 minutes"
            time.sleep(0.5)
        assert run.poll() is None, "the cluster run ended before it could be killed"
        forced = _terminate(run, log, killed_spool, workdir)
    time.sleep(2)  # let the cancelled jobs' processes end
    left = {"returncode": run.returncode, "stderr": log.read_text(), "forced": forced,
            "files": sorted(results.rglob("*.nc"))}  # fmt: skip
    rerun = snakemake(*_executor_args(), workdir=workdir,
                      env={"RESTITUTION_CLUSTER_SPOOL": str(spool)})  # fmt: skip
    return workdir, spool, left, rerun


def test_the_killed_run_left_nothing_half_written(cluster_run):
    _, _, left, _ = cluster_run
    assert left["returncode"] != 0, "a killed run must not report success"
    assert left["files"], "the kill came before any result"
    for path in left["files"]:
        read_dataset(path)  # every file under a final name is complete (atomic writes)


def test_every_job_of_the_rerun_ran_as_its_own_job_and_succeeded(cluster_run):
    workdir, spool, left, rerun = cluster_run
    assert rerun.returncode == 0, output_of(rerun) + left["stderr"]
    statuses = {p.stem: p.read_text().strip() for p in spool.glob("*.status")}
    # one submitted job per rule instance not finished before the kill, each a process of
    # its own that exited 0
    assert len(statuses) >= 50, len(statuses)
    assert set(statuses.values()) == {"0"}, statuses


def test_cluster_results_equal_the_local_run(cluster_run, smoke_run):
    workdir, _, left, rerun = cluster_run
    assert rerun.returncode == 0, output_of(rerun) + left["stderr"]
    local_dir, local = smoke_run
    assert local.returncode == 0, output_of(local)
    ours = sorted((workdir / "results" / "smoke").rglob("*.nc"))
    theirs = sorted((local_dir / "results" / "smoke").rglob("*.nc"))
    relative = [p.relative_to(workdir) for p in ours]
    assert relative == [p.relative_to(local_dir) for p in theirs]
    compared = 0
    for path in relative:
        if "benchmarks" in path.parts:
            continue  # timings by design
        a, b = read_dataset(workdir / path), read_dataset(local_dir / path)
        assert set(a.data_vars) == set(b.data_vars), path
        for name in a.data_vars:
            if is_timing(name, a[name]):
                continue
            # to rounding: a job's thread count under another executor may differ (numpy's
            # BLAS), and with it the order of a sum (6e-14 seen in rod_modes/quiet)
            _assert_equal_to_rounding(a[name].values, b[name].values, f"{path}:{name}")
            compared += 1
        for key, value in a.attrs.items():
            if isinstance(value, (int, float)) and not is_timing(key):
                other = b.attrs[key]
                assert math.isclose(value, other, rel_tol=1e-12) or (
                    math.isnan(value) and math.isnan(other)
                ), (path, key)
    assert compared > 100


def test_the_slurm_profile_is_current(tmp_path):
    """workflow/profiles/slurm is read by the installed Snakemake and SLURM executor plugin:
    a dry run of the smoke workflow through it plans every job (an option either no longer
    knows, or a resource a job asks for in a form the plugin refuses, stops it)."""
    workdir = smoke_workdir(tmp_path)
    profile = CLUSTER.parents[1] / "workflow" / "profiles" / "slurm"
    completed = snakemake("--profile", str(profile), "-n", workdir=workdir)
    assert completed.returncode == 0, output_of(completed)
    assert "sound_peaks_run" in completed.stdout and "total" in completed.stdout, output_of(
        completed
    )
