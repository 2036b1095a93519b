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
    t0 = time.perf_counter()
    with event.trigger_event("numba:compile", data={}):
        assert _jit.compiling()
        with event.trigger_event("numba:compile", data={}):
            _busy(0.05)
        _busy(0.05)
    outer = time.perf_counter() - t0
    spent = _jit.compile_seconds() - before
    assert not _jit.compiling()
    # the outer compilation only: counting the nested one too would give outer + 0.05
    assert 0.1 <= spent <= outer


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


# ----------------------------------------------------------------------- fresh caches
def _package(tmp_path: Any, name: str) -> Any:
    """A package with a kernel module that imports a constant from another module."""
    import importlib
    import sys

    root = tmp_path / name
    (root / "__pycache__").mkdir(parents=True)
    (root / "__init__.py").write_text("")
    (root / "consts.py").write_text("SCALE = 2.0\n")
    (root / "other.py").write_text("X = 1\n")
    (root / "_scale_kernel.py").write_text(f"from {name}.consts import SCALE\n")
    sys.path.insert(0, str(tmp_path))
    importlib.invalidate_caches()
    importlib.import_module(name)
    return root


def _cached(root: Any) -> Any:
    """Plant a numba cache file, as numba writes them."""
    f = root / "__pycache__" / "_scale_kernel.scale-3.py311.nbi"
    f.write_text("index")
    return f


def test_fresh_caches_deletes_the_cache_when_a_kernel_or_what_it_imports_changes(
    tmp_path, monkeypatch
):
    import os

    root = _package(tmp_path, "jitpkg")
    assert {p.name for p in _jit.kernel_sources("jitpkg")} == {"_scale_kernel.py", "consts.py"}

    def check() -> None:  # as a new process would
        monkeypatch.setattr(_jit, "_FRESH", set())
        _jit.fresh_caches("jitpkg")

    planted = _cached(root)
    check()  # no stamp yet: whatever was cached may be stale
    assert not planted.exists() and (root / "__pycache__" / _jit.STAMP).is_file()
    planted = _cached(root)
    check()  # nothing changed: kept
    assert planted.exists()
    (root / "other.py").write_text("X = 22\n")  # no kernel imports it: kept
    check()
    assert planted.exists()
    consts = root / "consts.py"
    consts.write_text("SCALE = 3.0\n")  # a constant compiled into the kernel changed
    os.utime(consts, ns=(1, 1))
    check()
    assert not planted.exists()
