"""Audit of every force in the humanoid scene: each one a listed actuator, contact or constraint."""

from __future__ import annotations

import copy
from dataclasses import dataclass, field

import mujoco
import numpy as np

from cocarry.simulation.mujoco.humanoid_model import HumanoidModel
from cocarry.simulation.mujoco.partner_hands import GRASP_EQUALITY, HAND_ACTUATORS

#: The contacts the scene may have: the feet on the floor, the table on its stand.
LISTED_CONTACTS = frozenset(
    {
        frozenset({"floor", "left_foot"}),
        frozenset({"floor", "right_foot"}),
        frozenset({"table_top", "table_support_top"}),
    }
)
#: The equality constraints: the robot's grasp of the table and the partner's grip.
LISTED_EQUALITIES = frozenset({"grasp_left", "grasp_right", GRASP_EQUALITY})
#: Constraint rows that are the joints' own: dry friction and range limits.
JOINT_CONSTRAINTS = frozenset(
    {int(mujoco.mjtConstraint.mjCNSTR_FRICTION_DOF), int(mujoco.mjtConstraint.mjCNSTR_LIMIT_JOINT)}
)
CONTACT_CONSTRAINTS = frozenset(
    {
        int(mujoco.mjtConstraint.mjCNSTR_CONTACT_FRICTIONLESS),
        int(mujoco.mjtConstraint.mjCNSTR_CONTACT_PYRAMIDAL),
        int(mujoco.mjtConstraint.mjCNSTR_CONTACT_ELLIPTIC),
    }
)


@dataclass(frozen=True)
class ForceAuditResult:
    """What one audit found.

    Attributes:
        unlisted: Each force found that is not a listed body, actuator, contact or
            constraint (empty: the scene is honest).
        residual: Largest |M qacc + c - (sum of the listed generalized forces)| [N or N.m]:
            a force MuJoCo applied that the listed ones do not explain.
        over_limit: Actuators whose force exceeds their ``forcerange``.
        partner_wrench_joint: The partner's actuator forces (x, y, z [N], yaw, pitch, roll
            [N.m]), as MuJoCo computed them.
    """

    unlisted: list[str] = field(default_factory=list)
    residual: float = 0.0
    over_limit: list[str] = field(default_factory=list)
    partner_wrench_joint: np.ndarray = field(default_factory=lambda: np.zeros(6))


class ForceAudit:
    """Sums every force MuJoCo applies in the scene and names any that is not listed.

    Listed: gravity and the bodies' inertia (the model's bodies), the joints' damping,
    friction loss and limits (the robot's model), the robot's 30 joint servos and the
    partner's 6 arm actuators, the contacts of :data:`LISTED_CONTACTS` and the welds of
    :data:`LISTED_EQUALITIES`. Not allowed anywhere: ``xfrc_applied``, ``qfrc_applied``,
    springs, gravity compensation, fluid forces, and any other contact or constraint.

    The audit runs on a copy of the data (``mj_forward`` of the current state and inputs),
    so that it does not disturb the run.

    Args:
        scene: The loaded scene.
        robot_actuators: Names of the robot's actuators (its actuated joints).
    """

    def __init__(self, scene: HumanoidModel, robot_actuators: tuple[str, ...]) -> None:
        self.scene = scene
        model = scene.model
        self._listed_actuators = set(robot_actuators) | set(HAND_ACTUATORS)
        self._partner = np.array([scene.actuator_id(a) for a in HAND_ACTUATORS], dtype=int)
        self._equalities = {scene.equality_id(e) for e in LISTED_EQUALITIES}
        self._model_problems = self._check_model(model)

    def _check_model(self, model: mujoco.MjModel) -> list[str]:
        problems = []
        if np.any(model.jnt_stiffness != 0.0):
            problems.append("joint springs (jnt_stiffness)")
        if np.any(model.body_gravcomp != 0.0):
            problems.append("gravity compensation (body_gravcomp)")
        if model.opt.density != 0.0 or model.opt.viscosity != 0.0 or np.any(model.opt.wind):
            problems.append("fluid forces (density, viscosity, wind)")
        for i in range(model.nu):
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, i) or f"#{i}"
            if name not in self._listed_actuators:
                problems.append(f"actuator {name!r}")
            if model.actuator_trntype[i] != mujoco.mjtTrn.mjTRN_JOINT:
                problems.append(f"actuator {name!r} does not act on one joint")
        return problems

    def audit(self, data: mujoco.MjData) -> ForceAuditResult:
        """Audit the forces of the current state of ``data`` (left unchanged)."""
        model = self.scene.model
        d = copy.copy(data)
        # the constraint solver run to convergence: at its own tolerance (relative, 1e-8) it
        # stopped with up to 2e-4 N of imbalance once the soles had torsional friction
        # (measured), which would read as a force nobody applies
        tolerance = model.opt.tolerance
        model.opt.tolerance = 0.0
        try:
            mujoco.mj_forward(model, d)
        finally:
            model.opt.tolerance = tolerance
        unlisted = list(self._model_problems)
        for body in np.flatnonzero(np.any(d.xfrc_applied != 0.0, axis=1)):
            name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, int(body))
            unlisted.append(f"xfrc_applied on body {name!r}: {d.xfrc_applied[body]}")
        for dof in np.flatnonzero(d.qfrc_applied != 0.0):
            unlisted.append(f"qfrc_applied on dof {int(dof)}: {d.qfrc_applied[dof]:.3g}")
        # constraint rows: only listed contacts, listed welds, the joints' friction and limits
        listed_rows = np.zeros(d.nefc, dtype=bool)
        for row in range(d.nefc):
            kind = int(d.efc_type[row])
            index = int(d.efc_id[row])
            if kind in JOINT_CONSTRAINTS:
                listed_rows[row] = True
            elif kind == int(mujoco.mjtConstraint.mjCNSTR_EQUALITY):
                listed_rows[row] = index in self._equalities
                if not listed_rows[row]:
                    unlisted.append(f"equality #{index}")
            elif kind in CONTACT_CONSTRAINTS:
                contact = d.contact[index]
                pair = frozenset(
                    mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, int(g)) or ""
                    for g in contact.geom
                )
                listed_rows[row] = pair in LISTED_CONTACTS
                if not listed_rows[row]:
                    unlisted.append(f"contact {sorted(pair)}")
            else:
                unlisted.append(f"constraint row of type {kind}")
        constraint = np.zeros(model.nv)
        mujoco.mj_mulJacTVec(model, d, constraint, np.where(listed_rows, d.efc_force, 0.0))
        # the actuators, each on one joint: gear x force at the joint's dof
        actuator = np.zeros(model.nv)
        over = []
        for i in range(model.nu):
            joint = int(model.actuator_trnid[i, 0])
            actuator[model.jnt_dofadr[joint]] += model.actuator_gear[i, 0] * d.actuator_force[i]
            low, high = model.actuator_forcerange[i]
            if (
                model.actuator_forcelimited[i]
                and not low - 1e-6 <= d.actuator_force[i] <= high + 1e-6
            ):
                over.append(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, i) or f"#{i}")
        passive = -model.dof_damping * d.qvel
        inertia = np.zeros(model.nv)
        mujoco.mj_mulM(model, d, inertia, d.qacc)
        residual = inertia + d.qfrc_bias - (constraint + actuator + passive)
        return ForceAuditResult(
            unlisted=unlisted,
            residual=float(np.max(np.abs(residual))),
            over_limit=over,
            partner_wrench_joint=d.actuator_force[self._partner].copy(),
        )
