"""The harness's watchdog leaves numba compilation out of the wall-time limit."""

from __future__ import annotations

import pytest

from benchmarks.watchdog import EpisodeTimeout, call_with_time_limit
from tests.navsim.test_jit_clock import LIMIT, FirstActBusy


@pytest.mark.parametrize("compiling", [True, False])
def test_the_watchdog_leaves_compilation_out_of_the_limit(compiling):
    # the first act() is busy 0.6 s against a 0.3 s limit: compiling, it is let finish
    ctrl = FirstActBusy(compiling)
    ctrl.reset(robot=None, seed=0)
    if compiling:
        assert call_with_time_limit(lambda: ctrl.act(None), LIMIT).v == 0.05
    else:
        with pytest.raises(EpisodeTimeout):
            call_with_time_limit(lambda: ctrl.act(None), LIMIT)
