"""Parameters of ``cocarry serve``: address, rates, limits."""

from __future__ import annotations

from dataclasses import dataclass

from cocarry.parameters import Parameters, param


@dataclass(frozen=True)
class WebParameters(Parameters):
    """Parameters of the live web app."""

    host: str = param("127.0.0.1", "-", "address to bind; anything but loopback is exposed")
    port: int = param(8765, "-", "TCP port; 0 picks a free one", ge=0, le=65535)
    frame_rate_hz: float = param(
        40.0, "Hz", "frames broadcast to the pages (at most the control rate)", ge=1.0, le=200.0
    )
    input_timeout_s: float = param(
        0.5, "s", "silence of the controlling page after which its input is lost", gt=0.0, le=10.0
    )
    input_period_s: float = param(
        0.1, "s", "how often the page sends its input state (a heartbeat)", gt=0.0, le=5.0
    )
    max_message_bytes: int = param(
        4096, "B", "larger client messages are rejected (the run is unaffected)", ge=256, le=65536
    )
    max_frame_bytes: int = param(
        65536, "B", "hard cap of a websocket frame: the connection is closed", ge=1024, le=1 << 20
    )
    max_messages_per_s: int = param(
        200, "1/s", "messages of one client beyond this rate are dropped", ge=10, le=10000
    )
    max_clients: int = param(
        32,
        "-",
        "simultaneous pages; one is kept for the page with the token (spectators: one fewer)",
        ge=2,
        le=1000,
    )
    footstep_history: int = param(40, "-", "footsteps sent to the page", ge=0, le=1000)

    def validate(self) -> None:
        from cocarry.errors import InvalidParameter

        if self.input_period_s >= self.input_timeout_s:
            raise InvalidParameter(
                "input_period_s", self.input_period_s, f"< input_timeout_s = {self.input_timeout_s}"
            )
