"""The JIT compile clock: seconds this process spent compiling numba code.

A wall-time limit is a guard against hung controllers, not against a first run: the numba
kernels of navsim and of the controllers compile on first use (or load from their on-disk
cache), which on a fresh or busy machine can take longer than an episode's limit. The
episode loop (:func:`navsim.episode.run.run_episode`) and the harness's watchdog
(``benchmarks.watchdog``) therefore leave the time spent compiling out of the limit: they
read :func:`compile_seconds` when the plain wall clock says the limit has passed, and only
then.

The clock listens to numba's ``numba:compile`` event (``numba.core.event``), counting the
outermost compilation only (a compilation that compiles others is counted once, as numba's
``TimingListener`` does), including the one running now. It is installed on first use;
without numba it reads 0.

>>> before = compile_seconds()
>>> compile_seconds() >= before >= 0.0
True
"""

from __future__ import annotations

import threading
import time
from typing import Any

_LOCK = threading.Lock()
_STATE = {"done": 0.0, "depth": 0, "since": 0.0}  # seconds done, open depth, open since
_INSTALLED: list[Any] = []  # the listener, once registered (or None without numba)


def _install() -> None:
    """Register the listener with numba's event system (once per process)."""
    with _LOCK:
        if _INSTALLED:
            return
        try:  # numba is a dependency; a process without it has nothing to count
            from numba.core import event
        except ImportError:  # pragma: no cover - numba is always installed with navsim
            _INSTALLED.append(None)
            return

        class _Clock(event.Listener):  # type: ignore[misc]
            def on_start(self, ev: Any) -> None:
                with _LOCK:
                    if _STATE["depth"] == 0:
                        _STATE["since"] = time.perf_counter()
                    _STATE["depth"] += 1

            def on_end(self, ev: Any) -> None:
                with _LOCK:
                    _STATE["depth"] -= 1
                    if _STATE["depth"] == 0:
                        _STATE["done"] += time.perf_counter() - _STATE["since"]

        listener = _Clock()
        event.register("numba:compile", listener)
        _INSTALLED.append(listener)


def compile_seconds() -> float:
    """Seconds [s] this process has spent compiling numba code, the compilation now included."""
    if not _INSTALLED:
        _install()
    with _LOCK:
        open_for = time.perf_counter() - _STATE["since"] if _STATE["depth"] else 0.0
        return _STATE["done"] + open_for


def compiling() -> bool:
    """True while a numba compilation is running (in any thread)."""
    if not _INSTALLED:
        _install()
    with _LOCK:
        return _STATE["depth"] > 0
