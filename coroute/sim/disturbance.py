"""What the world does differently from the plan: the disturbance model's parameters and presets.

Plans are made with the nominal constants of the instance; the simulator executes them in a
world described by a :class:`Disturbance` (``docs/execution.md``):

- the UAV's airspeed is its planned speed times ``speed_factor``; a wind (a steady vector plus
  gusts from a first-order Gauss-Markov process, Dryden-like) changes its ground speed along
  the track (the crab model, :func:`coroute.sim.motion.ground_speed`);
- its position estimate carries a GPS error (a Gauss-Markov process in metres), and it
  declares a waypoint reached when the estimated error is below ``arrival_radius_m`` for
  ``dwell_s`` seconds (the paper's arrival rule);
- take-off and landing take ``takeoff_s`` and ``landing_s`` (flown at cruise power);
- the UGV's speed is its planned speed times ``ugv_speed_factor * (1 + x)``, ``x`` a
  Gauss-Markov process of relative standard deviation ``ugv_speed_sigma``.

``Disturbance()`` is the undisturbed world: every action then ends when the evaluator's
schedule says. :meth:`Disturbance.paper` is the paper's replanner study (wind gusts, GPS noise,
a cruise 15 % slower than planned). A YAML file (:func:`read_disturbance`) names a preset and
overrides its fields.
"""

from __future__ import annotations

import math
import os
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path

from ..io.fields import Fields
from ..io.text import read_text
from ..io.yamlsource import load_yaml
from ..model import Instance, InstanceError

#: The presets by name (``--disturbance none|paper``).
PRESETS: tuple[str, ...] = ("none", "paper")

#: The UGV's speed never drops below this share of its mean (a noise draw cannot stop it).
UGV_SPEED_FLOOR = 0.1


@dataclass(frozen=True)
class Disturbance:
    """The disturbance model's parameters (SI units; see the module docstring).

    Parameters
    ----------
    speed_factor
        UAV airspeed / planned cruise speed (the paper's study: 0.85).
    wind_speed_mps, wind_from_deg
        The steady wind: its speed and the compass direction it blows *from* (degrees
        clockwise from north, the meteorological convention; 270 is a west wind, blowing
        toward the east).
    gust_sigma_mps, gust_tau_s
        Gusts: stationary standard deviation per axis (east, north) and correlation time of
        the Gauss-Markov gust process.
    gps_sigma_m, gps_tau_s
        GPS error on the UAV's position estimate: standard deviation per axis and correlation
        time.
    arrival_radius_m, dwell_s
        The arrival rule: a waypoint is reached when the estimated distance to it stays below
        the radius for the dwell time (0 and 0: on arrival, exactly).
    takeoff_s, landing_s
        Durations of the take-off (climb clear of the UGV) and landing (descent to
        touchdown) phases, flown at cruise power.
    recovery_s
        Time for the UGV to take a UAV aboard after an emergency landing (``recover_UAV``).
    ugv_speed_factor, ugv_speed_sigma, ugv_speed_tau_s
        The UGV's mean speed factor, the relative standard deviation of its speed noise and
        the noise's correlation time.
    step_s
        The disturbance grid: every process is sampled every ``step_s`` seconds and held.
    """

    speed_factor: float = 1.0
    wind_speed_mps: float = 0.0
    wind_from_deg: float = 0.0
    gust_sigma_mps: float = 0.0
    gust_tau_s: float = 5.0
    gps_sigma_m: float = 0.0
    gps_tau_s: float = 20.0
    arrival_radius_m: float = 0.0
    dwell_s: float = 0.0
    takeoff_s: float = 0.0
    landing_s: float = 0.0
    recovery_s: float = 0.0
    ugv_speed_factor: float = 1.0
    ugv_speed_sigma: float = 0.0
    ugv_speed_tau_s: float = 10.0
    step_s: float = 0.1

    def __post_init__(self):
        positive = ("speed_factor", "gust_tau_s", "gps_tau_s", "ugv_speed_factor", "ugv_speed_tau_s", "step_s")
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                raise InstanceError(f"disturbance.{f.name}", f"must be a finite number (got {value!r})")
            if f.name in positive and value <= 0:
                raise InstanceError(f"disturbance.{f.name}", f"must be > 0 (got {value!r})")
            if f.name not in positive and f.name != "wind_from_deg" and value < 0:
                raise InstanceError(f"disturbance.{f.name}", f"must be >= 0 (got {value!r})")
            object.__setattr__(self, f.name, float(value))

    # ------------------------------------------------------------------ presets
    @classmethod
    def paper(cls, uav_speed_mps: float) -> Disturbance:
        """The paper's replanner study: wind gusts, GPS noise and a cruise 15 % slower than planned.

        Parameters
        ----------
        uav_speed_mps
            The instance's planned UAV speed: the gusts are sized relative to it (10 % of
            it per axis), so that the preset means the same on every family.

        Notes
        -----
        ``speed_factor = 0.85``; no steady wind; gusts of standard deviation ``0.1 v_a``
        per axis with a 5 s correlation time; GPS error 0.5 m per axis with a 20 s
        correlation time; the arrival rule 1.0 m held for 1.0 s; instantaneous take-off and
        landing (the paper's study lists no other disturbance; a file can add them).
        """
        v = float(uav_speed_mps)
        return cls(speed_factor=0.85, gust_sigma_mps=0.1 * v, gust_tau_s=5.0, gps_sigma_m=0.5, gps_tau_s=20.0,
                   arrival_radius_m=1.0, dwell_s=1.0)

    @classmethod
    def preset(cls, name: str, instance: Instance) -> Disturbance:
        """The preset called ``name`` (:data:`PRESETS`) for ``instance``."""
        if name == "none":
            return cls()
        if name == "paper":
            return cls.paper(instance.uav.speed_mps)
        raise InstanceError("disturbance.preset", f"unknown preset {name!r} (expected one of {', '.join(PRESETS)})")

    # ------------------------------------------------------------------ queries
    @property
    def undisturbed(self) -> bool:
        """True when execution follows the plan exactly (every parameter at its neutral value)."""
        return (self.speed_factor == 1.0 and self.ugv_speed_factor == 1.0 and not any((
            self.wind_speed_mps, self.gust_sigma_mps, self.gps_sigma_m, self.arrival_radius_m, self.dwell_s,
            self.takeoff_s, self.landing_s, self.ugv_speed_sigma)))

    def wind_vector(self) -> tuple[float, float]:
        """The steady wind as an (east, north) velocity, m/s (toward where it blows)."""
        bearing = math.radians(self.wind_from_deg)
        return -self.wind_speed_mps * math.sin(bearing), -self.wind_speed_mps * math.cos(bearing)

    def replace(self, **changes) -> Disturbance:
        """A validated copy with some fields changed."""
        return replace(self, **changes)

    def to_dict(self) -> dict:
        """The parameters as a JSON-ready dict (the file's ``disturbance`` keys)."""
        return asdict(self)


def resolve_disturbance(spec, instance: Instance) -> Disturbance:
    """A :class:`Disturbance` from what a caller gave: one, a preset name, a file path or ``None``.

    ``None`` and ``"none"`` are the undisturbed world; ``"paper"`` is :meth:`Disturbance.paper`
    for the instance; anything else is read as a disturbance file (:func:`read_disturbance`).
    """
    if spec is None:
        return Disturbance()
    if isinstance(spec, Disturbance):
        return spec
    if isinstance(spec, str) and spec in PRESETS:
        return Disturbance.preset(spec, instance)
    if isinstance(spec, (str, os.PathLike)):
        return read_disturbance(spec, instance)
    raise TypeError(f"disturbance must be a Disturbance, a preset name or a file path (got {type(spec).__name__})")


# ---------------------------------------------------------------------- the file
def read_disturbance(path: str | os.PathLike, instance: Instance) -> Disturbance:
    """Read a disturbance file (see :func:`parse_disturbance`)."""
    path = Path(path)
    return parse_disturbance(read_text(path), instance, source=str(path))


def parse_disturbance(text: str, instance: Instance, *, source: str = "<disturbance>") -> Disturbance:
    """Parse a disturbance file.

    The file is ``coroute: 1`` and a ``disturbance`` mapping: an optional ``preset`` (``none``,
    the default, or ``paper``) and any of :class:`Disturbance`'s fields, which override the
    preset's values::

        coroute: 1
        disturbance: {preset: paper, wind_speed_mps: 1.5, wind_from_deg: 270, takeoff_s: 4}

    Raises
    ------
    MissionFileError
        Naming the file, line and key: an unknown key, a value of the wrong type or out of
        range, an unknown preset.
    """
    doc = load_yaml(text, source)
    f = Fields(doc)
    top = doc.value
    if not isinstance(top, dict):
        f.fail("", "a disturbance file must be a YAML mapping (coroute, disturbance)")
    f.version(top)
    f.mapping(top, "", required=("coroute", "disturbance"))
    names = tuple(fl.name for fl in fields(Disturbance))
    body = f.mapping(top["disturbance"], "disturbance", optional=("preset", *names))
    preset = "none"
    if "preset" in body:
        preset = f.string(body["preset"], "disturbance.preset")
        if preset not in PRESETS:
            f.fail("disturbance.preset", f"unknown preset {preset!r} (expected one of {', '.join(PRESETS)})")
    values = {name: f.number(body[name], f"disturbance.{name}", finite=True) for name in names if name in body}
    try:
        return Disturbance.preset(preset, instance).replace(**values)
    except InstanceError as exc:
        f.fail(exc.field, exc.reason)
