"""The package's structure: short modules, no import cycle, imports only downwards through
the layers.

The import graph is built from the source (AST), with every ``import`` statement wherever
it stands -- inside functions too, so a function-level import cannot hide a cycle.
"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "trackvib"
ROOT_DIR = Path(__file__).resolve().parents[1]

#: longest module [lines] (one concept per module; the brief's "< ~400 lines")
MAX_LINES = 400

#: how :func:`layer_of` names the root package (its ``__init__``)
ROOT = "<root>"

#: the layer order: a module may import modules of its own layer or below, never above.
#: The root package ``trackvib`` (its ``__init__``, a facade that re-exports the model's
#: basic names) is the top layer: no module imports it.
LAYERS = [
    ("foundations", ["version", "choices", "errors", "validators", "linalg", "quadrature", "params",
                     "presets", "paper", "cache_entry", "cache", "progress", "store", "sweep",
                     "gluing", "fingerprint", "memo"]),
    ("closed-form model", ["dispersion", "fastroots", "green", "quasistatic", "derivation"]),
    ("perturbation method", ["field", "frf", "spectra", "covariance", "study", "volterra", "second_order",
                             "validity",
                             # split2
                             "green_operator", "pointloads", "frequency_integral", "ou_sampler"]),
    ("finite elements", ["fem"]),
    ("P-SAM and Monte Carlo", ["psam", "montecarlo", "opensees_beam", "opensees", "crosscheck", "crosscheck_store",
                              "sensitivity", "readings", "domain_doubling"]),
    ("transition zones", ["transition"]),
    ("shared results and report", ["results", "report", "plots"]),
    ("command line", ["cli_errors", "cli_options", "cli_montecarlo", "cli_transition", "cli_store",
                      "cli", "__main__"]),
    ("root package", [ROOT]),
]


def module_name(path: Path) -> str:
    rel = path.relative_to(PACKAGE.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _resolve(mod: str, is_package: bool, node: ast.ImportFrom) -> str:
    if node.level == 0:
        return node.module or ""
    base = mod.split(".") if is_package else mod.split(".")[:-1]
    base = base[:len(base) - (node.level - 1)]
    return ".".join(base + ([node.module] if node.module else []))


def import_graph(mods: dict[str, Path] | None = None) -> dict[str, set[str]]:
    """``{module: {trackvib modules it imports}}`` from every import statement."""
    mods = modules() if mods is None else mods
    graph = {}
    for mod, path in mods.items():
        is_package = path.name == "__init__.py"
        out = set()
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                target = _resolve(mod, is_package, node)
                # "from pkg import sub" imports the submodule pkg.sub
                targets = [f"{target}.{a.name}" if f"{target}.{a.name}" in mods else target
                           for a in node.names]
            else:
                continue
            for t in targets:
                while t and t not in mods:          # "import a.b.c" of a name: its module
                    t = t.rpartition(".")[0]
                if t and t != mod:
                    out.add(t)
        graph[mod] = out
    return graph


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of ``graph`` as a list of nodes (first == last), or None."""
    state, stack = {}, []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m):] + [m]
            if m not in state:
                c = visit(m)
                if c:
                    return c
        state[n] = 2
        stack.pop()
        return None

    for n in sorted(graph):
        if n not in state:
            c = visit(n)
            if c:
                return c
    return None


def layer_of(mod: str) -> int:
    parts = mod.split(".")
    top = parts[1] if len(parts) > 1 else ROOT
    for i, (_, names) in enumerate(LAYERS):
        if top in names:
            return i
    raise KeyError(mod)


def layer_violations(graph: dict[str, set[str]]) -> list[str]:
    bad = []
    for mod, deps in graph.items():
        lm = layer_of(mod)
        for d in deps:
            ld = layer_of(d)
            if ld > lm:
                bad.append(f"{mod} ({LAYERS[lm][0]}) imports {d} ({LAYERS[ld][0]})")
    return sorted(bad)


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


#: a dotted name that ends in a private attribute of a trackvib module, as a string
#: (``monkeypatch.setattr("trackvib.x._y", ...)``)
_PRIVATE_PATH = re.compile(r"^trackvib(\.\w+)*\._[A-Za-z0-9]\w*$")


def chapter_code(text: str) -> str:
    """The Python of a MyST chapter's code cells, every other line blank (so line numbers
    are the chapter's): without the cells' options (a ``---`` block or ``:key:`` lines) and
    IPython magics (``%``, ``!``)."""
    out, state = [], "prose"
    for line in text.splitlines():
        keep = False
        if state == "prose":
            if line.startswith("```{code-cell}"):
                state = "options"
        elif line.startswith("```"):
            state = "prose"
        elif state == "options" and line == "---":
            state = "yaml"
        elif state == "yaml":
            state = "options" if line == "---" else "yaml"
        elif state == "options" and line.startswith(":"):
            pass
        else:
            state = "code"
            keep = not line.lstrip().startswith(("%", "!"))
        out.append(line if keep else "")
    return "\n".join(out) + "\n"


def private_uses(mod: str, path: Path, package: dict[str, Path] | None = None,
                 source: str | None = None) -> list[str]:
    """Every place where the file ``path`` (module ``mod``; a test is ``tests.<name>``) uses
    a private name (``_x``, not a dunder) of *another* trackvib module: ``from m import _x``,
    ``m._x`` on a name bound to a trackvib module, ``setattr(m, "_x", ...)`` and
    ``getattr(m, "_x")`` (so ``monkeypatch.setattr`` too) and ``"trackvib.m._x"``.
    ``source``: the code, when it is not the file's text (a chapter's code cells)."""
    package = modules() if package is None else package
    tree = ast.parse(path.read_text() if source is None else source)
    is_package = path.name == "__init__.py"
    bound: dict[str, str] = {}                        # local name -> trackvib module
    bad = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                if a.name == "trackvib" or a.name.startswith("trackvib."):
                    if a.asname:
                        bound[a.asname] = a.name
                    else:
                        bound["trackvib"] = "trackvib"
        elif isinstance(node, ast.ImportFrom):
            if node.level and not mod.startswith("trackvib"):
                continue                              # a test's own relative import
            src = _resolve(mod, is_package, node)
            if not (src == "trackvib" or src.startswith("trackvib.")):
                continue
            for a in node.names:
                if _private(a.name) and src != mod:
                    bad.append(f"{path.name}:{node.lineno}: from {src} import {a.name}")
                elif f"{src}.{a.name}" in package:
                    bound[a.asname or a.name] = f"{src}.{a.name}"

    def target(expr) -> str | None:                   # the trackvib module an expression is
        if isinstance(expr, ast.Name):
            return bound.get(expr.id)
        if isinstance(expr, ast.Attribute):
            base = target(expr.value)
            if base is not None and f"{base}.{expr.attr}" in package:
                return f"{base}.{expr.attr}"
        return None

    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and _private(node.attr):
            owner = target(node.value)
            if owner is not None and owner != mod:
                bad.append(f"{path.name}:{node.lineno}: {owner}.{node.attr}")
        elif (isinstance(node, ast.Call) and len(node.args) >= 2
              and getattr(node.func, "attr", getattr(node.func, "id", None)) in ("setattr", "getattr")
              and isinstance(node.args[1], ast.Constant) and isinstance(node.args[1].value, str)
              and _private(node.args[1].value)):
            owner = target(node.args[0])
            if owner is not None and owner != mod:
                bad.append(f"{path.name}:{node.lineno}: {owner}.{node.args[1].value}")
        elif (isinstance(node, ast.Constant) and isinstance(node.value, str)
              and _PRIVATE_PATH.match(node.value)):
            bad.append(f"{path.name}:{node.lineno}: {node.value!r}")
    return bad


# ----------------------------------------------------------------------------- the checks
def test_no_module_is_long():
    long = {m: n for m, p in modules().items() if (n := len(p.read_text().splitlines())) > MAX_LINES}
    assert not long, f"modules over {MAX_LINES} lines (split them by concept): {long}"


def test_every_module_has_a_layer():
    for mod in modules():
        layer_of(mod)                                # KeyError names a module without a layer


def test_no_import_cycle():
    cycle = find_cycle(import_graph())
    assert cycle is None, "import cycle: " + " -> ".join(cycle)


def test_layer_order():
    bad = layer_violations(import_graph())
    assert not bad, "imports against the layer order:\n" + "\n".join(bad)


def test_no_private_name_is_used_across_modules():
    """A module's private names (``_x``) are its own: no other module and no test imports or
    patches one (a test exercises the public API, or the helper becomes public)."""
    package = modules()
    files = dict(package)
    for folder in ("tests", "benchmarks", "book/_ext"):
        files.update({f"{folder}.{p.stem}": p for p in sorted((ROOT_DIR / folder).glob("*.py"))})
    bad = [b for mod, path in files.items() for b in private_uses(mod, path, package)]
    for md in sorted((ROOT_DIR / "book").glob("*.md")):          # the chapters' code cells
        bad += private_uses(f"book.{md.stem}", md, package, source=chapter_code(md.read_text()))
    assert not bad, "private names used outside their module:\n" + "\n".join(bad)


# ------------------------------------------------- the checks can fail (synthetic inputs)
def test_cycle_check_finds_a_cycle():
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    # the real graph with one edge added back the way Track.vcr once went
    g = import_graph()
    g["trackvib.params"] = g["trackvib.params"] | {"trackvib.quasistatic"}
    assert find_cycle(g) is not None


def test_function_level_import_counts(tmp_path):
    pkg = tmp_path / "trackvib"
    pkg.mkdir()
    (pkg / "__init__.py").write_text("")
    (pkg / "params.py").write_text("def vcr():\n    from .quasistatic import critical_velocity\n")
    (pkg / "quasistatic.py").write_text("from .params import vcr\n")
    mods = {f"trackvib.{p.stem}" if p.stem != "__init__" else "trackvib": p
            for p in pkg.glob("*.py")}
    g = import_graph(mods)
    assert g["trackvib.params"] == {"trackvib.quasistatic"}
    assert find_cycle(g) is not None
    assert layer_violations(g) == [
        "trackvib.params (foundations) imports trackvib.quasistatic (closed-form model)"]


@pytest.mark.parametrize("src, expected", [
    ("from .fem.assembly import assemble", {"trackvib.fem.assembly"}),
    ("from . import montecarlo as mc", {"trackvib.montecarlo"}),
    ("import trackvib.fem.newmark", {"trackvib.fem.newmark"}),
    ("from .fem import newmark", {"trackvib.fem.newmark"}),
])
def test_graph_resolves_import_forms(tmp_path, src, expected):
    mods = modules()
    fake = tmp_path / "probe.py"
    fake.write_text(src + "\n")
    mods = dict(mods, **{"trackvib.probe": fake})
    assert import_graph(mods)["trackvib.probe"] == expected


def test_importing_the_root_package_breaks_the_layers():
    """The root package is the top layer: a module that imports it for ``__version__``
    (as the cache once did) is reported."""
    g = import_graph()
    g["trackvib.cache"] = g["trackvib.cache"] | {"trackvib"}
    assert "trackvib.cache (foundations) imports trackvib (root package)" in layer_violations(g)


def test_version_is_written_once():
    """pyproject.toml reads the version from trackvib/version.py; the installed metadata agrees."""
    import importlib.metadata
    import tomllib

    import trackvib
    project = tomllib.loads((PACKAGE.parent / "pyproject.toml").read_text())["project"]
    assert "version" not in project and "version" in project["dynamic"]
    assert importlib.metadata.version("trackvib") == trackvib.__version__


@pytest.mark.parametrize("src", [
    "from trackvib.cache import _code",
    "from trackvib import cache\ncache._code('x = 1')",
    "import trackvib.cache as c\nc._PACKAGE",
    "import trackvib\ntrackvib.fem.newmark._x",
    "from trackvib import cache\ndef test(monkeypatch):\n    monkeypatch.setattr(cache, '_PACKAGE', 1)",
    "def test(monkeypatch):\n    monkeypatch.setattr('trackvib.cache._PACKAGE', 1)",
])
def test_private_uses_are_found(tmp_path, src):
    probe = tmp_path / "test_probe.py"
    probe.write_text(src + "\n")
    assert len(private_uses("tests.test_probe", probe)) == 1
    # ... and in the package, from another module (a relative import counts too)
    rel = tmp_path / "probe.py"
    rel.write_text("from .cache import _code\nfrom . import cache\ncache.__name__, cache.ENTRY\n")
    assert private_uses("trackvib.probe", rel) == ["probe.py:1: from trackvib.cache import _code"]


def test_private_uses_are_found_in_a_chapter(tmp_path):
    md = tmp_path / "chapter.md"
    md.write_text("# A chapter\n\n```{code-cell} ipython3\n:tags: [remove-cell]\n:mystnb:\n"
                  ":  figure:\n:    caption: 'a\n:      b'\n%matplotlib inline\n"
                  "from trackvib import cache\n```\n\nProse.\n\n```{code-cell} ipython3\n"
                  "---\ntags: [hide-input]\n---\nv = cache._PACKAGE\n```\n")
    code = chapter_code(md.read_text())
    assert private_uses("book.chapter", md, source=code) == ["chapter.md:19: trackvib.cache._PACKAGE"]
    assert "caption" not in code and "matplotlib" not in code and "Prose" not in code
