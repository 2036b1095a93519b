"""CrowdNav's random crowds: agents' starts and goals drawn from a seed, never overlapping.

Pure numpy, no navground. :func:`circle_crossing` and :func:`square_crossing` follow
CrowdNav's ``generate_circle_crossing_human`` / ``generate_square_crossing_human``
(``crowd_sim/envs/crowd_sim.py``): on a circle, each agent starts at a uniform angle with a
uniform jitter and walks to the antipode of its start; in a square, each starts on one half
(left or right, a fair coin) and walks to a uniform point of the other half. A draw is kept
only when its start is ``gap`` (surface to surface) clear of every start placed so far and of
the ``keep_clear`` discs (the robot's start and goal, say), and its goal likewise of every
goal; up to ``max_tries`` draws per agent, then a one-line error. Draws come from ``rng``
alone, in agent order, so the same seed gives the same crowd.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from navsim.errors import SpecError

NO_DISCS = np.zeros((0, 3))


def circle_crossing(
    count: int,
    radius: float,
    circle_radius: float,
    rng: np.random.Generator,
    *,
    jitter: float = 0.0,
    gap: float = 0.0,
    keep_clear: np.ndarray = NO_DISCS,
    max_tries: int = 1000,
) -> tuple[np.ndarray, np.ndarray]:
    """Starts and goals (count, 2) [m] of agents crossing a circle about the origin.

    Args:
        count: the number of agents.
        radius: each agent's radius [m].
        circle_radius: the circle's radius [m].
        rng: the generator (three draws per try: angle, x and y jitter).
        jitter: each coordinate moves by a uniform offset in [-jitter/2, jitter/2] [m]
            (CrowdNav: the agent's preferred speed in m/s, read as metres).
        gap: the least surface-to-surface distance between two starts, two goals, or one and
            a ``keep_clear`` disc [m] (CrowdNav's ``discomfort_dist``).
        keep_clear: (k, 3) x, y, radius [m] of discs no start or goal may come near.
        max_tries: tries per agent before giving up.

    Raises:
        SpecError: an agent could not be placed within ``max_tries``.

    >>> s, g = circle_crossing(2, 0.3, 4.0, np.random.default_rng(0), gap=0.2)
    >>> bool(np.allclose(s, -g)), bool(np.allclose(np.hypot(*s.T), 4.0))
    (True, True)
    """

    def draw() -> tuple[tuple[float, float], tuple[float, float]]:
        a = 2.0 * math.pi * float(rng.random())
        dx, dy = (float(rng.random()) - 0.5) * jitter, (float(rng.random()) - 0.5) * jitter
        x, y = circle_radius * math.cos(a) + dx, circle_radius * math.sin(a) + dy
        return (x, y), (-x, -y)

    return _place(count, radius, gap, keep_clear, max_tries, draw, "circle crossing")


def square_crossing(
    count: int,
    radius: float,
    width: float,
    rng: np.random.Generator,
    *,
    gap: float = 0.0,
    keep_clear: np.ndarray = NO_DISCS,
    max_tries: int = 1000,
) -> tuple[np.ndarray, np.ndarray]:
    """Starts and goals (count, 2) [m] of agents crossing a square of side ``width`` [m].

    Each agent starts in the left or the right half (a fair coin) and its goal is a uniform
    point of the other half; ``gap``, ``keep_clear`` and ``max_tries`` as in
    :func:`circle_crossing` (five draws per try: side, start x, start y, goal x, goal y).

    Raises:
        SpecError: an agent could not be placed within ``max_tries``.

    >>> s, g = square_crossing(3, 0.3, 8.0, np.random.default_rng(1))
    >>> bool((np.sign(s[:, 0]) == -np.sign(g[:, 0])).all()), bool((np.abs(s) <= 4.0).all())
    (True, True)
    """
    half = 0.5 * width

    def draw() -> tuple[tuple[float, float], tuple[float, float]]:
        sign = -1.0 if rng.random() > 0.5 else 1.0
        x, y = float(rng.random()) * half * sign, (float(rng.random()) - 0.5) * width
        gx, gy = float(rng.random()) * half * -sign, (float(rng.random()) - 0.5) * width
        return (x, y), (gx, gy)

    return _place(count, radius, gap, keep_clear, max_tries, draw, "square crossing")


Pair = tuple[tuple[float, float], tuple[float, float]]  # (start, goal) [m]


def _place(
    count: int,
    radius: float,
    gap: float,
    keep_clear: np.ndarray,
    max_tries: int,
    draw: Callable[[], Pair],
    what: str,
) -> tuple[np.ndarray, np.ndarray]:
    """Rejection sampling of ``count`` (start, goal) pairs from ``draw``."""
    clear = np.asarray(keep_clear, dtype=float).reshape(-1, 3)
    starts: list[tuple[float, float]] = []
    goals: list[tuple[float, float]] = []
    for i in range(count):
        for _ in range(max_tries):
            start, goal = draw()
            if _free(start, starts, radius, gap, clear) and _free(goal, goals, radius, gap, clear):
                starts.append(start)
                goals.append(goal)
                break
        else:
            raise SpecError(
                f"{what}: agent {i} of {count} found no free start and goal in {max_tries} "
                f"tries (radius {radius:g} m, gap {gap:g} m); fewer agents or a larger area"
            )
    return np.array(starts).reshape(-1, 2), np.array(goals).reshape(-1, 2)


def _free(
    p: tuple[float, float],
    placed: list[tuple[float, float]],
    radius: float,
    gap: float,
    clear: np.ndarray,
) -> bool:
    """``p`` is ``gap`` clear of every placed disc (``radius``) and every ``clear`` disc."""
    x, y = p
    for qx, qy in placed:
        if math.hypot(x - qx, y - qy) < 2.0 * radius + gap:
            return False
    for cx, cy, cr in clear.tolist():
        if math.hypot(x - cx, y - cy) < radius + cr + gap:
            return False
    return True
