"""Each agent's current target along its route: a goal, or waypoints visited in order.

Pure numpy, no navground: :class:`Routes` keeps one index per agent and moves it on when the
agent's centre is within its tolerance of the current waypoint (a looping route wraps to
the first waypoint; any other stays on its last point, where navground stops the agent).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


class Routes:
    """The waypoint index of every agent of a crowd.

    Args:
        routes: each agent's points in order [m] (at least one each).
        loops: each agent's route wraps around after its last point.
        tolerances: each agent's reach distance [m].

    >>> r = Routes([((1.0, 0.0), (2.0, 0.0))], [False], [0.1])
    >>> r.targets(np.array([[0.0, 0.0]])).tolist(), r.targets(np.array([[0.95, 0.0]])).tolist()
    ([[1.0, 0.0]], [[2.0, 0.0]])
    """

    def __init__(
        self,
        routes: Sequence[Sequence[tuple[float, float]]],
        loops: Sequence[bool],
        tolerances: Sequence[float],
    ) -> None:
        self.points = [np.asarray(r, dtype=float).reshape(-1, 2) for r in routes]
        self.loops = list(loops)
        self.tolerances = np.asarray(tolerances, dtype=float)
        self.index = np.zeros(len(self.points), dtype=int)
        self.current = np.array([p[0] for p in self.points], dtype=float).reshape(-1, 2)
        self.changed = np.ones(len(self.points), dtype=bool)  # every target is new at first
        # the same routes as arrays, for navsim.crowds._kernel.prepare_kernel
        self.counts = np.array([len(p) for p in self.points], dtype=np.intp)
        self.padded = np.zeros((len(self.points), max(self.counts, default=1), 2))
        for i, p in enumerate(self.points):
            self.padded[i, : len(p)] = p
        self.loop_flags = np.array(self.loops, dtype=bool)

    def targets(self, positions: np.ndarray) -> np.ndarray:
        """Advance every agent that reached its waypoint; the current targets (n, 2) [m].

        An agent passes at most one round of its route per call (a loop whose points all lie
        within the tolerance cannot spin forever). :attr:`changed` marks the agents whose
        target moved in this call.
        """
        current = self.current
        near = np.hypot(*(positions - current).T) <= self.tolerances
        self.changed = np.zeros(len(self.points), dtype=bool)
        for i in np.flatnonzero(near):  # only agents at their waypoint: few per call
            pts, k, last = self.points[i], int(self.index[i]), len(self.points[i]) - 1
            for _ in range(len(pts)):
                if np.hypot(*(positions[i] - pts[k])) > self.tolerances[i]:
                    break
                if k == last and not self.loops[i]:
                    break
                k = 0 if k == last else k + 1
            self.changed[i] = k != self.index[i]
            self.index[i] = k
            current[i] = pts[k]
        return current.copy()


def noisy_route(
    points: Sequence[tuple[float, float]], noise: float, rng: np.random.Generator
) -> tuple[tuple[float, float], ...]:
    """Each point moved by an offset uniform in a disc of radius ``noise`` [m].

    Two draws per point (radius, angle) whatever ``noise`` is, so the stream stays aligned
    across agents with and without noise.

    >>> noisy_route([(1.0, 2.0)], 0.0, np.random.default_rng(0))
    ((1.0, 2.0),)
    """
    out = []
    for x, y in points:
        u, v = rng.random(2)
        r, a = noise * float(np.sqrt(u)), 2.0 * np.pi * float(v)
        out.append((x + r * float(np.cos(a)), y + r * float(np.sin(a))) if noise > 0 else (x, y))
    return tuple(out)
