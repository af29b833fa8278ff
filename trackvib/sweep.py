"""Parallel, cached, resumable parameter sweeps with progress.

:func:`sweep` evaluates ``func(**task)`` for a list of task dictionaries and returns the
results in task order.  With a cache directory, each finished task is written to its own
file as soon as it is done, under a key made of the function's name, the task's
parameters and the *code version* (a hash of every source file of ``trackvib``): an
interrupted sweep, rerun, loads what was finished and computes only the rest, and any
change to the package invalidates the cache by itself.

Tasks run on all cores through joblib (``n_jobs=-1``).  A sweep that outgrows one machine
runs unchanged on a Dask cluster through joblib's dask backend::

    from dask.distributed import Client
    client = Client("tcp://scheduler:8786")        # or Client(LocalCluster(...))
    results = sweep(func, tasks, backend="dask", n_jobs=-1, cache="cache/")

(install the optional extra: ``pip install -e .[dask]``).  The cache directory must then
be on a file system the client can write; results travel back to the client, which
writes them.
"""
from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import pickle
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

__all__ = ["sweep", "code_version", "task_key", "Progress", "write_atomic"]

_PACKAGE = Path(__file__).resolve().parent


def code_version() -> str:
    """Hash of every ``.py`` file of the installed ``trackvib`` (and its version)."""
    from . import __version__
    h = hashlib.sha256(__version__.encode())
    for path in sorted(_PACKAGE.rglob("*.py")):
        h.update(str(path.relative_to(_PACKAGE)).encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def _canonical(obj):
    """A JSON-able, order-independent form of task parameters."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {"__class__": type(obj).__name__,
                **{f.name: _canonical(getattr(obj, f.name)) for f in dataclasses.fields(obj)}}
    if isinstance(obj, dict):
        return {str(k): _canonical(v) for k, v in sorted(obj.items(), key=lambda kv: str(kv[0]))}
    if isinstance(obj, (list, tuple)):
        return [_canonical(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return {"__ndarray__": obj.tolist(), "dtype": str(obj.dtype)}
    if isinstance(obj, (np.floating, np.integer, np.bool_)):
        return obj.item()
    if isinstance(obj, float):
        return repr(obj)                     # exact, and distinguishes 1.0 from 1
    if obj is None or isinstance(obj, (str, int, bool)):
        return obj
    raise TypeError(f"sweep task parameter of type {type(obj).__name__} cannot be keyed: {obj!r}")


def task_key(func, task: dict, version: str | None = None) -> str:
    """Cache key of one task: function, parameters and code version."""
    name = f"{func.__module__}.{getattr(func, '__qualname__', repr(func))}"
    blob = json.dumps([name, _canonical(task), version or code_version()], sort_keys=True)
    return hashlib.sha256(blob.encode()).hexdigest()[:32]


class Progress:
    """A one-line text progress bar on stderr (marked NBVAL_IGNORE_OUTPUT in chapters)."""

    def __init__(self, total: int, desc: str = "", enabled: bool = True, stream=None):
        self.total, self.desc, self.enabled = total, desc, enabled and total > 0
        self.stream = stream or sys.stderr
        self.done = 0
        self.t0 = time.perf_counter()

    def update(self, n: int = 1):
        self.done += n
        if not self.enabled:
            return
        frac = self.done / self.total
        bar = "#" * int(30 * frac) + "-" * (30 - int(30 * frac))
        elapsed = time.perf_counter() - self.t0
        self.stream.write(f"\r{self.desc} [{bar}] {self.done}/{self.total} ({elapsed:.1f} s)")
        if self.done >= self.total:
            self.stream.write("\n")
        self.stream.flush()


def write_atomic(path: Path, obj) -> None:
    """Pickle ``obj`` to ``path`` through a temporary file in the same directory and an
    atomic rename, so a reader never sees a half-written file."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
    with os.fdopen(fd, "wb") as fh:
        pickle.dump(obj, fh, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(tmp, path)


def _call(index, func, task):
    return index, func(**task)


def sweep(func, tasks, *, cache=None, n_jobs: int = 1, backend: str | None = None,
          progress: bool = True, desc: str = "sweep") -> list:
    """Evaluate ``func(**task)`` for every task; results in task order.

    Parameters
    ----------
    func : callable
        A module-level function (it is pickled to worker processes).
    tasks : iterable of dict
        Keyword arguments of each call.  Values may be numbers, strings, arrays, lists,
        dicts and trackvib's parameter dataclasses.
    cache : path-like, optional
        Directory for per-task results.  Finished tasks are loaded, not recomputed.
    n_jobs : int
        joblib's ``n_jobs``; 1 runs in this process, -1 on all cores.
    backend : str, optional
        joblib backend (``"loky"`` default for n_jobs != 1, ``"dask"`` for a Dask cluster).
    progress : bool
        Show a progress bar on stderr.
    """
    tasks = list(tasks)
    results = [None] * len(tasks)
    todo = list(range(len(tasks)))
    paths = None
    if cache is not None:
        cache = Path(cache)
        cache.mkdir(parents=True, exist_ok=True)
        version = code_version()
        paths = [cache / f"{task_key(func, t, version)}.pkl" for t in tasks]
        todo = []
        for i, path in enumerate(paths):
            try:
                with open(path, "rb") as fh:
                    results[i] = pickle.load(fh)
            except (FileNotFoundError, EOFError, pickle.UnpicklingError):
                todo.append(i)
    bar = Progress(len(tasks), desc, progress)
    bar.update(len(tasks) - len(todo))

    def finish(i, value):
        results[i] = value
        if paths is not None:
            write_atomic(paths[i], value)
        bar.update()

    if todo and n_jobs == 1 and backend is None:
        for i in todo:
            finish(i, func(**tasks[i]))
    elif todo:
        from joblib import Parallel, delayed, parallel_config
        # parallel_config knows the external backends (dask) that Parallel(backend=) does not
        with parallel_config(backend=backend or "loky", n_jobs=n_jobs):
            par = Parallel(return_as="generator_unordered")
            for i, value in par(delayed(_call)(i, func, tasks[i]) for i in todo):
                finish(i, value)
    return results
