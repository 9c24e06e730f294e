"""The messages a page may send, and their validation (docs/web.md lists the schema)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import Any

from cocarry.web.invalid_message import InvalidMessage

MAX_KEYS = 16
MAX_KEY_LENGTH = 32
MAX_TOKEN_LENGTH = 128
MAX_VALUE_LENGTH = 64

ACTIONS = ("start", "pause", "reset", "take_lead", "give_lead", "set_mode", "set_scenario")
MODES = ("pilot", "partner")


@dataclass(frozen=True)
class HelloMessage:
    """Join the run: as a spectator, or as the controller with the token."""

    token: str | None


@dataclass(frozen=True)
class InputMessage:
    """The page's full input state; also the heartbeat of the controlling page.

    Attributes:
        keys: Key names held (browser ``KeyboardEvent.key``, ``pad:N`` for gamepad buttons).
        connected: False when the page lost its input (the browser gamepad in use unplugged).
    """

    keys: tuple[str, ...]
    connected: bool


@dataclass(frozen=True)
class CommandMessage:
    """A run control: start, pause, reset, take/give up the lead, choose mode or scenario."""

    action: str
    value: str | None


ClientMessage = HelloMessage | InputMessage | CommandMessage

_FIELDS: dict[str, set[str]] = {
    "hello": {"type", "token"},
    "input": {"type", "keys", "connected"},
    "command": {"type", "action", "value"},
}


def _string(data: dict[str, Any], key: str, limit: int, required: bool) -> str | None:
    value = data.get(key)
    if value is None:
        if required:
            raise InvalidMessage(f"{key!r} is required")
        return None
    if not isinstance(value, str) or not value or len(value) > limit:
        raise InvalidMessage(f"{key!r} must be a non-empty string of at most {limit} characters")
    return value


def parse_client_message(raw: str | bytes, max_bytes: int) -> ClientMessage:
    """Validate one websocket text message.

    Args:
        raw: The message as received.
        max_bytes: Size limit in [B] (UTF-8).

    Raises:
        InvalidMessage: Oversized, not a JSON object, an unknown type, a missing, unknown or
            ill-typed field, or out-of-range values.
    """
    size = len(raw) if isinstance(raw, bytes) else len(raw.encode("utf-8", "surrogatepass"))
    if size > max_bytes:
        raise InvalidMessage(f"message of {size} B exceeds the limit of {max_bytes} B")
    try:
        data = json.loads(raw)
    except (ValueError, RecursionError):
        raise InvalidMessage("not valid JSON") from None
    if not isinstance(data, dict):
        raise InvalidMessage("not a JSON object")
    kind = data.get("type")
    if not isinstance(kind, str) or kind not in _FIELDS:
        raise InvalidMessage(f"'type' must be one of {', '.join(sorted(_FIELDS))}")
    unknown = set(data) - _FIELDS[kind]
    if unknown:
        raise InvalidMessage(f"unknown field(s) for {kind!r}: {', '.join(sorted(unknown))}")
    if kind == "hello":
        return HelloMessage(token=_string(data, "token", MAX_TOKEN_LENGTH, required=False))
    if kind == "input":
        keys = data.get("keys")
        if not isinstance(keys, list) or len(keys) > MAX_KEYS:
            raise InvalidMessage(f"'keys' must be a list of at most {MAX_KEYS} key names")
        for k in keys:
            if not isinstance(k, str) or not k or len(k) > MAX_KEY_LENGTH:
                raise InvalidMessage(f"key names are strings of 1 to {MAX_KEY_LENGTH} characters")
        connected = data.get("connected", True)
        if not isinstance(connected, bool):
            raise InvalidMessage("'connected' must be true or false")
        return InputMessage(keys=tuple(keys), connected=connected)
    action = _string(data, "action", MAX_VALUE_LENGTH, required=True)
    if action not in ACTIONS:
        raise InvalidMessage(f"'action' must be one of {', '.join(ACTIONS)}")
    value = _string(
        data, "value", MAX_VALUE_LENGTH, required=action in ("set_mode", "set_scenario")
    )
    if action == "set_mode" and value not in MODES:
        raise InvalidMessage(f"mode must be one of {', '.join(MODES)}")
    return CommandMessage(action=action, value=value)
