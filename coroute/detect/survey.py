"""A survey: the capture poses of a mission, a detector run over them, the hazard report.

One image is taken over every node the UAV visits, at the flight altitude, heading along the
leg that arrives there (the way PX4 yaws towards each waypoint). Its pose comes either from
the plan's schedule (:func:`plan_captures`: the planned node at the evaluator's arrival time)
or from an execution (:func:`executed_captures`: a simulated run's telemetry, where and when the
UAV actually arrived, disturbances included; ``coroute detect --execution F.sim.json``). Both
are :class:`~coroute.detect.detection.Capture` values and go through :func:`run_survey` alike.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..actions import MOVE
from ..io.export.geo import GeoMission
from ..model import Frame
from .detection import Capture, Detector, DetectorError
from .geotag import SurveyResult


def plan_captures(mission: GeoMission, altitude_m: float) -> list[Capture]:
    """One capture per UAV ``move_to_location`` of ``mission``, posed from the plan's schedule."""
    captures = []
    for group in mission.sortie_actions("uav"):
        previous = group[0]["aoi_id"]
        for action in group[1:-1]:
            node = action["aoi_id"]
            (xa, ya), (xb, yb) = mission.xy(previous), mission.xy(node)
            heading = math.degrees(math.atan2(xb - xa, yb - ya)) % 360.0 if (xa, ya) != (xb, yb) else 0.0
            lat, lon = mission.latlon(node)
            captures.append(Capture(lat, lon, float(altitude_m), heading, float(action["end_time"]),
                                    action["ins_id"], node, None))
            previous = node
    return captures


def executed_captures(result, frame: Frame, altitude_m: float) -> list[Capture]:
    """One capture per UAV ``move_to_location`` that a simulated run completed, posed from its telemetry.

    Parameters
    ----------
    result
        A :class:`coroute.sim.SimResult` (:func:`coroute.sim.simulate`, or
        :func:`coroute.sim.output.read_result` of its files).
    frame
        The geodetic frame of the mission's local metres (:func:`coroute.io.export.export_frame`).
    altitude_m
        The flight altitude.

    The pose is the UAV's position estimate (the GPS fix a vehicle logs, ``x_est``, ``y_est`` of
    the trace) at the action's end, the arrival, interpolated between telemetry samples; the
    heading is that of the executed leg, from where the action started to where it ended.
    Moves that were cancelled or left unfinished took no image.
    """
    uav = result.trace.of("uav")
    t, x, y = uav["time_s"], uav["x_est"], uav["y_est"]

    def at(when: float) -> tuple[float, float]:
        return float(np.interp(when, t, x)), float(np.interp(when, t, y))

    captures = []
    for record in result.actions:
        if record.vehicle != "uav" or record.kind != MOVE or record.status != "done":
            continue
        (xa, ya), (xb, yb) = at(record.start_s), at(record.end_s)
        heading = math.degrees(math.atan2(xb - xa, yb - ya)) % 360.0 if (xa, ya) != (xb, yb) else 0.0
        lat, lon = frame.to_geodetic(xb, yb)
        captures.append(Capture(lat, lon, float(altitude_m), heading, float(record.end_s), record.ins_id,
                                record.node, None))
    return captures


def run_survey(captures: list[Capture], detector: Detector,
               image_of: Callable[[Capture], bytes | None]) -> list[SurveyResult]:
    """Run ``detector`` on the image of each capture; a failure is recorded, not raised.

    ``image_of(capture)`` gives the encoded image (``None`` when there is none: the
    result then records the missing image). A :class:`DetectorError` on one image is
    kept in that result's ``error`` and the survey goes on, so one bad reply does not
    lose the rest of a mission's report.
    """
    results = []
    for capture in captures:
        image = image_of(capture)
        if image is None:
            results.append(SurveyResult(capture, (), "no image"))
            continue
        try:
            results.append(SurveyResult(capture, tuple(detector.detect(image, capture))))
        except DetectorError as exc:
            results.append(SurveyResult(capture, (), str(exc)))
    return results
