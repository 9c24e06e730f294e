"""The paper's control scheme assembled: one controller object, planners swapped by role."""

from cocarry.scheme.carry_controller import CarryController, ControllerOutput
from cocarry.scheme.control_parameters import ControlParameters
from cocarry.scheme.role import Role
from cocarry.scheme.role_manager import RoleManager

__all__ = ["CarryController", "ControlParameters", "ControllerOutput", "Role", "RoleManager"]
