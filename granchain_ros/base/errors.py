"""Errors a user can act on: they name what was wrong (key, file, flag, parameter), the value and what is allowed.

`InputError` is the family of bad input: every command answers one with one line
``granchain: <label>: <message>`` and exit code 2. Its kinds say where the bad input came
from, so the line names it: a scene (or an override), a file, lab.yaml, a sweep file, a
node parameter, a command-line option, a launch file, the running graph.
"""

from __future__ import annotations

import reprlib
from typing import Any


class _Repr(reprlib.Repr):
    """reprlib's bounded repr, with numpy's scalars shown as the numbers they are (0.01, not np.float64(0.01))."""

    def repr1(self, x: Any, level: int) -> str:
        if type(x).__module__ == "numpy" and getattr(x, "ndim", None) == 0 and hasattr(x, "item"):
            x = x.item()
        return super().repr1(x, level)


#: repr() of a bad value, bounded (a YAML alias bomb must not turn into a gigabyte of message).
_REPR = _Repr()
_REPR.maxlevel, _REPR.maxdict, _REPR.maxlist, _REPR.maxtuple, _REPR.maxset = 3, 8, 8, 8, 8
_REPR.maxstring, _REPR.maxother, _REPR.maxlong = 240, 240, 60
_NO_VALUE = object()


def shown(value: Any) -> str:
    """repr() of `value`, cut short where it would be long (deep or huge structures, long strings)."""
    return _REPR.repr(value)


class InputError(ValueError):
    """Input the program cannot accept. Either (key, value, allowed) or one message naming what is wrong.

    `InputError("chain.spheres", 0, "must be a whole number from 1 to 100000")` reads
    ``chain.spheres = 0: must be a whole number from 1 to 100000``;
    `InputError("run.npz: is not a readable NPZ file")` reads as given.
    """

    label = "input error"

    def __init__(self, key: str, value: Any = _NO_VALUE, allowed: str = "") -> None:
        self.key = key
        self.value = None if value is _NO_VALUE else value
        self.allowed = allowed
        message = key if value is _NO_VALUE else f"{key} = {shown(value)}: {allowed}"
        super().__init__(message)

    def line(self) -> str:
        """The one line a command prints for this error."""
        return f"{self.label}: {self}"


class SceneError(InputError):
    """A scene (or an override) holds a value the simulator cannot accept."""

    label = "scene error"


class FileError(InputError):
    """A file that cannot be read (or written) as asked; the message names the file and the problem."""

    label = "file error"


class LabError(InputError):
    """lab.yaml (the real instruments and their limits) holds a value that cannot be used."""

    label = "lab error"


class SweepError(InputError):
    """A sweep file holds a value that cannot be used."""

    label = "sweep error"


class ParameterError(InputError):
    """A node parameter with a value the node cannot accept."""

    label = "parameter error"


class OptionError(InputError):
    """A command-line option (flag) with a value that cannot be used."""

    label = "option error"


class LaunchFileError(InputError):
    """A launch file (or a `name:=value` launch argument) that `granchain launch` cannot run as written."""

    label = "launch file error"


class GraphError(InputError):
    """A topic, node or type asked for by `granchain graph` that the running graph does not have."""

    label = "graph error"


class SimulationError(RuntimeError):
    """The integration could not go on (for example a non-finite state).

    `partial` holds the output computed before the failure, when there is any.
    """

    def __init__(self, message: str, partial: object | None = None) -> None:
        super().__init__(message)
        self.partial = partial
