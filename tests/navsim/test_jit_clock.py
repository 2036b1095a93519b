"""The wall-time limit leaves numba compilation out (navsim._jit's compile clock).

A controller whose first act() compiles for longer than the limit is no hung controller; one
that busies itself as long without compiling is. The compilation is numba's own event
(``numba:compile``), raised here around a busy wait so that its length is known.
"""

from __future__ import annotations

import time
from typing import Any

import pytest
from numba.core import event

import navsim
from navsim import _jit
from navsim.control import Command, ControllerInfo
from tests.navsim.core_helpers import scenario

BUSY = 0.6  # [s] of the first act()
LIMIT = 0.3  # [s] the wall-time limit


def _busy(seconds: float) -> None:
    """Python bytecodes for ``seconds`` [s] (an asynchronous exception lands in them)."""
    end = time.perf_counter() + seconds
    while time.perf_counter() < end:
        pass


class FirstActBusy:
    """Drives straight; its first act() is busy for BUSY s, compiling or not."""

    info = ControllerInfo("first-act-busy", "1", "test")

    def __init__(self, compiling: bool) -> None:
        self.compiling = compiling

    def reset(self, *, robot: Any, seed: int) -> None:
        """Busy at the next act()."""
        self.first = True

    def act(self, observation: Any) -> Command:
        """0.05 m/s ahead, after the busy first call."""
        if self.first:
            self.first = False
            if self.compiling:
                with event.trigger_event("numba:compile", data={"dispatcher": None, "args": ()}):
                    _busy(BUSY)
            else:
                _busy(BUSY)
        return Command(0.05, 0.0)


def _spec() -> navsim.ScenarioSpec:
    return scenario(limits={"max_time": 1.0, "stuck_time": None})


def test_the_clock_counts_a_compilation_once_even_nested():
    before = _jit.compile_seconds()
    with event.trigger_event("numba:compile", data={}):
        assert _jit.compiling()
        with event.trigger_event("numba:compile", data={}):
            _busy(0.05)
        _busy(0.05)
    spent = _jit.compile_seconds() - before
    assert not _jit.compiling()
    assert 0.1 <= spent < 0.1 + 0.05  # the outer one only (not 0.15)


def test_a_real_compilation_is_counted():
    import numba

    before = _jit.compile_seconds()

    @numba.njit
    def fresh(x: float) -> float:
        return x * 2.0 + 1.0

    assert fresh(1.0) == 3.0
    assert _jit.compile_seconds() > before


@pytest.mark.parametrize("compiling", [True, False])
def test_run_episode_leaves_compilation_out_of_the_limit(compiling):
    r = navsim.run_episode(_spec(), FirstActBusy(compiling), seed=0, max_wall_time=LIMIT)
    if compiling:  # busy 0.6 s, all of it compiling: the 1 s episode runs to its end
        assert r.outcome is navsim.Outcome.TIMEOUT, r.reason
    else:
        assert r.outcome is navsim.Outcome.ERROR
        assert "exceeded the wall-time limit of 0.3 s" in r.reason
