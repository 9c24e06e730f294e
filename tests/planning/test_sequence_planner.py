"""The standalone planner plays Table I and draws a Fig. 3 kind of trajectory."""

import math

import numpy as np
import pytest

from cocarry.errors import ForbiddenTransition, InvalidParameter
from cocarry.planning import (
    TABLE_I,
    DesiredTrajectory,
    PlannerObservation,
    Primitive,
    SequencePlanner,
    SequenceStep,
    TemplateParameters,
)

PERIOD = 0.005


def _play(steps, template=None):
    planner = SequencePlanner(steps, template or TemplateParameters(), PERIOD)
    planner.start(0.0, DesiredTrajectory.at_rest(np.array([0.0, 0.0, 0.8, 0.0])))
    samples = []
    for k in range(int(planner.total_duration_s / PERIOD) + 600):
        out = planner.step(PlannerObservation(k * PERIOD, np.zeros(4), np.zeros(4), np.zeros(4)))
        samples.append((k * PERIOD, out.primitive, out.trajectory.position.copy()))
    return planner, samples


def _at(samples, t):
    return next(p for s, _, p in samples if s >= t - 1e-9)


def test_table_i_draws_the_fig_3_trajectory():
    planner, samples = _play(TABLE_I)
    assert [h.target.value for h in planner.fsm.history] == [s.primitive for s in TABLE_I]
    ends = np.cumsum([s.duration_s for s in TABLE_I])
    start = _at(samples, 0.0)
    after_walks = _at(samples, ends[3])  # Stop, Walk 0.5, Walk 0.4, Stop
    after_side = _at(samples, ends[4])
    final = samples[-1][2]
    # Forward first (x), no lateral drift, no rotation.
    assert after_walks[0] == pytest.approx(0.5 * 3 + 0.4 * 3, abs=0.15)
    assert abs(after_walks[1]) < 1e-4 and abs(after_walks[3]) < 1e-9
    # Side: lateral only (to the left, +y).
    assert after_side[1] - after_walks[1] == pytest.approx(0.4 * 3, abs=0.15)
    assert after_side[0] == pytest.approx(after_walks[0], abs=1e-6)
    # Walk then Walk/Turn: the heading turns by about 0.5 rad/s * 3 s, on a left arc.
    assert final[3] == pytest.approx(1.5, abs=0.15)
    assert final[0] > after_side[0] + 1.5 and final[1] > after_side[1] + 0.3
    # The vertical axis is untouched, and the path ends at rest.
    assert final[2] == 0.8
    assert np.linalg.norm(final - _at(samples, samples[-1][0] - 1.0)) < 1e-3
    assert math.isclose(start[0], 0.0)


def test_a_forbidden_sequence_is_refused_at_construction():
    steps = (SequenceStep("walk", (0.3, 0, 0), 1.0), SequenceStep("side", (0, 0.2, 0), 1.0))
    with pytest.raises(ForbiddenTransition, match="walk -> side"):
        SequencePlanner(steps, TemplateParameters(), PERIOD)


def test_a_template_using_a_component_the_primitive_does_not_is_invalid():
    with pytest.raises(InvalidParameter, match="template"):
        SequenceStep("walk", (0.3, 0.1, 0.0), 1.0)


def test_every_primitive_of_table_i_is_known():
    assert {s.primitive for s in TABLE_I} <= {p.value for p in Primitive}
