"""trackvib.memo.cached: one computation per arguments and code version, shared on disk."""
from __future__ import annotations

import pytest

from trackvib.memo import cached

CALLS = []


def _square_plus(x: float, offset: float = 0.0) -> float:
    """Record the call, return x^2 + offset."""
    CALLS.append((x, offset))
    return x * x + offset


square_plus = cached(_square_plus)


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("TRACKVIB_CACHE", str(tmp_path / "cache"))
    CALLS.clear()
    return tmp_path / "cache"


def test_second_call_reads_the_cache(cache):
    assert square_plus(3.0) == 9.0
    assert square_plus(3.0, offset=0.0) == 9.0            # the same arguments, bound
    assert CALLS == [(3.0, 0.0)]
    assert len(list(cache.glob("*.pkl"))) == 1


def test_other_arguments_are_other_entries(cache):
    assert square_plus(3.0) == 9.0
    assert square_plus(3.0, 1.0) == 10.0
    assert square_plus(3) == 9                             # an int is keyed apart from a float
    assert CALLS == [(3.0, 0.0), (3.0, 1.0), (3, 0.0)]


def test_unwritable_cache_computes_directly(cache, monkeypatch):
    # a directory the process may not write (os.access says so; as root every mode bit is
    # ignored, so the answer is what is replaced here)
    cache.mkdir(parents=True)
    monkeypatch.setattr("trackvib.memo.os.access", lambda path, mode: False)
    assert square_plus(2.0) == 4.0 and square_plus(2.0) == 4.0
    assert len(CALLS) == 2 and not list(cache.iterdir())


def test_a_cache_path_that_is_a_file_computes_directly(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("")
    monkeypatch.setenv("TRACKVIB_CACHE", str(blocker / "cache"))
    CALLS.clear()
    assert square_plus(2.0) == 4.0
    assert CALLS == [(2.0, 0.0)]


def _varargs(*xs):
    return sum(xs)


def test_varargs_are_refused():
    with pytest.raises(TypeError, match="args"):
        cached(_varargs)


def test_the_wrapped_function_keeps_its_signature_and_doc():
    import inspect
    assert inspect.signature(square_plus) == inspect.signature(_square_plus)
    assert square_plus.__doc__ == _square_plus.__doc__
    assert square_plus.__wrapped__ is _square_plus
