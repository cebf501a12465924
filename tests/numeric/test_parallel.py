"""Threads over compiled loops (:mod:`hapticsym.numeric._parallel`): same values, real threads, bad counts refused."""

from __future__ import annotations

import multiprocessing
import threading
import warnings

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.derivations.errors import InvalidValue, PoleOnAxisWarning
from hapticsym.numeric import _parallel as PAR
from hapticsym.numeric import distortion, freqresp
from hapticsym.numeric._backend import use_backend

numba = pytest.importorskip("numba")

N = 3 * PAR.PARALLEL_MIN + 17            # three ranges and a remainder


@pytest.fixture
def threads():
    """Set the thread count inside a test; restored afterwards."""
    previous = PAR.num_threads()
    yield PAR.set_num_threads
    PAR.set_num_threads(previous)


@given(st.integers(0, 10_000), st.integers(1, 64))
def test_split_ranges_cover_every_point_once_in_nearly_equal_parts(n, parts):
    ranges = PAR.split_ranges(n, parts)
    assert [i for a, b in ranges for i in range(a, b)] == list(range(n))
    sizes = [b - a for a, b in ranges]
    assert len(ranges) == min(n, parts)
    assert not sizes or max(sizes) - min(sizes) <= 1


def test_large_arrays_run_on_several_threads_and_small_ones_on_the_caller(threads):
    threads(4)
    seen: list[int] = []
    together = threading.Barrier(4, timeout=30)      # passes only if the four ranges run at the same time

    def call(a, b):
        seen.append(threading.get_ident())
        together.wait()
        return b - a

    assert sum(PAR.run_split(call, N)) == N
    assert len(set(seen)) == 4 and threading.get_ident() in seen
    seen.clear()
    together = threading.Barrier(1)
    assert PAR.run_split(call, PAR.PARALLEL_MIN - 1) == [PAR.PARALLEL_MIN - 1]
    assert seen == [threading.get_ident()]
    threads(1)
    seen.clear()
    assert PAR.run_split(call, N) == [N] and seen == [threading.get_ident()]


def test_the_compiled_loops_release_the_gil():
    from hapticsym.numeric._horner_numba import fused_loop, rational_loop
    from hapticsym.numeric._loops_numba import point_loop

    for loop in (fused_loop, rational_loop, point_loop("distortion")):
        assert loop.targetoptions.get("nogil") is True


#: P (4.16), a lead-lag controller with an integrator, R_d1 (4.17), as (num, den)
BLOCKS = (((1550.0,), (1.0, 0.775, 0.0)), ((2.0, 30.0, 400.0), (1.0, 12.0, 0.0)), ((474.0,), (1.0, 5.03, 158.0)))


@pytest.mark.parametrize("count", [2, 3, 8])
def test_values_are_the_same_bit_for_bit_whatever_the_thread_count(threads, count):
    """freqresp (fused and careful loops) and a structural kernel on threads equal the one-thread values;
    high frequencies in the last range make only that range's fast pass fail (redone carefully)."""
    w = np.logspace(-6, 7, N)
    w[-5:] = 1e100                                   # |D|^2 overflows there: the careful loop
    results = {}
    for k in (1, count):
        threads(k)
        with use_backend("numba"), warnings.catch_warnings():
            warnings.simplefilter("error")
            P, C, R = (freqresp(b, w) for b in BLOCKS)
            results[k] = (P, C, R, distortion(P, C, R))
    for one, many in zip(results[1], results[count]):
        assert np.array_equal(one, many)
    assert np.all(np.isfinite(results[count][0]))


def test_a_pole_on_the_axis_in_one_range_is_found_on_threads(threads):
    threads(4)
    w = np.linspace(0.0, 10.0, N)
    k = N - 3
    w[k] = 2.0                                       # 1/(s^2 + 4): a pole at w = 2
    with use_backend("numba"), pytest.warns(PoleOnAxisWarning):
        v = freqresp(((1.0,), (1.0, 0.0, 4.0)), w)
    assert np.isinf(v[k]) and np.isfinite(np.delete(v, k)).all()


def _child(queue):
    w = np.logspace(-3, 3, N)
    queue.put(float(np.abs(freqresp(((1.0,), (1.0, 1.0)), w)).sum()))


def test_a_forked_child_evaluates_on_its_own_pool(threads):
    threads(2)
    w = np.logspace(-3, 3, N)
    expected = float(np.abs(freqresp(((1.0,), (1.0, 1.0)), w)).sum())     # the parent's pool exists now
    ctx = multiprocessing.get_context("fork")
    queue = ctx.Queue()
    proc = ctx.Process(target=_child, args=(queue,))
    proc.start()
    got = queue.get(timeout=60)
    proc.join(timeout=60)
    assert proc.exitcode == 0 and got == expected


@pytest.mark.parametrize("bad", [0, -2, 1.5, True, "2", None], ids=lambda v: f"set_num_threads({v!r})")
def test_a_thread_count_that_is_not_a_positive_integer_is_refused(threads, bad):
    with pytest.raises(InvalidValue, match="expected a positive integer"):
        threads(bad)


@pytest.mark.parametrize("env", ["0", "two", "-1", "1.5"], ids=lambda v: f"HAPTICSYM_NUM_THREADS={v}")
def test_a_bad_environment_setting_is_refused_by_name(monkeypatch, env):
    monkeypatch.setenv("HAPTICSYM_NUM_THREADS", env)
    with pytest.raises(InvalidValue, match=f"HAPTICSYM_NUM_THREADS={env!r}"):
        PAR._default_threads()


def test_the_environment_setting_and_the_default():
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("HAPTICSYM_NUM_THREADS", "3")
        assert PAR._default_threads() == 3
        mp.delenv("HAPTICSYM_NUM_THREADS")
        assert 1 <= PAR._default_threads() <= PAR.MAX_THREADS


def test_one_pool_per_thread_count_whatever_the_array_sizes(threads):
    """Arrays of different sizes (so different range counts) share the pool; a new count replaces it."""
    threads(8)
    pools = set()
    for n in (PAR.PARALLEL_MIN, 2 * PAR.PARALLEL_MIN, N, 8 * PAR.PARALLEL_MIN):   # 2, 4, 6 and 8 ranges
        assert sum(PAR.run_split(lambda a, b: b - a, n)) == n
        pools.add(id(PAR._STATE["pool"]))
    assert len(pools) == 1
    pool = PAR._STATE["pool"]
    threads(2)
    PAR.run_split(lambda a, b: b - a, N)
    assert PAR._STATE["pool"] is not pool and pool._shutdown
