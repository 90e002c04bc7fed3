"""Shared fixtures: the smoke run of the workflow, made once per test session.

The workflow tests (``tests/test_workflow.py``, ``test_report.py``, ``test_cluster.py``)
read the same smoke run, so it is a session fixture here rather than one per module.
Each run happens in a temporary working directory (``--directory``), so the repository's
own ``results/`` and ``.snakemake/`` are never touched.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SNAKEFILE = REPO / "workflow" / "Snakefile"
SMOKE_CONFIG = REPO / ".test" / "config" / "config.yaml"


def snakemake(*args, workdir, snakefile=SNAKEFILE, timeout=3600, env=None):
    """Run Snakemake in a subprocess with the repository's Snakefile; ``env`` adds to the
    environment."""
    argv = [sys.executable, "-m", "snakemake", "-s", str(snakefile), "--directory",
            str(workdir), *args]  # fmt: skip
    environment = None if env is None else os.environ | env
    return subprocess.run(argv, capture_output=True, text=True, timeout=timeout, check=False,
                          env=environment)  # fmt: skip


#: Units of measured times and rates: they differ between any two runs of the same job.
TIMING_UNITS = ("s", "1/s", "ns", "µs")


def is_timing(name, variable=None):
    """Whether a result (a data variable, or an attribute by name) is a measured time or
    rate, or derived from one (a cost), rather than a number the computation determines."""
    units = "" if variable is None else str(variable.attrs.get("units", ""))
    # "evaluations": the contact search's work count. Its certified steps branch on
    # rounding-level differences, so it differed between two runs of one job (82 of 200
    # collisions, by up to 8 %) while their ε agreed to rounding.
    words = ("wall", "time_s", "per_second", "cost", "seconds", "evaluations")
    return units in TIMING_UNITS or any(word in name for word in words)


def output_of(completed):
    return f"--- stdout ---\n{completed.stdout}\n--- stderr ---\n{completed.stderr}"


def smoke_workdir(path):
    """A working directory laid out like .test/: config/config.yaml is the smoke config,
    so that ``--directory`` alone selects it, as ``snakemake --directory .test`` does."""
    (path / "config").mkdir(parents=True, exist_ok=True)
    shutil.copy(SMOKE_CONFIG, path / "config" / "config.yaml")
    return path


@pytest.fixture(scope="session")
def smoke_run(tmp_path_factory):
    workdir = smoke_workdir(tmp_path_factory.mktemp("smoke"))
    completed = snakemake("--cores", "2", "--quiet", workdir=workdir)
    return workdir, completed
