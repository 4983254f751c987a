"""The mission files: state YAML (API layer 1), action-plan YAML (layer 2), plan files.

Every reader reports problems as :class:`MissionFileError` with the file, the key path
and the line; every writer writes atomically (:func:`atomic_write_text`) and in a stable
layout whose floats read back exactly.
"""

from .actions import action_plans, dump_action_plans, parse_action_plans, read_action_plans, write_action_plans
from .atomic import atomic_write_bytes, atomic_write_files, atomic_write_text
from .errors import MissionFileError
from .live import dump_live_state, live_state_to_dict, parse_live_state, read_live_state, write_live_state
from .planfile import PlanFile, dump_plan, parse_plan, plan_to_dict, read_plan, write_plan
from .state import dump_state, parse_state, read_state, state_to_dict, write_state
from .text import decode_text, read_text
from .yamlsource import SourceDocument, load_yaml

__all__ = [
    "MissionFileError", "PlanFile", "SourceDocument", "action_plans", "atomic_write_bytes", "atomic_write_files",
    "atomic_write_text", "decode_text", "dump_action_plans", "dump_live_state", "dump_plan", "dump_state",
    "live_state_to_dict", "load_yaml", "parse_action_plans", "parse_live_state", "parse_plan", "parse_state",
    "plan_to_dict", "read_action_plans", "read_live_state", "read_plan", "read_state", "read_text", "state_to_dict",
    "write_action_plans", "write_live_state", "write_plan", "write_state",
]
