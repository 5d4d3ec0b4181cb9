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


# A timing, so opt-in (PDR_TIMING_TESTS=1 on a quiet machine): on a shared machine it measures the
# load, not the module. The test above guards the GIL release whatever the load.
@pytest.mark.skipif(os.environ.get("PDR_TIMING_TESTS") != "1", reason="timing test: set PDR_TIMING_TESTS=1 on a quiet machine")
@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="parallel runs need 2 cores")
def test_two_threads_take_about_one_walk(long_walk):
    # With the GIL held two threads take 2x one walk; released, about 1x on 2 free cores. Other
    # work on the machine changes both, so each round times one walk and then two in threads
    # back to back (best of two each) and passes when a round shows the overlap. Rounds in which
    # one walk got less than 0.8 of a core cannot show it (the test above still shows the release).
    rounds = []
    for _ in range(5):
        one, one_cpu = min(seconds(lambda: one_walk(long_walk)) for _ in range(2))
        two, _ = min(seconds(lambda: in_threads(long_walk, 2)) for _ in range(2))
        if one_cpu < 0.8 * one:
            continue
        rounds.append((one, two))
        if two < 1.6 * one:
            return
    if not rounds:
        pytest.skip("machine busy: one walk never got 0.8 of a core")
    pytest.fail("two walks in threads took 1.6x one walk or more: " +
                ", ".join(f"{two:.3f} s vs {one:.3f} s" for one, two in rounds))
