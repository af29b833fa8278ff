"""Parallel, cached, resumable parameter sweeps with progress.

:func:`sweep` evaluates ``func(**task)`` for a list of task dictionaries and returns the
results in task order.  With a cache directory, each finished task is written to its own
file as soon as it is done, under a key (:func:`trackvib.cache.task_key`) made of the
function's name, the task's parameters by type and exact value, and the *code version*
(a hash of every source file of ``trackvib``, the numpy/scipy versions and the platform):
an interrupted sweep, rerun, loads what was finished and computes only the rest, and any
change to the package invalidates the cache by itself (``python -m trackvib cache prune``
then removes the stale entries).  Progress is a tqdm bar (:class:`Progress`).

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

import json
import os
import pickle
import sys
import tempfile
from pathlib import Path

from tqdm import tqdm as _tqdm_text

from .cache import code_version, task_key, touch

__all__ = ["sweep", "code_version", "task_key", "Progress", "progress_enabled", "write_atomic"]


def _in_notebook() -> bool:
    shell = sys.modules.get("IPython") and getattr(sys.modules["IPython"], "get_ipython", lambda: None)()
    return shell is not None and type(shell).__name__ == "ZMQInteractiveShell"


def progress_enabled(progress) -> bool:
    """Whether a bar is shown: ``progress=True`` shows it on a terminal (stderr a tty) or
    in a Jupyter notebook, not when the output goes to a file or pipe; ``"force"`` always;
    ``False`` never."""
    if progress == "force":
        return True
    if not progress:
        return False
    return _in_notebook() or bool(getattr(sys.stderr, "isatty", lambda: False)())


class Progress:
    """A tqdm progress bar on stderr (shown as :func:`progress_enabled` says; chapters tag
    the cells that show one ``nbval-ignore-output``).  In a notebook the bar is tqdm's
    widget when ``ipywidgets`` is installed, else tqdm's text bar."""

    def __init__(self, total: int, desc: str = "", enabled=True, stream=None):
        self.total, self.desc = total, desc
        self.enabled = progress_enabled(enabled) and total > 0
        self.done = 0
        self._bar = None
        if self.enabled:
            self._bar = _tqdm_class()(total=total, desc=desc, file=stream or sys.stderr,
                                      leave=True, dynamic_ncols=True)

    def update(self, n: int = 1):
        """Advance by ``n`` finished pieces (the bar closes when all are done)."""
        self.done += n
        if self._bar is not None:
            self._bar.update(n)
            if self.done >= self.total:
                self.close()

    def close(self):
        """Close the bar (also done when the last piece finishes)."""
        if self._bar is not None:
            self._bar.close()
            self._bar = None


def _tqdm_class():
    if _in_notebook():
        try:
            import ipywidgets  # noqa: F401  (tqdm.notebook needs it)
            from tqdm.notebook import tqdm
            return tqdm
        except ImportError:
            pass
    return _tqdm_text


def write_atomic(path: Path, obj) -> None:
    """Pickle ``obj`` to ``path`` through a temporary file in the same directory and an
    atomic rename, so a reader never sees a half-written file."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-")
    with os.fdopen(fd, "wb") as fh:
        pickle.dump(obj, fh, protocol=pickle.HIGHEST_PROTOCOL)
    os.replace(tmp, path)


def write_json_atomic(path, data: dict) -> Path:
    """Write ``data`` as JSON to ``path`` (parents created) through a temporary file and an
    atomic rename: the stored results the book reads are never half-written."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".json")
    with os.fdopen(fd, "w") as fh:
        fh.write(json.dumps(data, indent=1) + "\n")
    os.replace(tmp, path)
    return path


def read_json(path, command: str) -> dict:
    """Read stored results written by :func:`write_json_atomic`.

    Raises
    ------
    FileNotFoundError
        If ``path`` does not exist; the message names the ``command`` that makes it.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no stored results at {path}: run '{command}'")
    return json.loads(path.read_text())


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
    progress : bool or "force"
        Show a tqdm progress bar on stderr: ``True`` on a terminal or in a notebook,
        ``"force"`` always, ``False`` never (:func:`progress_enabled`).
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
                touch(path)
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
