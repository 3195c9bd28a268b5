"""Ship motions: the sea's modes, the closed-form RAOs and the response sum against outside numbers.

The ship of the long- and short-wave checks is the issue's 150 x 20 x 6 m box
at rest in head seas. Amplitudes are measured from the response's own time
series (its largest magnitude over three wave periods sampled 400 times each),
not read off the transfer function.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from shipwake_cli.physics.constants import G
from shipwake_cli.physics.motion import (
    HEAVE,
    PITCH,
    ROLL,
    SWAY,
    ClosedFormRao,
    ShipHydro,
    ShipResponse,
    attitude_matrix,
    attitude_quaternion,
    euler_from_matrix,
    hermite,
    imo_roll_period_s,
)
from shipwake_cli.physics.ocean import (
    OceanParams,
    OceanTile,
    SwellComponent,
    swell_modes,
    tile_modes,
    wavenumber_rad_m,
)
from shipwake_cli.physics.track import Track

BOX = ShipHydro(150.0, 20.0, 6.0, block_coefficient=0.6, gm_m=1.0, roll_damping=0.05)


def regular(ship: ShipHydro, wavelength_m: float, beta_deg: float, speed=0.0, depth=None):
    """Time series (n, 6) of a ship on heading 0 in one regular wave of unit amplitude."""
    k = 2 * math.pi / wavelength_m
    omega = math.sqrt(G * k * (math.tanh(k * depth) if depth else 1.0))
    modes = swell_modes([SwellComponent(1.0, 2 * math.pi / omega, beta_deg)], depth)
    response = ShipResponse(ClosedFormRao(ship), modes)
    omega_e = abs(omega - k * speed * math.cos(math.radians(beta_deg)))
    period = 2 * math.pi / omega_e
    times = np.arange(1200) * (3 * period / 1200)
    values = [response.at((speed * t, 0.0), 0.0, speed, t)[0] for t in times]
    return np.array(values), k


# -- the sea's modes ----------------------------------------------------------


@pytest.mark.parametrize("depth", [None, 15.0])
def test_mode_amplitudes_are_the_oceans_travelling_waves(depth):
    """sum_j Re[A_j exp(i (k.x - w t))] is the tile's own height at its pixels, anywhere."""
    params = OceanParams(tile_size_m=200.0, tile_cells=64, wind_speed_mps=9.0, depth_m=depth)
    tile = OceanTile(params)
    modes = tile_modes(tile)
    t = 37.25
    height = tile.fields(t).height_m
    scale = float(np.abs(height).max())
    for iy, ix in [(0, 0), (5, 17), (40, 63), (63, 2)]:
        x, y = ix * 200.0 / 64, iy * 200.0 / 64
        for shift in [(0.0, 0.0), (600.0, -200.0)]:  # the tile repeats: so do the modes
            got = modes.height_m(x + shift[0], y + shift[1], t)
            assert abs(got - float(height[iy, ix])) < 2e-6 * scale


def test_swell_is_the_tiles_own_wave_when_it_fits_the_tile():
    """A swell on the tile's lattice gives the tile's fields for that one mode:
    height, choppy displacement and its direction, foam (the same sign conventions)."""
    from shipwake_cli.grid import Grid
    from shipwake_cli.physics.ocean import mode_indices, ocean_on_grid, sea_on_grid

    size, n, mx, my = 256.0, 64, 3, -2
    k = 2 * math.pi / size * math.hypot(mx, my)
    period = 2 * math.pi / math.sqrt(G * k)
    direction = math.degrees(math.atan2(my, mx))
    amplitude, phase = 4.5, 40.0
    params = OceanParams(tile_size_m=size, tile_cells=n, choppiness=1.3)
    h0 = np.zeros((n, n), complex)
    ix, iy = mode_indices(n)
    h0[(ix == mx) & (iy == my)] = 0.5 * amplitude * np.exp(1j * math.radians(phase))
    tile = OceanTile.from_amplitudes(params, h0)
    flat = OceanTile(OceanParams(tile_size_m=size, tile_cells=n, choppiness=1.3, spectrum="none"))
    swell = swell_modes([SwellComponent(amplitude, period, direction, phase)])
    grid = Grid((0.0, size - size / n), (size / n, -size / n), (n, n))
    want = ocean_on_grid(tile, grid, 11.0)
    got = sea_on_grid(flat, swell, grid, 11.0)
    for name in ("height_m", "dx_m", "dy_m", "foam"):
        np.testing.assert_allclose(getattr(got, name), getattr(want, name), atol=2e-5)
    assert np.abs(got.dx_m).max() > 1.0 and got.foam.max() > 0.5


@pytest.mark.parametrize(
    ("period", "depth", "wavelength"),
    [(10.0, None, G * 100 / (2 * math.pi)), (60.0, 10.0, 60.0 * math.sqrt(G * 10.0))],
)
def test_swell_wavenumber_from_its_period(period, depth, wavelength):
    """Deep water lambda = g T^2 / (2 pi); a long wave in shallow water c -> sqrt(g d)."""
    k = wavenumber_rad_m(2 * math.pi / period, depth)
    assert 2 * math.pi / k == pytest.approx(wavelength, rel=0.005)
    if depth is not None:
        assert G * k * math.tanh(k * depth) == pytest.approx((2 * math.pi / period) ** 2, 1e-12)


# -- long and short waves ---------------------------------------------------------


@pytest.mark.parametrize("ratio", [14.0, 20.0, 40.0])
def test_long_head_waves_carry_the_ship_with_them(ratio):
    """lambda / L >= 14: heave / a within 1 % of 1 and pitch / (k a) within 1 % of 1."""
    series, k = regular(BOX, ratio * BOX.length_m, 180.0)
    assert np.abs(series[:, HEAVE]).max() == pytest.approx(1.0, abs=0.01)
    assert np.abs(series[:, PITCH]).max() / k == pytest.approx(1.0, abs=0.01)


def test_short_head_waves_barely_move_the_ship():
    series, _ = regular(BOX, 0.3 * BOX.length_m, 180.0)
    assert np.abs(series[:, HEAVE]).max() < 0.03


def test_long_waves_give_the_surface_its_height_slope_and_signs():
    """In a long oblique wave heave is the height at the ship, pitch (+ bow-down) minus the
    slope along the heading and roll (+ starboard-down) the slope across it, to port."""
    ship = ShipHydro(20.0, 5.0, 1.0, gm_m=0.5, roll_damping=0.05, roll_period_s=2.0)
    modes = swell_modes([SwellComponent(0.5, 16.0, 60.0, 30.0)])
    response = ShipResponse(ClosedFormRao(ship), modes)
    heading, d = math.radians(-25.0), 0.05
    fwd = np.array([math.cos(heading), math.sin(heading)])
    port = np.array([-fwd[1], fwd[0]])
    k_a = modes.k_rad_m[0] * 0.5
    for t in np.linspace(0.0, 16.0, 9):
        v, _ = response.at((3.0, -4.0), heading, 0.0, t)
        eta = modes.height_m(3.0, -4.0, t)
        along = (modes.height_m(*(np.array([3.0, -4.0]) + d * fwd), t) - eta) / d
        across = (modes.height_m(*(np.array([3.0, -4.0]) + d * port), t) - eta) / d
        assert v[HEAVE] == pytest.approx(eta, abs=0.02 * 0.5)
        assert v[PITCH] == pytest.approx(-along, abs=0.03 * k_a)
        assert v[ROLL] == pytest.approx(across, abs=0.03 * k_a)


# -- roll -------------------------------------------------------------------------


def test_imo_roll_period():
    """T = 2 C B / sqrt(GM), C = 0.373 + 0.023 B/d - 0.043 L/100 (worked by hand)."""
    c = 0.373 + 0.023 * 20.0 / 6.0 - 0.043 * 1.5
    assert imo_roll_period_s(150.0, 20.0, 6.0, 1.0) == pytest.approx(2 * c * 20.0, rel=1e-12)


def test_roll_resonance_in_beam_seas():
    """Roll peaks at the natural roll period, at k a / (2 zeta) within 5 % for a small ship."""
    zeta = 0.05
    ship = ShipHydro(16.0, 4.0, 0.5, gm_m=0.2, roll_damping=zeta)
    t_roll = ship.natural_roll_period_s
    periods = t_roll * np.linspace(0.8, 1.2, 41)
    peaks = []
    for period in periods:
        k = 2 * math.pi / (G * period**2 / (2 * math.pi))
        series, _ = regular(ship, 2 * math.pi / k, 90.0)
        peaks.append(np.abs(series[:, ROLL]).max() / (k / (2 * zeta)))
    best = int(np.argmax(peaks))
    assert periods[best] == pytest.approx(t_roll, rel=0.011)
    assert peaks[20] == pytest.approx(1.0, abs=0.05)


@pytest.mark.parametrize(("speed", "beta_deg"), [(10.0, 10.0), (10.0, 150.0), (0.5, 20.0)])
def test_roll_is_the_steady_state_of_its_oscillator_equation(speed, beta_deg):
    """phi'' + 2 zeta w phi' + w^2 phi = w^2 slope(t), slope the surface's across the moving
    ship (finite differences of the sea): integrated in time, its steady state is the
    response, also where the ship overtakes the wave (omega_e < 0: |omega_e| and the
    oscillator's conjugate phase). The ship is tiny, so the slope needs no averaging."""
    modes = swell_modes([SwellComponent(0.05, 2.0, beta_deg)])
    k, omega = modes.k_rad_m[0], modes.omega_rad_s[0]
    omega_e = omega - k * speed * math.cos(math.radians(beta_deg))
    w, zeta = 0.9 * abs(omega_e), 0.1
    ship = ShipHydro(0.2, 0.1, 0.01, gm_m=0.01, roll_damping=zeta, roll_period_s=2 * math.pi / w)
    response = ShipResponse(ClosedFormRao(ship), modes)

    def slope(t):
        d = 1e-4
        x = speed * t
        return (modes.height_m(x, d, t) - modes.height_m(x, -d, t)) / (2 * d)

    def rhs(t, y):
        return [y[1], w * w * (slope(t) - y[0]) - 2 * zeta * w * y[1]]

    t_end = 60.0 / zeta / w
    sol = solve_ivp(rhs, (0.0, t_end), [0.0, 0.0], max_step=0.02 * 2 * math.pi / w, rtol=1e-9)
    tail = sol.t > t_end - 4 * math.pi / w
    ours = np.array([response.at((speed * t, 0.0), 0.0, speed, t)[0][ROLL] for t in sol.t[tail]])
    assert (omega_e < 0) == (speed == 10.0 and beta_deg == 10.0)
    assert np.abs(ours - sol.y[0][tail]).max() < 0.01 * np.abs(ours).max()


# -- irregular sea ------------------------------------------------------------------


def irregular_sea(hours: float = 3.0, step_s: float = 2.0):
    """A 100 x 15 x 5 m ship at 5 m/s heading 30 deg in a 10 m/s Pierson-Moskowitz sea:
    times (n,), the motion series (n, 6), the predicted stds sqrt(sum |H A|^2 / 2) (6,), modes."""
    tile = OceanTile(OceanParams(tile_size_m=400.0, tile_cells=64, wind_speed_mps=10.0, seed=5))
    modes = tile_modes(tile)
    response = ShipResponse(ClosedFormRao(ShipHydro(100.0, 15.0, 5.0, gm_m=0.75)), modes)
    track = Track.straight((0.0, 0.0), 30.0, 5.0)
    predicted = np.sqrt(response.coefficients(float(track.heading_rad(0.0)), 5.0).variance())
    times = np.arange(0.0, hours * 3600.0, step_s)
    series = np.array([response.on_track(track, t)[0] for t in times])
    return times, series, predicted, modes


@pytest.mark.slow
def test_irregular_sea_heave_variance_is_the_spectral_prediction():
    """std of heave over three hours = sqrt(sum |H A|^2 / 2) within 3 % (moving ship, so
    no two modes meet it at the same frequency)."""
    _, series, predicted, modes = irregular_sea()
    amplitude = np.abs(modes.amplitude_m) ** 2 / 2
    assert predicted[HEAVE] ** 2 <= amplitude.sum()  # a ship heaves less than the sea
    assert series[:, HEAVE].std() == pytest.approx(predicted[HEAVE], rel=0.03)
    assert series[:, SWAY].std() == pytest.approx(predicted[SWAY], rel=0.03)


# -- attitude ----------------------------------------------------------------------


def test_attitude_conventions():
    """Pitch + puts the bow down, roll + the starboard side (-y) down; the quaternion and the
    Euler angles are the matrix's."""
    bow = attitude_matrix(0.0, 0.1, 0.0) @ [1.0, 0.0, 0.0]
    starboard = attitude_matrix(0.0, 0.0, 0.1) @ [0.0, -1.0, 0.0]
    assert bow[2] < 0 and starboard[2] < 0
    r = attitude_matrix(2.9, -0.3, 0.2)
    assert euler_from_matrix(r) == pytest.approx((2.9, -0.3, 0.2), abs=1e-12)
    w, x, y, z = attitude_quaternion(2.9, -0.3, 0.2)
    q = np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )
    np.testing.assert_allclose(q, r, atol=1e-14)


def test_hermite_is_exact_for_cubics():
    t = np.linspace(0.0, 1.0, 7)
    f, df = (lambda s: 2 * s**3 - s + 0.5), (lambda s: 6 * s**2 - 1)
    v, r = hermite(
        t / 0.5 - 1.0, 0.5, *(np.full((7, 1), x) for x in (f(0.5), f(1.0), df(0.5), df(1.0)))
    )
    s = 0.5 + (t / 0.5 - 1.0) * 0.5
    np.testing.assert_allclose(v[:, 0], f(s), atol=1e-12)
    np.testing.assert_allclose(r[:, 0], df(s), atol=1e-12)


def test_a_block_of_frame_times_is_the_response_at_each_time():
    # a ship at one velocity: the phases turned by products over 16 frame times give the
    # sum computed at each time on its own, to rounding
    from shipwake_cli.physics.motion import ResponseCoefficients, response, response_block

    rng = np.random.default_rng(4)
    m, velocity, start = 20000, np.array([6.0, -2.0]), np.array([40.0, -15.0])
    kx, ky = rng.uniform(-0.3, 0.3, m), rng.uniform(-0.3, 0.3, m)
    omega = np.sqrt(9.81 * np.hypot(kx, ky))
    coefficients = ResponseCoefficients(
        rng.standard_normal((6, m)), rng.standard_normal((6, m)), kx, ky, omega,
        omega - (kx * velocity[0] + ky * velocity[1]),
    )  # fmt: skip
    values, rates = response_block(coefficients, tuple(start), -3.5, 1 / 24, 16)
    for k in range(16):
        t = -3.5 + k / 24
        want, want_rates = response(coefficients, tuple(start + velocity * (k / 24)), t)
        np.testing.assert_allclose(values[k], want, rtol=0, atol=1e-11 * np.abs(want).max())
        scale = np.abs(want_rates).max()
        np.testing.assert_allclose(rates[k], want_rates, rtol=0, atol=1e-11 * scale)
