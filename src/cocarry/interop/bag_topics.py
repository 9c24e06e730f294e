"""The ROS 2 topics of a cocarry bag: names, message types and the log columns behind them.

Every pose, twist and wrench is in the world frame (``frame_id`` ``world``); a pose's
orientation is the yaw about z as a unit quaternion; a wrench's torque is about z only (the
other two components are 0, as the log holds only ``tau_z``).
"""

from __future__ import annotations

from dataclasses import dataclass

FRAME_ID = "world"
WRENCH = "geometry_msgs/msg/WrenchStamped"
POSE = "geometry_msgs/msg/PoseStamped"
TWIST = "geometry_msgs/msg/TwistStamped"
PATH = "nav_msgs/msg/Path"
STRING = "std_msgs/msg/String"
JOY = "sensor_msgs/msg/Joy"


@dataclass(frozen=True)
class VectorTopic:
    """A topic of one message per control tick, from four log columns ``<prefix>_x/y/z/yaw``.

    A planar signal (only ``_x`` and ``_y`` in the log) has ``planar`` set: z and yaw are 0.
    """

    name: str
    msgtype: str
    prefix: str
    meaning: str
    planar: bool = False
    optional: bool = False  # absent (NaN) in runs without legs


WRENCH_TOPICS = (
    VectorTopic(
        "/cocarry/wrench/measured", WRENCH, "F", "robot force on the object at X, as measured"
    ),
    VectorTopic("/cocarry/wrench/true", WRENCH, "Ftrue", "the same, true (simulator)"),
    VectorTopic("/cocarry/wrench/partner", WRENCH, "Fh", "partner force at its grasp"),
)
POSE_TOPICS = (
    VectorTopic("/cocarry/X", POSE, "X", "admittance output X: the hands' command"),
    VectorTopic("/cocarry/Xd", POSE, "Xd", "desired trajectory Xd of the active planner"),
    VectorTopic("/cocarry/X0", POSE, "X0", "equilibrium trajectory X0 of (4)"),
    VectorTopic("/cocarry/hands", POSE, "hands", "the hands' actual pose"),
    VectorTopic("/cocarry/robot_body", POSE, "robot_body", "centre of the robot's footprint", True),
    VectorTopic(
        "/cocarry/partner_body", POSE, "human_body", "centre of the partner's footprint", True
    ),
    VectorTopic("/cocarry/com", POSE, "com", "the robot's centre of mass", True, True),
)
TWIST_TOPICS = (
    VectorTopic("/cocarry/X/twist", TWIST, "dX", "dX"),
    VectorTopic("/cocarry/Xd/twist", TWIST, "dXd", "dXd"),
    VectorTopic("/cocarry/com/twist", TWIST, "com_v", "the centre of mass' velocity", True, True),
)
VECTOR_TOPICS = WRENCH_TOPICS + POSE_TOPICS + TWIST_TOPICS

# Text columns, one std_msgs/String message each time the value changes (and at the start).
TEXT_TOPICS = {
    "/cocarry/primitive": "primitive",
    "/cocarry/role": "role",
    "/cocarry/planner": "planner",
    "/cocarry/intention": "intention",
}
FOOTSTEPS_TOPIC = "/cocarry/footsteps"  # nav_msgs/Path: the steps so far, at each new one
JOYSTICK_TOPIC = "/cocarry/joystick"  # sensor_msgs/Joy, one per tick, buttons as below
RUN_TOPIC = "/cocarry/run"  # std_msgs/String: the log's metadata as JSON, once at t = 0

# sensor_msgs/Joy.buttons: one 0/1 per devices.joystick_state.Button in this order, then
# 1 if the device is disconnected.
JOY_BUTTONS = ("up", "down", "left", "right", "side_left", "side_right", "leadership")

# What `cocarry replay` reads by default: the measured wrench at X.
DEFAULT_WRENCH_TOPIC = WRENCH_TOPICS[0].name


def x_y_z_yaw(topic: VectorTopic) -> tuple[str, str, str | None, str | None]:
    """The log columns of a topic's x, y, z and yaw (None: 0 in the message)."""
    if topic.prefix == "com_v":
        return ("com_vx", "com_vy", None, None)
    p = topic.prefix
    if topic.planar:
        return (f"{p}_x", f"{p}_y", None, None)
    return (f"{p}_x", f"{p}_y", f"{p}_z", f"{p}_yaw")
