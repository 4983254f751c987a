"""The disturbed world (coroute.sim.world): Gauss-Markov processes, seeded streams, lazy chunks."""

from __future__ import annotations

import math

import numpy as np
import pytest

from coroute.sim import Disturbance, World
from coroute.sim.world import CHUNK, GaussMarkov


def test_gauss_markov_has_its_stationary_sigma_and_correlation():
    """Over many cells the sample sigma is sigma and the lag-1 correlation is exp(-step / tau)."""
    gm = GaussMarkov(np.random.default_rng(0), sigma=2.0, tau_s=5.0, step_s=0.5, dim=2)
    x = gm.cells(0, 200_000)
    assert x.std(axis=0) == pytest.approx([2.0, 2.0], rel=0.03)
    lag1 = np.mean(x[1:] * x[:-1], axis=0) / x.var(axis=0)
    assert lag1 == pytest.approx([math.exp(-0.1)] * 2, abs=0.01)


def test_values_do_not_depend_on_how_far_ahead_or_in_what_order_cells_are_asked():
    a = GaussMarkov(np.random.default_rng(7), 1.0, 3.0, 0.1, 2)
    b = GaussMarkov(np.random.default_rng(7), 1.0, 3.0, 0.1, 2)
    far = a.cells(0, 3 * CHUNK + 5)
    pieces = np.vstack([b.cells(0, 10), b.cells(10, CHUNK + 1), b.cells(CHUNK + 1, 3 * CHUNK + 5)])
    assert np.array_equal(far, pieces)
    assert np.array_equal(a.cells(100, 110), far[100:110])  # asked again: the same values


def test_zero_sigma_is_zero_and_draws_nothing():
    rng = np.random.default_rng(3)
    gm = GaussMarkov(rng, 0.0, 5.0, 0.1, 2)
    assert gm.constant and not gm.cells(0, 50).any()
    assert rng.standard_normal() == np.random.default_rng(3).standard_normal()


def test_each_process_has_its_own_stream():
    """Turning the GPS noise off leaves the wind and the UGV noise exactly as they were."""
    full = Disturbance(gust_sigma_mps=1.0, gps_sigma_m=0.5, ugv_speed_sigma=0.1)
    a = World(full, seed=11)
    b = World(full.replace(gps_sigma_m=0.0), seed=11)
    assert np.array_equal(a.wind(0, 5000), b.wind(0, 5000))
    assert np.array_equal(a.ugv_speed_factor(0, 5000), b.ugv_speed_factor(0, 5000))
    assert a.gps_error(0, 10).any() and not b.gps_error(0, 10).any()
    assert not np.array_equal(World(full, seed=12).wind(0, 10), a.wind(0, 10))


def test_steady_wind_vector_follows_the_meteorological_convention():
    """A wind *from* the west (270 deg) blows toward the east."""
    east, north = Disturbance(wind_speed_mps=3.0, wind_from_deg=270.0).wind_vector()
    assert east == pytest.approx(3.0) and north == pytest.approx(0.0, abs=1e-12)
    east, north = Disturbance(wind_speed_mps=2.0, wind_from_deg=0.0).wind_vector()
    assert (east, north) == pytest.approx((0.0, -2.0))
    w = World(Disturbance(wind_speed_mps=3.0, wind_from_deg=270.0), 0).wind(0, 3)
    assert w == pytest.approx(np.array([[3.0, 0.0]] * 3))


def test_ugv_speed_factor_never_stops_it():
    w = World(Disturbance(ugv_speed_sigma=5.0), seed=1)
    f = w.ugv_speed_factor(0, 10_000)
    assert f.min() >= 0.1 - 1e-12 and f.max() > 1.5


def test_cells_index_times():
    w = World(Disturbance(step_s=0.5), 0)
    assert [w.cell(t) for t in (0.0, 0.49, 0.5, 1.2)] == [0, 0, 1, 2]
    assert w.cell(2.9999999999999996) == 6  # rounding just below a boundary lands on it
    with pytest.raises(TypeError):
        World(Disturbance(), seed=1.5)


def test_the_recursion_is_lfilters_bit_for_bit():
    """The values are those of scipy.signal.lfilter, which the world used before, to the last bit
    (so recorded study rows do not move), over several chunks and both starts."""
    from scipy.signal import lfilter

    for seed, (sigma, tau, step, dim) in enumerate([(2.0, 5.0, 0.1, 2), (0.7, 0.05, 0.1, 1), (3.0, 40.0, 0.25, 2)]):
        gm = GaussMarkov(np.random.default_rng(seed), sigma, tau, step, dim)
        got = gm.cells(0, 2 * CHUNK)
        w = np.random.default_rng(seed).standard_normal((2 * CHUNK, dim))  # the same draws, chunk by chunk
        first = sigma * w[0]
        rest, _ = lfilter([gm.q], [1.0, -gm.phi], w[1:], axis=0, zi=(gm.phi * first)[None, :])
        want = np.vstack([first[None, :], rest])
        assert np.array_equal(got.view(np.int64), want.view(np.int64))


def test_importing_the_simulator_leaves_scipy_signal_out():
    """scipy.signal pulls in scipy.stats: seconds of start-up for every agent process."""
    import subprocess
    import sys

    code = "import sys, coroute.sim; print('scipy.signal' in sys.modules, 'scipy.stats' in sys.modules)"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120, check=True)
    assert done.stdout.split() == ["False", "False"]
