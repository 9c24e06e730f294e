"""The per-session secret that a page must present to control the robot."""

from __future__ import annotations

import hmac
import secrets


class SessionToken:
    """A random token, made at server start and printed to the terminal.

    Pages that present it may control the run; the others only watch. The comparison runs
    in constant time.

    Args:
        value: The token; None draws 24 random bytes (URL-safe base64).
    """

    def __init__(self, value: str | None = None) -> None:
        self.value = value if value is not None else secrets.token_urlsafe(24)

    def matches(self, candidate: object) -> bool:
        """Whether ``candidate`` is the token (False for anything but a string)."""
        if not isinstance(candidate, str):
            return False
        return hmac.compare_digest(candidate.encode("utf-8"), self.value.encode("utf-8"))

    def __repr__(self) -> str:
        return "SessionToken(<hidden>)"
