"""The linear wake's lattice cell and its resampling onto the output grid.

Each ship's waves are computed on a lattice whose cell the footprint's waves
need (a whole multiple of the output cell) and sampled at the output pixels by
Fourier interpolation. Expected values: the footprint's own transform at the
lattice's Nyquist wavenumber, the zero-padded inverse FFT (the textbook form of
band-limited interpolation), and the wake computed directly on a lattice with
the output grid's cells.
"""

import numpy as np
import pytest
import scipy.fft

from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import G
from shipwake_cli.physics.linear import (
    Lattice,
    LinearParams,
    LinearWake,
    PressureShip,
    linear_wake_frames,
    plan_linear_wake,
    pressure_transform,
    sample_field,
)
from shipwake_cli.physics.linear import domain as dom
from shipwake_cli.physics.track import Track


def _gaussian(track: Track, b: float = 10.0) -> PressureShip:
    return PressureShip.from_draught(track, b, b, 0.1, shape="gaussian")


def test_sample_field_is_the_zero_padded_inverse_fft():
    """At every output pixel, refine = 3, rows and columns crossing the period's edge."""
    rng = np.random.default_rng(1)
    ny, nx, m = 48, 64, 3
    lattice = Lattice((ny, nx), (3.0, -3.0), 0.1)
    spectrum = scipy.fft.rfft2(rng.standard_normal((ny, nx))) * lattice.cell_area_m2
    spectrum[ny // 2, :] = 0.0  # the Nyquist modes are never forced
    spectrum[:, -1] = 0.0
    spectrum = spectrum.astype(np.complex64)
    padded = np.zeros((m * ny, m * nx // 2 + 1), complex)
    padded[: ny // 2, : nx // 2] = spectrum[: ny // 2, : nx // 2]
    padded[-ny // 2 :, : nx // 2] = spectrum[ny // 2 :, : nx // 2]
    fine = scipy.fft.irfft2(padded, s=(m * ny, m * nx)) * m * m / lattice.cell_area_m2
    rows, cols = np.arange(-7, m * ny - 12), np.arange(5, 5 + m * nx)
    got = sample_field(lattice, spectrum, m, rows, cols)
    expected = fine[np.ix_(rows % (m * ny), cols % (m * nx))]
    assert got.dtype == np.float32
    np.testing.assert_allclose(got, expected, atol=1e-6 * np.abs(expected).max())
    same = sample_field(lattice, spectrum, 1, np.arange(ny), np.arange(nx))
    np.testing.assert_allclose(same, fine[::m, ::m], atol=1e-6 * np.abs(expected).max())


def test_lattice_cell_follows_the_footprint_not_the_output_cell():
    """A 10 m Gaussian needs pi/k_res = 1.90 m cells; a paraboloid has the output cell."""
    track = Track.straight((0.0, 0.0), 0.0, 14.86)
    params = LinearParams()
    for cell, refine in ((0.25, 7), (0.5, 3), (0.9, 2), (1.0, 1), (4.0, 1)):
        grid = Grid.from_domain((0.0, 0.0), (400.0, 200.0), cell)
        (plan,) = plan_linear_wake(grid, [_gaussian(track)], params)
        assert plan.refine == refine, cell
        assert plan.cell_m == pytest.approx((refine * cell, -refine * cell))
        # the transform at the lattice's Nyquist wavenumber, along its most forced
        # direction, is below the tolerance of its peak, unless the output cell limits it
        k_nyquist = np.pi / (refine * cell)
        ratio = pressure_transform(np.array([k_nyquist]), np.zeros(1), 0.0, 10, 10, "gaussian", 1)
        ratio /= pressure_transform(np.zeros(1), np.zeros(1), 0.0, 10, 10, "gaussian", 1)
        if refine > 1:
            assert ratio[0, 0] <= params.resolve_tolerance
    grid = Grid.from_domain((0.0, 0.0), (400.0, 200.0), 0.1)
    paraboloid = PressureShip.from_draught(track, 10.0, 10.0, 0.1)
    roomy = LinearParams(max_fft_cells=65536)  # planning allocates nothing
    assert plan_linear_wake(grid, [paraboloid], roomy)[0].refine == 1


def _resampled_error(ship, grid, params, t_s, refine):
    """(max |resampled - wake on the output cell's lattice| / peak, peak) at time t.

    Asserts the lattice has ``refine`` output cells (and the reference one).
    """
    direct_params = LinearParams(**{**params.__dict__, "lattice_cell_m": grid.cell_size_m})
    assert plan_linear_wake(grid, [ship], direct_params)[0].refine == 1
    assert plan_linear_wake(grid, [ship], params)[0].refine == refine
    resampled = LinearWake(grid, [ship], params).advance_to(t_s)
    direct = LinearWake(grid, [ship], direct_params).advance_to(t_s)
    peak = float(np.abs(direct).max())
    return float(np.abs(resampled - direct).max()) / peak, peak


def test_resampled_wake_equals_the_wake_on_the_output_cell_lattice():
    """Darmon's body at Fr 1.5 on 0.5 m cells: its 1.5 m lattice resampled, within 1e-3 of peak.

    The difference is the footprint's transform beyond the coarse lattice's
    Nyquist wavenumber (below 1e-3 of its peak) and the wrapped waves of two
    different periods (below ``wrap_tolerance``, 1e-2 here); measured 5e-6.
    """
    speed = 1.5 * np.sqrt(G * 10.0)
    ship = _gaussian(Track.straight((0.0, 0.0), 0.0, speed))
    grid = Grid.from_domain((-100.0, 0.0), (260.0, 120.0), 0.5)
    params = LinearParams(damping_per_s=0.1, wrap_tolerance=1e-2)
    error, peak = _resampled_error(ship, grid, params, 0.0, refine=3)
    assert peak > 0.01
    assert error < 1e-3


def test_turning_gaussian_on_a_coarse_lattice_and_its_chunks():
    """A 3 m Gaussian turning 90 deg at 5.2 m/s on 0.25 m cells (lattice 0.5 m).

    Resampled = the output-cell lattice within 1e-3 of the peak (measured
    1.7e-4); frames run alone = the full run's (bitwise within the memory time).
    """
    times = np.array([0.0, 10.0, 20.0, 30.0])
    angle = np.linspace(0.0, 0.5 * np.pi, times.size)
    points = np.stack([100 * np.sin(angle), 100 * (1 - np.cos(angle))], axis=1)
    ship = _gaussian(Track.from_waypoints(times, points), b=3.0)
    grid = Grid.from_domain((60.0, 40.0), (140.0, 140.0), 0.25)
    params = LinearParams(damping_per_s=0.2, wrap_tolerance=1e-2)
    error, peak = _resampled_error(ship, grid, params, 25.0, refine=2)
    assert peak > 0.05
    assert error < 1e-3
    frame_times = np.arange(5.0, 30.0, 5.0)
    full = list(linear_wake_frames(grid, [ship], params, frame_times))
    alone = list(linear_wake_frames(grid, [ship], params, frame_times[3:]))
    for a, b in zip(alone, full[3:], strict=True):
        np.testing.assert_array_equal(a, b)


def test_a_lattice_over_the_limit_says_how_large_it_would_be():
    grid = Grid.from_domain((0.0, 0.0), (400.0, 200.0), 0.5)
    ship = PressureShip.from_draught(Track.straight((0.0, 0.0), 0.0, 14.86), 10.0, 10.0, 0.1)
    assert plan_linear_wake(grid, [ship], LinearParams()) is not None  # no cap by default
    with pytest.raises(dom.LatticeTooLarge) as info:
        plan_linear_wake(grid, [ship], LinearParams(max_fft_cells=8192))
    assert (info.value.cells, info.value.axis, info.value.max_cells) == (12500, "x", 8192)
    assert info.value.extent_m == pytest.approx(6180.0, abs=1.0)
