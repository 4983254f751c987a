"""The one error every mission-file reader raises: file, key path, line and what is wrong."""

from __future__ import annotations

import os
import reprlib
from typing import Any

#: The longest value an error message quotes; longer ones are cut in the middle.
SHOWN_CHARS = 60


class MissionFileError(ValueError):
    """A mission file (state, action plan, plan) that cannot be read as the model asks.

    Parameters
    ----------
    path
        The file (or a label such as ``"<string>"`` for text parsed from memory).
    key
        The key path of the offending value: ``"uav.speed_mps"``, ``"nodes[3].x"``,
        ``"roads[2]"``, ``"actions[4].ins_id"``; ``""`` when the whole file is concerned.
    line
        1-based line of the offending value in the file, or ``None`` when unknown.
    message
        What is wrong, in words a user can act on.

    Notes
    -----
    ``str()`` reads like a compiler message, so that editors can jump to it::

        state.yaml:12: uav.speed_mps: must be a positive finite number (got -3.0)
    """

    def __init__(self, path: str | os.PathLike, key: str, line: int | None, message: str):
        self.path = os.fspath(path)
        self.key = key
        self.line = line
        self.reason = message
        super().__init__(self._render())

    def _render(self) -> str:
        where = self.path if self.line is None else f"{self.path}:{self.line}"
        what = f"{self.key}: {self.reason}" if self.key else self.reason
        return f"{where}: {what}"

    def __reduce__(self):
        # Exceptions pickle through their args; ours has four of them.
        return (type(self), (self.path, self.key, self.line, self.reason))



def _short_repr() -> reprlib.Repr:
    short = reprlib.Repr()
    short.maxlevel, short.maxlist, short.maxtuple, short.maxdict, short.maxset = 2, 4, 4, 3, 4
    short.maxstring = short.maxother = short.maxlong = SHOWN_CHARS
    return short


_SHORT = _short_repr()


def shown(value: Any) -> str:
    """``repr(value)`` cut to about :data:`SHOWN_CHARS` characters, for quoting a value in a message.

    A mistaken or hostile file can hold a value of megabytes, or a list that aliases make
    enormous; a message quotes its head and tail, never all of it, and stays on one line
    (strings are quoted with their line breaks escaped).
    """
    try:
        return _SHORT.repr(value)
    except ValueError:  # an int past Python's digit limit for str() (a hex literal can be that long)
        return f"<an integer of {value.bit_length()} bits>" if isinstance(value, int) else "<a value too large to show>"
