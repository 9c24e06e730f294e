"""The autonomous leader in the dyad: it reaches the two-door goal along its planned path."""

import pytest
from shapely.geometry import LineString, Point

from cocarry.planning.path_leader import PathLeader
from cocarry.scenario import load_scenario
from cocarry.scenario.builders import with_leader
from cocarry.scheme.role import Role
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator

#: Documented tracking tolerance of X about the planned path (docs/control.md).
TOLERANCE_M = 0.2


@pytest.fixture(scope="module")
def two_doors_planner():
    sim = DyadSimulator(with_leader(load_scenario("two_doors"), "planner"), seed=0)
    sim.run()
    return sim


def test_reaches_the_goal_through_door_2_without_collision(two_doors_planner):
    sim = two_doors_planner
    assert sim.collisions == 0
    assert sim.goal_time_s is not None
    leader = sim.controller.roles.planners[Role.LEADER]
    assert isinstance(leader, PathLeader)
    assert not leader.no_path and leader.paths
    # The robot took the lead when it pressed its own key (planner.path_leader.take_lead_s).
    roles = sim.frame()["role"].astype(str).to_numpy()
    first = sim.frame()["t"].to_numpy()[roles == "leader"][0]
    assert first == pytest.approx(20.0, abs=0.01)


def test_follows_the_planned_path_within_the_tolerance(two_doors_planner):
    sim = two_doors_planner
    leader = sim.controller.roles.planners[Role.LEADER]
    path = leader.paths[-1]
    line = LineString(path.poses[:, :2])
    frame = sim.frame()
    planned_at = [t for t, text in leader.events if text.startswith("planned")][-1]
    rows = frame[(frame["t"] >= planned_at) & (frame["role"].astype(str) == "leader")]
    off = [line.distance(Point(x, y)) for x, y in zip(rows["X_x"], rows["X_y"], strict=True)]
    assert max(off) < TOLERANCE_M
