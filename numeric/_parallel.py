"""Threads for the compiled loops: large arrays are split into contiguous ranges evaluated in parallel.

The numba loops (:mod:`hapticsym.numeric._horner_numba`, :mod:`hapticsym.numeric._loops_numba`) are
compiled with ``nogil=True``, so ranges of one array run on several cores at once from Python
threads, as numexpr and the BLAS libraries do: the points are independent, so every value is the same
bit for bit whatever the number of threads.  Arrays below :data:`PARALLEL_MIN` points stay on the
calling thread (starting work on a thread costs tens of microseconds).

The number of threads is ``HAPTICSYM_NUM_THREADS`` when set, else the cores this process may run on,
at most :data:`MAX_THREADS`; :func:`set_num_threads` changes it (``1``: no threads).  The pool is
created on first use, again in a forked child (a pool does not survive ``fork``), and only for the
numba backend: the numpy fallback runs on the calling thread.
"""

from __future__ import annotations

import itertools
import os
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

from hapticsym.numeric import _errors as _E

__all__ = ["PARALLEL_MIN", "MAX_THREADS", "num_threads", "set_num_threads", "split_ranges", "run_split", "split_loop"]

#: arrays with fewer points are evaluated on the calling thread
PARALLEL_MIN = 1 << 17

#: the default number of threads is at most this (memory bandwidth is shared beyond a few cores)
MAX_THREADS = 8

R = TypeVar("R")

_STATE: dict = {"threads": None, "pool": None, "pool_key": None}


def _default_threads() -> int:
    """``HAPTICSYM_NUM_THREADS``, else the usable cores (at most :data:`MAX_THREADS`)."""
    env = os.environ.get("HAPTICSYM_NUM_THREADS", "").strip()
    if env:
        if not env.isdigit() or int(env) < 1:
            raise _E.InvalidValue(f"HAPTICSYM_NUM_THREADS={env!r}: expected a positive integer")
        return int(env)
    try:
        cores = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - platforms without sched_getaffinity
        cores = os.cpu_count() or 1
    return max(1, min(cores, MAX_THREADS))


def num_threads() -> int:
    """The number of threads the compiled loops use on large arrays.

    Returns
    -------
    int
        ``HAPTICSYM_NUM_THREADS`` when set, else the cores this process may run on (at most
        :data:`MAX_THREADS`), unless :func:`set_num_threads` changed it.

    Raises
    ------
    InvalidValue
        ``HAPTICSYM_NUM_THREADS`` is not a positive integer.
    """
    if _STATE["threads"] is None:
        _STATE["threads"] = _default_threads()
    return _STATE["threads"]


def set_num_threads(n: int) -> int:
    """Set the number of threads of the compiled loops (``1``: evaluate on the calling thread only).

    Parameters
    ----------
    n : int
        A positive number of threads.

    Returns
    -------
    int
        The previous number.

    Raises
    ------
    InvalidValue
        ``n`` is not a positive integer.

    Examples
    --------
    >>> previous = set_num_threads(1)
    >>> num_threads()
    1
    >>> _ = set_num_threads(previous)
    """
    if isinstance(n, bool) or not isinstance(n, int) or n < 1:
        raise _E.InvalidValue(f"set_num_threads({n!r}): expected a positive integer")
    previous = num_threads()
    _STATE["threads"] = n
    return previous


def split_ranges(n: int, parts: int) -> list[tuple[int, int]]:
    """``parts`` contiguous ranges covering ``0..n`` with sizes differing by at most one.

    Parameters
    ----------
    n : int
        The number of points.
    parts : int
        The number of ranges (at least 1).

    Returns
    -------
    list of (int, int)
        ``(start, stop)`` pairs in order; empty ranges are left out.

    Examples
    --------
    >>> split_ranges(10, 3)
    [(0, 4), (4, 7), (7, 10)]
    """
    q, r = divmod(n, parts)
    bounds = [0]
    for k in range(parts):
        bounds.append(bounds[-1] + q + (k < r))
    return [(a, b) for a, b in itertools.pairwise(bounds) if b > a]


def _pool(threads: int) -> ThreadPoolExecutor:
    """The pool of this process for ``threads`` threads: ``threads - 1`` workers beside the caller.

    One pool per process and thread count: made again after ``fork`` (the parent's threads do not exist
    in the child) or when :func:`set_num_threads` changed the count (the old pool is shut down).
    """
    key = (os.getpid(), threads)
    if _STATE["pool_key"] != key:
        old = _STATE["pool"]
        if old is not None and _STATE["pool_key"][0] == os.getpid():
            old.shutdown(wait=False)
        _STATE["pool"] = ThreadPoolExecutor(max_workers=threads - 1, thread_name_prefix="hapticsym-numeric")
        _STATE["pool_key"] = key
    return _STATE["pool"]


def run_split(call: Callable[[int, int], R], n: int) -> list[R]:
    """``call(start, stop)`` over ranges covering ``0..n``, on :func:`num_threads` threads for large ``n``.

    Parameters
    ----------
    call : callable
        ``call(start, stop)`` evaluates the points ``start..stop-1`` (a compiled ``nogil`` loop on
        slices); the ranges are disjoint, so the calls write disjoint parts of the result.
    n : int
        The number of points.

    Returns
    -------
    list
        The results of the calls, in range order (one call when ``n < PARALLEL_MIN`` or one thread).
    """
    threads = num_threads()
    if threads == 1 or n < PARALLEL_MIN:
        return [call(0, n)]
    ranges = split_ranges(n, min(threads, n // (PARALLEL_MIN // 2)))
    if len(ranges) == 1:
        return [call(0, n)]
    pool = _pool(threads)                    # at most threads - 1 ranges go to it
    futures = [pool.submit(call, a, b) for a, b in ranges[1:]]
    first = call(*ranges[0])                 # the calling thread takes the first range
    return [first] + [f.result() for f in futures]


def split_loop(loop: Callable[..., int], arrays: list, out, careful: bool) -> int:
    """A generated point loop ``loop(*arrays, out, careful)`` over ranges of the points (:func:`run_split`).

    Parameters
    ----------
    loop : callable
        A compiled ``nogil`` point loop (:func:`hapticsym.numeric._loops_numba.point_loop`).
    arrays : list of numpy.ndarray
        Its 1-D arguments, all of the length of ``out``.
    out : numpy.ndarray
        The 1-D result, written.
    careful : bool
        Passed to the loop (the careful pass).

    Returns
    -------
    int
        The number of non-finite values, summed over the ranges.
    """
    return sum(run_split(lambda a, b: loop(*(v[a:b] for v in arrays), out[a:b], careful), out.size))
