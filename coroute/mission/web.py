"""The live web view: the manager's mission state, served read-only over HTTP on the loopback interface.

:class:`LiveView` is a small HTTP/1.1 server (asyncio streams, GET only) that serves the page
in ``coroute/mission/web/`` (plain HTML, SVG and JavaScript, no library, nothing fetched from
elsewhere) and the mission's state:

- ``GET /`` (and ``/view.js``, ``/view.css``): the page;
- ``GET /map.json``: the mission's map (nodes, roads, frame), once;
- ``GET /state.json``: the latest snapshot (:meth:`coroute.mission.manager.Manager.snapshot`);
- ``GET /events``: server-sent events, one ``data:`` line per snapshot (a few per second).

It needs no login, so it listens on loopback only; another interface has to be asked for
explicitly (``allow_remote=True``, ``--web-host ADDR --allow-remote`` on the command line).
"""

from __future__ import annotations

import asyncio
import contextlib
import json
import logging
from importlib import resources

from .transport import is_loopback

log = logging.getLogger(__name__)

_HTML = ("index.html", "text/html; charset=utf-8")
STATIC = {"/": _HTML, "/index.html": _HTML, "/view.js": ("view.js", "text/javascript; charset=utf-8"),
          "/view.css": ("view.css", "text/css; charset=utf-8")}
#: Snapshots pushed to each event-stream client, at most this many per wall second.
MAX_PUSH_HZ = 5.0
#: A request line and its headers must arrive within this many seconds.
REQUEST_TIMEOUT_S = 5.0


class WebViewError(ValueError):
    """The live view cannot listen where it was asked to."""


def map_of(instance) -> dict:
    """The static map of a mission: nodes, roads and frame, in local metres."""
    return {"mission": instance.name, "frame": instance.frame.kind,
            "nodes": [{"id": n.id, "type": n.kind, "x": n.x, "y": n.y} for n in instance.nodes],
            "roads": [[r.a, r.b] for r in instance.roads], "depot": instance.depot}


class LiveView:
    """The web view's server (see the module docstring).

    Parameters
    ----------
    mission_map
        The mission's map (:func:`map_of`).
    """

    def __init__(self, mission_map: dict):
        self.map = mission_map
        self.snapshot: dict = {}
        self._data = b"{}"
        self._version = 0
        self._changed = asyncio.Condition()
        self._server: asyncio.base_events.Server | None = None
        self._streams: set[asyncio.Task] = set()
        self.address: tuple[str, int] | None = None

    async def start(self, host: str = "127.0.0.1", port: int = 0, *, allow_remote: bool = False) -> tuple[str, int]:
        """Listen on ``host:port``; returns the address. Non-loopback needs ``allow_remote``."""
        if not is_loopback(host) and not allow_remote:
            raise WebViewError(f"the web view has no login; it listens on loopback only (asked for {host!r}: "
                               "allow another interface explicitly with --allow-remote)")
        self._server = await asyncio.start_server(self._serve, host, port)
        self.address = self._server.sockets[0].getsockname()[:2]
        return self.address

    @property
    def url(self) -> str:
        host, port = self.address
        return f"http://{host}:{port}/"

    def publish(self, snapshot: dict) -> None:
        """Make ``snapshot`` the state served from now on (and pushed to the event streams)."""
        self.snapshot = snapshot
        self._data = json.dumps(snapshot, separators=(",", ":"), allow_nan=False).encode("utf-8")
        self._version += 1
        asyncio.get_running_loop().create_task(self._notify())

    async def _notify(self) -> None:
        async with self._changed:
            self._changed.notify_all()

    async def close(self) -> None:
        """Stop listening and end every event stream."""
        if self._server is not None:
            self._server.close()
        for task in list(self._streams):
            task.cancel()
        for task in list(self._streams):
            with contextlib.suppress(asyncio.CancelledError, Exception):
                await task
        if self._server is not None:
            with contextlib.suppress(Exception):
                await asyncio.wait_for(self._server.wait_closed(), 1.0)
            self._server = None

    # ------------------------------------------------------------------ HTTP
    async def _serve(self, reader: asyncio.StreamReader, writer: asyncio.StreamWriter) -> None:
        task = asyncio.current_task()
        self._streams.add(task)
        try:
            try:
                async with asyncio.timeout(REQUEST_TIMEOUT_S):
                    head = await reader.readuntil(b"\r\n\r\n")
            except (TimeoutError, asyncio.IncompleteReadError, asyncio.LimitOverrunError):
                return
            method, _, rest = head.decode("latin-1").partition(" ")
            path = rest.split(" ", 1)[0].split("?", 1)[0]
            if method != "GET":
                await self._reply(writer, 405, b"only GET", "text/plain")
            elif path in STATIC:
                name, ctype = STATIC[path]
                await self._reply(writer, 200, resources.files(__package__).joinpath("web", name).read_bytes(), ctype)
            elif path == "/map.json":
                await self._reply(writer, 200, json.dumps(self.map).encode(), "application/json")
            elif path == "/state.json":
                await self._reply(writer, 200, self._data, "application/json")
            elif path == "/events":
                await self._stream(writer)
            else:
                await self._reply(writer, 404, b"not found", "text/plain")
        except (ConnectionError, asyncio.CancelledError):
            pass
        finally:
            self._streams.discard(task)
            writer.close()
            with contextlib.suppress(Exception):
                await writer.wait_closed()

    async def _reply(self, writer, status: int, body: bytes, ctype: str) -> None:
        reason = {200: "OK", 404: "Not Found", 405: "Method Not Allowed"}[status]
        writer.write(f"HTTP/1.1 {status} {reason}\r\nContent-Type: {ctype}\r\nContent-Length: {len(body)}\r\n"
                     "Cache-Control: no-store\r\nConnection: close\r\n\r\n".encode() + body)
        await writer.drain()

    async def _stream(self, writer) -> None:
        """Server-sent events: the latest snapshot whenever it changes, at most MAX_PUSH_HZ a second."""
        writer.write(b"HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n"
                     b"Connection: keep-alive\r\n\r\n")
        seen = -1
        while True:
            if self._version != seen:
                seen = self._version
                writer.write(b"data: " + self._data + b"\n\n")
                await writer.drain()
            await asyncio.sleep(1.0 / MAX_PUSH_HZ)
            async with self._changed:
                if self._version == seen:
                    try:
                        async with asyncio.timeout(10.0):
                            await self._changed.wait()
                    except TimeoutError:
                        writer.write(b": still here\n\n")  # keeps proxies and the browser from timing out
                        await writer.drain()
