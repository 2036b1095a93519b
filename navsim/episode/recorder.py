"""What an episode records: one row per control step, moving obstacles, and optionally physics.

:class:`Recorder` collects the rows while the episode runs and builds the
:class:`~navsim.trajectory.EpisodeResult` tables at the end: the trajectory (columns
:data:`navsim.trajectory.TRAJECTORY_COLUMNS` plus a ``diag.<key>`` column for every controller
diagnostic), the moving obstacles' long-format track at control rate, and with
``record_physics`` the robot's and moving obstacles' poses at every physics step.

The numbers go into preallocated float arrays (one row per control step, the moving
obstacles' states one slot per record, copied from the world's state array; all doubled when
full), which the compiled control period (:mod:`navsim.episode._kernel`) writes as well,
through :attr:`Recorder.descriptor`; the tables are built from them in one pass at the end.
A row holds only floats and nothing that the garbage collector tracks survives a step
(diagnostics only when a controller gives some), so long episodes do not slow the collector
down.
"""

from __future__ import annotations

import math
from array import array
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pandas as pd

_NAN = math.nan

# The trajectory's columns in row order; ``min_range`` is inserted before ``act_time``.
ROW_COLUMNS = ["t", "x", "y", "theta", "v_cmd", "w_cmd", "v", "w",
               "vr_cmd", "vl_cmd", "vr", "vl", "act_time"]  # fmt: skip
OBSTACLE_COLUMNS = ["t", "id", "x", "y", "theta", "vx", "vy"]
PHYSICS_COLUMNS = ["t", "x", "y", "theta"]
_WIDTH = len(ROW_COLUMNS) + 1  # and min_range
_STATE = 5  # x, y, theta, vx, vy of an obstacle
SCAN_BLOCK = 256  # the compiled loop's scans per block
# The trajectory's columns without diagnostics, as a pandas Index built once: a DataFrame
# given a list of names builds the Index itself, about 0.1 ms of a 60 s episode's 25 ms
_TRAJECTORY_INDEX = pd.Index([*ROW_COLUMNS[:12], "min_range", ROW_COLUMNS[12]])


class Recorder:
    """Row buffers of one episode; :meth:`trajectory` and friends build the tables.

    Args:
        obstacle_ids: the ids of the moving obstacles, in the order of their states.
        state_width: the columns of the states given to :meth:`obstacles` (x, y, theta, vx,
            vy, then any others: the world's state rows), at least 5; kept whole, as a copy
            of a whole row is cheaper than of a slice, and cut to 5 in the tables.
        capacity: control rows to allocate at first (doubled whenever full).
        beams: the scan's rays: the compiled loop has each period's scan written in a row
            of :attr:`scans`, a block of :data:`SCAN_BLOCK` rows from row :attr:`scan_base`
            (read-only to everyone else; a full block is replaced, never refilled, so an
            observation keeps its scan and the block lives as long as one does), 0 without a
            compiled scan.
    """

    def __init__(
        self,
        obstacle_ids: Sequence[str] = (),
        state_width: int = _STATE,
        capacity: int = 64,
        beams: int = 0,
    ) -> None:
        if state_width < _STATE:
            raise ValueError(f"state_width must be at least {_STATE}, got {state_width}")
        self.ids = list(obstacle_ids)
        self.rows = 0  # control rows recorded so far
        self.capacity = max(int(capacity), 1)
        self._width = state_width
        self._rows = np.empty((self.capacity, _WIDTH))  # ROW_COLUMNS + min_range per row
        self._diags: list[tuple[int, Mapping[str, float]]] = []  # (row, non-empty mapping)
        self._records = 0  # moving-obstacle records so far (<= rows + 1)
        self._obstacle_t = np.empty(self.capacity)
        self._obstacles = np.empty((self.capacity, len(self.ids), state_width))
        self._beams = beams
        self.scan_base = 0
        self._scans = np.empty((SCAN_BLOCK, beams))
        self.scans = self._read_only(self._scans)
        self.room = min(self.capacity, SCAN_BLOCK)  # the row where make_room() is due
        self._physics = array("d")  # t, x, y, theta per physics step
        self._physics_t = array("d")
        self._physics_obstacles = array("d")
        self.descriptor = self._describe()

    @staticmethod
    def _read_only(a: np.ndarray) -> np.ndarray:
        view = a.view()
        view.setflags(write=False)
        return view

    def _describe(self) -> np.ndarray:
        """The arrays' (address, rows, columns), then the scan block's first row (and room)."""
        cap = self.capacity
        self.room = min(cap, self.scan_base + SCAN_BLOCK)
        return np.array(
            [self._rows.ctypes.data, cap, _WIDTH, self._obstacle_t.ctypes.data, cap, 0,
             self._obstacles.ctypes.data, cap, len(self.ids) * self._width,
             self._scans.ctypes.data, SCAN_BLOCK, self._beams, self.scan_base],
            dtype=np.int64,
        )  # fmt: skip

    def grow(self) -> None:
        """Double the capacity (the descriptor follows)."""
        cap = self.capacity
        self._rows = np.concatenate((self._rows, np.empty_like(self._rows)))
        self._obstacle_t = np.concatenate((self._obstacle_t, np.empty(cap)))
        self._obstacles = np.concatenate((self._obstacles, np.empty_like(self._obstacles)))
        self.capacity = 2 * cap
        self.descriptor = self._describe()

    def make_room(self) -> None:
        """Room for the compiled period's row :attr:`rows` (and its scan): due at :attr:`room`."""
        k = self.rows
        while k >= self.capacity:
            self.grow()
        if k - self.scan_base >= SCAN_BLOCK:  # a new block; the old one lives while viewed
            self.scan_base = k
            self._scans = np.empty((SCAN_BLOCK, self._beams))
            self.scans = self._read_only(self._scans)
        self.descriptor = self._describe()

    def control_row(self, row: Sequence[float], diagnostics: Mapping[str, float]) -> None:
        """One control step: the ROW_COLUMNS values then the scan's shortest reading, diagnostics.

        The shortest reading [m] is NaN without a scan.
        """
        k = self.rows
        if k == self.capacity:
            self.grow()
        if diagnostics:
            self._diags.append((k, diagnostics))
        self._rows[k] = row
        self.rows = k + 1

    def written(self, diagnostics: Mapping[str, float]) -> None:
        """Count the row (and the movers' record) the compiled period wrote at :attr:`rows`."""
        k = self.rows
        if diagnostics:
            self._diags.append((k, diagnostics))
        self.rows = k + 1
        if self.ids:
            self._records = k + 1

    def obstacles(self, t: float, states: np.ndarray) -> None:
        """Moving obstacles' (x, y, theta, vx, vy, ...) rows, one per obstacle, at time ``t`` [s].

        ``states`` has ``state_width`` columns.
        """
        k = self._records
        if k == self.capacity:
            self.grow()
        self._obstacles[k] = states
        self._obstacle_t[k] = t
        self._records = k + 1

    def physics(self, t: float, robot: Sequence[float], states: np.ndarray) -> None:
        """The robot's (x, y, theta) and the moving obstacles' states after a physics step."""
        self._physics.append(t)
        self._physics.extend(robot)
        self._physics_t.append(t)
        self._physics_obstacles.frombytes(np.ascontiguousarray(states[:, :_STATE]).tobytes())

    def trajectory(self) -> pd.DataFrame:
        """The control-rate table, with ``min_range`` and one column per diagnostic key."""
        values = self._rows[: self.rows]
        keys: list[str] = []
        for _, d in self._diags:
            for k in d:
                if k not in keys:
                    keys.append(k)
        table = np.empty((len(values), _WIDTH + len(keys)))
        table[:, :12] = values[:, :12]
        table[:, 12] = values[:, -1]  # min_range before act_time
        table[:, 13] = values[:, 12]
        if keys:
            table[:, _WIDTH:] = _NAN
            col = {k: _WIDTH + c for c, k in enumerate(keys)}
            for i, d in self._diags:
                for k, x in d.items():
                    table[i, col[k]] = float(x)
        if not keys:
            return pd.DataFrame(table, columns=_TRAJECTORY_INDEX, copy=False)
        names = [*_TRAJECTORY_INDEX, *(f"diag.{k}" for k in keys)]
        return pd.DataFrame(table, columns=names, copy=False)

    def obstacle_table(self) -> pd.DataFrame:
        """Moving obstacles at control rate, long format (OBSTACLE_COLUMNS)."""
        k = self._records
        return self._long(self._obstacle_t[:k], self._obstacles[:k, :, :_STATE].reshape(-1))

    def physics_tables(self) -> tuple[pd.DataFrame, pd.DataFrame]:
        """(robot at every physics step, moving obstacles at every physics step)."""
        robot = np.frombuffer(self._physics, dtype=float).reshape(-1, len(PHYSICS_COLUMNS))
        if not len(robot):
            table = pd.DataFrame([], columns=PHYSICS_COLUMNS)
        else:
            table = pd.DataFrame(robot.copy(), columns=PHYSICS_COLUMNS)
        return table, self._long(self._physics_t, self._physics_obstacles)

    def _long(self, times: array | np.ndarray, states: array | np.ndarray) -> pd.DataFrame:
        """The long format: one row per (time, obstacle), times in order, obstacles in order."""
        n = len(self.ids)
        if not n or not len(times):
            return pd.DataFrame([], columns=OBSTACLE_COLUMNS)
        values = np.asarray(states if isinstance(states, np.ndarray) else np.frombuffer(states))
        by_column = np.ascontiguousarray(values.reshape(-1, _STATE).T)  # one copy, not five
        ids = _id_column(tuple(self.ids), len(times))
        columns = {"t": np.repeat(np.asarray(times, dtype=float), n), "id": ids}
        for c, name in enumerate(OBSTACLE_COLUMNS[2:]):
            columns[name] = by_column[c]
        return pd.DataFrame(columns, copy=False)


_ID_COLUMNS: dict[tuple[str, ...], Any] = {}  # ids -> their column for the most records yet
_ID_COLUMNS_KEPT = 64  # distinct id lists remembered (the oldest is dropped)


def _id_column(ids: tuple[str, ...], records: int) -> Any:
    """The long table's ``id`` column: ``ids`` repeated ``records`` times, in pandas' str dtype.

    Built once per id list (for twice the records asked, at least 256) and sliced after that:
    a slice of the pyarrow-backed array shares its buffers, which nothing writes (pandas copies
    on write). Building it is half a table's cost at 4 movers; the suites run the same
    obstacles in every episode.

    >>> _id_column(("a", "b"), 2).tolist()
    ['a', 'b', 'a', 'b']
    """
    need = len(ids) * records
    column = _ID_COLUMNS.get(ids)
    if column is None or len(column) < need:
        if len(_ID_COLUMNS) >= _ID_COLUMNS_KEPT:
            _ID_COLUMNS.pop(next(iter(_ID_COLUMNS)))
        times = max(2 * records, 256)
        column = pd.Series(list(ids)).array.take(np.tile(np.arange(len(ids)), times))
        _ID_COLUMNS[ids] = column
    return column[:need]


def min_ranges(scans: list[np.ndarray | None]) -> np.ndarray:
    """Shortest reading of every scan (NaN where there was none), in one pass.

    >>> min_ranges([np.array([0.3, 0.1]), None]).tolist()
    [0.1, nan]
    """
    out = np.full(len(scans), _NAN)
    idx = [i for i, r in enumerate(scans) if r is not None]
    if idx:
        out[idx] = np.vstack([scans[i] for i in idx]).min(axis=1)
    return out
