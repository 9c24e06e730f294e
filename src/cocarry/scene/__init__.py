"""What a scene is made of, as parameters: the robot, the table, the partner and the partner's
scripted intention. The scenario (``cocarry.scenario``) and the simulators
(``cocarry.simulation``) both read them; neither owns them."""

from cocarry.scene.human_parameters import HumanParameters
from cocarry.scene.intention_script import IntentionScript
from cocarry.scene.intention_segment import IntentionSegment
from cocarry.scene.robot_parameters import RobotParameters
from cocarry.scene.table_parameters import TableParameters

__all__ = [
    "HumanParameters",
    "IntentionScript",
    "IntentionSegment",
    "RobotParameters",
    "TableParameters",
]
