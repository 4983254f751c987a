"""The disturbed world: seeded random processes on a fixed time grid, one stream per process.

Each process is sampled on the grid ``k * step_s`` (mission clock) and held constant within a
cell, so that a vehicle's speed is piecewise constant and its motion can be integrated exactly
cell by cell (:mod:`coroute.sim.motion`). Values are generated lazily, in fixed-size chunks, as
the mission clock advances, and kept: asking for cell ``k`` twice gives the same value, and the
values do not depend on which vehicle asked first or how far ahead.

Determinism: the world of seed ``s`` draws each process from its own stream,
``default_rng(SeedSequence(s).spawn(3)[i])`` for the wind (``i = 0``), the GPS error (1) and the
UGV's speed (2). Turning one process off (a zero sigma) draws nothing from its stream and leaves
the others' values unchanged, bit for bit.
"""

from __future__ import annotations

import math

import numpy as np

from .disturbance import UGV_SPEED_FLOOR, Disturbance

#: Cells generated at a time (fixed, so that the values never depend on the access pattern).
CHUNK = 4096

#: Stream index of each process in ``SeedSequence(seed).spawn(N_STREAMS)``.
WIND_STREAM, GPS_STREAM, UGV_STREAM = 0, 1, 2
N_STREAMS = 3


class GaussMarkov:
    """A stationary first-order Gauss-Markov process, sampled exactly on a grid and held.

    ``x_{k+1} = phi x_k + sigma sqrt(1 - phi^2) w_k`` with ``phi = exp(-step / tau)`` and
    ``w_k`` standard normal: the exact discretisation of ``dx = -x / tau dt + noise`` with
    stationary standard deviation ``sigma`` per axis and correlation time ``tau``; ``x_0`` is
    drawn from the stationary law. A zero ``sigma`` gives zeros and draws nothing.

    Parameters
    ----------
    rng
        The process's own generator.
    sigma
        Stationary standard deviation per axis (>= 0).
    tau_s
        Correlation time, seconds (> 0).
    step_s
        Grid step, seconds (> 0).
    dim
        Number of independent axes.
    """

    def __init__(self, rng: np.random.Generator, sigma: float, tau_s: float, step_s: float, dim: int):
        self.rng = rng
        self.sigma = float(sigma)
        self.dim = int(dim)
        self.phi = math.exp(-step_s / tau_s)
        self.q = self.sigma * math.sqrt(max(0.0, 1.0 - self.phi * self.phi))
        self._buffer = np.zeros((0, self.dim))  # capacity doubles as it fills
        self._size = 0

    @property
    def constant(self) -> bool:
        """True when the process is identically zero."""
        return self.sigma == 0.0

    def cells(self, k0: int, k1: int) -> np.ndarray:
        """Values of cells ``k0 .. k1 - 1`` (shape ``(k1 - k0, dim)``; ``k0 >= 0``)."""
        if k1 <= k0:
            return np.zeros((0, self.dim))
        if self.constant:
            return np.zeros((k1 - k0, self.dim))
        while self._size < k1:
            self._extend()
        return self._buffer[k0:k1]

    def _extend(self) -> None:
        w = self.rng.standard_normal((CHUNK, self.dim))
        if self._size == 0:
            first = self.sigma * w[0]
            chunk = np.vstack([first[None, :], _recursion(self.phi, self.q, first, w[1:])])
        else:
            chunk = _recursion(self.phi, self.q, self._buffer[self._size - 1], w)
        if self._size + CHUNK > len(self._buffer):
            grown = np.empty((max(2 * len(self._buffer), self._size + CHUNK), self.dim))
            grown[:self._size] = self._buffer[:self._size]
            self._buffer = grown
        self._buffer[self._size:self._size + CHUNK] = chunk
        self._size += CHUNK


def _recursion(phi: float, q: float, before: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``x_k = phi x_{k-1} + q w_k`` for each row of ``w``, from ``x_{-1} = before`` (one per column).

    A plain loop over Python floats (IEEE doubles, no fused multiply-add), which gives the values
    of ``scipy.signal.lfilter([q], [1, -phi], w, zi=phi * before)`` bit for bit at a few
    milliseconds a chunk, without importing scipy.signal (and scipy.stats with it: seconds of
    start-up for every process that simulates). A closed form (powers of ``phi``) would round
    differently.
    """
    out = np.empty_like(w)
    for j in range(w.shape[1]):
        x = float(before[j])
        column = []
        for wk in w[:, j].tolist():
            x = phi * x + q * wk
            column.append(x)
        out[:, j] = column
    return out


class World:
    """The disturbance processes of one simulated mission (see the module docstring).

    Parameters
    ----------
    disturbance
        Their parameters.
    seed
        The mission's seed.
    """

    def __init__(self, disturbance: Disturbance, seed: int):
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)):
            raise TypeError(f"seed must be an integer (got {seed!r})")
        if seed < 0:
            raise ValueError(f"seed must be >= 0 (got {seed})")
        d = self.disturbance = disturbance
        self.seed = int(seed)
        self.step_s = d.step_s
        streams = [np.random.default_rng(s) for s in np.random.SeedSequence(self.seed).spawn(N_STREAMS)]
        self._gust = GaussMarkov(streams[WIND_STREAM], d.gust_sigma_mps, d.gust_tau_s, d.step_s, 2)
        self._gps = GaussMarkov(streams[GPS_STREAM], d.gps_sigma_m, d.gps_tau_s, d.step_s, 2)
        self._ugv = GaussMarkov(streams[UGV_STREAM], d.ugv_speed_sigma, d.ugv_speed_tau_s, d.step_s, 1)
        self.mean_wind = np.asarray(d.wind_vector(), dtype=float)

    # ------------------------------------------------------------------ grid
    def cell(self, t: float) -> int:
        """The grid cell holding time ``t`` (``t >= 0``)."""
        return max(0, int(math.floor(t / self.step_s + 1e-9)))

    def cell_start(self, k) -> np.ndarray | float:
        """Start time of cell(s) ``k``."""
        return k * self.step_s

    # ------------------------------------------------------------------ processes
    @property
    def calm(self) -> bool:
        """True when the wind is a constant vector (no gusts)."""
        return self._gust.constant

    @property
    def gps_noisy(self) -> bool:
        """True when the UAV's position estimate is noisy."""
        return not self._gps.constant

    @property
    def ugv_steady(self) -> bool:
        """True when the UGV's speed is constant."""
        return self._ugv.constant

    def wind(self, k0: int, k1: int) -> np.ndarray:
        """Wind (east, north) m/s of cells ``k0 .. k1 - 1``: the steady vector plus the gusts."""
        return self.mean_wind[None, :] + self._gust.cells(k0, k1)

    def gps_error(self, k0: int, k1: int) -> np.ndarray:
        """GPS error (east, north) metres of cells ``k0 .. k1 - 1``."""
        return self._gps.cells(k0, k1)

    def gps_error_at(self, t: np.ndarray) -> np.ndarray:
        """GPS error at times ``t`` (shape ``(len(t), 2)``)."""
        t = np.asarray(t, dtype=float)
        if not self.gps_noisy or len(t) == 0:
            return np.zeros((len(t), 2))
        k = np.maximum(0, np.floor(t / self.step_s + 1e-9).astype(np.int64))
        return self._gps.cells(0, int(k.max()) + 1)[k]

    def ugv_speed_factor(self, k0: int, k1: int) -> np.ndarray:
        """The UGV's speed factor of cells ``k0 .. k1 - 1``: ``mean * max(floor, 1 + x)``."""
        d = self.disturbance
        x = self._ugv.cells(k0, k1)[:, 0]
        return d.ugv_speed_factor * np.maximum(UGV_SPEED_FLOOR, 1.0 + x)
