"""The dyad's plain-float fast paths change nothing: the log equals the array interface's."""

import dataclasses

import numpy as np
import pandas as pd

from cocarry.scenario import load_scenario
from cocarry.scenario.builders import build_intention
from cocarry.simulation.dyad.dyad_simulator import DyadSimulator
from cocarry.simulation.human.impedance_human import ImpedanceHuman
from cocarry.simulation.human.partner_model import GraspState, PartnerModel


class _ArrayOnlyPartner(PartnerModel):
    """A partner model written against the interface's arrays only (``step``)."""

    def __init__(self, inner: ImpedanceHuman) -> None:
        self.inner = inner
        self.calls = 0

    def step(self, time_s, grasp, robot_role):
        assert isinstance(grasp, GraspState) and isinstance(grasp.pose, np.ndarray)
        self.calls += 1
        return self.inner.step(time_s, grasp, robot_role)

    def intention_label(self, time_s):
        return self.inner.intention_label(time_s)

    @property
    def leading(self):
        return self.inner.leading


def test_the_float_partner_path_logs_what_the_array_interface_logs():
    scenario = load_scenario("two_doors")
    # Start-up, the partner leading, walking: 8 s of the two-door run.
    scenario = dataclasses.replace(scenario, duration_s=8.0)
    fast = DyadSimulator(scenario, seed=7)
    assert isinstance(fast.partner, ImpedanceHuman)
    fast.run()
    # The same partner (same parameters, same random stream) behind the array interface.
    human_rng = np.random.default_rng(7).spawn(3)[1]
    inner = ImpedanceHuman(
        scenario.human,
        build_intention(scenario),
        scenario.table.length_m,
        scenario.table.mass_kg,
        scenario.control.period_s,
        human_rng,
    )
    partner = _ArrayOnlyPartner(inner)
    plain = DyadSimulator(scenario, seed=7, partner=partner)
    plain.run()
    assert partner.calls == plain.step_index > 1000
    frame = fast.frame()
    assert frame["Fh_x"].abs().max() > 1.0  # the partner did pull
    pd.testing.assert_frame_equal(frame, plain.frame(), check_exact=True)


def test_a_walking_state_handed_out_never_changes():
    sim = DyadSimulator(dataclasses.replace(load_scenario("two_doors"), duration_s=6.0))
    states = []
    while not sim.done:
        sim.step()
        if sim.step_index % 50 == 0:
            state = sim.walking_state
            states.append((state, state.left_foot_pose.copy(), state.right_foot_pose.copy()))
    feet = [s.left_foot_pose for s, _, _ in states] + [s.right_foot_pose for s, _, _ in states]
    assert len({tuple(f) for f in feet}) > 4  # the feet did move
    for state, left, right in states:
        # The feet's arrays are shared with the generator: read-only, replaced, never changed.
        assert not state.left_foot_pose.flags.writeable
        np.testing.assert_array_equal(state.left_foot_pose, left)
        np.testing.assert_array_equal(state.right_foot_pose, right)
