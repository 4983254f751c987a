"""YAML that remembers where each value came from, and that no file can hang or crash.

The mission files are read as PyYAML's event stream (``yaml.SafeLoader`` semantics: no
Python objects, ``.inf`` is infinity, ``<<`` merge keys) and built into plain Python
values while recording, for every key path (``uav.speed_mps``, ``nodes[3].x``,
``roads[2]``), the 1-based line it sits on. Every later check can then point at a line,
and YAML syntax errors become :class:`MissionFileError` too.

The builder is a loop over events, not a recursion, and it refuses what only a broken or
hostile file holds before building it: a document over
:data:`~coroute.io.text.MAX_DOCUMENT_CHARS`,
nesting deeper than :data:`MAX_DEPTH`, aliases that would expand to more than
:data:`MAX_ALIAS_VALUES` values (an "alias bomb", which a node-tree loader expands
exponentially), an alias inside the value it names, text that is not UTF-8, and control
characters. An alias gives the very value its anchor built (as ``yaml.SafeLoader``
does), so memory stays proportional to the file.

One extension over YAML 1.1: plain scalars such as ``1e-5`` or ``2.5e5`` (an exponent
without a dot or without a sign) read as floats, as in YAML 1.2 and JSON, instead of as
strings that would then fail a type check for no reason a user can see.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass, field
from typing import Any

import yaml
from yaml.events import (
    AliasEvent,
    DocumentEndEvent,
    DocumentStartEvent,
    MappingEndEvent,
    MappingStartEvent,
    ScalarEvent,
    SequenceEndEvent,
    StreamEndEvent,
)

from .errors import MissionFileError, shown
from .text import MAX_DOCUMENT_CHARS

#: Deepest nesting of lists and mappings; mission files need five levels.
MAX_DEPTH = 100
#: Most values that aliases may add to a document (each alias adds the size of what it names).
MAX_ALIAS_VALUES = 1_000_000
#: A syntax error found by libyaml is re-parsed by the pure-Python parser, whose messages
#: name the character they found, for documents up to this size (it reads about 300 kB/s).
_REPARSE_CHARS = 128 * 2**10

_EXPONENT_FLOAT = re.compile(r"^[-+]?[0-9][0-9_]*(?:\.[0-9_]*)?[eE][-+]?[0-9]+$")
_STR, _SEQ, _MAP, _MERGE = (f"tag:yaml.org,2002:{t}" for t in ("str", "seq", "map", "merge"))
_NON_PRINTABLE = yaml.reader.Reader.NON_PRINTABLE
_TOO_DEEP = f"lists and mappings nested deeper than {MAX_DEPTH} levels (a mission file needs a handful)"


class MissionLoader(yaml.SafeLoader):
    """``yaml.SafeLoader`` that also reads YAML 1.2 exponent floats (``1e-5``)."""


MissionLoader.add_implicit_resolver("tag:yaml.org,2002:float", _EXPONENT_FLOAT, list("-+0123456789"))

if hasattr(yaml, "CSafeLoader"):
    class _FastLoader(yaml.CSafeLoader):
        """The same rules on libyaml's parser, about ten times faster on long action plans."""

    _FastLoader.add_implicit_resolver("tag:yaml.org,2002:float", _EXPONENT_FLOAT, list("-+0123456789"))
else:  # pragma: no cover - PyYAML built without libyaml
    _FastLoader = MissionLoader


@dataclass(frozen=True)
class SourceDocument:
    """A parsed YAML document with the line of every key path.

    Attributes
    ----------
    value
        The document as plain Python values (dicts, lists, str, int, float, bool, None;
        dates and bytes where the file tags or spells them so).
    source
        The file name used in error messages.
    lines
        ``key path -> 1-based line``; the root is ``""``. Paths inside an aliased value
        are not listed: they point at the alias's line through :meth:`line`.
    """

    value: Any
    source: str
    lines: dict[str, int] = field(default_factory=dict)

    def line(self, key: str) -> int | None:
        """The line of ``key``, or of its nearest ancestor that has one (``None`` if none)."""
        while True:
            if key in self.lines:
                return self.lines[key]
            if not key:
                return None
            key = parent_key(key)

    def error(self, key: str, message: str) -> MissionFileError:
        """A :class:`MissionFileError` for ``key``, at its line."""
        return MissionFileError(self.source, key, self.line(key), message)


def parent_key(key: str) -> str:
    """``"nodes[3].x" -> "nodes[3]" -> "nodes" -> ""``."""
    cut = max(key.rfind("."), key.rfind("["))
    return key[:cut] if cut > 0 else ""


def child_key(parent: str, name: str | int) -> str:
    """The key path of a mapping entry (``str``) or a sequence item (``int``) of ``parent``."""
    if isinstance(name, int):
        return f"{parent}[{name}]"
    return f"{parent}.{name}" if parent else name


# ---------------------------------------------------------------------- parsing
def load_yaml(text: str, source: str | os.PathLike = "<string>") -> SourceDocument:
    """Parse one YAML document, keeping the line of every key path.

    Parameters
    ----------
    text
        The YAML text.
    source
        The file name to report in errors.

    Raises
    ------
    MissionFileError
        On a YAML syntax error (with its line), a control character, a duplicate mapping
        key, a key that is not a string, a malformed tagged value (``!!float abc``), an
        unsupported tag, an undefined or recursive alias, or a document beyond the limits
        of this module (size, depth, alias expansion).
    """
    source = os.fspath(source)
    if not isinstance(text, str):
        raise TypeError(f"load_yaml reads str, not {type(text).__name__} (decode_text decodes bytes)")
    if len(text) > MAX_DOCUMENT_CHARS:
        raise MissionFileError(source, "", None, f"is longer than {MAX_DOCUMENT_CHARS // 2**20} Mi characters, "
                                                 "the most a mission file may be")
    _check_printable(text, source)
    if _FastLoader is not MissionLoader:
        try:
            return _build(_FastLoader, text, source)
        except yaml.YAMLError as exc:
            if "maximum nesting depth" in str(getattr(exc, "problem", "")):  # libyaml's own cap, at 1000
                raise MissionFileError(source, "yaml", exc.problem_mark.line + 1, _TOO_DEEP) from None
            if len(text) > _REPARSE_CHARS:
                raise _syntax_error(exc, source) from None
            # Parse again below, so that syntax errors read the same with or without libyaml.
    try:
        return _build(MissionLoader, text, source)
    except yaml.YAMLError as exc:
        raise _syntax_error(exc, source) from None


def _check_printable(text: str, source: str) -> None:
    """YAML text holds no control characters other than tab and line breaks; say where one is."""
    bad = _NON_PRINTABLE.search(text)
    if bad is None:
        return
    at = bad.start()
    line = text.count("\n", 0, at) + 1
    column = at - (text.rfind("\n", 0, at) + 1) + 1
    char = ord(bad.group())
    hint = " (is this a binary or UTF-16 file?)" if char == 0 else ""
    raise MissionFileError(source, "yaml", line, f"invalid YAML: character U+{char:04X} at column {column}, which YAML "
                                                 f"text may not hold even quoted (write it as an escape in double "
                                                 f"quotes){hint}")


def _syntax_error(exc: yaml.YAMLError, source: str) -> MissionFileError:
    if not isinstance(exc, yaml.MarkedYAMLError):  # reader errors carry no mark
        return MissionFileError(source, "yaml", None, f"invalid YAML: {exc}")
    mark = exc.problem_mark or exc.context_mark
    problem = exc.problem or exc.context or "cannot be parsed"
    extra = f" (column {mark.column + 1}" if mark is not None else " ("
    if exc.context and exc.context_mark is not None and exc.context_mark is not mark:
        # The parser notices late (e.g. the line after an unclosed '{'): say where it began.
        extra += f"; {exc.context} that starts at line {exc.context_mark.line + 1}"
    extra = "" if extra == " (" else extra + ")"
    return MissionFileError(source, "yaml", None if mark is None else mark.line + 1, f"invalid YAML: {problem}{extra}")


class _Open:
    """A list or mapping whose end event has not come yet."""

    __slots__ = ("anchor", "is_map", "key", "merges", "merge_line", "name", "opened_at", "value")

    def __init__(self, is_map: bool, key: str, anchor: str | None, opened_at: int):
        self.is_map = is_map
        self.key = key  # its key path
        self.anchor = anchor
        self.opened_at = opened_at  # the value count when it opened, for its expanded size
        self.value: dict | list = {} if is_map else []
        self.name: str | object | None = None  # the key whose value comes next (None: a key comes next)
        self.merges: list[dict] = []  # mappings merged in by '<<', lowest precedence first
        self.merge_line = 0


_MERGING = object()  # the name of an entry whose key is '<<'


def _build(loader_class: type, text: str, source: str) -> SourceDocument:
    """The document of ``text``, built from its events; limits checked as each event arrives."""
    loader = loader_class(text)
    try:
        return _Builder(loader, source).document()
    finally:
        loader.dispose()


class _Builder:
    """Builds plain values from a loader's events, with the lines of their key paths."""

    def __init__(self, loader, source: str):
        self.loader = loader
        self.source = source
        self.lines: dict[str, int] = {}
        self.anchors: dict[str, tuple[Any, int]] = {}  # name -> (value, expanded size)
        self.open: list[_Open] = []
        self.values = 0  # values built so far, aliases counted at their expanded size
        self.alias_values = 0

    def fail(self, key: str, line: int, message: str):
        raise MissionFileError(self.source, key or "yaml", line, message)

    def document(self) -> SourceDocument:
        get = self.loader.get_event
        get()  # StreamStartEvent
        event = get()
        if isinstance(event, StreamEndEvent):
            return SourceDocument(None, self.source, {"": 1})
        assert isinstance(event, DocumentStartEvent), event
        root = self.root()
        get()  # DocumentEndEvent
        event = get()
        if not isinstance(event, StreamEndEvent):
            self.fail("", event.start_mark.line + 1,
                      "invalid YAML: expected a single document in the file, but found another ('---')")
        self.lines.setdefault("", 1)
        return SourceDocument(root, self.source, self.lines)

    def root(self) -> Any:
        get, stack = self.loader.get_event, self.open
        while True:
            event = get()
            kind = type(event)
            if kind is SequenceEndEvent or kind is MappingEndEvent:
                value, size = self.close(stack.pop())
            elif kind is DocumentEndEvent:  # pragma: no cover - the parser ends every collection first
                raise AssertionError("document ended inside a collection")
            else:
                line = event.start_mark.line + 1
                top = stack[-1] if stack else None
                if top is not None and top.is_map and top.name is None:
                    self.entry_name(top, event, line)
                    continue
                key = self.slot(top, line)
                if kind is ScalarEvent:
                    value, size = self.scalar(event, key, line), 1
                    self.values += 1
                    if event.anchor is not None:
                        self.anchors[event.anchor] = (value, 1)
                elif kind is AliasEvent:
                    value, size = self.alias(event.anchor, key, line)
                else:
                    self.start(event, kind is MappingStartEvent, key, line)
                    continue
            if not stack:
                return value
            self.attach(stack[-1], value)

    def slot(self, top: _Open | None, line: int) -> str:
        """The key path of the value that starts now, its line recorded."""
        if top is None:
            key = ""
        elif top.is_map:
            key = child_key(top.key, top.name) if top.name is not _MERGING else child_key(top.key, "<<")
        else:
            key = child_key(top.key, len(top.value))
        self.lines.setdefault(key, line)
        return key

    def scalar(self, event: ScalarEvent, key: str, line: int) -> Any:
        tag = event.tag
        if tag is None or tag == "!":
            tag = self.loader.resolve(yaml.ScalarNode, event.value, event.implicit)
        if tag == _STR:
            return event.value
        node = yaml.ScalarNode(tag, event.value, event.start_mark, event.end_mark, event.style)
        try:
            return self.loader.construct_object(node, deep=True)
        except Exception as exc:  # PyYAML's constructors fail in many ways on bad text
            # A malformed !!float/!!int/!!bool/!!timestamp/!!binary (an empty '!!int' is an IndexError,
            # '!!timestamp 2020-99-99' an AttributeError), or a tag no reader knows.
            why = getattr(exc, "problem", None) or str(exc).split("\n")[0]
            short_tag = tag.replace("tag:yaml.org,2002:", "!!")
            self.fail(key, line, f"invalid value {shown(event.value)} for the tag {shown(short_tag)[1:-1]}: {why}")
        finally:
            self.loader.constructed_objects.pop(node, None)

    def alias(self, name: str, key: str, line: int) -> tuple[Any, int]:
        if any(o.anchor == name for o in self.open):
            self.fail(key, line, f"recursive alias *{name}: it stands for a value that contains it")
        if name not in self.anchors:
            self.fail(key, line, f"invalid YAML: undefined alias *{name} (no &{name} before it)")
        value, size = self.anchors[name]
        self.alias_values += size
        self.values += size
        if self.alias_values > MAX_ALIAS_VALUES:
            self.fail(key, line, f"aliases expand to more than {MAX_ALIAS_VALUES:,} values (an alias bomb?)")
        return value, size

    def start(self, event, is_map: bool, key: str, line: int) -> None:
        tag = event.tag
        if tag not in (None, "!", _MAP if is_map else _SEQ):
            what = "mapping" if is_map else "list"
            self.fail(key, line, f"unsupported tag {shown(tag.replace('tag:yaml.org,2002:', '!!'))[1:-1]} on a "
                                 f"{what} (mission files use plain lists and mappings)")
        if len(self.open) >= MAX_DEPTH:
            self.fail(self.open[4].key + "...", line, _TOO_DEEP)
        self.values += 1
        self.open.append(_Open(is_map, key, event.anchor, self.values))

    def entry_name(self, top: _Open, event, line: int) -> None:
        """A mapping's key: a string, or '<<' to merge mappings in."""
        if isinstance(event, ScalarEvent):
            tag = event.tag
            if tag is None or tag == "!":
                tag = self.loader.resolve(yaml.ScalarNode, event.value, event.implicit)
            if tag == _MERGE:
                top.name, top.merge_line = _MERGING, line
                return
            name = self.scalar(event, top.key, line)
            self.values += 1
            if event.anchor is not None:
                self.anchors[event.anchor] = (name, 1)
        elif isinstance(event, AliasEvent):
            name, _ = self.alias(event.anchor, top.key, line)
        else:
            name = None
        if not isinstance(name, str):
            got = (shown(event.value) if isinstance(event, ScalarEvent) else f"*{event.anchor}"
                   if isinstance(event, AliasEvent) else "a mapping" if isinstance(event, MappingStartEvent)
                   else "a list")
            self.fail(top.key, line, f"mapping keys must be strings (got {got})")
        entry = child_key(top.key, name)
        if name in top.value:
            self.fail(entry, line, f"duplicate key {shown(name)} (first at line {self.lines[entry]})")
        self.lines[entry] = line
        top.name = name

    def attach(self, top: _Open, value: Any) -> None:
        if not top.is_map:
            top.value.append(value)
            return
        if top.name is _MERGING:
            sources = value if isinstance(value, list) else [value]
            if not all(isinstance(s, dict) for s in sources):
                self.fail(child_key(top.key, "<<"), top.merge_line,
                          "a '<<' merge key takes a mapping or a list of mappings")
            top.merges.extend(reversed(sources))  # the first of a list wins, as in yaml.SafeLoader
        else:
            top.value[top.name] = value
        top.name = None

    def close(self, done: _Open) -> tuple[Any, int]:
        value = done.value
        if done.merges:
            merged: dict = {}
            for source in done.merges:
                merged.update(source)
            for name in merged:
                if name not in value:
                    self.lines.setdefault(child_key(done.key, name), done.merge_line)
            merged.update(value)  # the mapping's own keys win
            value = merged
        size = self.values - done.opened_at + 1
        if done.anchor is not None:
            self.anchors[done.anchor] = (value, size)
        return value, size
