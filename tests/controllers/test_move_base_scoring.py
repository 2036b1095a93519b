"""move-base-dwa's trajectory-scoring weights are ROS noetic's, and they decide as ROS's do.

ROS navigation 1.16+ (melodic, noetic): ``TrajectoryPlanner::reconfigure``, which the
dynamic_reconfigure server of ``TrajectoryPlannerROS::initialize`` calls at start-up, multiplies
``path_distance_bias`` and ``goal_distance_bias`` by the costmap resolution when
``meter_scoring`` is set, and leaves ``occdist_scale`` per cost unit (base_local_planner 1.16.0,
"Make trajectory scoring scales consistent"; kinetic's 1.15 multiplied all three). The
decision test: a robot at rest on a straight plan, every cell more than 0.5 m from it at cost
c (its in-place rotations sweep only free cells): the fastest straight trajectory gains 19 cells
of goal distance, so an in-place rotation (not costlier) replaces it once
``occdist_scale * c > goal_distance_bias * 19``: c > 9.5 with ROS's weights, c > 190 with
kinetic's resolution-scaled ``occdist_scale``.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from controllers import _costmap as cmap
from controllers._move_base_config import LocalPlannerConfig, describe, load_config
from controllers._trajectory_rollout import TrajectoryPlannerROS

CFG = load_config()
RES = CFG.local_costmap.resolution  # [m] 0.05


def test_meter_scoring_scales_the_distance_biases_and_not_occdist_scale() -> None:
    lp = CFG.local_planner
    assert lp.path_distance_bias == 0.75 * RES and lp.goal_distance_bias == 1.0 * RES  # per cell
    assert lp.occdist_scale == 0.1  # per cost unit (0-254): BARN's value as it is
    assert "occdist_scale 0.1 per cost unit" in describe(CFG)


def test_without_meter_scoring_the_biases_are_per_cell_as_written(tmp_path: Path) -> None:
    (tmp_path / "base_local_planner_params.yaml").write_text(
        "TrajectoryPlannerROS:\n  meter_scoring: false\n  pdist_scale: 0.6\n"
    )
    lp = load_config(str(tmp_path)).local_planner
    assert (lp.path_distance_bias, lp.goal_distance_bias, lp.occdist_scale) == (0.6, 1.0, 0.1)


def choice(c: int, lp: LocalPlannerConfig) -> tuple[float, float, float]:
    """(v, w, cost) chosen at rest at (2, 3) m facing +x on a straight 3 m plan, cost c beyond 0.5 m."""
    cm = cmap.Costmap(
        dataclasses.replace(CFG.local_costmap, rolling_window=False, width=6.0, height=6.0),
        (0.0, 0.0),
    )
    cm.reinflate(np.array([0, 0, cm.nx - 1, cm.ny - 1]))
    x0, y0 = 2.0, 3.0
    iy, ix = np.divmod(np.arange(cm.nx * cm.ny), cm.nx)
    centre_x, centre_y = cm.ox + (ix + 0.5) * cm.res, cm.oy + (iy + 0.5) * cm.res
    cm.master[np.hypot(centre_x - x0, centre_y - y0) > 0.5] = c
    plan = np.column_stack((x0 + np.arange(120) * 0.025, np.full(120, y0)))  # to x = 4.975 m
    local = TrajectoryPlannerROS(lp, cm, (0.0, 0.0))
    local.set_plan(plan)
    ok, v, w = local.compute_velocity_commands(x0, y0, 0.0, 0.0, 0.0, 0.25)
    assert ok
    return v, w, local.tc.last.cost


@pytest.mark.parametrize(
    ("occdist", "below", "above"),
    [(0.1, 9, 10), (0.1 * RES, 189, 191)],  # ROS noetic's weight; kinetic's (x resolution)
)
def test_a_rotation_replaces_the_straight_run_once_occupancy_outweighs_its_progress(
    occdist: float, below: int, above: int
) -> None:
    lp = dataclasses.replace(CFG.local_planner, occdist_scale=occdist)
    gdist = lp.goal_distance_bias
    start_cell, end_cell, goal_cell = 40, 59, 99  # x = 2.0, 2.976 (0.4 dt + 48 * 0.5 dt), 4.975 m
    v, w, cost = choice(below, lp)
    assert (v, w) == (0.5, 0.0)
    assert cost == pytest.approx(gdist * (goal_cell - end_cell) + occdist * below)
    v, w, cost = choice(above, lp)
    assert v == 0.0 and abs(w) >= lp.min_in_place_vel_theta
    assert cost == pytest.approx(gdist * (goal_cell - start_cell))  # on the spot, free cells
    assert occdist * below < gdist * (end_cell - start_cell) < occdist * above
