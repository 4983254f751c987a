"""UDP endpoints with acknowledgements and retransmission, and the faults a test injects on them.

Each process (the manager, each agent) has one :class:`Endpoint`: a UDP socket, by default on
the loopback interface. Messages of a reliable kind (:func:`coroute.mission.protocol.reliable`)
get a sequence number; the receiver acknowledges each one (again on every copy it receives,
since an acknowledgement can be lost too) and delivers it once (duplicates are recognised by
sender, boot id and sequence number); the sender retransmits it every ``retry_s`` mission
seconds until it is acknowledged, superseded (a newer plan for the same agent replaces an older
one still unacknowledged) or the endpoint closes. Telemetry and acknowledgements go once.

:class:`Faults` degrades every datagram an endpoint sends: loss, duplication, reordering (a
datagram held back so that later ones overtake it) and a fixed delay, all in mission seconds,
drawn from a seeded generator. The manager's and the agents' ``--loss``/``--duplicate``/
``--reorder``/``--delay`` options and the tests use it.
"""

from __future__ import annotations

import asyncio
import ipaddress
import logging
import math
import os
import random
import socket
from collections import OrderedDict, deque
from dataclasses import dataclass

from .clock import MissionClock
from .protocol import PROTOCOL_VERSION, ProtocolError, decode, encode, reliable

log = logging.getLogger(__name__)

Address = tuple[str, int]

#: Retransmission never waits longer than this many wall-clock seconds (before the mission
#: clock exists its scale is 1, and a hello should not wait half a second).
MAX_RETRY_WALL_S = 0.25
#: Sequence numbers remembered per sender boot, to recognise duplicates.
SEEN_WINDOW = 4096


@dataclass(frozen=True)
class Faults:
    """What the network does to each datagram an endpoint sends.

    Parameters
    ----------
    loss
        Probability that a datagram is dropped.
    duplicate
        Probability that it is sent twice.
    reorder
        Probability that it is held back by an extra ``reorder_s`` (so later ones overtake it).
    delay_s
        Every datagram arrives this much later (mission seconds).
    reorder_s
        The hold-back of a reordered datagram (mission seconds).
    seed
        Seeds the draws (``None``: from the operating system).
    """

    loss: float = 0.0
    duplicate: float = 0.0
    reorder: float = 0.0
    delay_s: float = 0.0
    reorder_s: float = 0.5
    seed: int | None = None

    def __post_init__(self):
        for name in ("loss", "duplicate", "reorder"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not 0.0 <= value <= 1.0:
                raise ValueError(f"faults.{name}: must be a probability in [0, 1] (got {value!r})")
        for name in ("delay_s", "reorder_s"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
                raise ValueError(f"faults.{name}: must be a finite number >= 0 (got {value!r})")
        if self.loss >= 1.0:
            raise ValueError("faults.loss: 1 would drop every datagram (the mission cannot run)")

    @property
    def none(self) -> bool:
        """True when the network is perfect."""
        return not (self.loss or self.duplicate or self.reorder or self.delay_s)


@dataclass
class LinkStats:
    """What an endpoint counted (the fault matrix reports them)."""

    sent: int = 0
    dropped: int = 0
    duplicated: int = 0
    reordered: int = 0
    retransmitted: int = 0
    received: int = 0
    duplicates_ignored: int = 0
    malformed: int = 0
    foreign: int = 0


@dataclass
class _Pending:
    data: bytes
    addr: Address
    key: str | None
    next_s: float  # wall clock (the event loop's time) of the next retransmission


def is_loopback(host: str) -> bool:
    """True when ``host`` names a loopback address (``127.0.0.0/8``, ``::1``, ``localhost``)."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        return False


class Endpoint(asyncio.DatagramProtocol):
    """One process's UDP socket (see the module docstring).

    Parameters
    ----------
    sender
        This process's name in the envelope (``manager``, ``uav``, ``ugv``, ``operator``).
    mission
        The mission's name: datagrams of another mission are ignored (``None``: any mission, for
        an agent that does not know it yet; a hello, which does not know it either, carries ``""``).
    clock
        The mission clock (retransmission intervals and fault delays are mission seconds).
    faults
        What the network does to what this endpoint sends (``None``: nothing).
    retry_s
        Retransmission interval of unacknowledged reliable messages, mission seconds.
    """

    def __init__(self, sender: str, mission: str, *, clock: MissionClock, faults: Faults | None = None,
                 retry_s: float = 0.5):
        self.sender, self.mission, self.clock = sender, mission, clock
        self.faults = faults or Faults()
        self.retry_s = float(retry_s)
        self.boot = os.urandom(6).hex()
        self.stats = LinkStats()
        self.inbox: asyncio.Queue[tuple[dict, Address]] = asyncio.Queue()
        self.address: Address | None = None
        self._rng = random.Random(self.faults.seed)
        self._seq = 0
        self._pending: dict[int, _Pending] = {}
        self._seen: dict[tuple[str, str], OrderedDict] = {}
        self._transport: asyncio.DatagramTransport | None = None
        self._retry_task: asyncio.Task | None = None
        self._timers: deque[asyncio.TimerHandle] = deque()

    # ------------------------------------------------------------------ life
    async def open(self, host: str = "127.0.0.1", port: int = 0) -> Address:
        """Bind ``host:port`` (port 0: any free one); returns the bound address."""
        loop = asyncio.get_running_loop()
        family = socket.AF_INET6 if ":" in host else socket.AF_INET
        self._transport, _ = await loop.create_datagram_endpoint(lambda: self, local_addr=(host, port), family=family)
        self.address = self._transport.get_extra_info("sockname")[:2]
        self._retry_task = asyncio.create_task(self._retransmit())
        return self.address

    def close(self) -> None:
        """Stop retransmitting and close the socket."""
        if self._retry_task is not None:
            self._retry_task.cancel()
            self._retry_task = None
        while self._timers:
            self._timers.popleft().cancel()
        if self._transport is not None:
            self._transport.close()
            self._transport = None

    @property
    def unacknowledged(self) -> int:
        """Reliable messages still waiting for their acknowledgement."""
        return len(self._pending)

    # ------------------------------------------------------------------ sending
    def _envelope(self, kind: str, seq: int, body: dict) -> dict:
        return {"v": PROTOCOL_VERSION, "kind": kind, "from": self.sender, "mission": self.mission or "",
                "boot": self.boot, "seq": seq, **body}

    def send(self, kind: str, body: dict, addr: Address, *, key: str | None = None) -> int:
        """Send a message of ``kind`` to ``addr``; returns its seq (0 when not reliable).

        A reliable message is retransmitted until acknowledged; one sent with the ``key`` of
        a message still unacknowledged replaces it (a newer plan for the same agent).
        """
        seq = 0
        if reliable(kind):
            if key is not None:
                for old in [s for s, p in self._pending.items() if p.key == key]:
                    del self._pending[old]
            self._seq += 1
            seq = self._seq
        data = encode(self._envelope(kind, seq, body))
        if seq:
            self._pending[seq] = _Pending(data, addr, key, self._wall() + self._retry_wall_s())
        self._emit(data, addr)
        return seq

    def _emit(self, data: bytes, addr: Address) -> None:
        """One datagram through the faults."""
        f = self.faults
        self.stats.sent += 1
        if f.none:
            self._write(data, addr)
            return
        rng = self._rng
        if rng.random() < f.loss:
            self.stats.dropped += 1
            return
        copies = 2 if rng.random() < f.duplicate else 1
        self.stats.duplicated += copies - 1
        for _ in range(copies):
            delay = f.delay_s
            if rng.random() < f.reorder:
                self.stats.reordered += 1
                delay += f.reorder_s * (0.5 + rng.random())
            if delay > 0:
                loop = asyncio.get_running_loop()
                self._timers.append(loop.call_later(self.clock.wall_s(delay), self._write, data, addr))
                while self._timers and self._timers[0].cancelled():
                    self._timers.popleft()
            else:
                self._write(data, addr)

    def _write(self, data: bytes, addr: Address) -> None:
        if self._transport is not None:
            try:
                self._transport.sendto(data, addr)
            except OSError as exc:  # pragma: no cover - an unreachable address on a real network
                log.debug("sendto %s failed: %s", addr, exc)

    def _retry_wall_s(self) -> float:
        return min(self.clock.wall_s(self.retry_s), MAX_RETRY_WALL_S)

    @staticmethod
    def _wall() -> float:
        return asyncio.get_running_loop().time()

    async def _retransmit(self) -> None:
        # Timed on the wall clock (scaled to mission seconds): the mission clock stands still before
        # the mission starts, when hellos must be retransmitted too.
        while True:
            await asyncio.sleep(self._retry_wall_s() / 2)
            now = self._wall()
            for p in list(self._pending.values()):
                if p.next_s <= now:
                    p.next_s = now + self._retry_wall_s()
                    self.stats.retransmitted += 1
                    self._emit(p.data, p.addr)

    # ------------------------------------------------------------------ receiving
    async def receive(self, timeout_s: float) -> tuple[dict, Address]:
        """The next message and its sender's address; ``TimeoutError`` after ``timeout_s`` wall seconds.

        (``asyncio.timeout`` rather than ``wait_for``: Python 3.11's ``wait_for`` can lose a
        cancellation that comes as the message does, and a manager must stop when told.)
        """
        async with asyncio.timeout(timeout_s):
            return await self.inbox.get()

    def datagram_received(self, data: bytes, addr) -> None:
        addr = tuple(addr[:2])
        try:
            message = decode(data)
        except ProtocolError as exc:
            self.stats.malformed += 1
            log.warning("%s: ignored a datagram from %s:%s: %s", self.sender, addr[0], addr[1], exc)
            return
        if self.mission is not None and message["mission"] not in (self.mission, ""):
            self.stats.foreign += 1
            log.warning("%s: ignored a %s for mission %r (this is %r)", self.sender, message["kind"],
                        message["mission"], self.mission)
            return
        self.stats.received += 1
        if message["kind"] == "ack":
            if message["of_boot"] == self.boot:
                self._pending.pop(message["of"], None)
            return
        if message["seq"]:
            self.send("ack", {"of": message["seq"], "of_boot": message["boot"]}, addr)
            seen = self._seen.setdefault((message["from"], message["boot"]), OrderedDict())
            if message["seq"] in seen:
                self.stats.duplicates_ignored += 1
                return
            seen[message["seq"]] = None
            if len(seen) > SEEN_WINDOW:
                seen.popitem(last=False)
        self.inbox.put_nowait((message, addr))

    def error_received(self, exc) -> None:  # pragma: no cover - ICMP errors from a closed peer port
        log.debug("%s: %s", self.sender, exc)
