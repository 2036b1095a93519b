"""Compiled (numba) physics stepping: a control period's pymunk steps in one call.

The simulation loop's Python overhead per physics step (the motion laws, their pymunk
writes, the robot's drive and the step) cost more than Chipmunk's step itself. Here the
same Chipmunk functions are called from compiled code, by address: :func:`advance` runs
``n`` steps (laws, writes, drive, ``cpSpaceStep``), :func:`read_bodies` reads the state of
a list of bodies (and moves the scene geometry's moving circles there), and
:func:`advance_and_read` does both in one call (:func:`advance_read_scan` also the robot's
scan, :mod:`navsim._raykernel`). Python contact callbacks still run inside ``cpSpaceStep`` (cffi takes the
GIL, which a compiled function without ``nogil`` holds).

Its readable twin is the Python step of :meth:`navsim.world.World.step_physics` (laws from
:mod:`navsim.motion`, the drive of :meth:`navsim.robot.DiffDriveRobot.drive`): the same
Chipmunk calls with the same values in the same order, so both give bitwise-equal worlds
(``tests/navsim/test_pymunk_fast_path.py``). Only functions whose arguments are pointers
and doubles are called (no struct passed or returned by value, so the calls hold on every
64-bit ABI); positions and velocities go through pymunk's batch iterators
(``pmSpaceBody{Set,Get}IteratorFuncBatched``, one body at a time) and a scratch array that
is the iterators' float buffer. The addresses and buffers come from
:class:`navsim._pymunk.Stepper`; this module imports nothing of pymunk.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from llvmlite import ir
from numba import types
from numba.extending import intrinsic

from navsim._jit import fresh_caches
from navsim._lawkernel import law_position
from navsim._raykernel import cast_kernel

fresh_caches("navsim")  # its numba caches true to the sources (navsim._jit)

# ctx slots (navsim._pymunk.Stepper fills them)
STEP, ANGLE, ANGVEL, SET, GET, SPACE, ROBOT, CONTROL = 0, 1, 2, 3, 4, 5, 6, 7
SET_POS_VEL, SET_VEL, SET_VEL_ANGVEL, GET_STATE = 8, 9, 10, 11
ARB, POW, GET_ARB = 12, 13, 14
CTX = 15
# mover rows (int64): law kind, first path row, path rows, body, driven body, kinematic
M_KIND, M_START, M_COUNT, M_BODY, M_DRIVEN, M_KINEMATIC = 0, 1, 2, 3, 4, 5
MOVER = 6

_I8P = ir.IntType(8).as_pointer()


@intrinsic
def _call_v_pd(typingctx, fn, p, d):  # type: ignore[no-untyped-def]
    """Call ``void fn(void *, double)`` at address ``fn``."""
    sig = types.void(types.intp, types.intp, types.float64)

    def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
        fnty = ir.FunctionType(ir.VoidType(), [_I8P, ir.DoubleType()])
        f = builder.inttoptr(args[0], fnty.as_pointer())
        builder.call(f, [builder.inttoptr(args[1], _I8P), args[2]])
        return context.get_dummy_value()

    return sig, codegen


@intrinsic
def _call_d_p(typingctx, fn, p):  # type: ignore[no-untyped-def]
    """Call ``double fn(void *)`` at address ``fn``."""
    sig = types.float64(types.intp, types.intp)

    def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
        fnty = ir.FunctionType(ir.DoubleType(), [_I8P])
        f = builder.inttoptr(args[0], fnty.as_pointer())
        return builder.call(f, [builder.inttoptr(args[1], _I8P)])

    return sig, codegen


def _pointer_intrinsic(element):  # type: ignore[no-untyped-def]
    """An intrinsic turning an address into a typed pointer (for numba.carray views)."""

    @intrinsic
    def pointer(typingctx, address):  # type: ignore[no-untyped-def]
        ptr = types.CPointer(element)
        sig = ptr(types.intp)

        def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
            return builder.inttoptr(args[0], context.get_value_type(ptr))

        return sig, codegen

    return pointer


_f64_ptr = _pointer_intrinsic(types.float64)
_i64_ptr = _pointer_intrinsic(types.int64)
_i32_ptr = _pointer_intrinsic(types.int32)


@intrinsic
def _call_d_dd(typingctx, fn, x, y):  # type: ignore[no-untyped-def]
    """Call ``double fn(double, double)`` at address ``fn`` (opaque: never folded by LLVM)."""
    sig = types.float64(types.intp, types.float64, types.float64)

    def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
        fnty = ir.FunctionType(ir.DoubleType(), [ir.DoubleType(), ir.DoubleType()])
        f = builder.inttoptr(args[0], fnty.as_pointer())
        return builder.call(f, [args[1], args[2]])

    return sig, codegen


@intrinsic
def _call_v_pp(typingctx, fn, p, q):  # type: ignore[no-untyped-def]
    """Call ``void fn(void *, void *)`` at address ``fn``."""
    sig = types.void(types.intp, types.intp, types.intp)

    def codegen(context, builder, signature, args):  # type: ignore[no-untyped-def]
        fnty = ir.FunctionType(ir.VoidType(), [_I8P, _I8P])
        f = builder.inttoptr(args[0], fnty.as_pointer())
        builder.call(f, [builder.inttoptr(args[1], _I8P), builder.inttoptr(args[2], _I8P)])
        return context.get_dummy_value()

    return sig, codegen


@numba.njit(cache=True, inline="always")
def _write(ctx, num, body, data):  # type: ignore[no-untyped-def]
    """Write the scratch values into ``body`` (the fields of batch ``data``)."""
    num[0] = 0
    _call_v_pp(ctx[SET], body, ctx[data])


@numba.njit(cache=True, inline="always")
def _contact_sums(ctx, scratch, num, ints, int_num, acols, arbiters, sums):  # type: ignore[no-untyped-def]
    """What :meth:`navsim.contacts.ContactLog.post_solve` adds, for every open contact.

    The arbiter iterator reads the step's total impulse, the normal and the contact points
    (``cpArbiterTotalImpulse``, ``cpArbiterGetNormal``, ``cpArbiterGetPointA/B``); the depth is
    ``cpArbiterGetContactPointSet``'s dot product, (B - A) . n, and the impulse's length goes
    through the C library's ``pow`` as Python's ``x**2`` does.
    """
    for k in range(arbiters.shape[0]):
        if arbiters[k] == 0:
            continue
        num[0] = 0
        int_num[0] = 0
        _call_v_pp(ctx[ARB], arbiters[k], ctx[GET_ARB])
        ix, iy = scratch[acols[0]], scratch[acols[0] + 1]
        sq = _call_d_dd(ctx[POW], abs(ix), 2.0) + _call_d_dd(ctx[POW], abs(iy), 2.0)
        sums[k, 0] += math.sqrt(sq)
        nx, ny = scratch[acols[1]], scratch[acols[1] + 1]
        for i in range(ints[0]):
            a, b = acols[2 + 2 * i], acols[3 + 2 * i]
            d = (scratch[b] - scratch[a]) * nx + (scratch[b + 1] - scratch[a + 1]) * ny
            if -d > sums[k, 1]:
                sums[k, 1] = -d


@numba.njit(cache=True)
def advance(  # noqa: PLR0913
    n: int,
    steps: int,
    h: float,
    v: float,
    w: float,
    ctx: np.ndarray,  # (CTX,) int64 addresses
    scratch: np.ndarray,  # float64, the batch iterators' float buffer
    num: np.ndarray,  # int32 view of that buffer's fill count
    movers: np.ndarray,  # (k, MOVER) int64, law-driven movers only
    params: np.ndarray,  # (k, 8) law parameters
    paths: np.ndarray,  # (m, 4) patrol polylines
    next_pos: np.ndarray,  # (k, 2) each law's position at the coming step's start (updated)
    ints: np.ndarray,  # the arbiter iterator's integer buffer
    int_num: np.ndarray,  # int32 view of its fill count
    acols: np.ndarray,  # where it puts impulse, normal, A1, B1, A2, B2 (navsim._pymunk)
    arbiters: np.ndarray,  # open contacts' arbiter addresses (0: none); empty: not here
    sums: np.ndarray,  # their (impulse [N s], largest depth [m]), updated after each step
) -> None:
    """``n`` physics steps of length ``h`` [s] after ``steps`` done, the robot driven at (v, w).

    An external mover is a law like the others (a segment, :class:`navsim.motion.SegmentLaw`):
    the world stops the call at its driver's updates and rewrites its ``params`` row there.
    """
    for i in range(n):
        t_next = (steps + i + 1) * h
        for j in range(movers.shape[0]):
            m = movers[j]
            x, y = next_pos[j, 0], next_pos[j, 1]
            nx, ny = law_position(m[M_KIND], params[j], paths, m[M_START], m[M_COUNT], t_next)
            if m[M_KINEMATIC]:
                scratch[0], scratch[1] = x, y
                scratch[2], scratch[3] = (nx - x) / h, (ny - y) / h
                _write(ctx, num, m[M_BODY], SET_POS_VEL)
            else:
                scratch[0], scratch[1] = (nx - x) / h, (ny - y) / h
                _write(ctx, num, m[M_DRIVEN], SET_VEL)
            next_pos[j, 0], next_pos[j, 1] = nx, ny
        b = ctx[ROBOT]
        a = _call_d_p(ctx[ANGLE], b) + _call_d_p(ctx[ANGVEL], b) * h + 0.5 * w * h
        half = 0.5 * w * h
        chord = v if abs(half) < 1e-12 else v * math.sin(half) / half
        scratch[0], scratch[1], scratch[2] = chord * math.cos(a), chord * math.sin(a), w
        _write(ctx, num, ctx[CONTROL], SET_VEL_ANGVEL)
        _call_v_pd(ctx[STEP], ctx[SPACE], h)
        _contact_sums(ctx, scratch, num, ints, int_num, acols, arbiters, sums)


@numba.njit(cache=True)
def read_bodies(
    ctx: np.ndarray,
    scratch: np.ndarray,
    num: np.ndarray,
    columns: np.ndarray,  # (5,) int64: where the iterator puts x, y, angle, vx, vy
    bodies: np.ndarray,  # (k,) int64 body addresses
    out: np.ndarray,  # (k, 6): x, y, angle, vx, vy, angular velocity
    circle_index: np.ndarray,  # (c,) moving circles of the scene geometry
    circle_rows: np.ndarray,  # (c,) their bodies' rows in ``out``
    circles: np.ndarray,  # (3, n) the scene geometry's circles (centres updated)
) -> None:
    """The state of every body in ``bodies`` (``cpBodyGet*``, as pymunk's properties).

    Then the moving circles of the scene geometry are put at their bodies' positions, as
    :meth:`navsim.sensors.SceneGeometry.refresh` does.
    """
    for j in range(bodies.shape[0]):
        num[0] = 0
        _call_v_pp(ctx[GET], bodies[j], ctx[GET_STATE])
        for c in range(5):
            out[j, c] = scratch[columns[c]]
        out[j, 5] = _call_d_p(ctx[ANGVEL], bodies[j])
    for k in range(circle_index.shape[0]):
        circles[0, circle_index[k]] = out[circle_rows[k], 0]
        circles[1, circle_index[k]] = out[circle_rows[k], 1]


@numba.njit(cache=True)
def advance_and_read(  # noqa: PLR0913
    n: int,
    steps: int,
    h: float,
    v: float,
    w: float,
    ctx: np.ndarray,
    scratch: np.ndarray,
    num: np.ndarray,
    movers: np.ndarray,
    params: np.ndarray,
    paths: np.ndarray,
    next_pos: np.ndarray,
    ints: np.ndarray,
    int_num: np.ndarray,
    acols: np.ndarray,
    arbiters: np.ndarray,
    sums: np.ndarray,
    columns: np.ndarray,
    bodies: np.ndarray,
    out: np.ndarray,
    circle_index: np.ndarray,
    circle_rows: np.ndarray,
    circles: np.ndarray,
) -> None:
    """:func:`advance`, then :func:`read_bodies` at the new state (one call per control period)."""
    advance(n, steps, h, v, w, ctx, scratch, num, movers, params, paths, next_pos,
            ints, int_num, acols, arbiters, sums)  # fmt: skip
    read_bodies(ctx, scratch, num, columns, bodies, out, circle_index, circle_rows, circles)


@numba.njit(cache=True)
def advance_read_scan(  # noqa: PLR0913
    n: int,
    steps: int,
    h: float,
    v: float,
    w: float,
    ctx: np.ndarray,
    scratch: np.ndarray,
    num: np.ndarray,
    movers: np.ndarray,
    params: np.ndarray,
    paths: np.ndarray,
    next_pos: np.ndarray,
    ints: np.ndarray,
    int_num: np.ndarray,
    acols: np.ndarray,
    arbiters: np.ndarray,
    sums: np.ndarray,
    columns: np.ndarray,
    bodies: np.ndarray,
    out: np.ndarray,
    circle_index: np.ndarray,
    circle_rows: np.ndarray,
    circles: np.ndarray,
    rel: np.ndarray,  # the sensor: ray angles [rad], range and min range [m], mount offset [m]
    sensor: np.ndarray,  # (max_range, min_range, offset x, offset y, a0, step, mode)
    segments: np.ndarray,
    box: np.ndarray,
    index: np.ndarray,
    seen: np.ndarray,
    ranges: np.ndarray,
) -> float:
    """:func:`advance_and_read`, then the robot's scan at the new state into ``ranges``.

    As :meth:`navsim.sensors.RangeSensor.scan` without noise: the robot's pose is row 0 of
    ``out`` with its heading wrapped to [-pi, pi) (:func:`navsim.geometry.wrap_angle`), the
    rays leave from the mount point and readings below ``min_range`` read ``min_range``.
    Returns the shortest reading.
    """
    advance_and_read(n, steps, h, v, w, ctx, scratch, num, movers, params, paths, next_pos,
                     ints, int_num, acols, arbiters, sums, columns, bodies, out,
                     circle_index, circle_rows, circles)  # fmt: skip
    x, y = out[0, 0], out[0, 1]
    theta = (out[0, 2] + math.pi) % (2.0 * math.pi) - math.pi
    max_range, min_range, dx, dy = sensor[0], sensor[1], sensor[2], sensor[3]
    if dx != 0.0 or dy != 0.0:  # Pose.to_world
        c, s = math.cos(theta), math.sin(theta)
        x, y = x + c * dx - s * dy, y + s * dx + c * dy
    a0, step, mode = sensor[4], sensor[5], int(sensor[6])
    shortest = cast_kernel(x, y, theta, rel, max_range, a0, step, mode, circles, segments, box,
                           index, seen, ranges)  # fmt: skip
    if min_range > 0.0:
        for k in range(ranges.shape[0]):
            if ranges[k] < min_range:  # np.maximum(r, min_range)
                ranges[k] = min_range
        shortest = max(shortest, min_range)
    return shortest


# :func:`period`'s descriptor: one (address, rows, columns) triple per array, in this order
# (the arguments of advance_read_scan after n, steps, h, v, w); navsim.world builds it.
DESCRIPTOR = (
    ("ctx", "i8", 1), ("scratch", "f8", 1), ("num", "i4", 1), ("movers", "i8", 2),
    ("params", "f8", 2), ("paths", "f8", 2), ("next_pos", "f8", 2), ("ints", "i8", 1),
    ("int_num", "i4", 1), ("acols", "i8", 1), ("arbiters", "i8", 1), ("sums", "f8", 2),
    ("columns", "i8", 1), ("bodies", "i8", 1), ("out", "f8", 2), ("circle_index", "i8", 1),
    ("circle_rows", "i8", 1), ("circles", "f8", 2), ("rel", "f8", 1), ("sensor", "f8", 1),
    ("segments", "f8", 2), ("box", "f8", 1), ("index", "i8", 1), ("seen", "i8", 1),
)  # fmt: skip


@numba.njit(cache=True, inline="always")
def f64_1d(d, k):  # type: ignore[no-untyped-def]
    """The 1-D float64 array of descriptor ``d``'s triple ``k`` (address, rows, columns)."""
    return numba.carray(_f64_ptr(d[3 * k]), (d[3 * k + 1],))


@numba.njit(cache=True, inline="always")
def f64_2d(d, k):  # type: ignore[no-untyped-def]
    """The 2-D float64 array of descriptor ``d``'s triple ``k``."""
    return numba.carray(_f64_ptr(d[3 * k]), (d[3 * k + 1], d[3 * k + 2]))


@numba.njit(cache=True, inline="always")
def i64_1d(d, k):  # type: ignore[no-untyped-def]
    """The 1-D int64 array of descriptor ``d``'s triple ``k``."""
    return numba.carray(_i64_ptr(d[3 * k]), (d[3 * k + 1],))


@numba.njit(cache=True, inline="always")
def i64_2d(d, k):  # type: ignore[no-untyped-def]
    """The 2-D int64 array of descriptor ``d``'s triple ``k``."""
    return numba.carray(_i64_ptr(d[3 * k]), (d[3 * k + 1], d[3 * k + 2]))


@numba.njit(cache=True, inline="always")
def i32_1d(d, k):  # type: ignore[no-untyped-def]
    """The 1-D int32 array of descriptor ``d``'s triple ``k``."""
    return numba.carray(_i32_ptr(d[3 * k]), (d[3 * k + 1],))


@numba.njit(cache=True)
def period(
    n: int, steps: int, h: float, v: float, w: float, d: np.ndarray, scan: bool, ranges: np.ndarray
) -> float:
    """:func:`advance_read_scan` (``scan``) or :func:`advance_and_read`, in one argument.

    The arrays are given by the descriptor ``d`` (:data:`DESCRIPTOR`), one array argument
    instead of 24, as numba checks every argument's type at every call. Returns the scan's
    shortest reading (NaN without a scan).
    """
    args = (i64_1d(d, 0), f64_1d(d, 1), i32_1d(d, 2), i64_2d(d, 3), f64_2d(d, 4), f64_2d(d, 5), f64_2d(d, 6),
            i64_1d(d, 7), i32_1d(d, 8), i64_1d(d, 9), i64_1d(d, 10), f64_2d(d, 11))  # fmt: skip
    ctx, scratch, num, movers, params, paths, next_pos, ints, int_num, acols, arbiters, sums = args
    columns, bodies, out = i64_1d(d, 12), i64_1d(d, 13), f64_2d(d, 14)
    circle_index, circle_rows, circles = i64_1d(d, 15), i64_1d(d, 16), f64_2d(d, 17)
    if not scan:
        advance_and_read(n, steps, h, v, w, ctx, scratch, num, movers, params, paths, next_pos,
                         ints, int_num, acols, arbiters, sums, columns, bodies, out,
                         circle_index, circle_rows, circles)  # fmt: skip
        return math.nan
    return advance_read_scan(n, steps, h, v, w, ctx, scratch, num, movers, params, paths,
                             next_pos, ints, int_num, acols, arbiters, sums, columns, bodies,
                             out, circle_index, circle_rows, circles, f64_1d(d, 18), f64_1d(d, 19),
                             f64_2d(d, 20), f64_1d(d, 21), i64_1d(d, 22), i64_1d(d, 23), ranges)  # fmt: skip


@numba.njit(cache=True)
def period_pair(
    n: int, steps: int, h: float, v: float, w: float, d: np.ndarray, scan: bool, ranges: np.ndarray
) -> tuple[float, int]:
    """:func:`period` and 0: the (shortest reading, result) a world's compiled call reads."""
    return period(n, steps, h, v, w, d, scan, ranges), 0
