"""The project's one linter configuration (ruff, 99 columns) and mypy on the library."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _run(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", *args], cwd=ROOT, capture_output=True,
                          text=True, timeout=600, check=False)


def test_ruff_is_clean():
    res = _run("ruff", "check", "airship_dt_control", "airship_sim", "test", "bench")
    assert res.returncode == 0, res.stdout + res.stderr


def test_mypy_is_clean():
    res = _run("mypy")
    assert res.returncode == 0, res.stdout + res.stderr
