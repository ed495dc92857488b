"""Errors a user can act on: they name the key, the value and what is allowed."""

from __future__ import annotations

from typing import Any


class SceneError(ValueError):
    """A scene (or an override) holds a value the simulator cannot accept."""

    def __init__(self, key: str, value: Any, allowed: str) -> None:
        self.key = key
        self.value = value
        self.allowed = allowed
        super().__init__(f"{key} = {value!r}: {allowed}")


class SimulationError(RuntimeError):
    """The integration could not go on (for example a non-finite state).

    `partial` holds the output computed before the failure, when there is any.
    """

    def __init__(self, message: str, partial: object | None = None) -> None:
        super().__init__(message)
        self.partial = partial
