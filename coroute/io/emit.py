"""Writing mission files: a small, stable YAML emitter.

PyYAML's dumper can neither keep the layout of ``docs/model.md``'s examples (flow style for
each node, road and action, one per line, inside block collections) nor guarantee that
every float reads back bit for bit, so the files are rendered here: the top level and
the values holding collections of collections in block style, everything smaller in
flow style; floats written with ``repr`` precision, always with a dot so that any YAML
1.1 reader takes them as floats; strings quoted only when a plain scalar would read back
as something else.
"""

from __future__ import annotations

import json
import math
import re
from functools import lru_cache
from typing import Any

import yaml

from .yamlsource import MissionLoader

_PLAIN = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.\-/]*$")


def scalar(value: Any) -> str:
    """One YAML scalar that reads back (with ``yaml.SafeLoader``) as exactly ``value``."""
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return ".nan"
        if math.isinf(value):
            return ".inf" if value > 0 else "-.inf"
        text = repr(value)
        if "e" in text and "." not in text:  # '1e-05' is a string in YAML 1.1; '1.0e-05' is not
            mantissa, exponent = text.split("e")
            text = f"{mantissa}.0e{exponent}"
        return text
    if isinstance(value, str):
        if _reads_back_plain(value):
            return value
        if not _NEEDS_ESCAPE.search(value):
            return json.dumps(value, ensure_ascii=False)  # a JSON string is a YAML double-quoted scalar
        return '"' + _NEEDS_ESCAPE.sub(_escape, value) + '"'
    raise TypeError(f"cannot write {type(value).__name__} to YAML")


# What a double-quoted YAML scalar cannot hold as itself: its quote and backslash, characters YAML
# text may not hold (controls, surrogates), and those it reads as line breaks (NEL, LS, PS).
_NEEDS_ESCAPE = re.compile('["\\\\\x85\u2028\u2029]|' + yaml.reader.Reader.NON_PRINTABLE.pattern)


def _escape(match: re.Match) -> str:
    char = match.group()
    if char in '"\\':
        return "\\" + char
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


@lru_cache(maxsize=4096)
def _reads_back_plain(text: str) -> bool:
    # Judge with the readers' own loader, which also takes '1e5' as a float.
    return bool(_PLAIN.match(text)) and yaml.load(text, Loader=MissionLoader) == text


def flow(value: Any) -> str:
    """``value`` on one line: ``{a: 1, b: [x, y]}``."""
    if isinstance(value, dict):
        return "{" + ", ".join(f"{scalar(k)}: {flow(v)}" for k, v in value.items()) + "}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(flow(v) for v in value) + "]"
    return scalar(value)


def _is_flat(mapping: dict) -> bool:
    """True when no value of ``mapping`` is a mapping (so it is written on one line)."""
    return all(not isinstance(v, dict) for v in mapping.values())


def dump(doc: dict) -> str:
    """Render a top-level mapping; see the module docstring for the layout."""
    out: list[str] = []
    _block_mapping(doc, 0, out)
    return "\n".join(out) + "\n"


def _block_mapping(mapping: dict, indent: int, out: list[str]) -> None:
    pad = " " * indent
    for key, value in mapping.items():
        if isinstance(value, (list, tuple)) and value:
            out.append(f"{pad}{scalar(key)}:")
            for item in value:
                out.append(f"{pad}  - {flow(item)}")
        elif isinstance(value, dict) and value and not _is_flat(value):
            out.append(f"{pad}{scalar(key)}:")
            _block_mapping(value, indent + 2, out)
        else:
            out.append(f"{pad}{scalar(key)}: {flow(value)}")
