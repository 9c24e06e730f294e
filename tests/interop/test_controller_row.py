"""The controller's log columns, shared by the bag replay and (to adopt) the simulators'
recorder, are the log schema's own, in its order, with the values the simulators log."""

from __future__ import annotations

import dataclasses

import numpy as np

from cocarry.analysis.controller_row import CONTROLLER_COLUMNS, controller_values
from cocarry.analysis.log_schema import NUMERIC_NAMES
from cocarry.scenario import load_scenario
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator


def test_the_controller_columns_are_the_schemas_in_order():
    start = NUMERIC_NAMES.index(CONTROLLER_COLUMNS[0])
    assert NUMERIC_NAMES[start : start + len(CONTROLLER_COLUMNS)] == CONTROLLER_COLUMNS


def test_the_values_are_those_the_simulator_logs():
    scenario = dataclasses.replace(load_scenario("straight_walk"), duration_s=3.0)
    sim = DyadSimulator(scenario)
    inner = sim.controller.step
    rows: list[list[float]] = []

    def step(*args, **kwargs):  # type: ignore[no-untyped-def]
        out = inner(*args, **kwargs)
        # The raw vectors in the schema's order, independently of controller_values (which
        # the run log itself uses): the mapping and the log must both equal them.
        d = out.desired
        raw = (out.position, out.velocity, d.position, d.velocity, d.acceleration)
        raw += (out.equilibrium, out.force_used)
        rows.append(np.concatenate(raw).tolist())
        assert controller_values(out) == rows[-1]
        return out

    sim.controller.step = step  # type: ignore[method-assign]
    sim.run()
    frame = sim.frame()
    np.testing.assert_array_equal(frame[list(CONTROLLER_COLUMNS)].to_numpy(), np.array(rows))
