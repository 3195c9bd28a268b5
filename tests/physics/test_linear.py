"""The linear (pressure-patch) wave model against analytic and published results.

Expected values come from outside the model: method.md's closed forms (static
depression, moving line pressure, transverse wavelength 2 pi U^2/g, Kelvin's
asin(1/3)), Havelock's finite-depth wedge (computed from the dispersion
relation alone, ``finite_depth_wedge_deg``), and for the Gaussian body of
Darmon, Benzaquen and Raphael (2014) the far-field wave integral evaluated by
residues and quadrature over wave directions (``deep_wave_height_m``; no FFT, no
time stepping) and its stationary-phase limit derived in docs/validation/linear.md.
"""

import numpy as np
import pytest
import scipy.fft
import scipy.spatial

from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import KELVIN_HALF_ANGLE_DEG, G
from shipwake_cli.physics.linear import (
    Lattice,
    LinearParams,
    LinearWake,
    PressureShip,
    deep_wave_height_m,
    exact_step,
    finite_depth_wedge_deg,
    footprint_pa,
    line_wake_m,
    linear_wake_frames,
    memory_time_s,
    pressure_transform,
    resolve_damping_per_s,
    steady_modes,
    surface_modes,
)
from shipwake_cli.physics.track import Track
from shipwake_cli.validation import wake_metrics as wm

RHO_WORKED = 1000.0  # method.md's worked numbers use 1000 kg/m^3


def straight_wake(grid, ship, params):
    """The wake of a ship on a straight track at t = 0 (ship at the track's start)."""
    return LinearWake(grid, [ship], params).advance_to(0.0)


# -- footprints ------------------------------------------------------------------


@pytest.mark.parametrize("shape", ["paraboloid", "gaussian"])
def test_pressure_transform_matches_a_brute_force_fourier_sum(shape):
    """The analytic transform equals the Riemann sum of the footprint on a fine grid."""
    length, beam, heading, p0 = 40.0, 12.0, np.deg2rad(30.0), 500.0
    cell = 0.1
    x = (np.arange(1200) - 600) * cell
    xx, yy = np.meshgrid(x, x)
    c, s = np.cos(heading), np.sin(heading)
    p = footprint_pa(c * xx + s * yy, -s * xx + c * yy, length, beam, shape, p0)
    kx = np.array([0.0, 0.05, 0.1, 0.2, -0.15])
    ky = np.array([0.0, 0.07, -0.12, 0.3])
    phase_x = np.exp(-1j * kx[None, :] * x[:, None])  # (n, nkx)
    phase_y = np.exp(-1j * ky[:, None] * x[None, :])  # (nky, n)
    brute = phase_y @ p @ phase_x * cell**2
    analytic = pressure_transform(kx, ky, heading, length, beam, shape, p0)
    scale = np.abs(brute).max()
    np.testing.assert_allclose(analytic, brute.real, atol=2e-4 * scale)
    assert np.abs(brute.imag).max() < 1e-6 * scale


# -- the static case and the moving 2-D line (method.md) --------------------------


def test_pressure_held_on_from_rest_settles_to_the_hydrostatic_depression():
    """p0 = 1000 Pa switched on over still water settles to -p0/(rho g) = -0.10194 m."""
    lat = Lattice((512, 512), (4.0, -4.0), damping_per_s=0.2)
    pq = pressure_transform(lat.kx_m, lat.ky_m, 0.0, 40.0, 40.0, "gaussian", 1000.0)
    q = (pq * lat.forcing_mask * (-1.0 / (RHO_WORKED * G))).astype(np.complex64)
    c = np.zeros(lat.spectrum_shape, np.complex64)
    d = c.copy()
    for _ in range(100):  # 100 s = 20 damping times, exact steps of 1 s
        c, d = exact_step(lat, c, d, q, np.zeros(2), 1.0)
    zeta = scipy.fft.irfft2(surface_modes(c, d), s=lat.shape) / lat.cell_area_m2
    # the k = 0 mode is held at zero: the displaced volume raises the whole field by
    # V / (domain area) = 52 m^3 / 4.2 km^2 = 1.2e-5 m here, inside the tolerance
    assert zeta[0, 0] == pytest.approx(-0.10194, abs=3e-5)


def test_ship_at_rest_shows_its_depression_only_when_asked():
    grid = Grid.from_domain((0.0, 0.0), (400.0, 400.0), 2.0)
    track = Track.from_waypoints([0.0, 10.0], [[1.0, 1.0], [1.0, 1.0]])  # on a pixel centre
    ship = PressureShip(track=track, length_m=60.0, beam_m=60.0, p0_pa=1000.0, shape="gaussian")
    kept = LinearParams(rho_kg_m3=RHO_WORKED, include_static_depression=True)
    height = LinearWake(grid, [ship], kept).advance_to(5.0)
    row, col = np.unravel_index(np.argmin(height), height.shape)
    assert (grid.x_m()[col], grid.y_m()[row]) == pytest.approx((1.0, 1.0))
    assert height.min() == pytest.approx(-0.10194, abs=2e-4)
    hidden = LinearWake(grid, [ship], LinearParams(rho_kg_m3=RHO_WORKED)).advance_to(5.0)
    assert np.abs(hidden).max() < 1e-6


def _line_case(h_s, from_rest):
    """A 2-D line pressure p0 exp(-x^2/(2 s^2)) moving at U on a one-row lattice."""
    speed, sigma, p0, eps, cell = 5.0, 2.0, 1000.0, 0.02, 0.5
    lat = Lattice((1, 8192), (cell, 1.0), eps)
    p_hat = p0 * sigma * np.sqrt(2 * np.pi) * np.exp(-0.5 * (lat.kx_m * sigma) ** 2)
    pq = (-p_hat / (RHO_WORKED * G) * lat.forcing_mask[0]).astype(np.float32)[None, :]
    velocity = np.array([speed, 0.0])
    x_start, duration = -1000.0, 400.0
    if from_rest:
        c = np.zeros(lat.spectrum_shape, np.complex64)
        d = c.copy()
    else:
        c, d = steady_modes(lat, (pq * lat.phase((x_start, 0.0), (0.0, 0.0))), velocity)
    for j in range(round(duration / h_s)):
        x1 = x_start + speed * h_s * (j + 1)
        c, d = exact_step(lat, c, d, pq * lat.phase((x1, 0.0), (0.0, 0.0)), velocity, h_s)
    x_end = x_start + speed * duration
    static = pq * lat.phase((x_end, 0.0), (0.0, 0.0))
    wave = scipy.fft.irfft((surface_modes(c, d) - static)[0], n=lat.shape[1]) / cell
    x = np.arange(lat.shape[1]) * cell
    x = np.where(x > 0.5 * x.size * cell, x - x.size * cell, x) - x_end
    expected = line_wake_m(x, speed, sigma, p0, RHO_WORKED, eps)
    return x, wave, expected, 2 * np.pi * speed**2 / G


def test_moving_line_pressure_leaves_the_analytic_wave_behind_and_nothing_ahead():
    """zeta = A e^{-2 eps |x|/U} sin(k0 x) behind, A = 2 k0 P^(k0)/(rho g); ~0 ahead."""
    x, wave, expected, wavelength = _line_case(h_s=1.0, from_rest=True)
    amplitude = np.abs(expected).max()
    # behind: past the near field, and ahead of the start-up transient (which
    # trails the ship by half the distance it has run)
    behind = (x < -3 * wavelength) & (x > -1000.0 + 10 * wavelength)
    assert np.abs(wave - expected)[behind].max() < 0.005 * amplitude
    ahead = (x > 3 * wavelength) & (x < 1000.0)
    assert np.abs(wave[ahead]).max() < 0.002 * amplitude


def test_exact_step_is_exact_on_a_straight_run_whatever_the_step():
    """From the analytic steady state, steps of 0.25 s and 8 s (|k U| h up to 250) agree."""
    _, fine, expected, wavelength = _line_case(h_s=0.25, from_rest=False)
    x, coarse, _, _ = _line_case(h_s=8.0, from_rest=False)
    amplitude = np.abs(expected).max()
    assert np.abs(fine - coarse).max() < 1e-4 * amplitude
    behind = (x < -3 * wavelength) & (x > -1500.0)
    assert np.abs(coarse - expected)[behind].max() < 0.005 * amplitude


# -- deep water, low Froude number ---------------------------------------------------


@pytest.fixture(scope="module")
def low_froude_wake():
    """A hull-like paraboloid, L = 40 m, B = 6.7 m, at U = 5 m/s (Fr_L = 0.25)."""
    speed = 5.0
    wavelength = 2 * np.pi * speed**2 / G
    grid = Grid.from_domain((-10 * wavelength, 0.0), (28 * wavelength, 18 * wavelength), 1.0)
    ship = PressureShip.from_draught(Track.straight((0.0, 0.0), 0.0, speed), 40.0, 6.7, 1.0)
    params = LinearParams(damping_per_s=0.03, wrap_tolerance=1e-2)
    return grid, straight_wake(grid, ship, params), wavelength


def test_transverse_wavelength_is_2_pi_u2_over_g(low_froude_wake):
    """Along the track 3 to 12 wavelengths behind: 2 pi U^2/g = 16.01 m, +-2%."""
    grid, height, wavelength = low_froude_wake
    measured = wm.centreline_wavelength_m(
        grid, height, np.zeros(2), 0.0, (3 * wavelength, 12 * wavelength)
    )
    assert measured == pytest.approx(wavelength, rel=0.02)


def test_outer_wedge_is_the_kelvin_angle_far_from_the_ship(low_froude_wake):
    """The outer edge of the pattern 6 to 22 wavelengths behind: 19.47 deg +- 1 deg."""
    grid, height, wavelength = low_froude_wake
    xs, ys = wm.ship_frame_m(grid, np.zeros(2), 0.0)
    stations = np.arange(6.0, 22.5, 1.0) * wavelength
    angle, _ = wm.outer_wedge_deg(xs, ys, height, stations, wavelength, grid.cell_size_m)
    assert angle == pytest.approx(KELVIN_HALF_ANGLE_DEG, abs=1.0)


def test_nothing_ahead_of_the_bow(low_froude_wake):
    grid, height, wavelength = low_froude_wake
    xs, _ = wm.ship_frame_m(grid, np.zeros(2), 0.0)
    ahead = xs > 20.0 + wavelength  # one wavelength beyond the bow
    assert np.abs(height[ahead]).max() < 0.01 * np.abs(height).max()


# -- Darmon, Benzaquen and Raphael (2014): angle of maximum amplitude ---------------

DARMON_STATIONARY_PHASE_DEG = {0.5: KELVIN_HALF_ANGLE_DEG, 1.5: 8.60, 2.0: 6.44}
"""Far-field angle of maximum amplitude (stationary phase, docs/validation/linear.md):
the divergent branch's amplitude peaks at 8.60 deg (Fr = 1.5) and 6.44 deg (Fr = 2),
12.86 deg / Fr asymptotically; at Fr = 0.5 the cusp (19.47 deg) is largest."""


def _max_amplitude_angles(froude, window_b, cells_per_b, eps):
    """(model, reference) angle of maximum amplitude over r in window_b (units of b)."""
    b = 1.0
    speed = froude * np.sqrt(G * b)
    r1, r2 = window_b[0] * b, window_b[1] * b
    grid = Grid.from_domain((-0.55 * r2, 0.25 * r2), (1.2 * r2, 0.55 * r2), b / cells_per_b)
    ship = PressureShip(
        track=Track.straight((0.0, 0.0), 0.0, speed),
        length_m=b,
        beam_m=b,
        p0_pa=100.0,
        shape="gaussian",
    )
    params = LinearParams(damping_per_s=eps, rho_kg_m3=RHO_WORKED, wrap_tolerance=1e-2)
    height = straight_wake(grid, ship, params)
    xs, ys, sel = wm.port_sector_m(grid, np.zeros(2), 0.0, (r1, r2), 25.0)
    ref = deep_wave_height_m(
        xs[sel], ys[sel], speed, b, b, "gaussian", 100.0, RHO_WORKED, eps, n_nodes=4001
    )
    angles = [
        wm.peak_angle_deg(*wm.angular_amplitude(xs[sel], ys[sel], field, (r1, r2)))
        for field in (height[sel], ref)
    ]
    return angles[0], angles[1]


@pytest.mark.parametrize("froude", [0.5, 1.5, 2.0])
def test_angle_of_maximum_amplitude_for_a_gaussian_body(froude):
    """alpha_max(Fr) of p0 exp(-pi^2 r^2/b^2), 20 b to 40 b behind: Kelvin, then ~1/Fr.

    Expected: the far-field wave integral at the same pixels (residues and
    quadrature, no FFT, no time stepping), within 0.3 deg; it in turn lies within
    1 deg of the stationary-phase angle (Fr = 1.5, 2), or, at Fr = 0.5, within
    1.5 deg inside the cusp (the caustic's Airy peak sits inside 19.47 deg at
    these distances). Near Fr = 1 the answer depends on distance: not asserted.
    """
    model, reference = _max_amplitude_angles(froude, (20.0, 40.0), 6, eps=0.1)
    assert model == pytest.approx(reference, abs=0.3)
    expected = DARMON_STATIONARY_PHASE_DEG[froude]
    if froude < 1.0:
        assert expected - 1.5 < reference < expected
    else:
        assert reference == pytest.approx(expected, abs=1.0)


@pytest.mark.slow
@pytest.mark.parametrize("froude", [1.5, 2.0])
def test_angle_of_maximum_amplitude_far_window(froude):
    """40 b to 80 b behind, less damping: closer to the stationary-phase angle (0.5 deg)."""
    model, reference = _max_amplitude_angles(froude, (40.0, 80.0), 5, eps=0.05)
    assert model == pytest.approx(reference, abs=0.3)
    assert reference == pytest.approx(DARMON_STATIONARY_PHASE_DEG[froude], abs=0.5)


# -- finite depth ---------------------------------------------------------------------


def _shallow_wedge(depth_froude):
    speed, length = 5.0, 24.0
    wavelength = 2 * np.pi * speed**2 / G
    theory = finite_depth_wedge_deg(depth_froude)
    d1, d2 = 12 * wavelength, 24 * wavelength
    width = 2 * d2 * np.tan(np.radians(min(theory + 8.0, 80.0))) + 20.0
    grid = Grid.from_domain((-(d2 + 2 * wavelength) / 2, 0.0), (d2 + 4 * wavelength, width), 1.0)
    position = np.array([grid.x_m()[-1] - wavelength, 0.0])
    ship = PressureShip.from_draught(
        Track.straight(tuple(position), 0.0, speed), length, length / 6, 1.0
    )
    depth = speed**2 / (G * depth_froude**2)
    params = LinearParams(damping_per_s=0.01, wrap_tolerance=1e-2, depth_m=depth)
    height = LinearWake(grid, [ship], params).advance_to(0.0)
    xs, ys = wm.ship_frame_m(grid, position, 0.0)
    stations = np.linspace(d1, d2, 12)
    angle, _ = wm.outer_wedge_deg(xs, ys, height, stations, wavelength, grid.cell_size_m)
    return angle, theory


def test_shallow_water_wedge_widens_toward_critical_depth_froude_number():
    """F_h = 0.6, 0.8, 0.9: wider and wider, each within 2 deg of Havelock's wedge."""
    measured, theory = zip(*[_shallow_wedge(f) for f in (0.6, 0.8, 0.9)], strict=True)
    assert measured[0] < measured[1] < measured[2]
    assert measured[2] > KELVIN_HALF_ANGLE_DEG + 10.0
    np.testing.assert_allclose(measured, theory, atol=2.0)


@pytest.mark.parametrize("depth_froude", [1.2, 1.5, 2.0])
def test_supercritical_wedge_is_the_mach_angle(depth_froude):
    """F_h > 1: the wedge is asin(sqrt(g h)/U) (no transverse waves), +-1.5 deg."""
    angle, _ = _shallow_wedge(depth_froude)
    assert angle == pytest.approx(np.degrees(np.arcsin(1.0 / depth_froude)), abs=1.5)


# -- time stepping: chunks, curved tracks, speed changes, several ships ---------------


def _turning_ship():
    times = np.array([0.0, 60.0, 120.0, 180.0, 240.0, 300.0])
    angle = np.linspace(0.0, 2 * np.pi, times.size)
    points = np.stack([200 * np.cos(angle) - 100 + 0.6 * times, 200 * np.sin(angle)], axis=1)
    return PressureShip.from_draught(Track.from_waypoints(times, points), 30.0, 5.0, 2.0)


def test_frames_run_alone_match_a_full_run():
    """Chunks started cold equal a full run's frames to 1e-4 of the peak wake height."""
    grid = Grid.from_domain((0.0, 0.0), (600.0, 600.0), 3.0)
    ship = _turning_ship()
    params = LinearParams(damping_per_s=0.1)  # memory time 115 s < the 300 s track
    times = np.arange(0.0, 260.0, 10.0)
    full = list(linear_wake_frames(grid, [ship], params, times))
    peak = max(np.abs(f).max() for f in full)
    for first in (3, 16, 21):  # inside the memory time of the first waypoint, and beyond
        chunk = list(linear_wake_frames(grid, [ship], params, times[first : first + 3]))
        for alone, reference in zip(chunk, full[first : first + 3], strict=True):
            assert np.abs(alone - reference).max() < 1e-4 * peak
    wake = LinearWake(grid, [ship], params)  # the pre-roll is bounded by T_mem / h + 1 steps
    assert wake.preroll_steps(times[21]) <= np.ceil(wake.memory_time_s / wake.time_steps_s[0]) + 1


def test_straight_track_frames_are_exact_at_any_time():
    grid = Grid.from_domain((0.0, 0.0), (400.0, 300.0), 2.0)
    ship = PressureShip.from_draught(Track.straight((-100.0, 0.0), 10.0, 6.0), 30.0, 5.0, 2.0)
    full = list(linear_wake_frames(grid, [ship], None, [0.0, 10.0, 20.0]))
    alone = next(linear_wake_frames(grid, [ship], None, [20.0]))
    np.testing.assert_array_equal(alone, full[2])


def test_curved_track_wake_follows_the_path_and_nothing_is_ahead():
    """After a 90 deg turn the wave energy lies along the path sailed, not straight astern."""
    grid = Grid.from_domain((0.0, 0.0), (700.0, 700.0), 2.5)
    track = Track.from_waypoints([0.0, 50.0, 100.0], [[-300.0, -250.0], [0.0, -250.0], [0.0, 50.0]])
    ship = PressureShip.from_draught(track, 30.0, 5.0, 2.0)
    params = LinearParams(damping_per_s=0.03, wrap_tolerance=1e-2)
    height = LinearWake(grid, [ship], params).advance_to(100.0)
    position, heading = track.position_m(100.0), float(track.heading_rad(100.0))
    xs, _ = wm.ship_frame_m(grid, position, heading)
    assert np.abs(height[xs > 60.0]).max() < 0.02 * np.abs(height).max()  # 45 m past the bow
    xw, yw = grid.mesh_m()

    def distance_to(points):
        return (
            scipy.spatial.cKDTree(points)
            .query(np.stack([xw.ravel(), yw.ravel()], 1))[0]
            .reshape(xw.shape)
        )

    to_path = distance_to(track.position_m(np.linspace(-100.0, 100.0, 401)))
    astern = position - np.outer(np.linspace(0.0, 800.0, 401), [np.cos(heading), np.sin(heading)])
    to_astern = distance_to(astern)
    energy = height.astype(np.float64) ** 2
    waves = np.hypot(xw - position[0], yw - position[1]) > 60.0  # away from the hull
    total = energy[waves].sum()
    assert energy[waves & (to_path < 60.0)].sum() > 0.85 * total
    assert energy[waves & (to_astern < 60.0) & (to_path >= 60.0)].sum() < 0.05 * total


def test_speed_change_shortens_the_waves_left_at_the_lower_speed():
    """Accelerating 4 -> 6 m/s: waves near the ship have 2 pi U^2/g of the new speed."""
    grid = Grid.from_domain((0.0, 0.0), (900.0, 300.0), 2.0)
    times = np.array([0.0, 100.0, 160.0])
    points = np.array([[-600.0, 0.0], [-100.0, 0.0], [260.0, 0.0]])  # 5 m/s mean, then 6 m/s
    track = Track.from_waypoints(times, points)
    ship = PressureShip.from_draught(track, 30.0, 5.0, 2.0)
    params = LinearParams(damping_per_s=0.02, wrap_tolerance=1e-2)
    height = LinearWake(grid, [ship], params).advance_to(150.0)
    position, speed = track.position_m(150.0), float(track.speed_mps(150.0))
    wavelength = 2 * np.pi * speed**2 / G
    near = wm.centreline_wavelength_m(grid, height, position, 0.0, (30.0, 30.0 + 4 * wavelength))
    assert near == pytest.approx(wavelength, rel=0.04)
    far = wm.centreline_wavelength_m(grid, height, position, 0.0, (330.0, 330.0 + 4 * wavelength))
    assert far < 0.9 * near
    xs, _ = wm.ship_frame_m(grid, position, 0.0)
    assert np.abs(height[xs > 50.0]).max() < 0.02 * np.abs(height).max()


def test_several_ships_add():
    grid = Grid.from_domain((0.0, 0.0), (500.0, 400.0), 2.0)
    a = PressureShip.from_draught(Track.straight((100.0, -60.0), 0.0, 6.0), 30.0, 5.0, 2.0)
    b = _turning_ship()
    params = LinearParams(damping_per_s=0.1)
    both = LinearWake(grid, [a, b], params).advance_to(30.0)
    alone_a = LinearWake(grid, [a], params).advance_to(30.0)
    alone_b = LinearWake(grid, [b], params).advance_to(30.0)
    each = alone_a + alone_b
    np.testing.assert_allclose(both, each, atol=1e-6 * np.abs(both).max())


def test_padding_keeps_wrapped_waves_below_the_tolerance():
    """A domain padded by a further 500 m changes the wake by less than the wrap tolerance."""
    grid = Grid.from_domain((0.0, 0.0), (500.0, 300.0), 2.0)
    ship = PressureShip.from_draught(Track.straight((200.0, 0.0), 0.0, 6.0), 30.0, 5.0, 2.0)
    base = LinearParams(damping_per_s=0.05)
    padded = LinearParams(damping_per_s=0.05, extra_padding_m=250.0)
    h0 = straight_wake(grid, ship, base)
    h1 = straight_wake(grid, ship, padded)
    assert np.abs(h1 - h0).max() < base.wrap_tolerance * np.abs(h1).max()


# -- parameters ------------------------------------------------------------------------


def test_parameters_and_defaults():
    track = Track.straight((0.0, 0.0), 0.0, 8.0)
    ship = PressureShip.from_draught(track, 100.0, 15.0, 5.0)
    assert ship.p0_pa == pytest.approx(1025.0 * G * 5.0)
    assert ship.shape == "paraboloid"
    params = LinearParams()
    eps = resolve_damping_per_s([ship], params)
    # transverse waves decay by 1/e over 3 wavelengths: 2 eps (3 lambda) / U = 1
    assert 2 * eps * 3 * (2 * np.pi * 8.0**2 / G) / 8.0 == pytest.approx(1.0)
    assert memory_time_s(eps, 1e-5) == pytest.approx(np.log(1e5) / eps)
    with pytest.raises(ValueError):
        PressureShip(track=track, length_m=10.0, beam_m=2.0, p0_pa=1.0, shape="box")
    grid = Grid.from_domain((0.0, 0.0), (200.0, 200.0), 2.0)
    wake = LinearWake(grid, [ship])
    wake.advance_to(1.0)
    with pytest.raises(ValueError):
        wake.advance_to(0.5)


def test_same_inputs_same_bytes():
    grid = Grid.from_domain((0.0, 0.0), (300.0, 300.0), 3.0)
    ship = _turning_ship()
    params = LinearParams(damping_per_s=0.1)
    a = list(linear_wake_frames(grid, [ship], params, [20.0, 20.5]))
    b = list(linear_wake_frames(grid, [ship], params, [20.0, 20.5]))
    for x, y in zip(a, b, strict=True):
        assert x.dtype == np.float32 and x.shape == grid.shape
        np.testing.assert_array_equal(x, y)
