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


def test_docstrings_hold_no_control_characters():
    """A TeX macro in a non-raw docstring (``"\\bar k"``) turns into a control character (here a
    backspace) that MathJax cannot typeset in the API reference; ruff does not flag it, as ``\\b``
    is a valid escape."""
    import ast
    from pathlib import Path

    bad = []
    for path in sorted((Path(__file__).resolve().parents[1] / "trackvib").rglob("*.py")):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
                doc = ast.get_docstring(node, clean=False) or ""
                ctrl = sorted({repr(c) for c in doc if ord(c) < 32 and c not in "\n\t"})
                if ctrl:
                    bad.append(f"{path.name}:{getattr(node, 'lineno', 1)} {ctrl}")
    assert not bad, f"docstrings with control characters (make them raw strings r\"\"\"...\"\"\"): {bad}"
