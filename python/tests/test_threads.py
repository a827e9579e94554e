"""Long work releases the interpreter's lock: another Python thread runs while it computes."""

import threading
import time

import numpy as np

import stereoflight as sf
from conftest import LOGS


def python_progress_during(work):
    """How many times a pure-Python loop in this thread went round while ``work`` ran in
    another, counting only the rounds between the work's own start and end."""
    span = {}

    def run():
        span["start"] = time.perf_counter()
        work()
        span["end"] = time.perf_counter()

    worker = threading.Thread(target=run)
    ticks = []
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    worker.join()
    inside = [t for t in ticks if span["start"] < t < span["end"]]
    return len(inside), span["end"] - span["start"]


def test_integrate_lets_other_threads_run():
    start = sf.Attitude.from_euler([0, 0, 0])
    rates = np.tile([0.0, 0.5, 0.1], (1_000_000, 1))
    rounds, seconds = python_progress_during(lambda: sf.integrate(start, rates, 1e-3))
    assert seconds > 0.05
    # A loop that held no lock would go round about a million times a second; with the lock
    # held by the work it could not go round at all, but for the interpreter's switch
    # interval (5 ms) before the call.
    assert rounds > 1000, (rounds, seconds)


def test_reading_and_analysing_let_other_threads_run():
    path = LOGS / "ulog" / "loop-250hz.ulg"

    def work():
        for _ in range(20):
            sf.analyse(sf.read_log(path))

    rounds, seconds = python_progress_during(work)
    assert rounds > 1000, (rounds, seconds)
