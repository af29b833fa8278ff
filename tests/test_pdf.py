"""The PDF of the whole book (``python book/_ext/book_pdf.py``), built from the stored outputs
under ``_build/pdf/`` and read back with poppler's ``pdftotext`` and ``pdfimages``.

Checked: every document of ``_toc.yml`` is in it by its title, the chapters are numbered
1, 2, ... in the toc's order, every equation was typeset by MathJax before printing and no raw
TeX shows in the text outside code, the figures are in it, and so is the bibliography.

Without ``chromium`` or poppler's tools the test is skipped with the reason shown; under CI
(``CI=true``), where ``.ci/run`` installs both, a missing tool is a failure.
"""
from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import book_pdf  # noqa: E402
import render  # noqa: E402

pytestmark = pytest.mark.slow

missing = [tool for tool, path in [("chromium", render.BROWSER), ("pdftotext", shutil.which("pdftotext")),
                                   ("pdfimages", shutil.which("pdfimages"))] if path is None]
if missing:
    reason = f"PDF check skipped: {', '.join(missing)} not on PATH (apt-get install chromium poppler-utils)"
    if os.environ.get("CI") == "true":
        pytest.fail(f"CI=true but {reason}", pytrace=False)
    pytest.skip(reason, allow_module_level=True)

#: TeX that MathJax removes when it typesets (delimiters, environments, common commands)
RAW_TEX = re.compile(r"\\\(|\\\[|\\begin\{|\\frac|\$\$")


def _title(doc: str) -> str:
    for line in (ROOT / f"{doc}.md").read_text().splitlines():
        if line.startswith("# "):
            return line[2:].strip()
    raise AssertionError(f"{doc}.md has no title")


def _flat(text: str) -> str:
    """Whitespace collapsed, typographic quotes and dashes made plain (pdftotext keeps them)."""
    text = text.replace("\u2019", "'").replace("\u2018", "'").replace("\u2013", "-").replace("\u2014", "-")
    return " ".join(text.split())


@pytest.fixture(scope="module")
def pdf():
    path = ROOT / "_build" / "pdf" / "trackvib.pdf"
    info = book_pdf.build_pdf(path)
    text = subprocess.run(["pdftotext", "-enc", "UTF-8", str(path), "-"], capture_output=True, text=True,
                          check=True).stdout
    images = subprocess.run(["pdfimages", "-list", str(path)], capture_output=True, text=True,
                            check=True).stdout.splitlines()[2:]
    return info, text, images


def test_every_document_is_in_it(pdf):
    info, text, _ = pdf
    flat = _flat(text)
    absent = [doc for doc in render.toc_files() if _flat(re.sub(r"[`*$\\]", "", _title(doc))) not in flat]
    assert not absent, f"documents whose title is not in the PDF: {absent}"


def test_chapters_numbered_in_toc_order(pdf):
    info, text, _ = pdf
    numbered = [d for d in render.toc_files()[1:] if not d.startswith(("book/api/", "book/bibliography",
                                                                       "book/concordance"))]
    expected = [f"{i}. {_flat(_title(d))}" for i, d in enumerate(numbered, start=1)]
    assert [_flat(c) for c in info["chapters"]] == expected
    flat = _flat(text)
    assert all(e in flat for e in expected), [e for e in expected if e not in flat]


def test_equations_typeset(pdf):
    info, text, _ = pdf
    assert info["math"] > 100 and info["typeset"] >= info["math"], \
        f"MathJax typeset {info['typeset']} of {info['math']} equations before printing"
    assert info["texerrors"] == 0, f"MathJax could not typeset {info['texerrors']} expressions"
    # printed without the hidden MathML copy of each equation (book_pdf.print_page)
    assert info["assistive"] == 0, f"{info['assistive']} hidden MathML copies on the printed page"
    raw = len(RAW_TEX.findall(text))
    assert raw <= info["tex_in_code"], \
        f"{raw} raw TeX markers in the PDF's text, only {info['tex_in_code']} of them in code"


def test_figures_and_bibliography(pdf):
    info, text, images = pdf
    assert not info["images"], f"images that did not load: {info['images']}"
    assert info["figures"] > 10 and len(images) >= info["figures"], \
        f"{len(images)} images in the PDF for {info['figures']} on the page"
    bib = _flat(text).split("Bibliography")[-1]
    assert "Andersen" in bib and "Nielsen" in bib, "the bibliography does not list the paper"
