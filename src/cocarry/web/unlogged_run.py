"""A live run whose log could not be made."""

from __future__ import annotations

from cocarry.web.session_log import NullSessionLog


class UnloggedRun(NullSessionLog):
    """Logs nothing; ``error`` says why (shown on the pages as ``log_error``)."""

    def __init__(self, error: str) -> None:
        super().__init__()
        self.error = error
