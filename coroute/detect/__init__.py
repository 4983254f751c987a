"""Hazard detection over a survey: the detector protocol, clients, geotagging, the report.

- :mod:`~coroute.detect.detection` -- :class:`Detection`, :class:`Capture` and the
  :class:`Detector` protocol ``detect(image, metadata) -> [Detection]``;
- :mod:`~coroute.detect.registry` -- detectors by name (entry-point group ``coroute.detectors``);
- :mod:`~coroute.detect.vision_chat` -- a client for any OpenAI-compatible vision chat
  endpoint with the paper's disaster-response prompt (standard library only);
- :mod:`~coroute.detect.scene` -- a simulated detector of known hazards, for dry runs;
- :mod:`~coroute.detect.geotag` and :mod:`~coroute.detect.survey` -- poses, the survey
  run and the GeoJSON hazard report.

See ``docs/field.md``.
"""

from .detection import Capture, Detection, Detector, DetectorError
from .geotag import SurveyResult, geotag, ground_to_image, hazard_report, image_to_ground
from .registry import UnknownDetectorError, available_detectors, load_detector
from .scene import Hazard, SceneDetector, read_scene
from .survey import executed_captures, plan_captures, run_survey
from .vision_chat import DEFAULT_PROMPT, VisionChatDetector, parse_reply

__all__ = [
    "DEFAULT_PROMPT", "Capture", "Detection", "Detector", "DetectorError", "Hazard", "SceneDetector",
    "SurveyResult", "UnknownDetectorError", "VisionChatDetector", "available_detectors", "executed_captures", "geotag",
    "ground_to_image", "hazard_report", "image_to_ground", "load_detector", "parse_reply", "plan_captures",
    "read_scene", "run_survey",
]
