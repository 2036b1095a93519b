"""The same crowd without the robot: the counterfactual of the social metrics.

:func:`crowd_alone` runs a scenario's crowd with nobody seeing a robot and integrates it as
navsim's world integrates kinematic agents: at each update (every ``period``, from t = 0)
the driver's velocity v is held, and a position at time t is the closed form
``p(t_u) + v (t - t_u)`` with times counted in physics steps (as
:class:`navsim.motion.SegmentLaw`). Kinematic agents never touch each other in pymunk, so
for a crowd of kinematic agents that cannot see the robot, the robot's episode and this run
give the same agent tracks (``tests/crowds/test_social_episode.py`` checks it): whatever
differs in a visible crowd is the robot's doing. The agents are not pushed by anyone here,
so for dynamic agents the baseline is the crowd's own plan, not its pushed motion. The other
moving obstacles the agents see follow their laws as the world moves kinematic bodies
(:func:`law_states`); a pushable one stands at its start.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from navsim.crowds.scene import crowd_agents
from navsim.motion import Law, make_law
from navsim.specs import DiscObstacle, ScenarioSpec, WallObstacle, is_moving
from navsim.specs.crowd import AgentMotion
from navsim.specs.obstacles import ExternalMotion


def without_robot(spec: ScenarioSpec) -> ScenarioSpec:
    """``spec`` with every agent blind to the robot (``robot_visible: false``)."""
    obstacles = tuple(
        dataclasses.replace(ob, motion=dataclasses.replace(ob.motion, robot_visible=False))
        if isinstance(ob, DiscObstacle) and isinstance(ob.motion, AgentMotion)
        else ob
        for ob in spec.obstacles
    )
    return dataclasses.replace(spec, obstacles=obstacles)


def crowd_alone(
    spec: ScenarioSpec, rng: np.random.Generator, t_end: float
) -> tuple[np.ndarray, np.ndarray]:
    """The crowd of ``spec`` without the robot, sampled at control rate up to ``t_end`` [s].

    Args:
        spec: the concrete scenario.
        rng: the generator the episode's world gave its driver (the same route noise).
        t_end: the last time to sample [s].

    Returns:
        ``t`` (k,) the control times [s] ``i * control_dt`` up to ``t_end``, and positions
        (k, n, 2) [m] of the n agents in spec order.
    """
    from navsim.crowds import make_driver  # the package's factory (navground's check)

    blind = without_robot(spec)
    agents = crowd_agents(blind)
    driver = make_driver(blind, rng)
    h = spec.limits.physics_dt
    period_steps = max(1, round(driver.period / h))
    control_steps = spec.limits.physics_substeps
    k_end = int(np.floor(t_end / spec.limits.control_dt + 1e-9))
    start = np.array([[a.x, a.y] for a in agents], dtype=float).reshape(-1, 2)
    seg_p, seg_v, seg_t = start.copy(), np.zeros_like(start), 0.0
    out = np.empty((k_end + 1, len(agents), 2))
    robot = np.zeros(5)
    laws = other_laws(spec)
    for step in range(k_end * control_steps + 1):
        t = step * h
        if step % period_steps == 0:  # an update: the new segment starts where the old ended
            seg_p = seg_p + seg_v * (t - seg_t)
            states = np.hstack((seg_p, seg_v))
            others = law_states(laws, step, h)
            seg_v = np.asarray(driver.update(t, states, robot, others), dtype=float)
            seg_t = t
        if step % control_steps == 0:
            out[step // control_steps] = seg_p + seg_v * (t - seg_t)
    times = np.arange(k_end + 1) * spec.limits.control_dt
    return times, out


def other_laws(spec: ScenarioSpec) -> list[tuple[Law | None, float, float]]:
    """(law or None, x, y) of every moving obstacle that is no external mover, in spec order."""
    out: list[tuple[Law | None, float, float]] = []
    for ob in spec.obstacles:
        motion = getattr(ob, "motion", None)
        if isinstance(ob, WallObstacle) or not is_moving(ob) or isinstance(motion, ExternalMotion):
            continue
        law = None if motion is None else make_law(motion, ob.x, ob.y, ob.bounding_radius, "")
        out.append((law, ob.x, ob.y))
    return out


def law_states(laws: list[tuple[Law | None, float, float]], step: int, h: float) -> np.ndarray:
    """(m, 4) x, y, vx, vy [m, m/s] the world reads for kinematic law bodies after ``step``.

    As :meth:`navsim.world.World.step_physics` moves them: at each step the body is put at
    the law's position and given the chord velocity to the next, which pymunk integrates;
    at step 0, the law's start and its first chord velocity. A body without law stands.

    >>> from navsim.motion import ConstantLaw
    >>> law_states([(ConstantLaw(0.0, 0.0, 0.5, 0.0), 0.0, 0.0)], 2, 0.1).round(12).tolist()
    [[0.1, 0.0, 0.5, 0.0]]
    """
    out = np.zeros((len(laws), 4))
    for i, (law, x, y) in enumerate(laws):
        if law is None:
            out[i, :2] = x, y
            continue
        k = max(step - 1, 0)
        (x0, y0), (x1, y1) = law(k * h), law((k + 1) * h)
        vx, vy = (x1 - x0) / h, (y1 - y0) / h
        out[i] = (x0, y0, vx, vy) if step == 0 else (x0 + vx * h, y0 + vy * h, vx, vy)
    return out
