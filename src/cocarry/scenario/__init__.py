"""Scenarios: the TOML files that describe a run, and their validated loading."""

from cocarry.scenario.loader import (
    DEFAULT_SCENARIO,
    check_consistency,
    load_scenario,
    scenario_path,
    shipped_scenarios,
)
from cocarry.scenario.scenario import FOLLOWERS, PlannerSetup, RoleSetup, Scenario

__all__ = [
    "DEFAULT_SCENARIO",
    "FOLLOWERS",
    "PlannerSetup",
    "RoleSetup",
    "Scenario",
    "check_consistency",
    "load_scenario",
    "scenario_path",
    "shipped_scenarios",
]
