"""The autonomous leader's arcs: slower than its Walk, at the planner's radius (synthetic path)."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.motion_planning import MotionPlannerParameters
from cocarry.motion_planning.dyad_path import DyadPath
from cocarry.planning import (
    DesiredTrajectory,
    LeaderParameters,
    PlannerObservation,
    Primitive,
    TemplateParameters,
)
from cocarry.planning.path_leader import PathLeader, arc_amplitudes
from cocarry.planning.path_leader_parameters import PathLeaderParameters

PERIOD_S = 0.005
AMPLITUDES = LeaderParameters(walk_speed=0.2, turn_rate=0.2)  # a 1 m radius


def _l_path() -> DyadPath:
    """1 m straight along +x, a quarter arc of 1 m radius to the left, 1 m straight along +y."""
    spacing = 0.05
    poses = [(s, 0.0, 0.0) for s in np.arange(0.0, 1.0, spacing)]
    for a in np.arange(0.0, 0.5 * math.pi, spacing):
        poses.append((1.0 + math.sin(a), 1.0 - math.cos(a), a))
    poses += [(2.0, 1.0 + s, 0.5 * math.pi) for s in np.arange(0.0, 1.0 + 1e-9, spacing)]
    return DyadPath.from_poses(np.array(poses), 0.0, "synthetic")


class _Planner(SimpleNamespace):
    """Stands in for DyadPathPlanner: always the same path; the table in the goal at its end."""

    def plan(self, start):
        return self.path

    def table_in_goal(self, x, y, yaw):
        return True


def _drive(scale: float, until_s: float = 40.0) -> tuple[PathLeader, list]:
    """Drive the path with X on Xd (a perfect follower of (5)); the template per tick."""
    path = _l_path()
    planner = _Planner(path=path, params=MotionPlannerParameters())
    params = PathLeaderParameters(amplitudes=AMPLITUDES, arc_speed_scale=scale)
    leader = PathLeader(TemplateParameters(), AMPLITUDES, params, planner, PERIOD_S)
    leader.start(0.0, DesiredTrajectory.at_rest(np.zeros(4)))
    seen = []
    t = 0.0
    while t < until_s and not leader.reached:
        sample = leader.trajectory.sample
        leader.step(PlannerObservation(t, sample.position, sample.velocity, np.zeros(4)))
        seen.append((leader.primitive, leader.template, sample.position.copy()))
        t += PERIOD_S
    return leader, seen


def _templates(seen, primitive):
    """The magnitudes of V held in ``primitive`` (a pursuit correction may turn the other way)."""
    return {tuple(round(abs(v), 9) for v in template) for p, template, _ in seen if p == primitive}


@pytest.mark.parametrize("scale", [0.95, 0.7, 1.0])
def test_arcs_are_pressed_slower_at_the_same_radius(scale):
    leader, seen = _drive(scale)
    assert leader.reached and not leader.no_path
    # The straight stretches: Walk's amplitude, unscaled.
    assert _templates(seen, Primitive.WALK) == {(0.2, 0.0, 0.0)}
    # The arcs (planned, or a pursuit's correction): both V components scaled, so the radius
    # walk_speed / turn_rate stays 1 m.
    arcs = _templates(seen, Primitive.WALK_TURN)
    assert arcs == {(round(0.2 * scale, 9), 0.0, round(0.2 * scale, 9))}
    # Xd still draws the planned path (its arcs have the planner's radius).
    poses = _l_path().poses
    for _, _, xd in seen:
        assert np.min(np.hypot(poses[:, 0] - xd[0], poses[:, 1] - xd[1])) < 0.1


def test_a_slower_arc_takes_longer():
    _, full = _drive(1.0)
    _, slow = _drive(0.7)
    on_arc = [sum(p == Primitive.WALK_TURN for p, _, _ in run) for run in (full, slow)]
    assert on_arc[1] > on_arc[0] / 0.7 * 0.9


def test_arc_amplitudes_keep_the_radius_and_the_rest():
    arc = arc_amplitudes(LeaderParameters(walk_speed=0.3, turn_rate=0.25, side_speed=0.15), 0.5)
    assert (arc.walk_speed, arc.turn_rate, arc.side_speed) == pytest.approx((0.15, 0.125, 0.15))
    assert arc.walk_speed / arc.turn_rate == pytest.approx(0.3 / 0.25)


def test_the_scale_is_validated():
    with pytest.raises(InvalidParameter, match="arc_speed_scale"):
        PathLeaderParameters(arc_speed_scale=0.0)
    with pytest.raises(InvalidParameter, match="arc_speed_scale"):
        PathLeaderParameters(arc_speed_scale=1.2)
