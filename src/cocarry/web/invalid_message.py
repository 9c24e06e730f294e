"""The error raised for a client message that breaks the schema."""

from __future__ import annotations

from cocarry.errors import CocarryError


class InvalidMessage(CocarryError, ValueError):
    """A client message is oversized, not JSON, or not one of the documented messages.

    The server answers with an ``error`` message and drops it; the run goes on.
    """
