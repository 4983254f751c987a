"""Print what the fuzz tests ran: cases per target and outcome, the slowest case, peak memory."""

from __future__ import annotations

from fuzzing import RECORD


def pytest_terminal_summary(terminalreporter):
    if RECORD.counts or RECORD.peaks:
        for line in RECORD.lines():
            terminalreporter.write_line(line)
