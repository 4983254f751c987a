"""The sortie rules are written once, in ``coroute/tables.py``: a second copy of the energy formula fails here.

The check reads the code of every module of ``coroute/`` and ``solvers/`` (docstrings and
comments left out, each logical line joined) and flags a line that multiplies both a
cruise-power name and a waiting-power name: ``P * fly + P_wait * wait`` in any spelling
(``power * fly + wait_power * ...``, ``uav.power_w * f + uav.wait_power_w * ...``).
"""

from __future__ import annotations

import io
import re
import tokenize
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: Where the formula may appear: its one definition (scalar, numba and array forms; the DRL
#: plugin's torch tensors go through the array form).
ALLOWED = {"coroute/tables.py"}

_WORD = re.compile(r"\w")
#: A cruise-power name (``power``, ``power_w``, ``p``, ``uav.power_w``, ``rule.power.view(...)``) times something.
_POWER = re.compile(r"(?<![\w.])(?:[\w.]*\.)?(?:power|power_w|p|power_)(?:\.view\([^()]*\))?\*")
#: A waiting-power name (``wait_power``, ``wait_power_w``, ``p_wait``, ``pw``) times something.
_WAIT = re.compile(r"(?<![\w.])(?:[\w.]*\.)?(?:wait_power|wait_power_w|p_wait|pw|wait_)(?:\.view\([^()]*\))?\*")


def code_lines(path: Path):
    """``(line number, code)`` of each logical line of ``path``, without strings and comments."""
    tokens = tokenize.generate_tokens(io.StringIO(path.read_text(encoding="utf-8")).readline)
    line, start = [], None
    for tok in tokens:
        if tok.type in (tokenize.NEWLINE, tokenize.ENDMARKER):
            if line:
                yield start, "".join(line)
            line, start = [], None
        elif tok.type not in (tokenize.STRING, tokenize.COMMENT, tokenize.NL, tokenize.INDENT, tokenize.DEDENT):
            start = start or tok.start[0]
            if line and _WORD.match(line[-1][-1:]) and _WORD.match(tok.string[:1]):
                line.append(" ")  # keep two names apart; everything else is joined tight
            line.append(tok.string)


def energy_formula_copies(root: Path = ROOT) -> list[str]:
    """``path:line`` of every line that spells out the energy formula, outside :data:`ALLOWED`."""
    found = []
    for folder in ("coroute", "solvers"):
        for path in sorted((root / folder).rglob("*.py")):
            rel = path.relative_to(root).as_posix()
            for number, code in code_lines(path):
                if _POWER.search(code) and _WAIT.search(code) and rel not in ALLOWED:
                    found.append(f"{rel}:{number}: {code}")
    return found


def test_the_energy_formula_is_written_once():
    assert energy_formula_copies() == [], "restated rules: call coroute.tables instead"


def test_the_check_finds_a_copy(tmp_path):
    (tmp_path / "coroute").mkdir()
    (tmp_path / "solvers").mkdir()
    (tmp_path / "solvers" / "mine.py").write_text(
        '"""P * fly + P_wait * wait in a docstring is fine."""\n'
        "def energy(uav, fly, drive):\n"
        "    # power * fly + wait_power * wait in a comment is fine too\n"
        "    return (uav.power_w * fly\n"
        "            + uav.wait_power_w * max(0.0, drive - fly))\n")
    assert energy_formula_copies(tmp_path) == [
        "solvers/mine.py:4: return(uav.power_w*fly+uav.wait_power_w*max(0.0,drive-fly))"]
