"""The fixed-frame cross-check: the extrapolation formula, the stored OpenSees results
(book/data/opensees_cases.json) against a fresh run, and the book's side against them."""
import pytest

import subprocess
import sys

from trackvib import crosscheck as cc, opensees, store
from trackvib.crosscheck_store import load
from trackvib.errors import EngineUnavailable, ParameterError


def _engine_missing():
    """Why the OpenSees engine cannot be used here (None when it can)."""
    try:
        opensees.require()
    except EngineUnavailable as exc:
        return str(exc)
    return None


DATA = load() if store.path("opensees").is_file() else None
ENGINE_MISSING = _engine_missing()
needs_data = pytest.mark.skipif(DATA is None, reason="no stored results: run "
                                "'python -m trackvib store opensees'")
needs_opensees = pytest.mark.skipif(ENGINE_MISSING is not None, reason=str(ENGINE_MISSING))

#: run in a fresh interpreter where openseespy's compiled part fails to load, as it does on a
#: machine without libblas3 (openseespy then raises a bare RuntimeError)
WITHOUT_BLAS = """
import sys
class NoBlas:
    def find_spec(self, name, path=None, target=None):
        if name.startswith("openseespylinux") or name.startswith("openseespywin") \\
                or name.startswith("openseespymac"):
            raise ImportError("libblas.so.3: cannot open shared object file: No such file")
sys.meta_path.insert(0, NoBlas())
for name in [m for m in sys.modules if m.startswith("openseespy")]:
    del sys.modules[name]
from trackvib import opensees
from trackvib.errors import EngineUnavailable
from trackvib.cli import main
assert not opensees.available()
try:
    opensees.require()
except EngineUnavailable as exc:
    print("require:", exc)
print("status:", main(["store", "opensees", "--out", sys.argv[1]]))
"""


def test_an_engine_that_does_not_load_is_engine_unavailable(tmp_path):
    """Without the system BLAS the module still imports; using the engine raises
    EngineUnavailable naming the cause, and ``store opensees`` exits with its status 5."""
    out = tmp_path / "never.json"
    res = subprocess.run([sys.executable, "-c", WITHOUT_BLAS, str(out)], capture_output=True,
                         text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert "require: openseespy does not import" in res.stdout and "libblas.so.3" in res.stdout
    assert "install" in res.stdout and "status: 5" in res.stdout and not out.exists()
    assert res.stderr.count("\n") == 1 and "engine unavailable" in res.stderr


#: imports what reads the stored OpenSees results, then uses the engine (argv[1] == "use")
LAZY = """
import sys
from trackvib import crosscheck, crosscheck_store, opensees  # noqa: F401
from trackvib.transition import witness  # noqa: F401
print("imported:", any(m.startswith("openseespy") for m in sys.modules))
if sys.argv[1] == "use":
    print("available:", opensees.available(), opensees.ops is not None, opensees.IMPORT_ERROR == "")
"""


def test_the_engine_is_imported_on_first_use_only():
    """openseespy writes a line to stderr when the process exits: a process that only reads
    the stored results never imports it (and stays silent); the first use imports it."""
    res = subprocess.run([sys.executable, "-c", LAZY, "read"], capture_output=True, text=True,
                         timeout=120)
    assert res.returncode == 0, res.stderr
    assert res.stdout.split() == ["imported:", "False"] and res.stderr == ""
    if ENGINE_MISSING is None:
        res = subprocess.run([sys.executable, "-c", LAZY, "use"], capture_output=True, text=True,
                             timeout=120)
        assert res.returncode == 0, res.stderr
        assert res.stdout.split() == ["imported:", "False", "available:", "True", "True", "True"]


def test_extrapolate_recovers_the_limit_of_a_power_law():
    # E = U + a dx^p + b dt^q exactly: the three-run formula returns U (independent of a, b)
    U, a, b, dx, dt = -2.1e-3, 3.0e-2, -7.0e1, 0.5, 4e-3
    for p, q in ((2, 2), (3, 2), (4, 1)):
        def E(h, k, p=p, q=q):
            return {key: U + a * h ** p + b * k ** q for key in cc.QUANTITIES}
        out = cc.extrapolate(E(dx, dt), E(dx, dt / 2), E(dx / 2, dt / 2),
                             {k: (p, q) for k in cc.QUANTITIES})
        for key in cc.QUANTITIES:
            assert out[key] == pytest.approx(U, rel=1e-12, abs=1e-15)
            assert out[key + "_dx_correction"] == pytest.approx(-a * (dx / 2) ** p, rel=1e-9)


def test_an_unmeasured_order_is_not_extrapolated():
    # p = None: the fine run keeps its dx error (no Richardson in dx) and the last dx
    # difference is reported as the bound of what is left; dt is still extrapolated
    U, a, b, dx, dt, q = 1.0, 0.3, -2.0, 0.5, 0.1, 2

    def E(h, k):
        return {key: U + a * h ** 5 + b * k ** q for key in cc.QUANTITIES}
    runs = E(dx, dt), E(dx, dt / 2), E(dx / 2, dt / 2)
    out = cc.extrapolate(*runs, {k: (None, q) for k in cc.QUANTITIES})
    for key in cc.QUANTITIES:
        assert out[key] == pytest.approx(U + a * (dx / 2) ** 5, rel=1e-12)
        assert out[key + "_dx_correction"] == 0.0
        assert out[key + "_unresolved"] == pytest.approx(a * dx ** 5 * (1 - 2.0 ** -5))
        assert out[key + "_unresolved"] >= abs(runs[2][key] - U - b * (dt / 2) ** q)
    both = cc.extrapolate(*runs, {k: (5, q) for k in cc.QUANTITIES})
    assert all(both[key + "_unresolved"] == 0.0 for key in cc.QUANTITIES)


def test_an_order_counts_when_two_observed_orders_confirm_it():
    # the rule of measured_orders: the last two observed orders within ORDER_TOLERANCE
    # (a quarter) of the same integer
    def study(dx, dt):
        return {"dx_order": {k: dx for k in cc.QUANTITIES}, "dx_shear_order": {},
                "dt_order": {k: dt for k in cc.QUANTITIES}}
    assert cc.measured_orders(study([3.1, 2.9], [2.5, 1.9, 2.04]))["mean"] == (3, 2)
    assert cc.measured_orders(study([2.99, 2.66], [1.97, 2.02]))["mean"] == (None, 2)
    assert cc.measured_orders(study([4.91, 3.48], [2.3, 1.9]))["mean"] == (None, None)
    assert cc.measured_orders(study([4.91], [float("nan"), 2.0]))["mean"] == (None, None)


def test_setup_is_validated():
    with pytest.raises(ParameterError, match="elements_per_wavelength"):
        opensees.FixedFrameSetup(elements_per_wavelength=2)
    with pytest.raises(ParameterError, match="periods"):
        opensees.FixedFrameSetup(periods=1)


@needs_opensees
def test_shear_damping_is_refused():
    with pytest.raises(ParameterError, match="beta"):
        opensees.run(cc.case_track(cc.SHEAR_G).replace(beta=0.1), 25.0, 0.6, 0.3)


@needs_data
def test_stored_file_says_how_it_was_made():
    assert DATA["command"] == "python -m trackvib store opensees"
    for key in ("openseespy", "numpy", "scipy", "trackvib_code_version", "git_commit"):
        assert DATA["versions"][key]
    assert len(DATA["cases"]) >= 10


@needs_data
def test_measured_orders_are_the_ones_used():
    # the extrapolation uses the orders measured by the convergence study, not assumed ones
    conv = DATA["convergence"]
    assert {k: tuple(v) for k, v in DATA["orders"]["no_shear"].items()} == cc.measured_orders(conv)
    assert ({k: tuple(v) for k, v in DATA["orders"]["shear"].items()}
            == cc.measured_orders(conv, shear=True))
    for row in DATA["cases"]:
        used = DATA["orders"]["shear" if row["case"]["G"] > 0 else "no_shear"]
        assert row["orders"] == used
    for _k, (_p, q) in DATA["orders"]["no_shear"].items():
        assert q == 2, "Newmark's average acceleration is second order in dt"


@needs_data
@pytest.mark.parametrize("i", [0, 9])
def test_book_side_recomputed_matches_the_stored(i):
    # the periodic solver is deterministic: the stored book-side values are reproduced
    row = DATA["cases"][i]
    fresh = cc.book_side(row["case"])
    for k in cc.QUANTITIES:
        assert fresh["periodic"][k] == pytest.approx(row["book"]["periodic"][k], rel=1e-9)


@needs_data
def test_book_and_opensees_agree_within_the_opensees_uncertainty():
    # the chapter's claim: for every case the periodic solver and the extrapolated OpenSees
    # value differ by less than the OpenSees uncertainty -- both corrections of its
    # extrapolation, each in full (the estimated error of its finest run), the difference of
    # a setting it does not extrapolate, and the change of its finest run from one period to
    # the next
    for row in DATA["cases"]:
        e, b = row["opensees"]["extrapolated"], row["book"]["periodic"]
        fine = row["opensees"]["runs"][-1]
        for k, change in (("mean", "mean_change"), ("rms_mean", "period_change")):
            diff = abs(b[k] - e[k])
            unc = (abs(e[k + "_dx_correction"]) + abs(e[k + "_dt_correction"])
                   + e[k + "_unresolved"] + fine[change] * abs(fine[k]))
            assert diff <= unc, (row["case"], k, diff, unc)


@needs_opensees
@needs_data
@pytest.mark.slow
def test_opensees_rerun_matches_the_stored_file():
    # the cheapest stored OpenSees run (convergence study, shortest beam), re-run now
    stored = DATA["convergence"]["end"][0]
    case = DATA["convergence"]["case"]
    fresh = cc.opensees_run(case, stored["n"] // DATA["convergence"]["base_elements_per_wavelength"],
                    stored["steps_per_element"], stored["end"], stored["travel"] / case["v"])
    assert fresh["n"] == stored["n"] and fresh["steps"] == stored["steps"]
    for k in cc.QUANTITIES:
        assert fresh[k] == pytest.approx(stored[k], rel=1e-9), k
