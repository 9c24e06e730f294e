"""The controller's part of a log row: the columns ``X_*`` to ``F_*`` of one tick's output.

Every host that logs a :class:`cocarry.scheme.carry_controller.ControllerOutput` writes these
28 columns in this order (the log schema's order, :mod:`cocarry.analysis.log_schema`): the bag
replay through :func:`controller_values`; the simulators' recorder writes the same values in
the same order.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from cocarry.scheme.carry_controller import ControllerOutput

#: The controller's vectors in a log row, each on the axes x, y, z, yaw.
CONTROLLER_VECTORS = ("X", "dX", "Xd", "dXd", "ddXd", "X0", "F")
AXES = ("x", "y", "z", "yaw")
#: Their column names, in the order of :func:`controller_values`.
CONTROLLER_COLUMNS = tuple(f"{vector}_{axis}" for vector in CONTROLLER_VECTORS for axis in AXES)


def controller_values(out: ControllerOutput) -> list[float]:
    """X, dX, Xd, dXd, ddXd, X0 of (4) and the force fed to the law, in the order of
    :data:`CONTROLLER_COLUMNS` ([m], [rad], [m/s], [m/s^2], [N], [N.m])."""
    d = out.desired
    values: list[float] = []
    extend = values.extend
    for part in (
        out.position,
        out.velocity,
        d.position,
        d.velocity,
        d.acceleration,
        out.equilibrium,
        out.force_used,
    ):
        extend(part.tolist())
    return values
