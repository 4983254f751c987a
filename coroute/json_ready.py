"""Values ready for JSON, which has no infinity or NaN: what every JSON file and ``--json`` print writes.

The simulator's and the mission's summaries (:mod:`coroute.sim.output`), ``coroute simulate
--json`` and the mission journal pass their payload through :func:`json_ready`.
"""

from __future__ import annotations

import math

import numpy as np


def json_ready(value):
    """``value`` with every non-finite float as ``None``, and numpy scalars as Python ones, recursively.

    Dicts, lists and tuples are walked (tuples become lists); anything else is returned as it is.
    """
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [json_ready(v) for v in value]
    if isinstance(value, np.generic):
        return json_ready(value.item())
    return value
