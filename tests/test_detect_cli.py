"""``coroute detect`` (a simulated scene over a coverage plan) and ``coroute map``."""

from __future__ import annotations

import json
import socket
from pathlib import Path

import pytest

pytest.importorskip("shapely")

from coroute.cli import main  # noqa: E402
from coroute.model import Frame  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FIELD = ROOT / "instances" / "field" / "field-0000.yaml"
CAMERA = "hfov=62.2,vfov=48.8,altitude=10,overlap=0.2"
ORIGIN = (47.397742, 8.545594)


def closed_port() -> int:
    """A loopback port that nothing listens on (just released)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def coverage_plan(tmp_path_factory):
    out = tmp_path_factory.mktemp("sar")
    assert main(["generate", "coverage", "--polygon-xy", "0,6 50,6 50,50 0,50", "--camera", CAMERA,
                 "--roads", str(FIELD), "--origin", "47.397742,8.545594", "--cells", str(out / "cells.geojson"),
                 "--out", str(out)]) == 0
    assert main(["solve", str(out / "coverage-field-0000.yaml"), "--solver", "greedy", "--out", str(out)]) == 0
    return out, [str(out / f"coverage-field-0000{k}.yaml") for k in ("", ".uav", ".ugv")]


def test_detect_with_a_scene_and_map_the_report(coverage_plan, capsys):
    out, (state, uav, ugv) = coverage_plan
    frame = Frame("geodetic", *ORIGIN)
    scene = out / "scene.geojson"
    scene.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"label": "victim"},
         "geometry": {"type": "Point", "coordinates": list(reversed(frame.to_geodetic(12.0, 20.0)))}}]}))
    report = out / "hazards.geojson"
    assert main(["detect", state, uav, ugv, "--camera", CAMERA, "--origin", "47.397742,8.545594",
                 "--detector", "scene", "--scene", str(scene), "--out", str(report)]) == 0
    printed = capsys.readouterr().out
    doc = json.loads(report.read_text())
    assert doc["coroute"]["hazards"] >= 1 and f"{doc['coroute']['captures']} captures" in printed
    assert main(["export", state, uav, ugv, "--format", "geojson", "--out", str(out / "plan.geojson"),
                 "--origin", "47.397742,8.545594"]) == 0
    png = out / "map.png"
    assert main(["map", str(out / "plan.geojson"), str(out / "cells.geojson"), str(report), "--out", str(png),
                 "--title", "SAR"]) == 0
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_detect_vision_chat_reads_images_by_aoi(coverage_plan, tmp_path, capsys, monkeypatch):
    out, (state, uav, ugv) = coverage_plan
    images = tmp_path / "images"
    images.mkdir()
    (images / "C0.png").write_bytes(b"\x89PNG\r\n\x1a\n" + b"\x00" * 8)
    # Nothing listens on this port: every capture with an image fails after its retries, and is recorded.
    monkeypatch.setenv("COROUTE_VLM_BASE_URL", f"http://127.0.0.1:{closed_port()}/v1")
    report = tmp_path / "r.geojson"
    assert main(["detect", state, uav, ugv, "--camera", CAMERA, "--origin", "47.397742,8.545594",
                 "--images", str(images), "--retries", "0", "--timeout", "1", "--out", str(report)]) == 0
    captures = [f["properties"] for f in json.loads(report.read_text())["features"]]
    c0 = next(p for p in captures if p["aoi_id"] == "C0")
    assert c0["image"] == "C0.png" and "cannot connect" in c0["error"]
    assert all(p["error"] == "no image" for p in captures if p["aoi_id"] != "C0")


def test_detect_and_map_errors(coverage_plan, tmp_path, capsys, monkeypatch):
    out, (state, uav, ugv) = coverage_plan
    for key in ("COROUTE_VLM_BASE_URL", "OPENAI_BASE_URL", "COROUTE_VLM_API_KEY", "OPENAI_API_KEY"):
        monkeypatch.delenv(key, raising=False)
    base = ["detect", state, uav, ugv, "--camera", CAMERA, "--origin", "47.397742,8.545594", "--out",
            str(tmp_path / "r.geojson")]
    assert main([*base, "--detector", "scene"]) == 2
    assert "give the scene with --scene" in capsys.readouterr().err
    assert main([*base, "--detector", "yolo"]) == 2
    assert "unknown detector 'yolo'" in capsys.readouterr().err
    assert main([*base, "--images", str(tmp_path / "none")]) == 2  # the first problem: no key for OpenAI
    assert "api_key: the OpenAI endpoint needs a key" in capsys.readouterr().err
    assert main([*base, "--images", str(tmp_path / "none"), "--base-url", f"http://127.0.0.1:{closed_port()}/v1"]) == 2
    assert "--images: no such folder" in capsys.readouterr().err
    bad = tmp_path / "bad.geojson"
    bad.write_text("{")
    assert main(["map", str(bad), "--out", str(tmp_path / "m.png")]) == 2
    assert "bad.geojson:1: not GeoJSON" in capsys.readouterr().err


def test_detect_from_a_simulated_execution(tmp_path, capsys):
    """With --execution, the captures are where and when the simulated UAV arrived (the paper's
    disturbances: a slower cruise, gusts, GPS error), not the plan's schedule."""
    from coroute.actions import MOVE
    from coroute.io import read_state
    from coroute.io.export.geo import rounded
    from coroute.sim.output import read_result

    plan, sim = tmp_path / "plan", tmp_path / "sim"
    assert main(["solve", str(FIELD), "--solver", "greedy", "--out", str(plan)]) == 0
    uav, ugv = (str(plan / f"field-0000.{v}.yaml") for v in ("uav", "ugv"))
    assert main(["simulate", str(FIELD), uav, ugv, "--seed", "3", "--disturbance", "paper",
                 "--out", str(sim)]) in (0, 1)
    frame = Frame("geodetic", *ORIGIN)
    instance = read_state(FIELD)
    scene = tmp_path / "scene.geojson"
    a0 = instance.node("A0")
    scene.write_text(json.dumps({"type": "FeatureCollection", "features": [
        {"type": "Feature", "properties": {"label": "victim"},
         "geometry": {"type": "Point", "coordinates": list(reversed(frame.to_geodetic(a0.x, a0.y)))}}]}))
    common = [str(FIELD), uav, ugv, "--camera", CAMERA, "--origin", ",".join(map(str, ORIGIN)), "--detector", "scene",
              "--scene", str(scene)]
    executed, planned = tmp_path / "executed.geojson", tmp_path / "planned.geojson"
    assert main(["detect", *common, "--execution", str(sim / "field-0000.sim.json"), "--out", str(executed)]) == 0
    assert main(["detect", *common, "--out", str(planned)]) == 0
    capsys.readouterr()

    def captures(path):
        features = json.loads(path.read_text())["features"]
        return [f["properties"] for f in features if f["properties"]["layer"] == "capture"]

    result = read_result(sim / "field-0000.sim.json", instance)
    arrivals = [a for a in result.actions if a.vehicle == "uav" and a.kind == MOVE and a.status == "done"]
    got = captures(executed)
    assert [c["ins_id"] for c in got] == [a.ins_id for a in arrivals] and [c["aoi_id"] for c in got] == [
        a.node for a in arrivals]
    assert [c["time_s"] for c in got] == [rounded(a.end_s) for a in arrivals]
    plan_times = {c["ins_id"]: c["time_s"] for c in captures(planned)}
    assert all(c["time_s"] > plan_times[c["ins_id"]] for c in got)  # a cruise 15 % slower arrives later
    assert any(c["hazard"] and c["aoi_id"] == "A0" for c in got)  # the victim, seen from the executed pose


def test_detect_execution_errors(tmp_path, capsys):
    from coroute.io import read_state

    plan = tmp_path / "plan"
    assert main(["solve", str(FIELD), "--solver", "greedy", "--out", str(plan)]) == 0
    uav, ugv = (str(plan / f"field-0000.{v}.yaml") for v in ("uav", "ugv"))
    args = ["detect", str(FIELD), uav, ugv, "--camera", CAMERA, "--origin", "47.397742,8.545594", "--detector",
            "scene", "--scene", str(tmp_path / "none.geojson"), "--out", str(tmp_path / "r.geojson")]
    assert main([*args, "--execution", str(tmp_path / "missing.sim.json")]) == 2
    assert "--execution: " in capsys.readouterr().err
    other = tmp_path / "other.sim.json"
    other.write_text(json.dumps({"mission": "elsewhere"}))
    assert main([*args, "--execution", str(other)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "elsewhere" in err and read_state(FIELD).name in err
