import os

import pytest
from hypothesis import HealthCheck, settings

# deterministic, bounded property tests (CI and developers alike)
settings.register_profile("trackvib", max_examples=60, deadline=None, derandomize=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "trackvib"))


@pytest.fixture
def track():
    from trackvib import preset
    return preset("verification")


# --- the fast tier stays fast ----------------------------------------------------------------
# The rule: a test of the fast tier (not marked ``slow``) takes at most about 2 s.  It is
# enforced on the CPU time of the test (setup and call: the process's own CPU time, all its
# threads, plus that of the child processes it waited for), not on the wall-clock time: on a
# shared, loaded machine the wall-clock time of a 1 s test can be ten times longer, while
# its CPU time barely moves.  The limit is FAST_TEST_FACTOR times the rule, because CPU time
# still varies between machines (clock speed, BLAS kernel, a second BLAS thread counted
# twice) -- generous enough not to fail a 2 s test on a slower machine, tight enough that a
# test of ten seconds or more fails until it is made faster or marked slow.
FAST_TEST_SECONDS = 2.0
FAST_TEST_FACTOR = 3.0
FAST_TEST_CPU_LIMIT = FAST_TEST_SECONDS * FAST_TEST_FACTOR


def _cpu_seconds() -> float:
    import resource
    import time
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    return time.process_time() + children.ru_utime + children.ru_stime


def cpu_limit_exceeded(item, seconds: float) -> str | None:
    """The failure message when ``item`` (not marked slow) used more CPU than allowed."""
    if item.get_closest_marker("slow") is not None or seconds <= FAST_TEST_CPU_LIMIT:
        return None
    return (f"{item.nodeid} used {seconds:.1f} s of CPU time; a fast-tier test takes at most "
            f"about {FAST_TEST_SECONDS:g} s (limit {FAST_TEST_CPU_LIMIT:g} s of CPU): make it "
            "faster or mark it @pytest.mark.slow")


@pytest.hookimpl(wrapper=True)
def pytest_runtest_setup(item):
    item._cpu_start = _cpu_seconds()
    return (yield)


@pytest.hookimpl(wrapper=True)
def pytest_runtest_call(item):
    result = yield
    start = getattr(item, "_cpu_start", None)
    if start is not None:
        msg = cpu_limit_exceeded(item, _cpu_seconds() - start)
        if msg:
            pytest.fail(msg, pytrace=False)
    return result


# --- the order in which the two workers take the files ----------------------------------------
# ``--dist loadfile`` hands whole files to the workers in the order of the collection
# (``--no-loadscope-reorder`` in pyproject.toml: xdist would otherwise sort them by their number
# of tests, which puts the 4-test PDF check, the longest file, near the end, where the other
# worker has nothing left to do while it runs).  The longest files go first, longest first, so
# the run ends with short files on both workers.  The PDF check reads the whole book into the
# Sphinx environment that the HTML build of the API-reference check then reuses
# (``book/_ext/render.py``), after the heavy chapters, by which time that environment is ready;
# the browser check, which opens that HTML, comes two long files later, so that the HTML is
# written by then and neither worker waits for the other's build.
FIRST = ["tests/test_pdf.py",
         "book/second_order.ipynb", "book/report.ipynb", "book/montecarlo.ipynb",
         "tests/test_second_order.py", "book/spectra.ipynb", "book/which_parameters.ipynb",
         "tests/test_api_reference.py", "book/fem_model.ipynb", "tests/test_transition.py",
         "tests/test_browser.py"]


def pytest_collection_modifyitems(session, config, items):
    rank = {name: i for i, name in enumerate(FIRST)}
    items.sort(key=lambda item: rank.get(item.nodeid.split("::")[0], len(FIRST)))
