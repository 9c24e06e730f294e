"""Errors of the MuJoCo humanoid backend, under the package's :class:`CocarryError`."""

from __future__ import annotations

from cocarry.errors import CocarryError


class MujocoModelError(CocarryError):
    """A model file is missing, does not compile, or lacks a joint, site, sensor or body."""


class GraspError(CocarryError):
    """The table grasp was used in an invalid state (e.g. released while not attached)."""
