"""TALOS in MuJoCo carrying the table with a simulated partner (issue 4).

Folder map: ``humanoid_model`` loads ``models/`` by name; ``wrist_wrench`` is the sensing of
the F of the admittance law (3); ``table_grasp`` the firm grasp; ``partner_hands`` the human
partner's hands (a body, force-limited arms); ``table_support`` the start-up stand;
``hands_level_feedback`` the level-keeping of the carried table; ``force_audit`` the check
that every force is a listed actuator, contact or weld; ``whole_body_ik`` the task-priority
IK; ``humanoid_host`` the 1 kHz / 200 Hz loop that wires them; ``com_stabilizer`` the CoM
target corrections; ``sole_wrench`` the ankle force-torque sensing; ``foot_force_control``
the feet's height difference; ``reanchor_blend`` the touchdown re-anchoring blended out of
the hands' target; ``scene_decor`` the scenario's walls and the partner's body;
``mujoco_simulator`` a scenario run (the ``"mujoco"`` backend, registered by
``mujoco_backend``); ``run_renderer`` the offscreen MP4 and poster.
"""

from cocarry.simulation.mujoco.com_stabilizer import ComStabilizer
from cocarry.simulation.mujoco.errors import GraspError, MujocoModelError
from cocarry.simulation.mujoco.foot_force_control import (
    FootForceDifferenceControl,
    planned_left_share,
)
from cocarry.simulation.mujoco.force_audit import ForceAudit, ForceAuditResult
from cocarry.simulation.mujoco.hands_level_feedback import HandsLevelFeedback
from cocarry.simulation.mujoco.humanoid_host import HumanoidHost, table_editor, transform
from cocarry.simulation.mujoco.humanoid_model import (
    MODEL_FILES,
    HumanoidModel,
    model_path,
    models_dir,
    warning_counts,
)
from cocarry.simulation.mujoco.mujoco_parameters import (
    BalanceParameters,
    FootForceControlParameters,
    HumanoidHostParameters,
    MujocoSimulatorParameters,
    PartnerImpedanceParameters,
    TableParameters,
    WholeBodyIkParameters,
    talos_walking_parameters,
)
from cocarry.simulation.mujoco.mujoco_simulator import LOOP_COMPONENTS, MujocoSimulator
from cocarry.simulation.mujoco.partner_hands import PartnerHands
from cocarry.simulation.mujoco.reanchor_blend import ReanchorBlend
from cocarry.simulation.mujoco.sole_wrench import SoleWrench, SoleWrenchEstimator
from cocarry.simulation.mujoco.table_grasp import TableGrasp
from cocarry.simulation.mujoco.table_support import TableSupport
from cocarry.simulation.mujoco.whole_body_ik import WholeBodyIk, WholeBodyTargets
from cocarry.simulation.mujoco.wrist_wrench import HandsWrench, WristWrenchEstimator

__all__ = [
    "LOOP_COMPONENTS",
    "MODEL_FILES",
    "BalanceParameters",
    "ComStabilizer",
    "FootForceControlParameters",
    "FootForceDifferenceControl",
    "ForceAudit",
    "ForceAuditResult",
    "GraspError",
    "HandsLevelFeedback",
    "HandsWrench",
    "HumanoidHost",
    "HumanoidHostParameters",
    "HumanoidModel",
    "MujocoModelError",
    "MujocoSimulator",
    "MujocoSimulatorParameters",
    "PartnerHands",
    "PartnerImpedanceParameters",
    "ReanchorBlend",
    "SoleWrench",
    "SoleWrenchEstimator",
    "TableGrasp",
    "TableParameters",
    "TableSupport",
    "WholeBodyIk",
    "WholeBodyIkParameters",
    "WholeBodyTargets",
    "WristWrenchEstimator",
    "model_path",
    "models_dir",
    "planned_left_share",
    "table_editor",
    "talos_walking_parameters",
    "transform",
    "warning_counts",
]
