"""The Kelvin-crest wake against method.md's physical facts and the paper's formulas.

Unless a test says otherwise: ``exact`` mode, calm sea, one destroyer as the
paper describes it (d/L = 1/22.5, the middle of its 1/25 to 1/20) at 10 m/s on
a straight track heading east from the origin. Angles are measured at the
pattern's apex, the bow, from the track behind it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import KELVIN_CUSP_THETA_DEG, KELVIN_HALF_ANGLE_DEG, G
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.kelvin import (
    KelvinParams,
    kelvin_layers,
    kelvin_samples,
    kelvin_wake_m,
    kelvin_wakes_m,
)
from shipwake_cli.physics.kelvin import geometry as kg
from shipwake_cli.physics.track import Track
from shipwake_cli.validation import wake_metrics as wm

U = 10.0
LAMBDA = 2 * math.pi * U**2 / G  # method.md: 64.0 m at 10 m/s
DESTROYER = HullDims(length_m=155.0, beam_m=18.0, draft_m=155.0 / 22.5)
APEX = (DESTROYER.length_m / 2, 0.0)
EPS_H = 0.15
H_EQ5 = 0.1448 * U**2 * math.sqrt(1 / 22.5) * (6 / 7) ** -2.5 * EPS_H
ENVELOPE_RANGE = (3 * LAMBDA, 8 * LAMBDA)


def straight(x0: float = 0.0, y0: float = 0.0) -> Track:
    return Track.straight((x0, y0), heading_deg=0.0, speed_mps=U)


@pytest.fixture(scope="module")
def wedge_grid() -> Grid:
    # 2 m cells from the bow to 9 wavelengths behind, the whole wedge across
    return Grid.from_domain((-250.0, 0.0), (680.0 + 2 * 77.5, 420.0), 2.0)


@pytest.fixture(scope="module")
def exact_field(wedge_grid: Grid) -> np.ndarray:
    return kelvin_wake_m(wedge_grid, straight(), DESTROYER, 0.0, KelvinParams())


@pytest.fixture(scope="module")
def paper_field(wedge_grid: Grid) -> np.ndarray:
    params = KelvinParams(theta_mapping="paper")
    return kelvin_wake_m(wedge_grid, straight(), DESTROYER, 0.0, params)


def envelope(grid: Grid, field: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return wm.angular_envelope(grid, field, APEX, 0.0, ENVELOPE_RANGE)


# -- formulas ---------------------------------------------------------------------


def test_eq1_wedge_angle_and_cusp_are_kelvins():
    theta = np.linspace(0.0, np.pi / 2, 200_001)
    alpha = kg.kelvin_alpha(theta)
    k = int(np.argmax(alpha))
    assert np.rad2deg(alpha[k]) == pytest.approx(math.degrees(math.asin(1 / 3)), abs=1e-6)
    assert np.rad2deg(theta[k]) == pytest.approx(KELVIN_CUSP_THETA_DEG, abs=1e-3)


def test_eq3_puts_the_axis_crest_a_quarter_of_the_path_behind():
    xp, yp = kg.crest_offsets_m(np.array(256.0), np.array(0.0))
    assert float(xp) == pytest.approx(64.0) and float(yp) == 0.0


def test_eq5_reproduces_the_worked_example():
    # method.md section 4: d/L = 1/22.5, V = 10 m/s, eps_h = 0.15 give H = 0.673 m
    assert kg.open_sea_height_m(10.0, 1 / 22.5, 0.15) == pytest.approx(0.673, abs=5e-4)


def test_eq4_becomes_eq5_when_its_exponential_equals_eps_h():
    h = 1000.0
    s = -math.log(EPS_H) * U / (0.588 * math.sqrt(G * h))
    assert kg.channel_height_m(U, 1 / 22.5, 7.0, h, s) == pytest.approx(H_EQ5, rel=1e-12)
    # at sea depth the exponential kills the wave within a metre of the hull
    at_hull = kg.channel_height_m(U, 1 / 22.5, 7.0, h, 0.0)
    assert kg.channel_height_m(U, 1 / 22.5, 7.0, h, 1.0) < 0.01 * at_hull


def test_crest_lines_are_four_wavelengths_apart_on_a_straight_track():
    lines = kg.crest_lines(straight(), 0.0, max_lines=12, max_age_s=1e5, speed_floor_mps=1.0)
    np.testing.assert_allclose(np.diff(lines.path_m), 4 * LAMBDA, rtol=1e-6)
    np.testing.assert_allclose(lines.age_s, lines.path_m / U, rtol=1e-9)
    np.testing.assert_allclose(lines.speed_mps, U)


def test_cusp_ratio_is_the_airy_peak_over_the_axis_amplitude():
    # uniform asymptotics of the Kelvin integral: 1.4195 n^(1/6)
    np.testing.assert_allclose(kg.cusp_ratio(np.array([1.0, 64.0])), [1.4195, 2.839], rtol=1e-3)
    assert kg.stationary_phase_gain(np.array(0.0)) == pytest.approx(1.0)


# -- the exact pattern ---------------------------------------------------------------


def test_outer_edge_is_at_the_kelvin_angle(wedge_grid, exact_field):
    angles, env = envelope(wedge_grid, exact_field)
    assert wm.edge_angle_deg(angles, env, 0.1) == pytest.approx(19.5, abs=1.0)


def test_amplitude_peaks_at_the_kelvin_angle(wedge_grid, exact_field):
    angles, env = envelope(wedge_grid, exact_field)
    assert wm.peak_angle_deg(angles, env) == pytest.approx(KELVIN_HALF_ANGLE_DEG, abs=1.5)


def test_transverse_wavelength_on_the_track(wedge_grid, exact_field):
    d = np.arange(2.5 * LAMBDA, 8.5 * LAMBDA, 0.25)
    profile = wm.axis_profile(wedge_grid, exact_field, APEX, 0.0, d)
    crossings = wm.zero_upcrossings(d, profile)
    crossings = crossings[(crossings > ENVELOPE_RANGE[0]) & (crossings < ENVELOPE_RANGE[1])]
    assert len(crossings) >= 4
    assert wm.crossing_wavelength_m(crossings) == pytest.approx(64.0, rel=0.03)


def test_crests_stand_still_relative_to_the_ship(wedge_grid):
    d = np.arange(2.5 * LAMBDA, 8.5 * LAMBDA, 0.25)
    crossings = []
    for t in (0.0, 1.0):
        grid = Grid(
            (wedge_grid.origin_m[0] + U * t, wedge_grid.origin_m[1]),
            wedge_grid.cell_m,
            wedge_grid.shape,
        )
        # shift the grid by 10 m (5 cells) with the ship, minus a third of a cell
        grid = Grid((grid.origin_m[0] - 0.7 * t, grid.origin_m[1]), grid.cell_m, grid.shape)
        field = kelvin_wake_m(grid, straight(), DESTROYER, t, KelvinParams())
        apex = (APEX[0] + U * t, 0.0)
        crossings.append(wm.zero_upcrossings(d, wm.axis_profile(grid, field, apex, 0.0, d)))
    assert len(crossings[0]) == len(crossings[1]) >= 5
    assert np.abs(crossings[1] - crossings[0]).max() < wedge_grid.cell_size_m


def test_nothing_ahead_of_the_bow(wedge_grid, exact_field):
    grid = Grid.from_domain((300.0, 0.0), (600.0, 300.0), 2.0)
    field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams())
    ahead = wm.sector_max(
        grid, field, APEX, 0.0, (0.5 * DESTROYER.length_m, 5 * LAMBDA), half_angle_deg=20.0
    )
    assert ahead <= 0.01 * np.abs(exact_field).max()


def turning_track(radius_m: float = 400.0) -> Track:
    """East at 10 m/s, a quarter circle to the north, then north."""
    phi = np.deg2rad(np.arange(0.0, 91.0, 15.0))
    points = [(-2000.0, 0.0)]
    points += [(radius_m * np.sin(p), radius_m * (1 - np.cos(p))) for p in phi]
    points += [(radius_m, radius_m + 2000.0)]
    times = [-200.0, *(radius_m * phi / U), radius_m * np.pi / 2 / U + 200.0]
    return Track.from_waypoints(np.array(times), np.array(points))


@pytest.mark.parametrize("turn_model", ["emission", "crest-line"])
def test_nothing_ahead_after_a_90_degree_turn(turn_model):
    track = turning_track()
    t = 400.0 * np.pi / 2 / U + 20.0  # 200 m after the turn
    pos, heading = track.position_m(t), float(track.heading_rad(t))
    assert np.rad2deg(heading) == pytest.approx(90.0, abs=0.5)
    bow = pos + DESTROYER.half_length_m * np.array([np.cos(heading), np.sin(heading)])
    grid = Grid.from_domain((pos[0], pos[1]), (1400.0, 1400.0), 2.0)
    field = kelvin_wake_m(grid, track, DESTROYER, t, KelvinParams(turn_model=turn_model))
    peak = np.abs(field).max()
    assert peak > 0.5 * H_EQ5 / (8 * np.pi * U / G)  # the wake is there
    ahead = wm.sector_max(grid, field, tuple(bow), heading, (77.5, 5 * LAMBDA), 20.0)
    assert ahead <= 0.01 * peak


def test_after_a_turn_the_recent_wake_is_that_of_the_recent_path():
    # emission mode: the waves within r of the bow were emitted within 2 r of path
    # back. After the quarter turn the ship runs north through waypoints 100 m
    # apart (exactly straight from the first of them on); 150 m further the first
    # 45 m behind the bow match a ship that always ran north. The crest-line
    # reading draws them from 4 wavelengths back, in the turn.
    radius = 400.0
    phi = np.deg2rad(np.arange(0.0, 91.0, 15.0))
    t_end = radius * np.pi / 2 / U
    points = [(-2000.0, 0.0)] + [(radius * np.sin(p), radius * (1 - np.cos(p))) for p in phi]
    points += [(radius, radius + 100.0 * k) for k in range(1, 31)]
    times = [-200.0, *(radius * phi / U)] + [t_end + 10.0 * k for k in range(1, 31)]
    track = Track.from_waypoints(np.array(times), np.array(points))
    t = t_end + 25.0
    pos = track.position_m(t)
    north = Track.straight((pos[0], pos[1]), heading_deg=90.0, speed_mps=U, start_time_s=t)
    grid = Grid.from_domain((pos[0], pos[1] + 40.0), (80.0, 80.0), 1.0)
    bow = (pos[0], pos[1] + DESTROYER.half_length_m)
    r, _ = wm.polar_from_apex(grid, bow, np.pi / 2)
    near = r < 45.0
    errors = {}
    for model in ("emission", "crest-line"):
        params = KelvinParams(turn_model=model)
        turned = kelvin_wake_m(grid, track, DESTROYER, t, params)
        ref = kelvin_wake_m(grid, north, DESTROYER, t, params)
        errors[model] = np.abs(turned[near] - ref[near]).max() / np.abs(ref[near]).max()
    assert errors["emission"] < 0.03
    assert errors["crest-line"] > 0.3


def test_port_and_starboard_mirror_each_other(exact_field):
    # the grid is symmetric about the track (y = 0), rows run north to south
    err = np.abs(exact_field - exact_field[::-1]).max()
    assert err <= 0.01 * np.abs(exact_field).max()


def test_exact_profile_has_zero_mean_and_eq7_raises_the_level(wedge_grid, exact_field, paper_field):
    r, ang = wm.polar_from_apex(wedge_grid, APEX, 0.0)
    band = (r > ENVELOPE_RANGE[0]) & (r < ENVELOPE_RANGE[1])
    inside = band & (np.abs(ang) < 19.0)
    arms = band & (np.abs(ang) > 14.5) & (np.abs(ang) < 19.0)
    scale = np.sqrt(np.mean(exact_field[inside] ** 2))
    assert abs(exact_field[inside].mean()) < 0.03 * scale
    # eq. 7: quarter points z_A/2, z_B/2 give a mean of (z_A + z_B)/8, a quarter of a crest
    crest = np.percentile(paper_field[arms], 99)
    assert paper_field[arms].mean() == pytest.approx(0.25 * crest, rel=0.4)


# -- heights ----------------------------------------------------------------------


def _cusp_peak(n: int, params: KelvinParams) -> float:
    """Largest wake height near the cusp of crest line n (track point 4 n lambda back)."""
    s = 4 * n * LAMBDA
    xp, yp = kg.crest_offsets_m(np.array(s), np.array(kg.THETA_CUSP))
    grid = Grid.from_domain((APEX[0] - float(xp), float(yp)), (LAMBDA / 2, LAMBDA / 2), 1.0)
    return float(kelvin_wake_m(grid, straight(), DESTROYER, 0.0, params).max())


@pytest.mark.parametrize("n", [2, 3, 5])
def test_cusp_heights_match_eq5_over_the_age_in_seconds(n):
    # the paper's literal decay: crest line n was passed 4 n lambda / U seconds ago;
    # the transverse and divergent branches meet at its cusp with H / t together
    params = KelvinParams(eps_h=EPS_H, decay_time_s=1.0)
    assert _cusp_peak(n, params) == pytest.approx(H_EQ5 / (4 * n * LAMBDA / U), rel=0.05)


@pytest.mark.parametrize("n", [1, 2, 3, 5])
def test_default_decay_counts_age_in_first_line_ages(n):
    # the default unit of age is the first line's, 8 pi U / g: line n carries H / n
    assert KelvinParams().decay_time_s is None
    assert _cusp_peak(n, KelvinParams(eps_h=EPS_H)) == pytest.approx(H_EQ5 / n, rel=0.05)


def test_paper_mode_crests_carry_the_uniform_height():
    n = 3
    s = 4 * n * LAMBDA
    theta = kg.paper_theta(np.deg2rad(np.array([15.0, 18.0])))
    xp, yp = kg.crest_offsets_m(np.array(s), theta)
    params = KelvinParams(theta_mapping="paper", eps_h=EPS_H, decay_time_s=1.0)
    for x, y in zip(xp, yp, strict=True):
        grid = Grid.from_domain((APEX[0] - float(x), float(y)), (16.0, 16.0), 1.0)
        field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, params)
        assert field.max() == pytest.approx(H_EQ5 / (s / U), rel=0.06)


def test_channel_formula_scales_the_whole_field():
    grid = Grid.from_domain((-100.0, 0.0), (200.0, 120.0), 2.0)
    sea = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams(eps_h=EPS_H))
    channel = KelvinParams(
        height_formula="channel", channel_n=7.0, channel_depth_m=5.0, channel_side_distance_m=0.0
    )
    field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, channel)
    np.testing.assert_allclose(field, sea / EPS_H, atol=1e-6 * np.abs(field).max())


def test_channel_heights_fall_off_away_from_the_hull():
    grid = Grid.from_domain((-200.0, 0.0), (400.0, 300.0), 2.0)
    params = KelvinParams(height_formula="channel", channel_depth_m=3.0)
    field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, params)
    r, ang = wm.polar_from_apex(grid, APEX, 0.0)
    near = np.abs(field[(r > 100) & (r < 250) & (np.abs(ang) < 5)]).max()
    far = np.abs(field[(r > 100) & (r < 250) & (np.abs(ang) > 15)]).max()
    assert far < 0.2 * near


# -- lifetime and ageing --------------------------------------------------------------


def test_ageing_trims_the_transverse_waves_first():
    # T = 10 line ages: line n (age 25.6 n s) keeps only |alpha| > 19.47 n / 10 deg
    t_life = 10 * 8 * np.pi * U / G
    grid = Grid.from_domain((-200.0, 0.0), (400.0, 300.0), 1.0)
    field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams(lifetime_s=t_life))
    n = 5
    r, ang = wm.polar_from_apex(grid, APEX, 0.0)
    ring = np.abs(r - n * LAMBDA) < 0.1 * LAMBDA
    cut = KELVIN_HALF_ANGLE_DEG * n / 10  # 9.7 deg
    assert np.abs(field[ring & (np.abs(ang) < cut - 3.0)]).max() < 0.02 * np.abs(field).max()
    assert np.abs(field[ring & (np.abs(ang) > cut + 2.0)]).max() > 0.2 * np.abs(field).max()


def test_default_lifetime_keeps_the_transverse_system_for_ten_wavelengths(wedge_grid):
    grid = Grid.from_domain((APEX[0] - 10 * LAMBDA, 0.0), (2 * LAMBDA, 40.0), 2.0)
    field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams())
    axis = np.abs(field[grid.ny // 2 - 2 : grid.ny // 2 + 3]).max(axis=0)
    # the axis amplitude there: H / n min(1, R / 2) / R (the cap shared by two branches),
    # n = 10 first-line ages (the default decay unit)
    ratio = float(kg.cusp_ratio(10.0))
    crest = H_EQ5 / 10 * min(1.0, ratio / 2) / ratio
    assert axis.max() == pytest.approx(crest, rel=0.1)


def test_lines_past_their_lifetime_are_gone():
    grid = Grid.from_domain((-600.0, 0.0), (400.0, 300.0), 2.0)
    # lifetime 3 line ages: nothing of lines 3 and beyond (on the axis 3 lambda back)
    params = KelvinParams(lifetime_s=3 * 8 * np.pi * U / G)
    field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, params)
    r, _ = wm.polar_from_apex(grid, APEX, 0.0)
    assert np.abs(field[r > 3.5 * LAMBDA]).max() == 0.0


def test_paper_mode_leaves_the_sector_near_the_track_empty(wedge_grid, paper_field):
    r, ang = wm.polar_from_apex(wedge_grid, APEX, 0.0)
    band = (r > ENVELOPE_RANGE[0]) & (r < ENVELOPE_RANGE[1])
    assert np.abs(paper_field[band & (np.abs(ang) < 10.0)]).max() == 0.0
    assert np.abs(paper_field[band & (np.abs(ang) > 14.0)]).max() > 0.0


def test_paper_mode_edge_and_peak_angles_are_reported(wedge_grid, paper_field, record_property):
    angles, env = envelope(wedge_grid, paper_field)
    edge = wm.edge_angle_deg(angles, env, 0.1)
    peak = wm.peak_angle_deg(angles, env)
    record_property("paper_edge_deg", edge)
    record_property("paper_peak_deg", peak)
    # reported, not judged: only that they exist and lie in the paper's sector
    assert math.isfinite(edge) and math.isfinite(peak)
    assert 13.0 < peak < 21.0 and 13.0 < edge < 21.0


# -- sampling and splatting -----------------------------------------------------------


CELLS = [0.25, 0.5, 1.0, 2.0, 4.0]


@pytest.fixture(scope="module")
def cell_fields() -> dict[float, tuple[Grid, np.ndarray, list]]:
    # a 128 m square 2.5 to 4.5 wavelengths behind the bow, over the port half
    out = {}
    params = KelvinParams(min_wavelength_m=16.0)  # the same waves on every grid
    for cell in CELLS:
        grid = Grid.from_domain((APEX[0] - 3.5 * LAMBDA, 64.0), (128.0, 128.0), cell)
        layers = kelvin_layers(grid, straight(), DESTROYER, 0.0, params)
        field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, params)
        out[cell] = (grid, field, layers)
    return out


@pytest.mark.parametrize("cell", CELLS)
def test_no_holes_on_any_grid(cell_fields, cell):
    grid, _, layers = cell_fields[cell]
    r, ang = wm.polar_from_apex(grid, APEX, 0.0)
    interior = (np.abs(ang) > 1.0) & (np.abs(ang) < 18.0) & (r > 2.6 * LAMBDA)
    transverse, divergent = (weight for _, weight in layers)
    assert transverse[interior].min() > 0.85
    # the divergent waves are resolved (longer than 16 m) from 15.5 deg out to the cusp
    arms = interior & (np.abs(ang) > 15.5)
    assert divergent[arms].min() > 0.85


@pytest.mark.parametrize(("cell", "tolerance"), [(0.5, 0.02), (1.0, 0.02), (2.0, 0.05), (4.0, 0.1)])
def test_field_does_not_depend_on_the_grid(cell_fields, cell, tolerance):
    # against the 0.25 m field; what differs is the splat's smoothing of the
    # shortest waves drawn (32 m at full strength): sinc^6(pi h / 32 m) is 0.99 at
    # h = 1 m and 0.86 at h = 4 m
    fine_grid, fine, _ = cell_fields[CELLS[0]]
    grid, field, _ = cell_fields[cell]
    x, y = grid.mesh_m()
    ref = fine_grid.sample_bilinear(fine.astype(np.float64), x, y)
    r, ang = wm.polar_from_apex(grid, APEX, 0.0)
    interior = (np.abs(ang) > 1.0) & (np.abs(ang) < 18.5) & (r > 2.6 * LAMBDA)
    rms = np.sqrt(np.mean(ref[interior] ** 2))
    err = np.sqrt(np.mean((field[interior] - ref[interior]) ** 2))
    assert err < tolerance * rms


@pytest.mark.parametrize("cell", [1.0, 4.0])
def test_waves_too_short_for_the_grid_are_left_out(cell):
    # the divergent waves near the track, 64 cos^2(theta) m long, fade out between
    # 8 and 4 cells instead of aliasing: next to no power is left near the Nyquist
    # wavenumber (what remains comes from the wedge's sharp outer edge)
    grid = Grid.from_domain((APEX[0] - 4 * LAMBDA, 60.0), (128 * cell, 128 * cell), cell)
    field = kelvin_wake_m(grid, straight(), DESTROYER, 0.0, KelvinParams()).astype(float)
    window = np.outer(np.hanning(grid.ny), np.hanning(grid.nx))
    power = np.abs(np.fft.fft2(field * window)) ** 2
    ky = np.fft.fftfreq(grid.ny, cell)[:, None]
    kx = np.fft.fftfreq(grid.nx, cell)[None, :]
    short = np.hypot(kx, ky) > 1.0 / (2.5 * cell)
    assert power[short].sum() < 0.005 * power.sum()


# -- several ships, purity ----------------------------------------------------------


def test_two_ships_wakes_add():
    grid = Grid.from_domain((-250.0, 64.0), (512.0, 384.0), 2.0)
    a, b = straight(), straight(0.0, 128.0)  # 64 cells apart across the track
    params = KelvinParams()
    wa = kelvin_wake_m(grid, a, DESTROYER, 0.0, params)
    wb = kelvin_wake_m(grid, b, DESTROYER, 0.0, params)
    both = kelvin_wakes_m(grid, [(a, DESTROYER), (b, DESTROYER)], 0.0, params)
    np.testing.assert_array_equal(both, wa + wb)
    # each ship's wake is the other's, moved: no interaction through the splat
    np.testing.assert_allclose(wb[:-64], wa[64:], atol=1e-3 * np.abs(wa).max())
    overlap = (np.abs(wa) > 0.05 * np.abs(wa).max()) & (np.abs(wb) > 0.05 * np.abs(wb).max())
    assert overlap.sum() > 1000


def test_a_frame_alone_equals_the_same_frame_of_a_run():
    grid = Grid.from_domain((-100.0, 0.0), (300.0, 200.0), 2.0)
    track = turning_track()
    alone = kelvin_wake_m(grid, track, DESTROYER, 30.0, KelvinParams())
    for t in (0.0, 10.0, 20.0):
        kelvin_wake_m(grid, track, DESTROYER, t, KelvinParams())
    again = kelvin_wake_m(grid, track, DESTROYER, 30.0, KelvinParams())
    assert alone.dtype == np.float32 and alone.shape == grid.shape
    assert alone.tobytes() == again.tobytes()


def test_drift_moves_crest_points_by_their_age():
    # three crest lines, all on the grid: the same samples, moved by drift x age
    grid = Grid.from_domain((-100.0, 0.0), (1000.0, 800.0), 4.0)
    still = kelvin_samples(grid, straight(), DESTROYER, 0.0, KelvinParams(max_crest_lines=3))[0]
    params = KelvinParams(max_crest_lines=3, drift_mps=(0.0, 0.5))
    drift = kelvin_samples(grid, straight(), DESTROYER, 0.0, params)[0]
    np.testing.assert_allclose(drift.x_m, still.x_m)
    shift = drift.y_m - still.y_m
    # ages run from 0 at the bow to 3 x 4 lambda / U = 77 s at the third line
    assert shift.min() >= 0.0
    assert shift.max() == pytest.approx(0.5 * 3 * 4 * LAMBDA / U, rel=0.05)


def test_a_ship_at_rest_makes_no_waves():
    grid = Grid.from_domain((0.0, 0.0), (200.0, 200.0), 2.0)
    track = Track.straight((0.0, 0.0), 0.0, 10.0, extend_back=False)
    assert np.abs(kelvin_wake_m(grid, track, DESTROYER, -5.0, KelvinParams())).max() == 0.0


@pytest.mark.parametrize(
    "kwargs",
    [
        {"theta_mapping": "literal"},
        {"eps_h": 0.0},
        {"eps_h": 1.5},
        {"channel_n": 1.0},
        {"lifetime_s": -1.0},
        {"samples_per_wavelength": 2.0},
        {"turn_model": "straight"},
    ],
)
def test_bad_parameters_are_refused(kwargs):
    with pytest.raises(ValueError):
        KelvinParams(**kwargs)


@pytest.mark.parametrize("heading_deg", [0.0, 25.0, 90.0])
def test_ship_frame_lattice_has_kelvins_angles_and_wavelength(heading_deg):
    # a straight track at constant speed: the pattern splatted once on a lattice in the
    # ship's frame, evaluated at the grid's cells wherever the ship is, at any heading
    from shipwake_cli.physics.kelvin import KelvinShip

    h = math.radians(heading_deg)
    c, s = math.cos(h), math.sin(h)
    apex = (APEX[0] * c, APEX[0] * s)
    grid = Grid.from_domain((-250.0 * c, -250.0 * s), (900.0, 900.0), 2.0)
    track = Track.straight((0.0, 0.0), heading_deg=heading_deg, speed_mps=U)
    ship = KelvinShip(track, DESTROYER, KelvinParams(), grid)
    assert ship.stationary
    field = np.zeros(grid.shape, np.float32)
    ship.add_to(field, 0.0)
    angles, env = wm.angular_envelope(grid, field, apex, h, ENVELOPE_RANGE)
    assert wm.edge_angle_deg(angles, env, 0.1) == pytest.approx(19.5, abs=1.0)
    assert wm.peak_angle_deg(angles, env) == pytest.approx(KELVIN_HALF_ANGLE_DEG, abs=1.5)
    d = np.arange(2.5 * LAMBDA, 8.5 * LAMBDA, 0.25)
    crossings = wm.zero_upcrossings(d, wm.axis_profile(grid, field, apex, h, d))
    crossings = crossings[(crossings > ENVELOPE_RANGE[0]) & (crossings < ENVELOPE_RANGE[1])]
    assert wm.crossing_wavelength_m(crossings) == pytest.approx(64.0, rel=0.03)


@pytest.mark.parametrize(("cell", "heading_deg"), [(2.0, 25.0), (0.5, 45.0), (0.5, 90.0)])
def test_ship_frame_lattice_is_the_wake_computed_at_each_time_to_the_splats_smoothing(
    cell, heading_deg
):
    # the same samples splatted on the ship's lattice instead of the grid: the waves
    # agree but for the splat's smoothing of the shortest waves drawn (4 to 8 cells,
    # near the bow); measured rms 0.1 to 0.17 % of the peak, largest 5 to 10 %
    from shipwake_cli.physics.kelvin import KelvinShip

    grid = Grid.from_domain((-150.0, 40.0), (300.0, 200.0), cell)
    track = Track.straight((20.0, 10.0), heading_deg=heading_deg, speed_mps=U)
    ship = KelvinShip(track, DESTROYER, KelvinParams(), grid)
    for t in (0.0, 7.3, 20.0):
        lattice = np.zeros(grid.shape, np.float32)
        ship.add_to(lattice, t)
        direct = kelvin_wake_m(grid, track, DESTROYER, t, KelvinParams())
        peak = float(np.abs(direct).max())
        assert peak > 0.1
        diff = lattice - direct
        assert float(np.sqrt(np.mean(diff**2))) < 0.005 * peak
        assert float(np.abs(diff).max()) < 0.15 * peak
        assert float(np.sum(lattice**2) / np.sum(direct**2)) == pytest.approx(1.0, abs=0.01)


@pytest.mark.parametrize("turn_model", ["emission", "crest-line"])
def test_culling_crest_lines_far_from_the_grid_changes_no_interval(monkeypatch, turn_model):
    # the pairs of crest lines left out by the geometric bound have no live cell in
    # the box: the intervals are those of every pair, on a turning track, small boxes
    from shipwake_cli.physics.kelvin import wake as kv

    track = Track.from_waypoints(
        [-90, -60, -30, 0, 30], [[-444.6, -288.9], [-200, -446.4], [79.1, -364.6], [200, -100],
                                  [79.1, 164.6]]
    )  # fmt: skip
    grid = Grid.from_domain((0.0, 0.0), (1600.0, 1200.0), 2.0)
    params = KelvinParams(turn_model=turn_model)
    everything = kv._pairs_reaching
    live = 0
    for box in ((-800.0, 800.0, -600.0, 600.0), (150.0, 350.0, -150.0, 50.0), (-60, -20, 30, 80)):
        f = kv._frame(grid, track, DESTROYER, 3.0, params)
        if turn_model == "emission" and box[0] > -800.0:  # the bound leaves lines out
            assert everything(f, 0, box).sum() < len(f.lines) - 1
        for lo, hi in kv._sheets(False):
            culled = kv._intervals(f, lo, hi, box)
            monkeypatch.setattr(kv, "_pairs_reaching", lambda f, first, b: np.ones(
                len(f.lines) - 1 - first, bool))  # fmt: skip
            whole = kv._intervals(kv._frame(grid, track, DESTROYER, 3.0, params), lo, hi, box)
            monkeypatch.setattr(kv, "_pairs_reaching", everything)
            assert culled.keys() == whole.keys()
            live += len(whole.get("nr", ()))
            for key in whole:
                np.testing.assert_array_equal(culled[key], whole[key])
    assert live > 1000
