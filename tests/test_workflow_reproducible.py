"""Running a rule twice with the same config and seed gives identical numbers."""

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from restitution.io import read_dataset

REPO = Path(__file__).resolve().parents[1]
pytestmark = pytest.mark.workflow


def _run(workdir, *extra):
    (workdir / "config").mkdir(exist_ok=True)
    shutil.copy(REPO / ".test" / "config" / "config.yaml", workdir / "config" / "config.yaml")
    # The target goes first: --quiet and --forcerun take optional/multiple values.
    cmd = [sys.executable, "-m", "snakemake", "results/smoke/pbeta/mc_4-5.nc",
           "-s", str(REPO / "workflow" / "Snakefile"), "--directory", str(workdir),
           "--cores", "2", "--quiet", "all", *extra]  # fmt: skip
    subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=600)


def test_rule_twice_identical(tmp_path):
    target = tmp_path / "results/smoke/pbeta/mc_4-5.nc"
    _run(tmp_path)
    first = read_dataset(target)
    written = target.stat().st_mtime_ns
    _run(tmp_path, "--forcerun", "pbeta_mc")
    assert target.stat().st_mtime_ns != written  # the rule really ran again
    second = read_dataset(target)
    assert first.attrs["seed"] == second.attrs["seed"]
    for name in first.data_vars:
        np.testing.assert_array_equal(first[name].values, second[name].values, err_msg=name)
    assert first.mean_epsilon.notnull().all()
