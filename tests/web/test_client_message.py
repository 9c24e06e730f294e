import json

import pytest

from cocarry.web import (
    CommandMessage,
    HelloMessage,
    InputMessage,
    InvalidMessage,
    parse_client_message,
)

LIMIT = 4096


def test_valid_messages():
    assert parse_client_message('{"type": "hello"}', LIMIT) == HelloMessage(token=None)
    assert parse_client_message('{"type": "hello", "token": "abc"}', LIMIT) == HelloMessage("abc")
    assert parse_client_message(
        '{"type": "input", "keys": ["ArrowUp", "pad:4"], "connected": false}', LIMIT
    ) == InputMessage(("ArrowUp", "pad:4"), False)
    assert parse_client_message('{"type": "input", "keys": []}', LIMIT) == InputMessage((), True)
    assert parse_client_message(
        '{"type": "command", "action": "set_mode", "value": "partner"}', LIMIT
    ) == CommandMessage("set_mode", "partner")
    assert parse_client_message(b'{"type": "command", "action": "start"}', LIMIT) == (
        CommandMessage("start", None)
    )


@pytest.mark.parametrize(
    "raw",
    [
        "",
        "not json",
        "[1, 2]",
        '"hello"',
        "null",
        "{}",
        '{"type": 3}',
        '{"type": "shutdown"}',
        '{"type": "hello", "token": 5}',
        '{"type": "hello", "token": ""}',
        '{"type": "hello", "token": "' + "x" * 200 + '"}',
        '{"type": "hello", "admin": true}',
        '{"type": "input"}',
        '{"type": "input", "keys": "ArrowUp"}',
        '{"type": "input", "keys": [1]}',
        '{"type": "input", "keys": [""]}',
        '{"type": "input", "keys": ["' + "k" * 33 + '"]}',
        '{"type": "input", "keys": ' + json.dumps(["a"] * 17) + "}",
        '{"type": "input", "keys": [], "connected": "yes"}',
        '{"type": "command"}',
        '{"type": "command", "action": "explode"}',
        '{"type": "command", "action": "set_mode"}',
        '{"type": "command", "action": "set_mode", "value": "god"}',
        '{"type": "command", "action": "set_scenario", "value": 7}',
        "[" * 100000 + "]" * 100000,
        '{"type": "input", "keys": [' + ",".join(['"a"'] * 3000) + "]}",
        "\udcff",
    ],
)
def test_malformed_messages_are_rejected(raw):
    with pytest.raises(InvalidMessage):
        parse_client_message(raw, 1 << 20)


def test_oversized_message_is_rejected_before_parsing():
    raw = json.dumps({"type": "hello", "token": "x" * 100})
    parse_client_message(raw, len(raw))
    with pytest.raises(InvalidMessage, match="exceeds"):
        parse_client_message(raw, len(raw) - 1)
    with pytest.raises(InvalidMessage, match="exceeds"):
        parse_client_message("é" * 3000, LIMIT)  # 6000 B in UTF-8
