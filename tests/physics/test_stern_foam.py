"""The stern foam strip: about a beam wide at the stern, spreading and fading as documented."""

from __future__ import annotations

import numpy as np
import pytest

from shipwake_cli.grid import Grid
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.kelvin import SternFoamParams, stern_foam
from shipwake_cli.physics.track import Track

HULL = HullDims(length_m=155.0, beam_m=18.0, draft_m=6.9)
U = 10.0
PARAMS = SternFoamParams()
STERN_X = -HULL.half_length_m  # the ship's reference point is at the origin, heading east


def fwhm_m(y: np.ndarray, profile: np.ndarray) -> float:
    """Full width at half maximum of a single-peaked profile (linear interpolation)."""
    half = 0.5 * profile.max()
    above = np.nonzero(profile >= half)[0]
    i0, i1 = above[0], above[-1]
    left = np.interp(half, [profile[i0 - 1], profile[i0]], [y[i0 - 1], y[i0]])
    right = np.interp(half, [profile[i1 + 1], profile[i1]], [y[i1 + 1], y[i1]])
    return float(abs(right - left))


@pytest.fixture(scope="module")
def strip() -> tuple[Grid, np.ndarray]:
    grid = Grid.from_domain((-1000.0, 0.0), (2200.0, 160.0), 1.0)
    track = Track.straight((0.0, 0.0), heading_deg=0.0, speed_mps=U)
    return grid, stern_foam(grid, track, HULL, 0.0, PARAMS)


def cross_section(grid: Grid, foam: np.ndarray, age_s: float) -> tuple[np.ndarray, np.ndarray]:
    col = round((STERN_X - U * age_s - grid.origin_m[0]) / grid.cell_m[0])
    return grid.y_m(), foam[:, col].astype(np.float64)


def test_foam_is_a_fraction_on_the_grid(strip):
    grid, foam = strip
    assert foam.dtype == np.float32 and foam.shape == grid.shape
    assert foam.min() >= 0.0 and foam.max() <= 1.0
    assert foam.max() > 0.8


@pytest.mark.parametrize("age_s", [10.0, 60.0, 180.0])
def test_strip_width_is_a_beam_at_the_stern_and_spreads(strip, age_s):
    grid, foam = strip
    y, profile = cross_section(grid, foam, age_s)
    expected = float(PARAMS.width_m(HULL.beam_m, age_s))  # 18 m sqrt(1 + age / 60 s)
    assert fwhm_m(y, profile) == pytest.approx(expected, rel=0.1)


def test_strip_is_about_a_beam_wide_behind_the_stern(strip):
    grid, foam = strip
    y, profile = cross_section(grid, foam, 5.0)
    assert fwhm_m(y, profile) == pytest.approx(HULL.beam_m, rel=0.15)


@pytest.mark.parametrize("age_s", [30.0, 100.0, 200.0])
def test_strip_fades_over_minutes(strip, age_s):
    grid, foam = strip
    _, profile = cross_section(grid, foam, age_s)
    # peak = (w0 / w) exp(-age / 300 s) at full speed
    expected = float(np.exp(-age_s / 300.0) / np.sqrt(1.0 + age_s / 60.0))
    assert profile.max() == pytest.approx(expected, rel=0.08)


def test_nothing_ahead_of_the_stern(strip):
    grid, foam = strip
    x = grid.x_m()
    assert foam[:, x > STERN_X + 10.0].max() == 0.0


def test_foam_follows_a_turning_path():
    phi = np.deg2rad(np.arange(0.0, 91.0, 15.0))
    radius = 300.0
    points = [(-1500.0, 0.0)] + [(radius * np.sin(p), radius * (1 - np.cos(p))) for p in phi]
    points += [(radius, radius + 1500.0)]
    times = [-150.0, *(radius * phi / U), radius * np.pi / 2 / U + 150.0]
    track = Track.from_waypoints(np.array(times), np.array(points))
    t = radius * np.pi / 2 / U + 30.0
    grid = Grid.from_domain((150.0, 250.0), (700.0, 700.0), 2.0)
    foam = stern_foam(grid, track, HULL, t, PARAMS)
    # where the stern was 20 s to 60 s ago, the strip is at least half its peak there
    for age in (20.0, 40.0, 60.0):
        tau = t - age
        pos, h = track.position_m(tau), float(track.heading_rad(tau))
        stern = pos - HULL.half_length_m * np.array([np.cos(h), np.sin(h)])
        value = grid.sample_bilinear(foam.astype(float), np.array([stern[0]]), np.array([stern[1]]))
        peak = float(PARAMS.peak(U, age))
        assert value[0] == pytest.approx(peak, rel=0.15)


def test_a_ship_at_rest_leaves_no_foam():
    grid = Grid.from_domain((0.0, 0.0), (400.0, 200.0), 2.0)
    track = Track.straight((0.0, 0.0), 0.0, U, extend_back=False)
    assert stern_foam(grid, track, HULL, -10.0, PARAMS).max() == 0.0


@pytest.mark.parametrize("kwargs", [{"width_beams": 0.0}, {"fade_time_s": -1.0}, {"intensity": 2}])
def test_bad_parameters_are_refused(kwargs):
    with pytest.raises(ValueError):
        SternFoamParams(**kwargs)


def test_ship_frame_strip_is_the_strip_computed_at_each_time_to_the_splats_smoothing():
    # the strip's samples splatted once on a lattice in the ship's frame, evaluated at
    # the grid's cells: the same foam but for the splat's smoothing where the strip is
    # a few cells wide (at the stern); measured rms 0.001, largest 0.04 to 0.09
    from shipwake_cli.physics.kelvin import SternFoamShip

    grid = Grid.from_domain((-300.0, 50.0), (800.0, 400.0), 2.0)
    track = Track.straight((40.0, 30.0), 30.0, 9.0)
    ship = SternFoamShip(track, HULL, PARAMS, grid, stationary=True)
    for t in (0.0, 3.7, 40.0):
        direct = stern_foam(grid, track, HULL, t, PARAMS)
        assert direct.max() > 0.5
        foam = ship.foam(t)
        assert foam.min() >= 0.0 and foam.max() <= 1.0
        diff = foam - direct
        assert float(np.sqrt(np.mean(diff**2))) < 0.003
        assert float(np.abs(diff).max()) < 0.15
        assert float(foam.sum() / direct.sum()) == pytest.approx(1.0, abs=0.01)
