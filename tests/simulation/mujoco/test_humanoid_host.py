"""The 1 kHz / 200 Hz humanoid loop: standing with the table, determinism, parameters."""

from __future__ import annotations

import numpy as np
import pytest

from cocarry.errors import InvalidParameter
from cocarry.simulation.mujoco import (
    GraspError,
    HumanoidHost,
    HumanoidHostParameters,
    TableParameters,
    warning_counts,
)


@pytest.fixture(scope="module")
def standing_log() -> tuple[HumanoidHost, list[dict[str, float]]]:
    host = HumanoidHost()
    return host, host.run(5.0)


def test_standing_with_the_table_for_5_s_is_stable(standing_log) -> None:
    host, log = standing_log
    assert host.time_s == pytest.approx(5.0, abs=1e-6)
    pelvis = np.array([row["pelvis_height_m"] for row in log])
    table = np.array([row["table_height_m"] for row in log])
    assert np.ptp(pelvis) < 0.03
    assert np.ptp(table) < 0.05
    assert host.grasp.is_attached(host.data)
    assert warning_counts(host.data) == {}


def test_standing_hands_track_x_and_share_the_weight(standing_log) -> None:
    host, log = standing_log
    last = log[-1]
    for axis in "xyz":
        assert abs(last[f"x_{axis}_m"] - last[f"x_target_{axis}_m"]) < 0.02
    weight = host.parameters.table.mass_kg * 9.81
    # static: robot's and partner's vertical forces carry the table
    assert last["f_z_n"] + last["partner_f_z_n"] == pytest.approx(weight, rel=0.02)
    assert last["f_x_n"] + last["partner_f_x_n"] == pytest.approx(0.0, abs=0.5)


def _trajectory(seed: int) -> np.ndarray:
    params = HumanoidHostParameters(wrench_noise_std_n=1.0)
    host = HumanoidHost(params, rng=np.random.default_rng(seed))
    host.set_hands_middle_target(host.hands_middle_target + np.array([0.03, 0.0, 0.0, 0.05]))
    rows = host.run(0.5)
    return np.array(
        [[row[k] for k in sorted(row)] for row in rows] + [list(host.data.qpos)], dtype=object
    )


def test_same_seed_same_trajectory() -> None:
    a = _trajectory(7)
    b = _trajectory(7)
    c = _trajectory(8)
    assert all(
        np.array_equal(np.asarray(x, float), np.asarray(y, float))
        for x, y in zip(a, b, strict=True)
    )
    assert not all(
        np.array_equal(np.asarray(x, float), np.asarray(y, float))
        for x, y in zip(a, c, strict=True)
    )


def test_table_parameters_reach_the_model() -> None:
    host = HumanoidHost(HumanoidHostParameters(table=TableParameters(length_m=1.0, mass_kg=6.0)))
    table = host.scene.body_id("table")
    assert host.model.body_subtreemass[table] == pytest.approx(6.0)
    end = host.data.site_xpos[host.scene.site_id("table_partner_end")]
    x_world = host.wrench_estimator.hands_middle_world(host.data)
    assert np.linalg.norm(end - x_world) == pytest.approx(1.0, abs=1e-6)


def test_release_then_release_again_raises() -> None:
    host = HumanoidHost()
    host.grasp.release(host.data)
    with pytest.raises(GraspError):
        host.grasp.release(host.data)


@pytest.mark.parametrize(
    ("key", "value"),
    [("physics_timestep_s", 0.0), ("control_period_s", 0.0045), ("wrench_noise_std_n", -1.0)],
)
def test_invalid_host_parameter_raises(key: str, value: float) -> None:
    with pytest.raises(InvalidParameter):
        HumanoidHostParameters.from_dict({key: value})


def test_invalid_table_parameter_names_the_key() -> None:
    with pytest.raises(InvalidParameter, match=r"table\.mass_kg"):
        HumanoidHostParameters.from_dict({"table": {"mass_kg": -1.0}}, source="s.toml")


def _sine_response(parameters: HumanoidHostParameters, frequency_hz: float) -> complex:
    """F_x over X_x at ``frequency_hz`` for a scripted sine on the X command, partner passive."""
    host = HumanoidHost(parameters)
    x0 = host.hands_middle_target.copy()
    weight = parameters.table.mass_kg * 9.80665
    host.partner.apply_force(np.array([0.0, 0.0, 0.5 * weight]))
    host.run(0.5)
    period = parameters.control_period_s
    ticks = round(3.0 / frequency_hz / period)
    rows = []
    for i in range(ticks):
        command = x0.copy()
        command[0] += 0.02 * np.sin(2.0 * np.pi * frequency_hz * i * period)
        host.set_hands_middle_target(command)
        row = host.step()
        rows.append(((i + 1) * period, row["x_x_m"] - x0[0], row["f_x_n"]))
    t, x, f = np.array(rows[ticks // 3 :]).T
    phasor = np.exp(-2j * np.pi * frequency_hz * t)
    return complex(np.mean(f * phasor) / np.mean(x * phasor))


@pytest.mark.parametrize("frequency_hz", [0.5, 2.0])
def test_sensed_force_of_a_moved_table_is_its_inertia(frequency_hz: float) -> None:
    # the hands move the table alone (the partner only carries its weight): F = m a, so
    # F / X = -m w^2, in phase; no force in phase with the velocity (a spurious damper
    # larger than B made the engaged admittance law oscillate: docs/mujoco.md)
    # the table's start-up stand removed at once: lowering it (until 1.0 s with the default
    # 0.5 s) overlapped the analysis window and read 8.7 kg at 2 Hz
    response = _sine_response(HumanoidHostParameters(support_removal_s=0.0), frequency_hz)
    mass = -response / (2.0 * np.pi * frequency_hz) ** 2
    # 10 kg of table and 0.92 kg of the partner's hands are moved
    assert 9.0 < mass.real < 14.0
    assert abs(np.degrees(np.angle(mass))) < 15.0
