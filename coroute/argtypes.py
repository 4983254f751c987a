"""Argument types of the ``coroute`` command line: each checks one option and says what is wrong.

``argparse`` calls them on the option's text; a bad value raises
``argparse.ArgumentTypeError``, which the command prints in one line
(``coroute: error: argument --time-limit: must be ...``) with exit status 2, before any
work starts.
"""

from __future__ import annotations

import argparse
import math

#: Seeds are non-negative and fit a 32-bit signed integer, the narrowest seed a backend
#: takes (SCIP's random seed shift); numpy, torch and OR-Tools accept every such value.
MAX_SEED = 2**31 - 1


def _number(text: str, what: str = "a number") -> float:
    """``text`` as a float, or the one-line error that says it should be ``what``."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected {what} (got {text!r})") from None


def positive(text: str) -> float:
    """A finite number above 0 (a length, an altitude, a rate)."""
    value = _number(text)
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"must be a finite number above 0 (got {text!r})")
    return value


def seconds(text: str) -> float:
    """A time limit: a finite number of seconds above 0 (``nan``, ``inf`` and negatives refused)."""
    value = _number(text, "a number of seconds")
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"must be a finite number of seconds above 0 (got {text!r})")
    return value


def integer(minimum: int, maximum: int | None = None):
    """The type of an integer option in ``[minimum, maximum]``."""

    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"expected a whole number (got {text!r})") from None
        if value < minimum or (maximum is not None and value > maximum):
            bounds = f"from {minimum} to {maximum}" if maximum is not None else f">= {minimum}"
            raise argparse.ArgumentTypeError(f"must be a whole number {bounds} (got {text!r})")
        return value

    parse.__name__ = "integer"
    return parse


#: ``--seed``: 0 .. :data:`MAX_SEED`.
seed = integer(0, MAX_SEED)


def non_negative(text: str) -> float:
    """A finite number >= 0 (a tolerance)."""
    value = _number(text)
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"must be a finite number >= 0 (got {text!r})")
    return value


def probability(text: str) -> float:
    """A probability of a fault: a number from 0 up to, not including, 1."""
    value = _number(text)
    if not 0.0 <= value < 1.0:
        raise argparse.ArgumentTypeError(f"must be a number from 0 up to 1, 1 excluded (got {text!r})")
    return value


#: ``--port``: a TCP/UDP port, 0 for any free one.
port = integer(0, 65535)
