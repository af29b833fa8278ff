"""The rendered book, checked in a real browser (headless Chromium).

The book is rendered from the notebooks' stored outputs (the same outputs nbval checks in
this run) into a temporary folder with ``-W -n``, served on 127.0.0.1, and every chapter
is opened in headless Chromium.  A small script injected into each page records, after
load, the natural size of every image, the number of equations MathJax typeset (and failed to typeset),
and the error or stderr outputs of cells; the test reads it back from the dumped DOM.
Screenshots land in ``_build/screenshots/`` (build artefacts, not in git).

Without Chromium the test is skipped with the reason shown; under CI (``CI=true``),
where ``.ci/run`` installs Debian's ``chromium``, a missing browser is a failure.
"""
from __future__ import annotations

import functools
import http.server
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
from pathlib import Path

import pytest
import yaml

#: renders the whole book: not part of the fast tier (python -m pytest -m "not slow" tests)
pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[1]
BROWSER = shutil.which("chromium") or shutil.which("chromium-browser")
#: pages that must exist and pass (issue 6 names the intro, Table 1 and Fig. 9 pages)
REQUIRED = ["book/intro", "book/verification", "book/parameter_study"]

if BROWSER is None:
    if os.environ.get("CI") == "true":
        pytest.fail("CI=true but no chromium on PATH (.ci/run should have installed it)",
                    pytrace=False)
    pytest.skip("headless browser check skipped: no 'chromium' on PATH "
                "(apt-get install chromium to run it)", allow_module_level=True)

PROBE = b"""<script>
window.addEventListener('load', function () { setTimeout(function () {
  var imgs = Array.prototype.map.call(document.images, function (i) {
    return [i.getAttribute('src'), i.naturalWidth, i.naturalHeight]; });
  var out = {images: imgs,
             math: document.querySelectorAll('div.math, span.math').length,
             typeset: document.querySelectorAll('mjx-container').length,
             texerrors: document.querySelectorAll('mjx-merror').length,
             errors: document.querySelectorAll('.cell_output .traceback, .cell_output .stderr').length,
             title: document.title};
  var pre = document.createElement('pre'); pre.id = 'trackvib-probe';
  pre.textContent = JSON.stringify(out); document.body.appendChild(pre);
}, 1500); });
</script></body>"""


def _toc_files():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    files = [toc["root"]]
    for part in toc.get("parts", []):
        files += [c["file"] for c in part.get("chapters", [])]
    return files


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    """Render the book from the notebooks' stored outputs (no execution) and serve it on localhost."""
    out = tmp_path_factory.mktemp("book")
    config = yaml.safe_load((ROOT / "_config.yml").read_text())
    config["execute"]["execute_notebooks"] = "off"
    # read the chapters from the notebooks (their stored outputs) instead of the Markdown sources
    paired = [str(p.relative_to(ROOT)) for p in sorted((ROOT / "book").glob("*.ipynb"))]
    config["exclude_patterns"] = [e for e in config["exclude_patterns"] if e != "book/*.ipynb"] \
        + [p[:-len(".ipynb")] + ".md" for p in paired]
    # the config file moves to a temporary folder: local extension paths must not be relative
    config["sphinx"]["local_extensions"] = {name: str(ROOT / path) for name, path in
                                            config["sphinx"].get("local_extensions", {}).items()}
    cfg = out / "_config.yml"
    cfg.write_text(yaml.safe_dump(config))
    exe = Path(sys.executable).with_name("jupyter-book")
    res = subprocess.run([str(exe), "build", str(ROOT), "--path-output", str(out), "--config", str(cfg),
                          "-W", "-n", "--keep-going", "--all"], capture_output=True, text=True,
                         timeout=900)
    assert res.returncode == 0, "book build (stored outputs, -W -n) failed:\n" + res.stdout[-4000:] + res.stderr[-4000:]
    html = out / "_build" / "html"

    class Handler(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

        def do_GET(self):
            path = Path(self.translate_path(self.path.split("?")[0]))
            if path.suffix == ".html" and path.is_file():
                data = path.read_bytes().replace(b"</body>", PROBE)
                self.send_response(200)
                self.send_header("Content-Type", "text/html; charset=utf-8")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)
            else:
                super().do_GET()

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Handler, directory=str(html)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    yield f"http://127.0.0.1:{server.server_address[1]}", html
    server.shutdown()


def _chromium(*args):
    profile = tempfile.mkdtemp(prefix="trackvib-chromium-")
    try:
        return subprocess.run([BROWSER, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                               "--no-first-run", "--disable-background-networking",
                               "--disable-component-update", "--disable-sync", "--hide-scrollbars",
                               f"--user-data-dir={profile}", *args],
                              capture_output=True, text=True, timeout=180)
    finally:
        shutil.rmtree(profile, ignore_errors=True)


@pytest.mark.parametrize("page", _toc_files())
def test_page_in_browser(site, page):
    base, html = site
    if not (html / f"{page}.html").is_file():
        assert page not in REQUIRED, f"{page}.html was not built"
        pytest.fail(f"{page} is in _toc.yml but {page}.html was not built")
    url = f"{base}/{page}.html"
    res = _chromium("--virtual-time-budget=15000", "--dump-dom", url)
    m = re.search(r'<pre id="trackvib-probe">(.*?)</pre>', res.stdout, re.S)
    assert m, f"probe did not run in {url}: {res.stderr[-1000:]}"
    probe = json.loads(m.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    broken = [src for src, w, h in probe["images"] if not (w > 0 and h > 0)]
    assert not broken, f"images that did not load in {page}: {broken}"
    assert probe["errors"] == 0, f"{page} shows {probe['errors']} error/stderr cell outputs"
    source = (ROOT / f"{page}.ipynb")
    if source.is_file() and "$$" in source.read_text():
        assert probe["typeset"] > 0, f"{page} has display equations but MathJax typeset none"
    assert probe["texerrors"] == 0, f"{page}: MathJax could not typeset {probe['texerrors']} expressions"
    shots = ROOT / "_build" / "screenshots"
    shots.mkdir(parents=True, exist_ok=True)
    _chromium("--window-size=1280,2400", f"--screenshot={shots / (page.replace('/', '_') + '.png')}", url)
