"""The replanner study's table, shaped like the paper's Table III, from a study folder's rows.

For each row (replanner) of :mod:`coroute.replan.study`: the risky sorties (planned longer than
the risky level), the **energy-margin violation rate** among them (executed energy above the
budget; in the ``rarp`` family, executed longer than 90 s) with a 95 % Wilson score interval,
the same over every sortie, the mean **deviation rate** ``|executed - planned| / planned`` over
the risky sorties, the mean mission time over completed missions (with a 95 % interval), UAVs
lost, emergency landings, and the targets left unserved. Beside them, the paper's figures:
83.33 % -> 20.00 % violations and 14.3 % -> 1.43 % deviation, without -> with RARP.
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass
from statistics import mean, stdev

from ..bench.results import as_float

#: The paper's Table III: (without replanning, with RARP).
PAPER_VIOLATION = (83.33, 20.00)
PAPER_DEVIATION = (14.3, 1.43)


def wilson(k: int, n: int, z: float = 1.96) -> tuple[float, float, float]:
    """The share ``k / n`` and its Wilson score interval (``z = 1.96``: 95 %); ``nan`` s when ``n = 0``."""
    if n == 0:
        return math.nan, math.nan, math.nan
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return p, max(0.0, centre - half), min(1.0, centre + half)


def _true(value: str) -> bool:
    return value in ("True", "true", "1")


@dataclass(frozen=True)
class RowSummary:
    """One row of the table (see the module docstring); rates are shares in [0, 1]."""

    row: str
    missions: int
    completed: int
    lost: int
    other: int
    sorties: int
    risky: int
    violated_risky: int
    violated: int
    deviation: float
    mission_time_s: float
    mission_time_ci_s: float
    emergencies: int
    targets: int
    served: int
    pending: int
    phases: tuple[int, int, int, int]
    resolves: int

    @property
    def violation(self) -> tuple[float, float, float]:
        """Violation rate among risky sorties, with its 95 % Wilson interval."""
        return wilson(self.violated_risky, self.risky)

    @property
    def violation_all(self) -> tuple[float, float, float]:
        """Violation rate among every sortie, with its 95 % Wilson interval."""
        return wilson(self.violated, self.sorties)


def summarise(missions: list[dict], sorties: list[dict], rows: list[str] | None = None) -> list[RowSummary]:
    """One :class:`RowSummary` per row, in ``rows`` order (default: as they first appear)."""
    by_row: dict[str, list[dict]] = defaultdict(list)
    for m in missions:
        by_row[m["replanner"]].append(m)
    sorties_of: dict[str, list[dict]] = defaultdict(list)
    for s in sorties:
        sorties_of[s["replanner"]].append(s)
    out = []
    for row in rows or list(by_row):
        ms, ss = by_row.get(row, []), sorties_of.get(row, [])
        risky = [s for s in ss if _true(s["risky"])]
        times = [as_float(m["mission_time_s"]) for m in ms if m["outcome"] in ("completed", "pending")
                 and as_float(m["mission_time_s"]) is not None]
        out.append(RowSummary(
            row=row, missions=len(ms), completed=sum(m["outcome"] == "completed" for m in ms),
            lost=sum(m["outcome"] == "failed" for m in ms),
            other=sum(m["outcome"] not in ("completed", "failed", "pending") for m in ms),
            sorties=len(ss), risky=len(risky), violated_risky=sum(_true(s["violated"]) for s in risky),
            violated=sum(_true(s["violated"]) for s in ss),
            deviation=mean(abs(float(s["executed_s"]) - float(s["planned_s"])) / float(s["planned_s"])
                           for s in risky) if risky else math.nan,
            mission_time_s=mean(times) if times else math.nan,
            mission_time_ci_s=1.96 * stdev(times) / math.sqrt(len(times)) if len(times) > 1 else math.nan,
            emergencies=sum(int(m["emergencies"] or 0) for m in ms),
            targets=sum(int(m["targets"] or 0) for m in ms), served=sum(int(m["served"] or 0) for m in ms),
            pending=sum(int(m["pending"] or 0) for m in ms),
            phases=tuple(sum(int(m[f"phase{p}"] or 0) for m in ms) for p in (1, 2, 3, 4)),
            resolves=sum(int(m["resolves"] or 0) for m in ms)))
    return out


def paired_mission_time(missions: list[dict], base: str, other: str) -> tuple[float, float, int]:
    """``other``'s mission time against ``base``'s on the draws (scenario, run) both completed.

    Returns the mean of the per-draw ratios, the ratio of the two means, and the number of draws.
    """
    times: dict[tuple[str, str], dict[str, float]] = defaultdict(dict)
    for m in missions:
        if m["outcome"] == "completed":
            times[(m["scenario"], m["run"])][m["replanner"]] = float(m["mission_time_s"])
    pairs = [(t[base], t[other]) for t in times.values() if base in t and other in t]
    if not pairs:
        return math.nan, math.nan, 0
    return mean(b / a for a, b in pairs), mean(b for _, b in pairs) / mean(a for a, _ in pairs), len(pairs)


def _pct(x: float, digits: int = 2) -> str:
    return "n/a" if math.isnan(x) else f"{100 * x:.{digits}f} %"


def _interval(p: tuple[float, float, float]) -> str:
    share, lo, hi = p
    return "n/a" if math.isnan(share) else f"{100 * share:.2f} % [{100 * lo:.2f}, {100 * hi:.2f}]"


def format_table(summaries: list[RowSummary], *, missions: list[dict] | None = None, base: str = "rarp") -> str:
    """The markdown table: one column per row, the paper's figures last."""
    head = "| | " + " | ".join(f"`{s.row}`" for s in summaries) + " | paper (without -> with RARP) |"
    lines = [head, "|---" * (len(summaries) + 2) + "|"]

    def line(label: str, cells: list[str], paper: str = "") -> None:
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {paper} |")

    line("missions (completed / UAV lost / other)", [f"{s.missions} ({s.completed} / {s.lost} / {s.other})"
                                                     for s in summaries])
    line("sorties flown", [str(s.sorties) for s in summaries])
    line("risky sorties (planned > 80 s)", [str(s.risky) for s in summaries])
    line("energy-margin violation rate, risky sorties [95 % Wilson]", [_interval(s.violation) for s in summaries],
         f"{PAPER_VIOLATION[0]:.2f} % -> {PAPER_VIOLATION[1]:.2f} %")
    line("violation rate, every sortie [95 % Wilson]", [_interval(s.violation_all) for s in summaries])
    line("mean deviation rate, risky sorties", [_pct(s.deviation) for s in summaries],
         f"{PAPER_DEVIATION[0]:.1f} % -> {PAPER_DEVIATION[1]:.2f} %")
    line("mean mission time, completed missions [95 %]",
         [("n/a" if math.isnan(s.mission_time_s) else f"{s.mission_time_s:.1f} s +- {s.mission_time_ci_s:.1f}")
          for s in summaries])
    if missions is not None and any(s.row == base for s in summaries):
        paired = [paired_mission_time(missions, base, s.row) for s in summaries]
        line(f"mission time / `{base}`'s, same draws (both completed): ratio of the means",
             ["n/a" if n == 0 else f"{of_means:.4f} ({n} draws)" for _, of_means, n in paired])
        line(f"mission time / `{base}`'s, same draws: mean of the per-draw ratios",
             ["n/a" if n == 0 else f"{ratios:.4f}" for ratios, _, n in paired])
    line("emergency landings", [str(s.emergencies) for s in summaries])
    line("targets left unserved (of all)", [f"{s.pending} (of {s.targets})" for s in summaries])
    line("targets served + pending = all, every mission", [
        f"{s.served} + {s.pending} = {s.served + s.pending}"
        + ("" if s.served + s.pending == s.targets else " MISMATCH") for s in summaries])
    line("replanner answers by phase 1 / 2 / 3 / 4", [" / ".join(map(str, s.phases)) for s in summaries])
    line("re-solves of the rest", [str(s.resolves) for s in summaries])
    return "\n".join(lines)


def format_by_scenario(missions: list[dict], sorties: list[dict], rows: list[str], *, base: str = "rarp") -> str:
    """A second markdown table: each scenario and row's violation rate and mission time."""
    lines = ["| scenario | row | completed | risky sorties | violation rate, risky [95 % Wilson] | mean mission time "
             f"| / `{base}`'s, same draws (ratio of the means) |", "|---|---|---|---|---|---|---|"]
    for scenario in sorted({m["scenario"] for m in missions}):
        ms = [m for m in missions if m["scenario"] == scenario]
        ss = [s for s in sorties if s["scenario"] == scenario]
        for s in summarise(ms, ss, rows):
            _, of_means, n = paired_mission_time(ms, base, s.row) if base in rows else (math.nan, math.nan, 0)
            time = "n/a" if math.isnan(s.mission_time_s) else f"{s.mission_time_s:.1f} s"
            lines.append(f"| {scenario} | `{s.row}` | {s.completed} / {s.missions} | {s.risky} | "
                         f"{_interval(s.violation)} | {time} | "
                         f"{'n/a' if n == 0 else f'{of_means:.4f} ({n})'} |")
    return "\n".join(lines)
