"""What the fuzz tests share: hostile values, text mutations, and a checked call that counts outcomes.

Every fuzz case goes through :func:`attempt`: the call must return, or raise one of the
errors the project promises (a :class:`~coroute.io.MissionFileError`, which names the
file and line), within a hang guard and with every warning an error. Anything else — a
traceback, a numpy warning, a hang, a message of several lines — fails the test with the
input that caused it. :data:`RECORD` counts the cases, which ``conftest.py`` prints at the
end of the run.

``COROUTE_FUZZ_EXAMPLES`` scales the number of hypothesis examples (default: a run of
well under a minute on two cores); the examples are derandomized, so a run repeats.
"""

from __future__ import annotations

import contextlib
import os
import re
import signal
import time
import tracemalloc
import warnings
from collections import Counter, defaultdict
from collections.abc import Callable

from hypothesis import HealthCheck, settings
from hypothesis import strategies as st

from coroute.io import MissionFileError

#: A case that runs this long is a hang (far above the slowest case; not a speed goal).
HANG_S = 30.0
EXAMPLES = int(os.environ.get("COROUTE_FUZZ_EXAMPLES", "1"))


def fuzz_settings(examples: int):
    """Hypothesis settings of a fuzz test: ``examples`` times the ``COROUTE_FUZZ_EXAMPLES`` factor."""
    return settings(max_examples=examples * EXAMPLES, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large,
                                           HealthCheck.filter_too_much])


class Record:
    """Outcome counts per target, and each target's slowest case."""

    def __init__(self):
        self.counts: dict[str, Counter] = defaultdict(Counter)
        self.slowest: dict[str, tuple[float, str]] = {}
        self.peaks: dict[str, int] = {}

    def add(self, target: str, outcome: str, seconds: float, case: str) -> None:
        self.counts[target][outcome] += 1
        if seconds > self.slowest.get(target, (-1.0, ""))[0]:
            self.slowest[target] = (seconds, case)

    def lines(self) -> list[str]:
        total = sum(sum(c.values()) for c in self.counts.values())
        bad = sum(c[o] for c in self.counts.values() for o in ("traceback", "hang", "wrong exit"))
        out = [f"fuzz: {total} cases, {bad} tracebacks/hangs/wrong exit codes"]
        for target in sorted(self.counts):
            counts = ", ".join(f"{n} {outcome}" for outcome, n in sorted(self.counts[target].items()))
            seconds, case = self.slowest.get(target, (None, ""))
            slowest = "" if seconds is None else f"; slowest {seconds * 1000:.1f} ms ({case[:60]})"
            out.append(f"  {target:20s} {counts}{slowest}")
        for name, peak in sorted(self.peaks.items()):
            out.append(f"  peak memory {name}: {peak / 2**20:.2f} MiB")
        return out


RECORD = Record()


class Hang(Exception):
    """A fuzz case ran past :data:`HANG_S`."""


@contextlib.contextmanager
def hang_guard(seconds: float = HANG_S):
    """Raise :class:`Hang` in the block after ``seconds`` (POSIX; elsewhere no guard)."""
    if not hasattr(signal, "setitimer"):  # pragma: no cover - Windows
        yield
        return

    def alarm(signum, frame):
        raise Hang(f"still running after {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def attempt(target: str, call: Callable, case, *, refusals: tuple[type[BaseException], ...] = (MissionFileError,)):
    """Run ``call()``; return ``("ok", value)`` or ``("refused", error)``, or fail naming ``case``.

    A refusal must be one of ``refusals`` and read as one line.
    """
    shown = repr(case)
    start = time.perf_counter()
    try:
        with hang_guard(), warnings.catch_warnings():
            warnings.simplefilter("error")
            value = call()
    except refusals as exc:
        RECORD.add(target, "refused", time.perf_counter() - start, shown)
        message = str(exc)
        assert message and "\n" not in message, f"{target}: a refusal of several lines for {shown[:300]}: {message!r}"
        return "refused", exc
    except Hang:
        RECORD.add(target, "hang", time.perf_counter() - start, shown)
        raise AssertionError(f"{target}: hang on {shown[:500]}") from None
    except Exception as exc:
        RECORD.add(target, "traceback", time.perf_counter() - start, shown)
        raise AssertionError(f"{target}: {type(exc).__name__} on {shown[:500]}") from exc
    RECORD.add(target, "ok", time.perf_counter() - start, shown)
    return "ok", value


def check_exit(target: str, code: int, err: str, allowed: set[int], case) -> None:
    """A command's exit status is one of ``allowed``; status 2 comes with a one-line error."""
    good = code in allowed and (code != 2 or (err.startswith("coroute: error: ") and err.count("\n") == 1))
    RECORD.counts[f"{target} exits"][f"exit {code}"] += 1
    if not good or "Traceback" in err:
        RECORD.counts[target]["wrong exit"] += 1
        raise AssertionError(f"{target}: exit {code} (expected {sorted(allowed)}), stderr {err!r} for {case!r}")


def peak_memory(name: str, call: Callable) -> int:
    """Run ``call()`` (whatever it raises is the caller's) and return its peak of traced memory in bytes."""
    tracemalloc.start()
    try:
        with contextlib.suppress(MissionFileError):
            call()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    RECORD.peaks[name] = peak
    return peak


# ---------------------------------------------------------------------- hostile values and mutations
#: Scalars a mistaken or hostile file may hold where a value belongs (YAML source text).
HOSTILE_SCALARS = (
    "9" * 400, "-" + "9" * 400, "0x" + "f" * 300, "1e308", "1.7976931348623157e308", "1e-308", "5e-324", "-1e308",
    "1e309", "-1e309", "1e-320", "1e300", "1e-300", "1e20", "1e-20", ".nan", ".inf", "-.inf", "-0.0", "0", "-1", "3",
    "0.5", "1000000", "!!float abc", "!!float 1e999", "!!int 1.5", "!!int", "!!bool maybe", "!!bool", "!!null x",
    "!!str", "!!timestamp 2020-99-99", "!!timestamp 2001-12-14t21:59:43.10-05:00", "!!binary a", "!!binary aGk=",
    "2020-01-01", "2020-01-01 10:00:00", "1:30", "0o17", "0b101", "1_000", "[]", "{}", "[1, [2, [3]]]", "{a: 1}",
    "null", "~", "yes", "no", "on", "'x'", '"\\x00"', '"\\u0001"', '"\\ud800"', '"\\x85"', '"a\\u2028b"', "*undefined",
    "&a [*a]", "!foo bar", "!!set {a, b}", "!!omap [a: 1]", "!!python/object:os.system x", "<<", "? [a]", "'" +
    "a" * 5000 + "'", "é", "日本", "R0", "A0", "N0", "R1", "A1", "takeoff_from_UGV", "land_on_UGV", "move_to_location",
    "allow_takeoff_from_UGV", "allow_land_on_UGV", "uav", "ugv", "geodetic", "planar", "rnp", "road", "aoi", "true",
)
HOSTILE_KEYS = ("x-extra", "<<", "'1'", "!!float k", "k k", "agent", "coroute", "id", "type", "speed_mps", "served",
                "frame_origin", "? [k]", "&k key", "*k")
SYNTAX = ("{", "}", "[", "]", ":", "- ", "&x ", "*x", "!!", "'", '"', "#", "\t", "\n", "? ", "|", ">", "%", "@", "`",
          "---\n", "...\n", "\\", ",", "\r", "\ufeff")
_SCALAR = re.compile(r"(?<=: )[^,{}\[\]\n]+|(?<=\[)[^,\]\n]+|(?<=, )[^,:{}\[\]\n]+")
_KEY = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(?=:)")


def _pick(draw, matches: list[re.Match], text: str, replacement: str) -> str:
    if not matches:
        return text
    m = draw(st.sampled_from(matches))
    return text[:m.start()] + replacement + text[m.end():]


#: Numbers a mistaken or hostile file may hold where a float belongs: the extremes of a double,
#: denormals, signed zeros, and the ordinary magnitudes around them.
EXTREME_NUMBERS = ("1e308", "1.7976931348623157e308", "1e300", "1e200", "1e100", "1e20", "1e12", "1e6", "1e-6",
                   "1e-12", "1e-20", "1e-100", "1e-200", "1e-300", "1e-308", "2.2250738585072014e-308", "5e-324",
                   "-5e-324", "0.0", "-0.0", "-1e-300", "-1e308", ".inf", "-.inf", ".nan", "9" * 310)
_NUMBER = re.compile(r"(?<=: )-?[0-9][0-9.e+-]*|(?<=: )\.inf")


@st.composite
def extreme_numbers(draw, text: str) -> str:
    """``text`` with one to three of its numbers replaced by extreme ones (the file stays well-formed)."""
    for _ in range(draw(st.integers(1, 3))):
        number = st.sampled_from(EXTREME_NUMBERS) | st.floats(allow_nan=False, width=64).map(repr)
        text = _pick(draw, list(_NUMBER.finditer(text)), text, draw(number).replace("inf", ".inf"))
    return text


def _splice(draw, text: str, piece: str) -> str:
    at = draw(st.integers(0, len(text)))
    return text[:at] + piece + text[at:]


def _lines(draw, text: str, how: str) -> str:
    lines = text.splitlines(keepends=True) or ["\n"]
    i = draw(st.integers(0, len(lines) - 1))
    if how == "delete":
        del lines[i]
    elif how == "duplicate":
        lines.insert(draw(st.integers(0, len(lines))), lines[i])
    else:
        j = draw(st.integers(0, len(lines) - 1))
        lines[i], lines[j] = lines[j], lines[i]
    return "".join(lines)


def _cut(draw, text: str) -> str:
    a = draw(st.integers(0, len(text)))
    return text[:a] + text[a + draw(st.integers(1, 40)):]


def _indent(draw, text: str) -> str:
    lines = text.splitlines(keepends=True) or [""]
    i = draw(st.integers(0, len(lines) - 1))
    lines[i] = draw(st.sampled_from(["  ", " ", "\t", "- "])) + lines[i]
    return "".join(lines)


def _extension(draw, text: str) -> str:
    """A hostile block under a key the readers ignore (``x-...``) or under a real one."""
    key = draw(st.sampled_from(["x-fuzz", "mission", "uav", "nodes", "actions", "sorties"]))
    block = draw(st.sampled_from([
        "&a [*a]", "[" * 150 + "]" * 150, "{k: " * 120 + "1" + "}" * 120,
        "&b0 [x, x, x, x, x, x, x, x, x, x]", "*b0", "!!set {a}", "!!float abc", "{<<: *b0}", "{<<: {a: 1}, a: 2}",
    ]))
    prefix = "b0: &b0 [x, x, x, x, x, x, x, x, x, x]\n" + "".join(
        f"b{k}: &b{k} [" + ", ".join([f"*b{k - 1}"] * 10) + "]\n" for k in range(1, draw(st.integers(1, 9))))
    return (prefix if draw(st.booleans()) else "") + text + f"{key}: {block}\n"


MUTATIONS = ("scalar", "key", "syntax", "delete", "duplicate", "swap", "cut", "indent", "extension", "truncate")


@st.composite
def mutated_text(draw, text: str, max_mutations: int = 3) -> str:
    """``text`` with one to ``max_mutations`` mutations: hostile values and keys, broken syntax, lines
    deleted, repeated or swapped, cuts, bad indentation, alias bombs and deep nesting."""
    for _ in range(draw(st.integers(1, max_mutations))):
        how = draw(st.sampled_from(MUTATIONS))
        if how == "scalar":
            text = _pick(draw, list(_SCALAR.finditer(text)), text, draw(st.sampled_from(HOSTILE_SCALARS)))
        elif how == "key":
            text = _pick(draw, list(_KEY.finditer(text)), text, draw(st.sampled_from(HOSTILE_KEYS)))
        elif how == "syntax":
            text = _splice(draw, text, draw(st.sampled_from(SYNTAX)))
        elif how in ("delete", "duplicate", "swap"):
            text = _lines(draw, text, how)
        elif how == "cut":
            text = _cut(draw, text)
        elif how == "indent":
            text = _indent(draw, text)
        elif how == "extension":
            text = _extension(draw, text)
        else:
            text = text[:draw(st.integers(0, len(text)))]
    return text


@st.composite
def mutated_bytes(draw, text: str) -> bytes:
    """``text`` as bytes that may not be UTF-8: flipped bytes, UTF-16, a byte-order mark, NULs."""
    data = bytearray(draw(mutated_text(text, 2)).encode("utf-8", "surrogatepass"))
    how = draw(st.sampled_from(["flip", "utf16", "bom", "nul", "latin1"]))
    if how == "flip" and data:
        for _ in range(draw(st.integers(1, 4))):
            data[draw(st.integers(0, len(data) - 1))] = draw(st.integers(0, 255))
    elif how == "utf16":
        return text.encode(draw(st.sampled_from(["utf-16", "utf-16-le", "utf-32"])))
    elif how == "bom":
        data = bytearray(b"\xef\xbb\xbf") + data
    elif how == "nul":
        data.insert(draw(st.integers(0, len(data))), 0)
    else:
        data = bytearray(text.replace("tiny", "tïny").encode("latin-1"))
    return bytes(data)
