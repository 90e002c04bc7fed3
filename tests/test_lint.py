"""The code passes ruff's lint rules and its formatter (configured in pyproject.toml)."""

import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def _ruff(*args):
    return subprocess.run([sys.executable, "-m", "ruff", *args], cwd=REPO, capture_output=True,
                          text=True, timeout=300, check=False)  # fmt: skip


def test_ruff_check():
    completed = _ruff("check", ".")
    assert completed.returncode == 0, completed.stdout + completed.stderr


def test_ruff_format():
    completed = _ruff("format", "--check", ".")
    assert completed.returncode == 0, completed.stdout + completed.stderr
