"""A solve runs without the GIL and stops on Ctrl-C (KeyboardInterrupt)."""

import os
import signal
import threading
import time

import pytest

import passage

# The paper case on a fine grid solved exactly: 36 s for passage-cli on this
# 2-core machine under load (one run), so an interrupt after 1 s finds it busy.
LARGE = {"grid.stages": 400, "grid.lateral_nodes": 60, "grid.lateral_spacing_nm": 3, "grid.max_lateral_step": 4,
         "optimality_gap_pct": 0}


def interrupted_after(seconds, call):
    """Runs call() with SIGINT sent to this process after `seconds`; the
    seconds from the signal to the KeyboardInterrupt."""
    sent = []
    timer = threading.Timer(seconds, lambda: (sent.append(time.perf_counter()), os.kill(os.getpid(), signal.SIGINT)))
    timer.start()
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
            pytest.fail("the solve finished before the interrupt")
    finally:
        timer.cancel()
    assert sent, "KeyboardInterrupt before the signal was sent"
    return time.perf_counter() - sent[0]


def test_ctrl_c_stops_a_large_plan_quickly():
    late = interrupted_after(1.0, lambda: passage.plan(strategies=["variable-rpm"], settings=LARGE))
    assert late < 5.0
    # The module still plans after it.
    assert round(passage.plan(strategies=["fixed-rpm"])["results"][0]["fuel_t"], 1) == 1014.8


def test_the_gil_is_free_while_a_prepared_passage_solves():
    prepared = passage.Passage(strategies=["variable-rpm"], settings=LARGE)
    ticks = []
    stop = threading.Event()

    def count():
        while not stop.is_set():
            ticks.append(1)
            time.sleep(0.01)

    counter = threading.Thread(target=count)
    counter.start()
    try:
        late = interrupted_after(2.0, prepared.solve)
    finally:
        stop.set()
        counter.join()
    assert late < 5.0
    # A thread holding the GIL for the 2 s would have let the counter run not at all.
    assert len(ticks) > 50
