"""Lint: ``ruff check trackvib tests`` with the rules of ``[tool.ruff]`` in pyproject.toml
(pyflakes, pycodestyle errors and warnings, bugbear, docstrings on the public API)."""
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _ruff():
    exe = Path(sys.executable).with_name("ruff")
    if exe.is_file():
        return [str(exe)]
    if shutil.which("ruff"):
        return [shutil.which("ruff")]
    pytest.skip("ruff is not installed (python -m pip install -r environment.txt installs it)")


def test_ruff_finds_nothing():
    res = subprocess.run(_ruff() + ["check", "--no-cache", "--output-format", "concise", "trackvib", "tests"],
                         cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stdout + res.stderr


def test_ruff_config_is_active():
    """The configuration is read (a finding the rules must report is reported)."""
    bad = "import os\n"                                   # F401: unused import
    res = subprocess.run(_ruff() + ["check", "--no-cache", "--stdin-filename", "trackvib/probe.py", "-"],
                         cwd=ROOT, input=bad, capture_output=True, text=True, timeout=60)
    assert res.returncode == 1 and "F401" in res.stdout and "D100" in res.stdout
