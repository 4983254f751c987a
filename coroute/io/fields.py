"""Typed access to a :class:`SourceDocument`: each wrong type or missing key is a one-line error.

The readers of the state, action-plan and plan files share these checks, so that the
same mistake reads the same way in every file.
"""

from __future__ import annotations

import datetime
import math
from collections.abc import Iterable
from typing import Any, NoReturn

from .errors import shown
from .yamlsource import SourceDocument, child_key

#: Version of the mission file formats this package reads and writes.
FORMAT_VERSION = 1


def describe(value: Any) -> str:
    """A short, user-facing description of a YAML value, for "got ..." in messages."""
    if value is None:
        return "nothing (null)"
    if isinstance(value, bool):
        return f"the boolean {str(value).lower()}"
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, str):
        return f"the string {shown(value)}"
    if isinstance(value, datetime.datetime):
        return f"the date and time {value.isoformat()} (quote it to make it a string)"
    if isinstance(value, datetime.date):
        return f"the date {value.isoformat()} (quote it to make it a string)"
    if isinstance(value, bytes):
        return f"binary data of {len(value)} bytes"
    return shown(value)


class Fields:
    """Checks on the values of one document; every failure raises ``MissionFileError``.

    Parameters
    ----------
    doc
        The parsed document whose lines the errors point at.
    """

    def __init__(self, doc: SourceDocument):
        self.doc = doc

    def fail(self, key: str, message: str) -> NoReturn:
        """Raise the error for ``key`` at its line."""
        raise self.doc.error(key, message)

    def mapping(self, value: Any, key: str, *, required: Iterable[str] = (), optional: Iterable[str] = (),
                extensions: bool = True) -> dict:
        """``value`` as a mapping with exactly the keys allowed.

        ``required`` keys must be present; any key outside ``required`` and ``optional``
        is rejected by name (typo protection), except ``x-...`` keys when ``extensions``.
        """
        if not isinstance(value, dict):
            self.fail(key, f"must be a mapping (got {describe(value)})")
        required, optional = tuple(required), tuple(optional)
        allowed = set(required) | set(optional)
        for name in value:
            if name not in allowed and not (extensions and name.startswith("x-")):
                expected = ", ".join(required + optional)
                self.fail(child_key(key, name), f"unknown key {shown(name)} (expected one of {expected})")
        for name in required:
            if name not in value:
                self.fail(child_key(key, name), f"missing required key {name!r}" + (f" in {key}" if key else ""))
        return value

    def sequence(self, value: Any, key: str) -> list:
        """``value`` as a list."""
        if not isinstance(value, list):
            self.fail(key, f"must be a list (got {describe(value)})")
        return value

    def number(self, value: Any, key: str, *, finite: bool = False, minimum: float | None = None) -> float:
        """``value`` as a float (ints accepted, booleans and strings not)."""
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(key, f"must be a number (got {describe(value)})")
        try:
            value = float(value)
        except OverflowError:  # an integer beyond 1.8e308
            digits = int(value.bit_length() * math.log10(2)) + 1
            self.fail(key, f"must be a number within +-1.8e308 (got an integer of about {digits} digits)")
        if math.isnan(value) or (finite and math.isinf(value)):
            self.fail(key, f"must be a finite number (got {value!r})")
        if minimum is not None and value < minimum:
            self.fail(key, f"must be >= {minimum:g} (got {value!r})")
        return value

    def integer(self, value: Any, key: str, *, minimum: int | None = None) -> int:
        """``value`` as an int (not a boolean, not a float)."""
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(key, f"must be an integer (got {describe(value)})")
        if minimum is not None and value < minimum:
            self.fail(key, f"must be >= {minimum} (got {value!r})")
        return value

    def string(self, value: Any, key: str) -> str:
        """``value`` as a non-empty string; a number where a name is expected says to quote it."""
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            self.fail(key, f"must be a string (got the number {shown(value)}; quote it: '{shown(value)}')")
        if not isinstance(value, str) or not value:
            self.fail(key, f"must be a non-empty string (got {describe(value)})")
        return value

    def boolean(self, value: Any, key: str) -> bool:
        """``value`` as a boolean (``true``/``false``)."""
        if not isinstance(value, bool):
            self.fail(key, f"must be true or false (got {describe(value)})")
        return value

    def version(self, top: dict) -> None:
        """Check the ``coroute:`` format version key of a file."""
        if "coroute" not in top:
            self.fail("coroute", f"missing format version key 'coroute' (expected coroute: {FORMAT_VERSION})")
        version = top["coroute"]
        if version != FORMAT_VERSION or isinstance(version, bool):
            self.fail("coroute", f"unsupported format version {shown(version)}; this reader knows version "
                                 f"{FORMAT_VERSION} only")
