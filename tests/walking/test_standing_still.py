"""When the hands rest, the legs stop within two steps and stand in double support (dyad)."""

from __future__ import annotations

import math

import pytest

from cocarry.scenario import load_scenario
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator

#: The hands are at rest once their speed stays below this [m/s, rad/s].
HANDS_REST = 0.01


@pytest.mark.parametrize("name", ["stop_and_go", "turn_in_place", "side_step"])
def test_the_robot_stands_within_two_steps_of_the_hands_resting(name: str) -> None:
    # The dyad feeds the regulator no hands' velocity: it estimates it from X, which the
    # partner's force noise keeps moving by a few mm/s; the feed-forward's dead-zone and the
    # rest hysteresis keep that noise from walking the legs (measured: 2 steps in each of the
    # five shipped scenarios with a final stop, no restart).
    sim = DyadSimulator(load_scenario(name))
    assert sim.walker is not None
    rows = []
    while not sim.done:
        sim.step()
        assert sim.walking_state is not None
        v = sim.servo.velocity
        moving = math.hypot(v[0], v[1]) > HANDS_REST or abs(v[3]) > HANDS_REST
        rows.append((sim.time_s, moving, sim.walking_state.timing_phase, sim.walker.touchdowns))
    rest_from = max(i for i, row in enumerate(rows) if row[1]) + 1
    after = rows[rest_from:]
    assert after[-1][0] - after[0][0] > 3.0, "the scenario should end with a rest"
    standing = [i for i, row in enumerate(after) if row[2] == "standing"]
    assert standing, "the legs never stood"
    first = standing[0]
    assert after[first][3] - after[0][3] <= 2  # touchdowns after the hands came to rest
    assert all(row[2] == "standing" for row in after[first:])  # and it stays standing
