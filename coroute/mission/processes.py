"""A mission as separate processes on this machine: the manager and both agents, each killable and restartable.

:class:`MissionProcesses` starts ``coroute mission manager`` and two ``coroute mission agent``
processes on loopback (the manager on a free UDP port), lets a caller kill one (``SIGKILL``:
no clean-up, as a crash) and start it again (a restarted manager with ``--resume``, a restarted
agent with the same vehicle-state file), and reads the manager's journal as the mission goes.
Every wait is bounded, and :meth:`close` kills whatever still runs. The fault tests and
``benchmarks/bench_mission_faults.py`` use it.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

VEHICLES = ("uav", "ugv")


def free_udp_port(host: str = "127.0.0.1") -> int:
    """A UDP port nobody listens on now."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        s.bind((host, 0))
        return s.getsockname()[1]


class MissionProcesses:
    """The manager and both agents of one mission, as processes (see the module docstring).

    Parameters
    ----------
    state
        The state file.
    out
        The manager's output folder; the agents' files (vehicle states, completion logs,
        stdout/stderr of every process) go there too.
    manager_args
        Options of ``coroute mission manager`` (planning, time scale, faults, ...).
    agent_args
        Options added to each ``coroute mission agent`` (faults).
    """

    def __init__(self, state: str | os.PathLike, out: str | os.PathLike, *, manager_args=(), agent_args=()):
        self.state, self.out = Path(state), Path(out)
        self.out.mkdir(parents=True, exist_ok=True)
        self.name = self.state.name.removesuffix(".yaml").removesuffix(".yml")
        self.port = free_udp_port()
        self.manager_args, self.agent_args = list(manager_args), list(agent_args)
        self.procs: dict[str, subprocess.Popen] = {}
        self.starts = {"manager": 0, "uav": 0, "ugv": 0}

    @property
    def journal_path(self) -> Path:
        return self.out / f"{self.name}.journal.jsonl"

    def completions_path(self, vehicle: str) -> Path:
        return self.out / f"{vehicle}.completions.jsonl"

    # ------------------------------------------------------------------ processes
    def _spawn(self, name: str, argv: list[str]) -> None:
        self.starts[name] += 1
        log = open(self.out / f"{name}.{self.starts[name]}.log", "w")  # noqa: SIM115 - closed with the process
        self.procs[name] = subprocess.Popen([sys.executable, "-m", "coroute.cli", *argv], stdout=log,
                                            stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        log.close()

    def start_manager(self, *, resume: bool = False) -> None:
        argv = ["mission", "manager", str(self.state), "--out", str(self.out), "--port", str(self.port),
                "--no-web", "--quiet", *self.manager_args]
        self._spawn("manager", argv + (["--resume"] if resume else []))

    def start_agent(self, vehicle: str) -> None:
        argv = ["mission", "agent", "--vehicle", vehicle, "--manager", f"127.0.0.1:{self.port}",
                "--vehicle-state", str(self.out / f"{vehicle}.vehicle.json"),
                "--completions-log", str(self.completions_path(vehicle)), *self.agent_args]
        self._spawn(vehicle, argv)

    def start(self) -> None:
        """The manager, then both agents."""
        self.start_manager()
        for vehicle in VEHICLES:
            self.start_agent(vehicle)

    def kill(self, name: str) -> None:
        """Kill ``name`` (``manager``, ``uav`` or ``ugv``) at once, as a crash would."""
        proc = self.procs[name]
        if proc.poll() is None:
            proc.send_signal(signal.SIGKILL)
        proc.wait(timeout=10)

    def restart(self, name: str) -> None:
        """Kill ``name`` and start it again (a manager resumes its journal)."""
        self.kill(name)
        if name == "manager":
            self.start_manager(resume=True)
        else:
            self.start_agent(name)

    def wait(self, timeout_s: float) -> int:
        """Wait for the manager to end the mission (then the agents, briefly); its exit status."""
        rc = self.procs["manager"].wait(timeout=timeout_s)
        for vehicle in VEHICLES:
            proc = self.procs.get(vehicle)
            if proc is not None:
                try:
                    proc.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    proc.kill()
        return rc

    def close(self) -> None:
        """Kill whatever still runs."""
        for proc in self.procs.values():
            if proc.poll() is None:
                proc.kill()
                proc.wait(timeout=10)

    def __enter__(self) -> MissionProcesses:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    # ------------------------------------------------------------------ the journal
    def records(self) -> list[dict]:
        """The journal's complete records so far (a line being written is left for later)."""
        if not self.journal_path.exists():
            return []
        out = []
        for line in self.journal_path.read_text(encoding="utf-8").splitlines():
            try:
                out.append(json.loads(line))
            except ValueError:
                break
        return out

    def mission_time(self) -> float | None:
        """Mission time now, from the journal's clock (``None`` before the mission starts)."""
        records = self.records()
        if not records:
            return None
        return (time.time() - records[0]["epoch"]) * records[0]["scale"]

    def wait_for(self, condition, timeout_s: float, poll_s: float = 0.02) -> None:
        """Poll ``condition(records)`` until it holds; ``TimeoutError`` after ``timeout_s`` wall seconds,
        ``RuntimeError`` if the manager exits first."""
        deadline = time.monotonic() + timeout_s
        while not condition(self.records()):
            if self.procs["manager"].poll() is not None:
                raise RuntimeError(f"the manager exited (status {self.procs['manager'].returncode}) first; see "
                                   f"{self.out / ('manager.' + str(self.starts['manager']) + '.log')}")
            if time.monotonic() > deadline:
                raise TimeoutError(f"not within {timeout_s:g} s")
            time.sleep(poll_s)
