"""ROS 2 bags: an exported run reads back as its log, and its replay reproduces X exactly."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from rosbags.rosbag2 import StoragePlugin, Writer

from cocarry.analysis.landed_footsteps import landed_footsteps
from cocarry.analysis.run_log import load_log
from cocarry.cli import main
from cocarry.devices.joystick_text import joystick_text
from cocarry.interop.bag_replay import _joystick_states, replay_bag
from cocarry.interop.bag_topics import (
    FOOTSTEPS_TOPIC,
    JOYSTICK_TOPIC,
    TEXT_TOPICS,
    VECTOR_TOPICS,
    WRENCH,
    x_y_z_yaw,
)
from cocarry.interop.rosbag_reader import RosbagReader
from cocarry.interop.rosbag_writer import TYPESTORE, stamp_ns
from cocarry.runner import run_scenario
from cocarry.scenario.loader import load_scenario, scenario_path

X_COLUMNS = ["X_x", "X_y", "X_z", "X_yaw"]


@pytest.fixture(scope="module")
def run(tmp_path_factory) -> tuple[pd.DataFrame, dict, Path]:  # type: ignore[no-untyped-def]
    """The two-door run cut at 27 s (follower, role switch at 20 s, leader, walking), exported
    once."""
    base = tmp_path_factory.mktemp("two_doors")
    source = scenario_path("two_doors").read_text(encoding="utf-8")
    assert "duration_s = 50.0" in source
    short = base / "two_doors_27s.toml"
    short.write_text(source.replace("duration_s = 50.0", "duration_s = 27.0", 1), encoding="utf-8")
    folder = base / "run"
    run_scenario(short, out=folder, figures=False)
    frame, metadata = load_log(folder / "log.parquet")
    assert main(["-q", "export", str(folder)]) == 0
    return frame, metadata, folder / "rosbag2"


def test_the_bag_is_mcap_and_reads_back_as_the_log(run) -> None:  # type: ignore[no-untyped-def]
    frame, metadata, bag = run
    assert (bag / "rosbag2.mcap").is_file() and (bag / "metadata.yaml").is_file()
    assert "storage_identifier: mcap" in (bag / "metadata.yaml").read_text()
    reader = RosbagReader(bag)
    stamps = np.array([stamp_ns(t) for t in frame["t"]])
    for topic in VECTOR_TOPICS:
        got_stamps, got = reader.vectors(topic.name)
        names = x_y_z_yaw(topic)
        expected = np.column_stack(
            [frame[n].to_numpy() if n else np.zeros(len(frame)) for n in names]
        )
        finite = np.isfinite(expected).all(axis=1)
        np.testing.assert_array_equal(got_stamps, stamps[finite], err_msg=topic.name)
        if topic.msgtype == "geometry_msgs/msg/PoseStamped":
            np.testing.assert_array_equal(got[:, :3], expected[finite, :3], err_msg=topic.name)
            yaw_error = np.angle(np.exp(1j * (got[:, 3] - expected[finite, 3])))
            assert np.abs(yaw_error).max() < 1e-12, topic.name  # a quaternion round trip
        else:
            np.testing.assert_array_equal(got, expected[finite], err_msg=topic.name)
    for topic, column in TEXT_TOPICS.items():
        words = frame[column].astype(str).to_numpy()
        changes = np.flatnonzero(np.concatenate(([True], words[1:] != words[:-1])))
        assert reader.texts(topic) == [(int(stamps[i]), words[i]) for i in changes]
    joy_stamps, states = _joystick_states(reader, JOYSTICK_TOPIC)
    np.testing.assert_array_equal(joy_stamps, stamps)
    assert [joystick_text(s) for s in states] == frame["joystick"].astype(str).tolist()
    # The leader phase is in: the operator took the lead and steered.
    assert {"leadership", "released"} < set(frame["joystick"].astype(str))
    paths = reader.messages(FOOTSTEPS_TOPIC)
    steps = landed_footsteps(frame, "left") + landed_footsteps(frame, "right")
    assert len(paths) == len(steps) > 10 and len(paths[-1][1].poses) == len(steps)
    assert reader.run_metadata() == metadata


def test_a_replay_of_the_bag_reproduces_x_exactly(run) -> None:  # type: ignore[no-untyped-def]
    frame, _, bag = run
    result = replay_bag(bag)
    assert result.ticks == len(frame)
    np.testing.assert_array_equal(result.frame[X_COLUMNS].to_numpy(), frame[X_COLUMNS].to_numpy())
    for column in ("role", "planner", "primitive"):
        assert result.frame[column].astype(str).tolist() == frame[column].astype(str).tolist()
    assert result.x_error_m == 0.0
    assert result.frame["mass_estimate"].iloc[-1] == frame["mass_estimate"].iloc[-1]


def test_a_robots_own_1khz_wrench_topic_is_replayed(run, tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Another robot's bag: one F/T topic at 1 kHz, no cocarry metadata, no joystick."""
    frame, _, exported = run
    bag = tmp_path / "ft_bag"
    wrench = TYPESTORE.types[WRENCH]
    types = TYPESTORE.types
    with Writer(bag, version=8, storage_plugin=StoragePlugin.MCAP) as writer:
        conn = writer.add_connection("/ft_sensor/wrench", WRENCH, typestore=TYPESTORE)
        start = 1_700_000_000_000_000_000  # a wall-clock stamp, as a robot records
        pressed = int(np.flatnonzero(frame["joystick"].astype(str).to_numpy() != "released")[0])
        assert pressed > 1000
        head = frame.iloc[:pressed]  # the follower phase, before the operator's first press
        for k, row in enumerate(head[["F_x", "F_y", "F_z", "F_yaw"]].to_numpy().tolist()):
            for sub in range(5):  # the same sample held for 5 ms, published every 1 ms
                ns = start + k * 5_000_000 + sub * 1_000_000
                header = types["std_msgs/msg/Header"](
                    stamp=types["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9),
                    frame_id="world",
                )
                v3 = types["geometry_msgs/msg/Vector3"]
                msg = wrench(
                    header=header,
                    wrench=types["geometry_msgs/msg/Wrench"](
                        force=v3(x=row[0], y=row[1], z=row[2]), torque=v3(x=0, y=0, z=row[3])
                    ),
                )
                writer.write(conn, ns, TYPESTORE.serialize_cdr(msg, WRENCH))
    with pytest.raises(Exception, match="--scenario"):
        replay_bag(bag, "/ft_sensor/wrench")
    result = replay_bag(
        bag, "/ft_sensor/wrench", load_scenario(exported.parents[1] / "two_doors_27s.toml")
    )
    assert result.ticks == pressed and result.joystick_topic is None
    np.testing.assert_array_equal(
        result.frame[X_COLUMNS].to_numpy()[:pressed], frame[X_COLUMNS].to_numpy()[:pressed]
    )


def test_replay_command_and_its_errors(run, tmp_path, capsys) -> None:  # type: ignore[no-untyped-def]
    _, _, bag = run
    out = tmp_path / "replay"
    assert main(["replay", str(bag), "--out", str(out)]) == 0
    assert "max |X - X recorded in the bag| = 0 m" in capsys.readouterr().out
    replayed, metadata = load_log(out / "log.parquet")
    assert metadata["backend"] == "replay" and math.isnan(replayed["hands_x"].iloc[0])
    for argv, text in (
        (["replay", str(tmp_path)], "not a readable ROS 2 bag"),
        (["replay", str(bag), "--topic", "/nope"], "no topic '/nope'"),
        (["replay", str(bag), "--topic", "/cocarry/X"], "not a geometry_msgs/msg/WrenchStamped"),
        (["replay", str(bag), "--out", str(out)], "already holds a run"),
    ):
        assert main(argv) == 2
        err = capsys.readouterr().err
        assert text in err and "Traceback" not in err, err
