"""The live web view: its HTTP endpoints on loopback, and the page in a real headless Chromium."""

import asyncio
import json
import os
import shutil
import tempfile
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

from coroute.io.events import read_events
from coroute.io.live import read_live_state
from coroute.mission.manager import ManagerConfig
from coroute.mission.runner import run_mission, world_config
from coroute.mission.web import LiveView, WebViewError, map_of
from coroute.sim.disturbance import Disturbance

STATE = "instances/field/field-0000.yaml"
EVENTS = "instances/field/field-0000.events.yaml"
CHROMIUM, CHROMEDRIVER = "/usr/bin/chromium", "/usr/bin/chromedriver"
#: Set to a path (docs/mission/live-view.png) to keep the browser's screenshot there.
SCREENSHOT_ENV = "COROUTE_MISSION_SCREENSHOT"


def get(url, timeout=5.0):
    with urllib.request.urlopen(url, timeout=timeout) as r:
        return r.status, r.headers.get("Content-Type"), r.read()


def test_the_endpoints_serve_the_page_the_map_and_the_state():
    state = read_live_state(STATE)

    async def main():
        view = LiveView(map_of(state.instance))
        host, port = await view.start()
        assert host == "127.0.0.1"
        view.publish({"t": 12.5, "mission": "field-0000"})
        try:
            base = view.url
            status, ctype, body = await asyncio.to_thread(get, base)
            assert status == 200 and ctype.startswith("text/html") and b"view.js" in body
            for path, kind in (("view.js", "javascript"), ("view.css", "css")):
                status, ctype, _ = await asyncio.to_thread(get, base + path)
                assert status == 200 and kind in ctype
            _, _, body = await asyncio.to_thread(get, base + "map.json")
            m = json.loads(body)
            assert m["mission"] == "field-0000" and len(m["roads"]) == len(state.instance.roads)
            _, _, body = await asyncio.to_thread(get, base + "state.json")
            assert json.loads(body)["t"] == 12.5
            with pytest.raises(urllib.error.HTTPError, match="404"):
                await asyncio.to_thread(get, base + "secret")
            request = urllib.request.Request(base + "state.json", data=b"x", method="POST")
            with pytest.raises(urllib.error.HTTPError, match="405"):
                await asyncio.to_thread(urllib.request.urlopen, request, None, 5.0)
            first = await asyncio.to_thread(sse_events, base + "events", 1)
            assert first == [{"t": 12.5, "mission": "field-0000"}]
        finally:
            await view.close()

    asyncio.run(asyncio.wait_for(main(), 30))


def sse_events(url, n):
    """The first ``n`` server-sent events of ``url`` (bounded by the socket timeout)."""
    out = []
    with urllib.request.urlopen(url, timeout=5.0) as r:
        assert r.headers.get("Content-Type") == "text/event-stream"
        while len(out) < n:
            line = r.readline().decode()
            if line.startswith("data: "):
                out.append(json.loads(line[6:]))
    return out


def test_it_listens_on_loopback_unless_told_otherwise():
    async def main():
        view = LiveView({})
        with pytest.raises(WebViewError, match="loopback only.*--allow-remote"):
            await view.start("0.0.0.0", 0)
        with pytest.raises(WebViewError, match="loopback only"):
            await view.start("192.168.0.10", 0)

    asyncio.run(main())


# ----------------------------------------------------------------------------- a real browser
def browser_missing() -> str | None:
    try:
        import selenium  # noqa: F401
    except ImportError:
        return "selenium is not installed (pip install -e '.[test]')"
    for path in (CHROMIUM, CHROMEDRIVER):
        if not os.access(path, os.X_OK):
            return f"no {path} (apt-get install chromium chromium-driver; .ci/run installs them)"
    return None


def chromium():
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    profile = tempfile.mkdtemp(prefix="coroute-chromium-")
    for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                 "--disable-background-networking", "--disable-component-update", "--disable-sync",
                 "--window-size=1400,900", f"--user-data-dir={profile}"):
        options.add_argument(flag)
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.set_page_load_timeout(30)
    driver.set_script_timeout(30)
    return driver, profile


POSITIONS = """
const p = id => { const e = document.getElementById(id); return e ? [+e.dataset.x, +e.dataset.y] : null; };
return {t: +document.body.dataset.t, uav: p("uav"), ugv: p("ugv"),
        airborne: document.getElementById("sortie").textContent.includes("in the air"),
        served: document.getElementById("served").textContent};
"""


def watch(url, shots: Path) -> list[dict]:
    """Open the view; sample the vehicles' drawn positions while the UAV flies; two screenshots."""
    driver, profile = chromium()
    try:
        driver.get(url)
        samples = []
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            s = driver.execute_script(POSITIONS)
            if s["uav"] is not None and s["airborne"] and s["t"] >= 150.0:  # after both insertions
                samples.append(s)
                driver.save_screenshot(str(shots / f"view-{len(samples)}.png"))
                if len(samples) == 2:
                    break
                time.sleep(0.5)  # 20 mission s at the test's scale
            else:
                time.sleep(0.1)
        return samples
    finally:
        driver.quit()
        shutil.rmtree(profile, ignore_errors=True)


@pytest.mark.skipif(browser_missing() is not None, reason=browser_missing() or "")
def test_the_page_in_headless_chromium_shows_the_vehicles_moving(tmp_path):
    state = read_live_state(STATE)
    config = ManagerConfig(solver="toursplit", iterations=200, time_scale=40.0, resolve="rendezvous",
                           energy_share=0.85, world=world_config(Disturbance.paper(state.instance.uav.speed_mps), 0))
    events = read_events(EVENTS, state.instance)

    async def main():
        view = LiveView(map_of(state.instance))
        await view.start()
        mission = asyncio.create_task(run_mission(state, config, tmp_path / "out", events=events,
                                                  on_update=view.publish))
        try:
            samples = await asyncio.to_thread(watch, view.url, tmp_path)
            result = await asyncio.wait_for(mission, 60)
            return samples, result
        finally:
            mission.cancel()
            await view.close()

    samples, result = asyncio.run(asyncio.wait_for(main(), 150))
    assert result.outcome == "completed" and result.inserted == ("A6", "A7")
    assert len(samples) == 2, "the page never showed the UAV in the air"
    first, second = samples
    assert second["t"] > first["t"]
    assert first["uav"] != second["uav"]  # it moved on the map between the two screenshots
    one, two = (tmp_path / "view-1.png").read_bytes(), (tmp_path / "view-2.png").read_bytes()
    assert one[:8] == b"\x89PNG\r\n\x1a\n" and len(one) > 20_000 and one != two
    keep = os.environ.get(SCREENSHOT_ENV)
    if keep:
        Path(keep).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(tmp_path / "view-2.png", keep)
