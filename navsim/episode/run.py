"""Running one episode to its end: :func:`run_episode`.

A controller that raises, or returns a non-finite or malformed command, ends the episode as
:attr:`~navsim.trajectory.Outcome.ERROR` with its message kept; so does a controller that
needs the disc detector on a scenario without one, or whose ``reset`` raises.
"""

from __future__ import annotations

import math
import time as _time
from collections.abc import Mapping
from types import MappingProxyType
from typing import Any

import numpy as np

from navsim._jit import compile_seconds
from navsim.control import Command, Observation
from navsim.episode.loop import Episode
from navsim.episode.termination import termination_reason
from navsim.registry import controller_params, make_controller
from navsim.specs import ScenarioSpec
from navsim.trajectory import EpisodeResult, Outcome

_NAN = math.nan
_NO_FLOATS = np.zeros(0)


def _bad_command(cmd: Any) -> str | None:
    """Why ``cmd`` is not a usable command, or None."""
    if _plain(cmd):
        return None  # the common case, checked without conversions
    if not hasattr(cmd, "v") or not hasattr(cmd, "w"):
        return f"act() returned {type(cmd).__name__}, not a Command"
    try:
        v, w = float(cmd.v), float(cmd.w)
    except (TypeError, ValueError):
        return f"act() returned a command with non-numeric v={cmd.v!r}, w={cmd.w!r}"
    if not (math.isfinite(v) and math.isfinite(w)):
        return f"act() returned a non-finite command v={v}, w={w}"
    diags = getattr(cmd, "diagnostics", None)
    if diags is None or not isinstance(diags, Mapping):
        return "act() returned a command whose diagnostics is not a mapping"
    return None


def _plain(cmd: Any) -> bool:
    """True for a :class:`Command` of finite floats with frozen diagnostics (the common case)."""
    return (
        type(cmd) is Command
        and type(cmd.v) is float
        and type(cmd.w) is float
        and math.isfinite(cmd.v)
        and math.isfinite(cmd.w)
        and type(cmd.diagnostics) is MappingProxyType  # the command froze a mapping
    )


def _start(ep: Episode, controller: Any) -> EpisodeResult | None:
    """Check the controller's sensor needs and reset it; a failed episode's result, or None."""
    need = set(getattr(controller, "requires", ()) or ())
    if "discs" in need and ep.scenario.disc_detector is None:
        return ep.finish(
            Outcome.ERROR,
            "controller needs the disc detector; the scenario declares no disc_detector",
            "missing disc_detector",
        )
    try:
        controller.reset(robot=ep.scenario.robot, seed=ep.controller_seed)
    except Exception as exc:
        msg = f"reset() raised {type(exc).__name__}: {exc}"
        return ep.finish(Outcome.ERROR, msg, msg)
    return None


def run_episode(
    scenario: ScenarioSpec | str,
    controller: Any,
    *,
    seed: int = 0,
    params: Mapping[str, Any] | None = None,
    record_physics: bool = False,
    observer: Any = None,
    max_wall_time: float | None = None,
) -> EpisodeResult:
    """Run one episode of ``controller`` on ``scenario`` with ``seed``.

    Args:
        scenario: a spec or a name/path (random parts are resolved from ``seed``).
        controller: a controller instance, or a registered name / ``"module:Class"``
            (built with ``params``).
        seed: the episode seed.
        params: controller parameters when ``controller`` is a name.
        record_physics: also record poses at every physics step (for the collision oracle).
        observer: optional watcher, e.g. ``navsim.render.video.VideoRecorder``.
        max_wall_time: end the episode as an error after this many wall-clock seconds [s]
            (numba compiling its or the controller's kernels on first use not counted).

    Returns:
        The :class:`EpisodeResult`; the same scenario, controller and seed give
        bitwise-identical trajectories.
    """
    if isinstance(controller, str):
        controller = make_controller(controller, **dict(params or {}))
    info = getattr(controller, "info", None)
    ep = Episode(
        scenario,
        seed=seed,
        record_physics=record_physics,
        observer=observer,
        controller_name=getattr(info, "name", type(controller).__name__),
        controller_version=str(getattr(info, "version", "")),
        params=controller_params(controller),
        controller=controller,
    )
    failed = _start(ep, controller)
    if failed is not None:
        return failed
    return _loop(ep, controller, max_wall_time)


def _loop(ep: Episode, controller: Any, max_wall_time: float | None) -> EpisodeResult:
    """Observe, check, act and step until the episode ends; its result.

    Hands the episode to :func:`_compiled_loop` as soon as every period can be one compiled
    call (at once, or once the time limit's clock starts), with the state observed and
    checked.
    """
    clock = _time.perf_counter
    observe, check, step_vw = ep.observe, ep.check, ep.step_vw  # looked up once: hot loop
    act = controller.act
    t_start, jit_start = clock(), compile_seconds()
    while True:
        obs = observe()
        if check() is not None:
            return ep.finish()
        if ep.compiled_loop_ready():
            return _compiled_loop(ep, act, obs, max_wall_time, t_start, jit_start)
        t0 = clock()
        try:
            cmd = act(obs)
        except Exception as exc:
            return _act_failed(ep, exc)
        ended = _apply(ep, cmd, clock() - t0, step_vw)
        if isinstance(ended, EpisodeResult):
            return ended
        if ended is None and max_wall_time is not None and clock() - t_start > max_wall_time:
            if _past(max_wall_time, t_start, jit_start):
                return _too_long(ep, max_wall_time)


def _compiled_loop(  # noqa: PLR0913
    ep: Episode, act: Any, obs: Observation, max_wall_time: float | None, t_start: float,
    jit_start: float,
) -> EpisodeResult:  # fmt: skip
    """:func:`_loop` with each period's Python flattened: act, one compiled call, observe.

    The same periods as the step-wise loop, without its layers (they cost as much as a simple
    controller): the controller, :func:`navsim.episode._kernel.control_period` (the rule at
    the new state included) called as :meth:`navsim.world.World.advance_compiled` calls it,
    the world's counters moved as it moves them (its private fields, on purpose), and
    :meth:`navsim.world.World.observation`. One hot loop, kept whole. Starts from ``obs``,
    observed and checked, once :meth:`Episode.compiled_loop_ready` holds (then to the end);
    ``tests/navsim/test_episode_kernel.py`` compares it with the step-wise loop bit for bit.
    """
    clock = _time.perf_counter
    world, rec, lim, e, h = ep.world, ep.recorder, ep.scenario.limits, ep.state_array(), ep.world.h
    kernel, n, sensor, goal = ep.kernel(), lim.physics_substeps, world.sensor, ep.scenario.goal
    c, log = world.compiled(), world.log
    if log.python_post_solve_on and c.stepper.compiled_contacts:
        log.python_post_solve(False)  # the kernel adds the contact sums (no Python step follows)
    beams = c.beams
    observe, plain, call, scan = world.observe, _plain, kernel, beams > 0
    # after a compiled period, World.observation builds the observation from the scan the
    # kernel wrote (world without a disc detector; with a range sensor, a compiled scan)
    fast = world.detector is None and (beams > 0 or sensor is None)
    observation = world.observation
    external = bool(world.movers) and any(m.external for m in world.movers)
    last_min = _NAN if obs.scan is None else sensor.last_min  # type: ignore[union-attr]
    while True:
        t0 = clock()
        try:
            cmd = act(obs)
        except Exception as exc:
            ep.observed(obs, last_min)
            return _act_failed(ep, exc)
        dt = clock() - t0
        if plain(cmd):
            v, w, k = cmd.v, cmd.w, rec.rows
            if k >= rec.room:
                rec.make_room()
            if external:
                world.update_movers()  # at a period start, as step_vw's call asks it
            d = c.descriptor if log.arbiters is c.arbiters else c.period_descriptor(log)
            steps = world.steps
            # the scan goes into the recorder's row k of scans (an empty ranges)
            shortest, code = call(n, steps, h, v, w, d, scan, _NO_FLOATS, dt, last_min, e,
                                  rec.descriptor, k, True)  # fmt: skip
            if call is kernel:  # from the second period on, without the dispatcher's checks
                args = (n, steps, h, v, w, d, scan, _NO_FLOATS, dt, last_min, e,
                        rec.descriptor, k, True)  # fmt: skip
                call = _entry_point(ep, args)
            steps += n  # World._call_compiled's moves (no moving polygons here)
            ranges = rec.scans[k - rec.scan_base] if beams else None
            world.steps = world._state_steps = steps
            world._t_next = steps * h
            rec.written(cmd.diagnostics)
            ended = termination_reason(code, lim, goal) if code else None
            fresh = fast and ended is None
            if beams and not fresh:
                world._scanned = (steps, ranges, shortest)  # for observe()
        else:
            fresh = False
            ended = _stepwise_period(ep, cmd, dt, obs, last_min)
            if isinstance(ended, EpisodeResult):
                return ended
            e = ep.state_array()  # the Python period's progress and command, for the kernel
        if ended is not None:
            if ep.outcome is None:
                ep.end(*ended)
            ep.observe()
            return ep.finish()
        if max_wall_time is not None and clock() - t_start > max_wall_time:
            if _past(max_wall_time, t_start, jit_start):
                ep.observed(obs, last_min)  # the last observation, as the step-wise loop has
                return _too_long(ep, max_wall_time)
        if fresh:  # observe()'s observation, built without its checks
            obs, last_min = observation(ranges, shortest), shortest
        else:
            obs = observe()
            last_min = _NAN if obs.scan is None else sensor.last_min  # type: ignore[union-attr]


def _stepwise_period(
    ep: Episode, cmd: Any, dt: float, obs: Observation, last_min: float
) -> EpisodeResult | tuple[Outcome | None, str] | None:
    """A command that is not plain, checked and stepped by the step-wise episode.

    Returns the failed episode's result (a bad command), the (outcome, reason) the period
    ended with, or None.
    """
    ep.observed(obs, last_min)
    result = _apply(ep, cmd, dt, ep.step_vw)
    if isinstance(result, EpisodeResult):
        return result
    if result is None and ep.check() is None:
        return None
    return ep.outcome, ""


_ENTRY: list[Any] = []  # the compiled loop's overload, once found (its argument types never vary)


def _entry_point(ep: Episode, args: tuple) -> Any:
    """The episode's kernel called direct for arguments like ``args`` (``_kernel.entry_point``).

    The compiled loop's arguments have the same types in every episode (ints, floats, a bool and
    C arrays of fixed dtypes), so the overload is looked up once per process (typing its 14
    arguments costs about 0.1 ms).
    """
    if not _ENTRY:
        from navsim.episode._kernel import entry_point  # lazy: numba only when an episode runs

        call = entry_point(ep.kernel(), args)
        if call is ep.kernel():
            return call  # no overload for these types (yet): not kept
        _ENTRY.append(call)
    return _ENTRY[0]


def _apply(ep: Episode, cmd: Any, dt: float, step_vw: Any) -> Outcome | EpisodeResult | None:
    """Step ``cmd``; the outcome it led to, or the failed episode's result for a bad command."""
    if _plain(cmd):  # ep.step(cmd, dt) without converting floats to floats
        return step_vw(cmd.v, cmd.w, dt, cmd.diagnostics)
    bad = _bad_command(cmd)
    if bad is not None:
        return ep.finish(Outcome.ERROR, f"{bad} at t={ep.time:.3f} s", bad)
    return ep.step(cmd, dt)


def _act_failed(ep: Episode, exc: Exception) -> EpisodeResult:
    msg = f"act() raised {type(exc).__name__}: {exc}"
    return ep.finish(Outcome.ERROR, f"{msg} at t={ep.time:.3f} s", msg)


def _past(limit: float, t_start: float, jit_start: float) -> bool:
    """True when the episode has run longer than ``limit`` [s] since ``t_start``.

    The numba compilation since the compile clock read ``jit_start`` is left out
    (:mod:`navsim._jit`): a kernel compiled on first use is no hung controller.
    """
    return _time.perf_counter() - t_start - (compile_seconds() - jit_start) > limit


def _too_long(ep: Episode, max_wall_time: float) -> EpisodeResult:
    msg = f"exceeded the wall-time limit of {max_wall_time:g} s"
    return ep.finish(Outcome.ERROR, f"{msg} at t={ep.time:.3f} s", msg)
