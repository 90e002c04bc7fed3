"""The smoke workflow through Snakemake's generic cluster executor, every job its own job.

``tests/cluster/submit.sh`` stands in for a cluster's ``sbatch``: it runs each job script
that Snakemake writes as a separate background process and reports its id;
``tests/cluster/status.sh`` reports the job's state from the exit status the job leaves.
So every rule runs the way it would on a cluster, from its own job script, with only
the files on disk in common, and the results must equal those of the local run.
"""

import math
from pathlib import Path

import numpy as np
import pytest

from restitution.io import read_dataset

from conftest import is_timing, output_of, smoke_workdir, snakemake

pytestmark = pytest.mark.workflow

CLUSTER = Path(__file__).resolve().parent / "cluster"


def _assert_equal_to_rounding(actual, desired, where):
    if np.issubdtype(np.asarray(actual).dtype, np.floating):
        np.testing.assert_allclose(actual, desired, rtol=1e-12, atol=0, err_msg=where)
    else:
        np.testing.assert_array_equal(actual, desired, err_msg=where)


@pytest.fixture(scope="module")
def cluster_run(tmp_path_factory):
    workdir = smoke_workdir(tmp_path_factory.mktemp("cluster"))
    spool = workdir / "spool"
    spool.mkdir()
    completed = snakemake(
        "--executor", "cluster-generic",
        "--cluster-generic-submit-cmd", str(CLUSTER / "submit.sh"),
        "--cluster-generic-status-cmd", str(CLUSTER / "status.sh"),
        "--jobs", "2", "--latency-wait", "10", "--seconds-between-status-checks", "1",
        "--quiet",
        workdir=workdir, env={"RESTITUTION_CLUSTER_SPOOL": str(spool)},
    )  # fmt: skip
    return workdir, spool, completed


def test_every_job_ran_as_its_own_job_and_succeeded(cluster_run):
    workdir, spool, completed = cluster_run
    assert completed.returncode == 0, output_of(completed)
    statuses = {p.stem: p.read_text().strip() for p in spool.glob("*.status")}
    outputs = list((workdir / "results" / "smoke").rglob("*.nc"))
    # one submitted job per rule instance, each a process of its own that exited 0
    assert len(statuses) >= 20 and len(statuses) >= len(outputs) // 4, len(statuses)
    assert set(statuses.values()) == {"0"}, statuses


def test_cluster_results_equal_the_local_run(cluster_run, smoke_run):
    workdir, _, completed = cluster_run
    assert completed.returncode == 0, output_of(completed)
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
            # to rounding: a job's thread count may differ from the local run's, and with it
            # the order of a parallel sum (1e-13 seen in rod_modes/quiet)
            _assert_equal_to_rounding(a[name].values, b[name].values, f"{path}:{name}")
            compared += 1
        for key, value in a.attrs.items():
            if isinstance(value, (int, float)) and not is_timing(key):
                other = b.attrs[key]
                assert math.isclose(value, other, rel_tol=1e-12) or (
                    math.isnan(value) and math.isnan(other)
                ), (path, key)
    assert compared > 100
