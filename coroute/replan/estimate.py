"""Online estimate of the disturbance from telemetry: the UAV's ground speed, its spread, the UGV's pace.

The world flies the plans slower or faster than planned: the UAV's airspeed is some factor of
its planned speed and the wind adds its along-track component (``docs/model.md``,
"Execution"). :class:`DisturbanceEstimate` learns that from the telemetry samples a replanner
observes:

- the UAV's **ground speed along a track** of direction ``u`` is modelled as ``s(u) = a + w . u``
  (airspeed ``a``, steady wind ``w``; a crosswind's crab is second order) and fitted by
  recursive least squares with forgetting on the mean speeds of short windows of flight
  (consecutive samples of one action, ``window_s`` apart, so that the slowly varying GPS
  error mostly cancels); ``a / v_planned`` is the ground-speed ratio;
- the **spread** of those window speeds around the fit (gusts, GPS noise) gives how uncertain a
  predicted flight time is: a flight of ``T`` seconds is off by about ``sqrt(q T)``, with
  ``q = window_s var (1 + rho) / (1 - rho) / s^2`` (``var`` the variance of a window's speed,
  ``rho`` the correlation of consecutive windows: an AR(1) sum), plus the fit's own
  uncertainty;
- the **UGV's pace** (its speed over its planned speed) is the mean of its moving windows;
- the **overhead of arriving** (the arrival rule's dwell, the turn) is what the legs' observed
  durations exceed the speed model's by (:meth:`DisturbanceEstimate.learn_leg`).

Windows in which the UAV barely moves (waiting for the UGV, holding over a waypoint) are not
speeds of flight and are skipped. :meth:`DisturbanceEstimate.timing` gives the leg and drive
durations a replanner predicts with.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..live import Telemetry
from ..model import Instance

#: A window whose mean speed is below this share of the planned speed is not flight.
MOVING_RATIO = 0.3
#: Predicted speeds are kept above this share of the planned speed.
SPEED_FLOOR_RATIO = 0.2


class DisturbanceEstimate:
    """What the telemetry says about the world (see the module docstring).

    Parameters
    ----------
    uav_speed_mps, ugv_speed_mps
        The planned speeds.
    window_s
        Seconds between the two samples of a speed window.
    forgetting
        RLS forgetting factor per window (1: never forget; 0.98 weighs the last ~50 windows).
    prior_ratio_sd, prior_wind_sd
        Prior standard deviations of the airspeed ratio and of each wind component (a share of
        the planned speed): how much the first windows may move the estimate.
    """

    def __init__(self, uav_speed_mps: float, ugv_speed_mps: float, *, window_s: float = 3.0,
                 forgetting: float = 0.98, prior_ratio_sd: float = 0.15, prior_wind_sd: float = 0.1):
        if not window_s > 0:
            raise ValueError(f"window_s must be > 0 (got {window_s!r})")
        if not 0 < forgetting <= 1:
            raise ValueError(f"forgetting must be in (0, 1] (got {forgetting!r})")
        self.v = float(uav_speed_mps)
        self.v_ugv = float(ugv_speed_mps)
        self.window_s = float(window_s)
        self.forgetting = float(forgetting)
        self.theta = np.array([self.v, 0.0, 0.0])
        self.cov = np.diag([(prior_ratio_sd * self.v) ** 2, (prior_wind_sd * self.v) ** 2,
                            (prior_wind_sd * self.v) ** 2])
        #: Noise variance of one window's speed (m^2/s^2); a prior of 5 % of the planned speed.
        self.noise_var = (0.05 * self.v) ** 2
        self.windows = 0
        self._last_residual: float | None = None
        self._lag_cov = 0.0
        self.ugv_ratio = 1.0
        self._ugv_weight = 0.0
        #: Seconds each leg takes beyond its length over the ground speed (the arrival rule's dwell).
        self.overhead_s = 0.0
        self._legs = 0
        self._open: dict[str, Telemetry] = {}

    @classmethod
    def of(cls, instance: Instance, **params) -> DisturbanceEstimate:
        """An estimate starting from ``instance``'s planned speeds."""
        return cls(instance.uav.speed_mps, instance.ugv.speed_mps, **params)

    # ------------------------------------------------------------------ learning
    def observe(self, sample: Telemetry) -> None:
        """Take one telemetry sample (samples of each vehicle in time order)."""
        moving = sample.ins_id is not None and (sample.vehicle == "ugv" or bool(sample.airborne))
        start = self._open.get(sample.vehicle)
        if not moving or start is None or start.ins_id != sample.ins_id:
            self._open[sample.vehicle] = sample if moving else None
            if sample.vehicle == "uav":
                self._last_residual = None  # a new flight: its windows start a new run
            return
        dt = sample.time_s - start.time_s
        if dt < self.window_s:
            return
        self._open[sample.vehicle] = sample
        dx, dy = sample.x - start.x, sample.y - start.y
        metres = math.hypot(dx, dy)
        if sample.vehicle == "uav":
            if metres >= MOVING_RATIO * self.v * dt:
                self.update(dx / metres, dy / metres, metres / dt)
        elif metres >= MOVING_RATIO * self.v_ugv * dt:
            # The UGV's road bends between samples at worst at a node: a mean with forgetting.
            self._ugv_weight = self.forgetting * self._ugv_weight + 1.0
            self.ugv_ratio += (metres / dt / self.v_ugv - self.ugv_ratio) / self._ugv_weight

    def update(self, ux: float, uy: float, speed_mps: float) -> None:
        """One RLS step on a window: mean ground speed ``speed_mps`` along the unit track ``(ux, uy)``."""
        phi = np.array([1.0, ux, uy])
        residual = speed_mps - float(phi @ self.theta)
        self._learn_noise(residual)
        p_phi = self.cov @ phi
        gain = p_phi / (self.noise_var + phi @ p_phi)
        self.theta = self.theta + gain * residual
        self.cov = (self.cov - np.outer(gain, p_phi)) / self.forgetting
        self.windows += 1

    def _learn_noise(self, residual: float) -> None:
        """Running variance of the window residuals and the correlation of consecutive ones.

        A mean over the windows seen, the prior counting as one, down to the forgetting's
        memory. Consecutive windows of one flight are correlated (gusts last longer than a
        window): the lag-one correlation says by how much the variance of a long flight
        exceeds the sum of its windows' variances.
        """
        weight = 1.0 / min(self.windows + 2, 1.0 / (1.0 - self.forgetting) if self.forgetting < 1 else math.inf)
        if self._last_residual is not None:
            self._lag_cov += weight * (residual * self._last_residual - self._lag_cov)
        self.noise_var += weight * (residual * residual - self.noise_var)
        self._last_residual = residual

    def learn_leg(self, observed_s: float, predicted_s: float) -> None:
        """A leg flown in ``observed_s`` that the speed model predicts ``predicted_s`` for: the rest is overhead.

        A mean over the legs (the prior, no overhead, counting as one), down to the
        forgetting's memory; each residual is clipped to +-5 s (a leg timed across a
        replan or a gap in the telemetry is not a leg).
        """
        self._legs += 1
        weight = 1.0 / min(self._legs + 1, 1.0 / (1.0 - self.forgetting) if self.forgetting < 1 else math.inf)
        residual = min(max(observed_s - predicted_s, -5.0), 5.0)
        self.overhead_s += weight * (residual - self.overhead_s)

    @property
    def correlation(self) -> float:
        """Lag-one correlation of consecutive window residuals, in [0, 0.9]."""
        return min(max(self._lag_cov / self.noise_var, 0.0), 0.9) if self.noise_var > 0 else 0.0

    # ------------------------------------------------------------------ predicting
    def speed(self, ux: float, uy: float) -> float:
        """Predicted ground speed along the unit track ``(ux, uy)``."""
        a, wx, wy = self.theta
        return max(float(a + wx * ux + wy * uy), SPEED_FLOOR_RATIO * self.v)

    @property
    def speed_ratio(self) -> float:
        """The estimated airspeed over the planned speed, ``a / v``."""
        return float(self.theta[0] / self.v)

    @property
    def wind(self) -> tuple[float, float]:
        """The estimated steady wind (m/s, east and north: where it blows to)."""
        return float(self.theta[1]), float(self.theta[2])

    def planning_speed_mps(self) -> float:
        """The one speed to plan whole sorties with: a round trip's mean ground speed, ``(a^2 - |w|^2) / a``.

        Out and back along any line in a steady wind takes ``2 d a / (a^2 - w_along^2)``; the
        strongest along-track wind is the whole wind, so this never promises more than it keeps.
        """
        a, wx, wy = self.theta
        a = max(float(a), SPEED_FLOOR_RATIO * self.v)
        return max(float((a * a - wx * wx - wy * wy) / a), SPEED_FLOOR_RATIO * self.v)

    def _time_variance_rate(self) -> float:
        """Variance of a flight's time per second flown: a window's, scaled for correlated windows."""
        s = self.planning_speed_mps()
        return self.window_s * self.noise_var * self._correlated / (s * s)

    @property
    def _correlated(self) -> float:
        """How much correlated windows inflate a variance: ``(1 + rho) / (1 - rho)`` (an AR(1) sum)."""
        rho = self.correlation
        return (1 + rho) / (1 - rho)

    def spread_s(self, flight_s: float) -> float:
        """The standard deviation of a predicted round trip of ``flight_s`` seconds (gusts, GPS, the fit).

        Out and back, the wind's share of the fit cancels to first order; the airspeed's does
        not: ``var = q T + (T sd(a) / s)^2``, the fit's variance scaled for correlated windows.
        """
        s = self.planning_speed_mps()
        fit = flight_s * flight_s * float(self.cov[0, 0]) * self._correlated / (s * s)
        return math.sqrt(self._time_variance_rate() * flight_s + max(fit, 0.0))

    def path_spread_s(self, points) -> float:
        """The standard deviation of the predicted time to fly the polyline ``points`` ((x, y) pairs).

        The fit's error moves every leg's time together: ``dT = g . d(theta)`` with ``g = sum_i
        L_i / s_i^2 (1, u_i)``, so its variance is ``g' P g`` (``P`` the fit's covariance, scaled
        for correlated windows); gusts and GPS add ``q T``.
        """
        g = np.zeros(3)
        total = 0.0
        for (ax, ay), (bx, by) in zip(points, points[1:]):
            metres = math.hypot(bx - ax, by - ay)
            if metres == 0.0:
                continue
            ux, uy = (bx - ax) / metres, (by - ay) / metres
            speed = self.speed(ux, uy)
            total += metres / speed
            g += metres / (speed * speed) * np.array([1.0, ux, uy])
        fit = float(g @ self.cov @ g) * self._correlated
        return math.sqrt(self._time_variance_rate() * total + max(fit, 0.0))

    def timing(self) -> EstimatedTiming:
        """Leg and drive durations at the estimated speeds."""
        return EstimatedTiming(self)


@dataclass(frozen=True)
class EstimatedTiming:
    """Leg and drive durations at the speeds a :class:`DisturbanceEstimate` predicts."""

    estimate: DisturbanceEstimate

    def fly_s(self, ax: float, ay: float, bx: float, by: float) -> float:
        """Seconds to fly from (ax, ay) to (bx, by): at the estimated ground speed along that track, plus
        the estimated overhead of arriving."""
        metres = math.hypot(bx - ax, by - ay)
        if metres == 0.0:
            return 0.0
        return self.speed_s(ax, ay, bx, by) + max(self.estimate.overhead_s, 0.0)

    def speed_s(self, ax: float, ay: float, bx: float, by: float) -> float:
        """Seconds to fly from (ax, ay) to (bx, by) at the estimated ground speed, arrival aside."""
        metres = math.hypot(bx - ax, by - ay)
        if metres == 0.0:
            return 0.0
        return metres / self.estimate.speed((bx - ax) / metres, (by - ay) / metres)

    def drive_s(self, metres: float) -> float:
        """Seconds for the UGV to drive ``metres`` at its estimated pace."""
        e = self.estimate
        return metres / (e.v_ugv * max(e.ugv_ratio, SPEED_FLOOR_RATIO))
