"""The per-episode wall-time limit: one watchdog thread per process interrupts a hung episode.

:func:`call_with_time_limit` runs a function in the calling thread and raises
:class:`EpisodeTimeout` in it once the limit has passed. The exception is injected between
bytecodes (``PyThreadState_SetAsyncExc``), so a pure-Python hang is interrupted in any thread.
Code stuck inside C for ``grace`` more seconds ends the process when it is a worker process
(the parent then records a failed row); in the main process that case cannot be interrupted.
Time spent compiling numba code (:mod:`navsim._jit`'s clock: navsim's and the controllers'
kernels on first use) moves the deadline back by as much: a first run is no hang.
"""

from __future__ import annotations

import ctypes
import multiprocessing
import os
import threading
import time
from collections.abc import Callable
from typing import Any

from navsim._jit import compile_seconds, compiling

HARD_EXIT_GRACE = 10.0  # [s] after the wall-time limit before a stuck worker process exits
HARD_EXIT_STATUS = 70  # exit status of a worker process ended by the watchdog


class EpisodeTimeout(BaseException):  # noqa: N818 - BaseException so controllers cannot swallow it
    """Raised asynchronously in the thread running an episode past its wall-time limit."""


def _async_raise(thread_id: int, exc: type[BaseException]) -> None:
    ctypes.pythonapi.PyThreadState_SetAsyncExc(ctypes.c_ulong(thread_id), ctypes.py_object(exc))


def _in_child_process() -> bool:
    return multiprocessing.parent_process() is not None


class _Watchdog:
    """One daemon thread per process that interrupts the episode running past its deadline."""

    def __init__(self) -> None:
        self.cond = threading.Condition()
        # token, thread id, deadline, grace, the compile clock when armed, seconds granted for it
        self.job: tuple[int, int, float, float, float, float] | None = None
        self.token = 0
        self.thread: threading.Thread | None = None

    def arm(self, limit: float, grace: float) -> int:
        """Watch the calling thread for ``limit`` seconds [s]; returns the job's token."""
        with self.cond:
            if self.thread is None or not self.thread.is_alive():
                self.thread = threading.Thread(
                    target=self._loop, name="navsim-watchdog", daemon=True
                )
                self.thread.start()
            self.token += 1
            start = time.monotonic() + limit
            self.job = (self.token, threading.get_ident(), start, grace, compile_seconds(), 0.0)
            self.cond.notify()
            return self.token

    def disarm(self, token: int) -> None:
        """Stop watching the job ``token`` (no-op when another job replaced it)."""
        with self.cond:
            if self.job is not None and self.job[0] == token:
                self.job = None
                self.cond.notify()

    def _loop(self) -> None:
        hard = _in_child_process()
        while True:
            with self.cond:
                while self.job is None:
                    self.cond.wait()
                token, tid, deadline, grace, jit0, granted = self.job
                left = deadline - time.monotonic()
                if left > 0:
                    self.cond.wait(left)
                    continue
                owed = compile_seconds() - jit0 - granted  # compiling since the last look
                if owed > 0.0 or compiling():
                    later = deadline + max(owed, 0.0) + (0.1 if compiling() else 0.0)
                    self.job = (token, tid, later, grace, jit0, granted + max(owed, 0.0))
                    continue
                _async_raise(tid, EpisodeTimeout)
                # keep the job armed: if the thread does not come back, end the process
                self.cond.wait(grace)
                if not hard or self.job is None or self.job[0] != token:
                    if self.job is not None and self.job[0] == token:
                        self.job = None
                    continue
            os._exit(HARD_EXIT_STATUS)


_WATCHDOG = _Watchdog()


def call_with_time_limit(
    fn: Callable[[], Any], limit: float, grace: float = HARD_EXIT_GRACE
) -> Any:
    """Run ``fn()`` in this thread; raise :class:`EpisodeTimeout` after ``limit`` seconds [s].

    A worker process still stuck ``grace`` seconds [s] later (inside C code) exits.
    """
    token = _WATCHDOG.arm(limit, grace)
    try:
        return fn()
    finally:
        while True:  # an EpisodeTimeout landing inside disarm() must not leave the job armed
            try:
                _WATCHDOG.disarm(token)
                break
            except EpisodeTimeout:
                continue
