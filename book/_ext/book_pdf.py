"""The whole book as one PDF, offline, from the notebooks' stored outputs.

    python book/_ext/book_pdf.py                 # -> _build/pdf/trackvib.pdf
    python book/_ext/book_pdf.py -o book.pdf

Route: Sphinx's ``singlehtml`` builder renders the book into one page (execution off, the
chapters read from the ``.ipynb`` files nbval checks, ``-W -n``, chapters numbered; the
equations and figures keep the book's numbers), headless Chromium opens it, MathJax (served
with the book) typesets every equation, and Chromium's ``Page.printToPDF`` prints it (A4,
one chapter per page break, page numbers in the footer).  Needs ``chromium`` on ``PATH``
(Debian's package; ``.ci/run`` installs it) and nothing online.
"""
from __future__ import annotations

import argparse
import json
import re
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import render  # noqa: E402

PDF = render.ROOT / "_build" / "pdf" / "trackvib.pdf"

#: print layout: no navigation, a page break before every chapter, code wrapped to the page
PRINT_CSS = r"""
@page { size: A4; }
.bd-header, .bd-sidebar-primary, .bd-sidebar-secondary, .header-article, .prev-next-area,
.bd-footer, .bd-footer-article, .bd-footer-content, footer, .headerlink, .toggle-button,
.theme-switch-button, .search-button, #pst-back-to-top, .sidebar-toggle, .dropdown-toggle,
.article-header-buttons { display: none !important; }
.bd-main .bd-content .bd-article-container { max-width: 100% !important; }
.bd-page-width { max-width: 100% !important; }
section:has(> h2 > .section-number) { break-before: page; }
pre, .highlight pre { white-space: pre-wrap !important; word-break: break-word; }
table { font-size: 80%; }
img { max-width: 100% !important; break-inside: avoid; }
h1, h2, h3 { break-after: avoid; }
/* no shadows in print (Chromium rasterises each as an image mask); the :not(#_) selector
   outranks the theme's own !important rules */
:not(#_) { box-shadow: none !important; text-shadow: none !important; }
"""

#: after MathJax's typeset: what the PDF test checks about the page
INSPECT = r"""(() => {
  const tex = /\\\(|\\\[|\\begin\{|\\frac|\$\$/g;
  const code = Array.from(document.querySelectorAll('pre')).map(p => p.textContent).join('\n');
  const count = (s) => (s.match(tex) || []).length;
  return {math: document.querySelectorAll('div.math, span.math').length,
          typeset: document.querySelectorAll('mjx-container').length,
          texerrors: document.querySelectorAll('mjx-merror').length,
          assistive: document.querySelectorAll('mjx-assistive-mml').length,
          tex_in_code: count(code),
          images: Array.from(document.images).filter(i => !(i.naturalWidth > 0)).map(i => i.src),
          figures: document.querySelectorAll('.bd-article img').length,
          chapters: Array.from(document.querySelectorAll('h1, h2')).filter(h => h.querySelector('.section-number'))
                    .map(h => h.textContent.replace('#', '').trim())};
})()"""


#: the MathJax configuration Sphinx writes into the page
MATHJAX_CONFIG = re.compile(r"window\.MathJax = (\{.*?\})</script>", re.S)


def print_page(page: str) -> str:
    """The single page as printed: MathJax without the hidden MathML copy of every equation.

    MathJax adds, for screen readers, an invisible MathML copy beside each typeset equation
    (its assistive-MathML extension).  A printed page has no screen reader; without the copies
    the page has a fifth fewer elements and prints in about three quarters of the time.  The
    HTML book keeps them."""
    match = MATHJAX_CONFIG.search(page)
    if match is None:
        raise AssertionError("book_pdf: the page has no 'window.MathJax = {...}' configuration")
    config = json.loads(match.group(1))
    options = config.setdefault("options", {})
    options["enableAssistiveMml"] = False
    options.setdefault("menuOptions", {}).setdefault("settings", {})["assistiveMml"] = False
    return page[:match.start(1)] + json.dumps(config) + page[match.end(1):]


def build_pdf(path: Path = PDF) -> dict:
    """Build the PDF at ``path``; return what the page showed before printing (numbers of
    equations and typeset equations, TeX errors, TeX markers inside code, broken images,
    the number of images, the numbered chapter headings)."""
    html = render.build("singlehtml")
    # the single page is written as <root doc>.html (book/intro.html) with links relative to the
    # output folder (_static/, _images/): served from there, a copy at the top resolves them
    page = html / "_book_pdf.html"
    page.write_text(print_page((html / (render.toc_files()[0] + ".html")).read_text()))
    server = render.Server(html)
    browser = render.Chromium()
    try:
        tab = browser.open(f"{server.base}/{page.relative_to(html).as_posix()}", timeout=300)
        browser.evaluate(tab, render.PROBE, timeout=600)  # images loaded, MathJax done
        style = "var s = document.createElement('style'); s.textContent = %r; document.head.appendChild(s);"
        browser.evaluate(tab, style % PRINT_CSS)
        info = browser.evaluate(tab, INSPECT)
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        browser.pdf(tab, path, timeout=600)
        browser.close_tab(tab)
    finally:
        browser.close()
        server.close()
    return info


def main(argv=None) -> int:
    """Command line (see the module docstring)."""
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("-o", "--output", type=Path, default=PDF, help=f"default: {PDF.relative_to(render.ROOT)}")
    args = ap.parse_args(argv)
    if render.BROWSER is None:
        print("book_pdf: no 'chromium' on PATH (apt-get install chromium)", file=sys.stderr)
        return 2
    try:
        info = build_pdf(args.output)
    except AssertionError as exc:
        print(f"book_pdf: {exc}", file=sys.stderr)
        return 1
    print(f"{args.output}: {len(info['chapters'])} chapters, {info['typeset']} of {info['math']} equations typeset")
    return 0


if __name__ == "__main__":
    sys.exit(main())
