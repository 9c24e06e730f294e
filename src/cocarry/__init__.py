"""cocarry: a humanoid robot carrying a table with a person, proactively.

The package follows the paper's architecture: ``control`` holds the trajectory-referenced
admittance law (Section II), ``planning`` the primitive-based planners (Sections III-IV),
``simulation`` the hosts that drive them, ``analysis`` the logs, metrics and figures.
"""

# First: decides whether the compiled (mypyc) modules or their sources are imported.
from cocarry import _compiled as _compiled
from cocarry.errors import (
    CocarryError,
    ForbiddenTransition,
    InvalidParameter,
    LogFormatError,
    ScenarioError,
    SensorFault,
    SolverFailure,
)

__version__ = "0.1.0"

__all__ = [
    "CocarryError",
    "ForbiddenTransition",
    "InvalidParameter",
    "LogFormatError",
    "ScenarioError",
    "SensorFault",
    "SolverFailure",
    "__version__",
]
