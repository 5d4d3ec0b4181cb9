"""Runs release the GIL: Python threads run walks in parallel."""
import os
import threading
import time

import numpy as np
import pytest

import pdrbench

REPEATS = 100  # the 32 s real walk 100 times over: 54 min of samples, about 0.7 s per run


@pytest.fixture(scope="module")
def long_walk():
    from conftest import dataset
    rec = pdrbench.load(dataset("iez/conf-3333-coleta04-02-06-21-5ds_03.csv"))
    span = rec.t[-1] - rec.t[0] + 0.01
    t = np.concatenate([rec.t + k * span for k in range(REPEATS)])
    return pdrbench.Recording(t, np.tile(rec.accel, (REPEATS, 1)), np.tile(rec.gyro, (REPEATS, 1)))


def one_walk(rec):
    pdrbench.run("15IEZ+ZARU+MAD", rec)


def seconds(f):
    """Wall and CPU seconds of f()."""
    w0, c0 = time.perf_counter(), time.process_time()
    f()
    return time.perf_counter() - w0, time.process_time() - c0
def in_threads(rec, n):
    threads = [threading.Thread(target=one_walk, args=(rec,)) for _ in range(n)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()


def test_python_runs_while_a_walk_runs(long_walk):
    """With the GIL held the main thread would stop for the whole walk; released, it keeps going."""
    span = {}

    def timed_walk():
        span["start"] = time.perf_counter()
        one_walk(long_walk)
        span["end"] = time.perf_counter()

    worker = threading.Thread(target=timed_walk)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
        time.sleep(0.001)
    walk = span["end"] - span["start"]
    assert walk > 0.2, "the walk should be long enough to tell"
    gaps = np.diff([span["start"], *[t for t in ticks if span["start"] < t < span["end"]], span["end"]])
    assert gaps.max() < 0.25 * walk, f"the main thread stopped for {gaps.max():.3f} s of a {walk:.3f} s walk"


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="parallel runs need 2 cores")
def test_two_threads_take_about_one_walk(long_walk):
    # With the GIL held two threads take 2x one walk; released, about 1x on 2 free cores. Best of
    # three against noise. On a machine whose other work leaves this process less than a core,
    # wall time cannot show parallelism (the test above still shows the release): skip there.
    one, one_cpu = min(seconds(lambda: one_walk(long_walk)) for _ in range(3))
    if one_cpu < 0.8 * one:
        pytest.skip(f"machine busy: one walk got {one_cpu / one:.2f} of a core")
    two, _ = min(seconds(lambda: in_threads(long_walk, 2)) for _ in range(3))
    assert two < 1.6 * one, f"one walk {one:.3f} s, two in threads {two:.3f} s"
