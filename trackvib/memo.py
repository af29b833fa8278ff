"""Slow results that a chapter and a test both need, computed once and kept in the result cache.

:func:`cached` wraps a module-level function of trackvib so that each call is one task of
:func:`trackvib.sweep.sweep` on the shared cache directory
(:func:`trackvib.cache_entry.cache_dir`): the result is keyed by the function, its arguments
by type and exact value and the code version (:func:`trackvib.cache.task_key`), so a changed
argument or a changed package computes afresh, and a second process asking while the first
computes waits for the entry's lock and reads the first one's result.  A cache directory
that cannot be written only costs the caching: the call is then computed directly.

It is used where the same slow computation appears in a chapter and in a test (the
adaptive-quadrature references of :func:`trackvib.spectra.sigma_bar`, the curves of
Figs. 9-10, the second-order coefficients, the domain-doubling check of the finite-element
solvers, the point-load reading of the V = 0.01 column): one run of the test suite computes
each of them once.
"""
from __future__ import annotations

import functools
import inspect
import os

from .cache_entry import cache_dir

__all__ = ["cached"]


def cached(func):
    """Return ``func`` with its results kept in the shared result cache.

    Parameters
    ----------
    func : callable
        A module-level function of trackvib whose arguments
        :func:`trackvib.cache.canonical` can key and whose result can be pickled.

    Returns
    -------
    callable
        The same function (signature and docstring), cached; the uncached function is its
        ``__wrapped__``.
    """
    signature = inspect.signature(func)
    if any(p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD) for p in signature.parameters.values()):
        raise TypeError(f"cached: {func.__qualname__} takes *args or **kwargs, which cannot "
                        "be keyed one by one")

    @functools.wraps(func)
    def wrapper(*args, **kwargs):
        bound = signature.bind(*args, **kwargs)
        bound.apply_defaults()
        task = dict(bound.arguments)
        directory = cache_dir()
        try:
            directory.mkdir(parents=True, exist_ok=True)
        except OSError:                      # no cache here: compute without it
            return func(**task)
        if not os.access(directory, os.W_OK | os.X_OK):
            return func(**task)
        from .sweep import sweep             # on first use: importing it pulls in tqdm
        return sweep(func, [task], cache=directory, progress=False)[0]

    return wrapper
