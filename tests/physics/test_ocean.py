"""The FFT ocean against independent expectations (method.md, linear wave theory)."""

import numpy as np
import pytest
import scipy.fft
from scipy.integrate import quad

from shipwake_cli.grid import Grid
from shipwake_cli.physics.ocean import (
    OceanParams,
    OceanTile,
    foam_from_j_minus,
    grid_nodes,
    mode_indices,
    ocean_on_grid,
    surface_normals,
)
from shipwake_cli.physics.ocean import spectra as spectra
from shipwake_cli.physics.ocean.modehash import mode_gaussians
from shipwake_cli.physics.ocean.tile import band_mask, directional_density

G = 9.81
BETA = 0.74


def _pm_peak_wavelength(u10: float) -> float:
    """method.md: w_p = 0.877 g / U19.5; deep water k_p = w_p^2 / g."""
    wp = 0.877 * G / (1.026 * u10)
    return 2 * np.pi * G / wp**2


def _pm_band_variance(u10: float, k1: float, k2: float) -> float:
    """method.md: m0 = (Hs / 4)^2, Hs = 0.2092 U19.5^2 / g, times the band's share."""
    u = 1.026 * u10
    m0 = (0.2092 * u**2 / G / 4) ** 2
    share = np.exp(-BETA / (k2 * u**2 / G) ** 2) - np.exp(-BETA / (k1 * u**2 / G) ** 2)
    return m0 * share


def _nyquist_ring(params: OceanParams) -> tuple[float, float]:
    """The band a tile resolves by default: 0 < |k| < pi N / L."""
    return 1e-9, np.pi * params.tile_cells / params.tile_size_m


def _pm_params(u10: float, seed: int = 0) -> OceanParams:
    # 24 peak wavelengths, 256 cells (k_max = 5.3 k_p): the 8-seed mean of Hs
    # has a relative spread of 0.41 % here (1900 independent mode pairs), so
    # the 2 % tolerance is about 5 standard deviations
    return OceanParams(
        spectrum="pierson-moskowitz",
        wind_speed_mps=u10,
        wind_direction_deg=25.0,
        tile_size_m=24 * _pm_peak_wavelength(u10),
        tile_cells=256,
        choppiness=0.0,
        seed=seed,
    )


def _single_component(params: OceanParams, mx: int, my: int, amplitude: float) -> OceanTile:
    """One wave ``a cos(k . x - w t)``, k = 2 pi (mx, my) / L: h0(k) = a / 2, h0(-k) = 0."""
    n = params.tile_cells
    h0 = np.zeros((n, n), dtype=complex)
    h0[my % n, mx % n] = amplitude / 2
    return OceanTile.from_amplitudes(params, h0)


@pytest.mark.parametrize("u10", [10.0, 20.0])
def test_pm_mode_variances_sum_to_the_band_integral(u10):
    params = _pm_params(u10)
    expected = _pm_band_variance(u10, *_nyquist_ring(params))
    assert OceanTile(params).variance_m2 == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize("u10", [10.0, 20.0])
def test_pm_significant_wave_height_over_eight_seeds(u10):
    params = _pm_params(u10)
    expected_hs = 4 * np.sqrt(_pm_band_variance(u10, *_nyquist_ring(params)))
    hs = [4 * OceanTile(_pm_params(u10, seed)).fields(0.0).height_m.std() for seed in range(8)]
    assert np.mean(hs) == pytest.approx(expected_hs, rel=0.02)
    # the band holds most of the full-band PM sea: 0.2092 U19.5^2 / g
    assert expected_hs > 0.97 * 0.2092 * (1.026 * u10) ** 2 / G


@pytest.mark.parametrize(
    ("spectrum", "depth"), [("jonswap", None), ("tma", 12.0), ("pierson-moskowitz", 8.0)]
)
def test_frequency_spectra_mode_variances_sum_to_the_band_integral(spectrum, depth):
    u10, fetch = 10.0, 5e4
    params = OceanParams(
        spectrum=spectrum,
        wind_speed_mps=u10,
        tile_size_m=900.0,
        tile_cells=256,
        depth_m=depth,
        fetch_m=fetch,
        spreading="cos-2s",
    )
    k1, k2 = _nyquist_ring(params)
    w1, w2 = (np.sqrt(G * k * np.tanh(k * (depth or 1e9))) for k in (k1, k2))

    def s(w):
        if spectrum == "pierson-moskowitz":
            return spectra.pierson_moskowitz(w, u10)
        if spectrum == "jonswap":
            return spectra.jonswap(w, u10, fetch)
        return spectra.tma(w, u10, fetch, depth)

    expected, _ = quad(s, w1, w2, limit=400, points=[spectra.jonswap_peak(u10, fetch)])
    assert OceanTile(params).variance_m2 == pytest.approx(expected, rel=0.01)


def test_phillips_mode_variances_sum_to_its_band_integral():
    params = OceanParams(spectrum="phillips", wind_speed_mps=8.0, tile_size_m=600.0, tile_cells=256)
    a = spectra.phillips_calibrated_amplitude()
    k2 = np.pi * params.tile_cells / params.tile_size_m
    big_l = 8.0**2 / G

    def radial(k):  # angular integral of cos^2 with osgOcean's 0.25 upwind: 1.25 pi / 2
        return a * np.exp(-1 / (k * big_l) ** 2 - (k * big_l / 100) ** 2) / k**3 * 1.25 * np.pi / 2

    expected, _ = quad(radial, 1e-4, k2, limit=400, points=[1 / big_l, 3 / big_l])
    assert OceanTile(params).variance_m2 == pytest.approx(expected, rel=0.01)


@pytest.mark.parametrize(("mx", "my", "depth"), [(8, 0, None), (-6, 3, None), (4, 4, 6.0)])
def test_a_crest_moves_along_k_at_the_phase_speed(mx, my, depth):
    params = OceanParams(tile_size_m=256.0, tile_cells=64, choppiness=0.0, depth_m=depth)
    tile = _single_component(params, mx, my, amplitude=0.7)
    k_vec = 2 * np.pi * np.array([mx, my]) / params.tile_size_m
    k = np.hypot(*k_vec)
    expected_c = np.sqrt(G / k * np.tanh(k * (depth or 1e9)))
    coords = np.arange(params.tile_cells) * params.tile_size_m / params.tile_cells
    y, x = np.meshgrid(coords, coords, indexing="ij")
    carrier = np.exp(-1j * (k_vec[0] * x + k_vec[1] * y))
    times = np.arange(0.0, 12.0, 0.25)
    # the crest, where k . x - w t = 0, sits at distance phase / k along k
    phase = np.unwrap([np.angle(np.sum(tile.fields(t).height_m * carrier)) for t in times])
    crest_m = -phase / k  # h = a cos(k.x - wt): sum h e^{-ik.x} ~ e^{-iwt}
    speed = np.polyfit(times, crest_m, 1)[0]
    assert speed == pytest.approx(expected_c, rel=1e-4)


@pytest.mark.parametrize("spectrum", ["jonswap", "phillips"])
@pytest.mark.parametrize("wind_deg", [30.0, 200.0])
def test_a_spectral_sea_travels_downwind(spectrum, wind_deg):
    u10 = 10.0
    wp = spectra.jonswap_peak(u10, 1e5) if spectrum == "jonswap" else 0.877 * G / (1.026 * u10)
    tp, cp = 2 * np.pi / wp, G / wp
    n, size = 256, 8 * 2 * np.pi * G / wp**2  # 8 peak wavelengths
    params = OceanParams(
        spectrum=spectrum,
        wind_speed_mps=u10,
        wind_direction_deg=wind_deg,
        tile_size_m=size,
        tile_cells=n,
        choppiness=0.0,
    )
    tile = OceanTile(params)
    dt = 0.5 * tp
    h1, h2 = tile.fields(0.0).height_m, tile.fields(dt).height_m
    corr = scipy.fft.irfft2(np.conj(scipy.fft.rfft2(h1)) * scipy.fft.rfft2(h2), s=h1.shape)
    iy, ix = np.unravel_index(np.argmax(corr), corr.shape)
    shift = ((np.array([ix, iy]) + n // 2) % n - n // 2) * size / n
    angle_error = (np.degrees(np.arctan2(shift[1], shift[0])) - wind_deg + 180) % 360 - 180
    # the best-matching shift points downwind (one pixel is 3.6 deg at this shift)
    assert abs(angle_error) < 8.0
    # and moves at about the peak phase speed (shorter, slower waves pull it below c_p)
    assert 0.6 * cp < np.hypot(*shift) / dt < 1.1 * cp


@pytest.mark.parametrize("depth", [None, 5.0])
def test_time_series_frequencies_follow_the_dispersion_relation(depth):
    size, n, nt, dt = 200.0, 64, 512, 0.25
    params = OceanParams(
        spectrum="jonswap", tile_size_m=size, tile_cells=n, choppiness=0.0, depth_m=depth, seed=5
    )
    tile = OceanTile(params)
    # space FFT of every frame, then a Hann-windowed, 8x zero-padded time FFT per mode
    modes = np.stack([np.fft.fft2(tile.fields(i * dt).height_m) for i in range(nt)])
    energy = np.sum(np.abs(modes) ** 2, axis=0)
    sel = energy > 1e-3 * energy.max()
    pad = 8 * nt
    spec = np.abs(np.fft.fft(modes[:, sel] * np.hanning(nt)[:, None], n=pad, axis=0))
    omega_axis = np.abs(np.fft.fftfreq(pad, dt) * 2 * np.pi)
    mx, my = mode_indices(n)
    k = 2 * np.pi / size * np.hypot(mx, my)[sel]
    measured = omega_axis[np.argmax(spec, axis=0)]
    expected = np.sqrt(G * k * np.tanh(k * (depth or 1e9)))
    bin_width = 2 * np.pi / (pad * dt)
    assert sel.sum() > 100
    np.testing.assert_allclose(measured, expected, atol=bin_width)
    if depth is not None:  # and the finite depth is seen: long waves far from deep water
        long = k * depth < 1.0  # sqrt(tanh(kd)) < 0.873 there
        assert long.sum() > 10
        assert np.all(measured[long] < 0.9 * np.sqrt(G * k[long]))


@pytest.mark.parametrize("lambda_ka", [0.9, 0.98, 1.02, 1.2])
def test_folding_appears_exactly_when_lambda_k_a_exceeds_one(lambda_ka):
    size, amplitude = 100.0, 0.5
    k = 2 * np.pi * 10 / size  # mode (6, 8): |m| = 10
    params = OceanParams(tile_size_m=size, tile_cells=64, choppiness=lambda_ka / (k * amplitude))
    fields = _single_component(params, 6, 8, amplitude).fields(0.0)
    jac = fields.jacobian()
    # J_min = 1 - |lambda| k a at the crest (a grid point at t = 0)
    assert jac.min() == pytest.approx(1 - lambda_ka, abs=2e-5)
    assert fields.j_minus().min() == pytest.approx(1 - lambda_ka, abs=2e-5)
    assert bool((jac < 0).any()) == (lambda_ka > 1)
    foam = foam_from_j_minus(fields.j_minus(), threshold=0.0, fade=1e-3)
    assert bool((foam > 0).any()) == (lambda_ka > 1)


@pytest.mark.parametrize(("mx", "my"), [(4, 0), (3, -4)])
def test_choppy_single_component_is_a_gerstner_wave_with_sharp_crests(mx, my):
    size, n, amplitude, chop = 64.0, 64, 0.5, 0.9
    k_vec = 2 * np.pi * np.array([mx, my]) / size
    k = np.hypot(*k_vec)
    params = OceanParams(tile_size_m=size, tile_cells=n, choppiness=chop)
    fields = _single_component(params, mx, my, amplitude).fields(0.0)
    coords = np.arange(n) * size / n
    y, x = np.meshgrid(coords, coords, indexing="ij")
    theta = k_vec[0] * x + k_vec[1] * y
    # Gerstner: x - lambda a k^ sin(k.x), z = a cos(k.x): points crowd toward the crests
    np.testing.assert_allclose(fields.height_m, amplitude * np.cos(theta), atol=1e-5)
    sin_part = -chop * amplitude * np.sin(theta) / k
    np.testing.assert_allclose(fields.dx_m, sin_part * k_vec[0], atol=1e-5)
    np.testing.assert_allclose(fields.dy_m, sin_part * k_vec[1], atol=1e-5)
    cos_part = chop * amplitude * np.cos(theta) / k
    np.testing.assert_allclose(fields.jxx, 1 - cos_part * k_vec[0] ** 2, atol=1e-5)
    np.testing.assert_allclose(fields.jxy, -cos_part * k_vec[0] * k_vec[1], atol=1e-5)
    s = amplitude * np.sin(theta)
    expected = np.stack([s * k_vec[0], s * k_vec[1], 1 - chop * amplitude * k * np.cos(theta)], -1)
    expected /= np.linalg.norm(expected, axis=-1, keepdims=True)
    np.testing.assert_allclose(fields.normals(), expected, atol=1e-5)


@pytest.mark.parametrize("shift", [(0.5, 0.5), (0.37, -1.9)])
def test_shifted_samples_are_the_mode_sum_at_the_shifted_points(shift):
    size, n, t, chop = 40.0, 16, 1.7, 0.8
    params = OceanParams(
        spectrum="phillips", wind_speed_mps=8.0, tile_size_m=size, tile_cells=n,
        choppiness=chop, seed=11,
    )  # fmt: skip
    tile = OceanTile(params)
    shift_m = (shift[0] * size / n, shift[1] * size / n)
    got = tile.fields(t, shift_m=shift_m)
    # the sea by its definition (module notes), summed mode by mode at the shifted points
    mx, my = mode_indices(n)
    kx, ky = 2 * np.pi / size * mx, 2 * np.pi / size * my
    k = np.hypot(kx, ky)
    omega = np.sqrt(G * k)
    h_t = tile.h0 * np.exp(-1j * omega * t) + np.conj(tile.h0[-my % n, -mx % n]) * np.exp(
        1j * omega * t
    )
    coords = np.arange(n) * size / n
    y, x = np.meshgrid(coords + shift_m[1], coords + shift_m[0], indexing="ij")
    carrier = np.exp(1j * (np.multiply.outer(x, kx) + np.multiply.outer(y, ky)))
    inv_k = np.divide(1.0, k, out=np.zeros_like(k), where=k > 0)
    scale = np.abs(h_t).sum()
    for field, factor in ((got.height_m, 1.0), (got.dx_m, 1j * chop * kx * inv_k),
                          (got.dy_m, 1j * chop * ky * inv_k)):  # fmt: skip
        want = np.real(np.sum(factor * h_t * carrier, axis=(-2, -1)))
        np.testing.assert_allclose(field, want, atol=2e-6 * scale)
    assert float(got.height_m.std()) > 0.01


@pytest.mark.parametrize("cells", [64, 256])
@pytest.mark.parametrize(("shift", "cut"), [(None, None), ((0.3, 0.7), None), (None, 0.9)])
def test_height_rows_on_demand_are_the_whole_transforms_bits(cells, shift, cut):
    """The column pass kept and the rows transformed when read (the spray's landing test)
    give each row the bits of the whole 2-D inverse transform, in any order of reading."""
    params = OceanParams(
        spectrum="jonswap", wind_speed_mps=9.0, tile_size_m=300.0, tile_cells=cells,
        choppiness=1.0, seed=4, fetch_m=80_000.0,
    )  # fmt: skip
    tile = OceanTile(params)
    t = -2.375
    h_t = tile.spectrum_at(t)
    if shift is not None:
        h_t = tile.shifted(h_t, shift)
    k_cut = None if cut is None else cut * np.pi * cells / 300.0
    whole = tile.transform(t, (0,), k_cut, 1, h_t)[0]
    rows = tile.height_rows(t, k_cut, 1, h_t)
    rng = np.random.default_rng(cells)
    for _ in range(3):
        r, c = rng.integers(0, cells, 200), rng.integers(0, cells, 200)
        np.testing.assert_array_equal(rows.at(r, c).view(np.uint32), whole[r, c].view(np.uint32))
    everything = rows.rows(np.arange(cells))
    np.testing.assert_array_equal(everything.view(np.uint32), whole.view(np.uint32))
    assert float(whole.std()) > 0.01
    if shift is not None:  # the look-back's path: spectrum, shift and factor in one pass
        fused = tile.shifted_height_rows(t, shift, 1).rows(np.arange(cells))
        np.testing.assert_array_equal(fused.view(np.uint32), whole.view(np.uint32))


def test_world_normals_of_a_plane_and_of_a_gerstner_wave():
    grid = Grid.from_domain((10.0, -4.0), (40.0, 30.0), 0.25)
    x, y = grid.mesh_m()
    plane = (0.2 * x - 0.1 * y).astype(np.float32)
    zero = np.zeros_like(plane)
    expected = np.array([-0.2, 0.1, 1.0]) / np.sqrt(1.05)
    np.testing.assert_allclose(surface_normals(grid, plane, zero, zero), np.broadcast_to(
        expected, (*grid.shape, 3)), atol=1e-5)  # fmt: skip
    a, k, lam = 0.5, 2 * np.pi / 16.0, 1.0
    phase = k * (x - y) / np.sqrt(2)  # a wave toward (1, -1) / sqrt 2
    height = (a * np.cos(phase)).astype(np.float32)
    disp = -lam * a * np.sin(phase) / np.sqrt(2)
    normals = surface_normals(grid, height, disp.astype(np.float32), (-disp).astype(np.float32))
    s = a * k * np.sin(phase)
    expected = np.stack([s / np.sqrt(2), -s / np.sqrt(2), 1 - lam * a * k * np.cos(phase)], -1)
    expected /= np.linalg.norm(expected, axis=-1, keepdims=True)
    # second-order differences: error ~ (k h)^2 / 6 of the slope, inside the border
    np.testing.assert_allclose(normals[1:-1, 1:-1], expected[1:-1, 1:-1], atol=2e-3)


def _seam_tile(min_wavelength_m: float | None = 6.0) -> OceanTile:
    # by default the shortest wave is 6 tile cells, where Catmull-Rom errs by at
    # most 2.6 % of a component's amplitude (docs/validation/ocean.md)
    params = OceanParams(
        spectrum="jonswap",
        wind_speed_mps=6.0,
        fetch_m=1e4,
        wind_direction_deg=60.0,
        tile_size_m=64.0,
        tile_cells=64,
        min_wavelength_m=min_wavelength_m,
    )
    return OceanTile(params)


def _fourier_series(field: np.ndarray, size: float, x: np.ndarray, y: np.ndarray, k_cut=None):
    """The trigonometric interpolant of periodic tile samples at world points."""
    n = field.shape[0]
    coeff = np.fft.fft2(field.astype(np.float64)) / n**2
    mx, my = mode_indices(n)
    keep = np.abs(coeff) > 1e-6 * np.abs(coeff).max()
    if k_cut is not None:
        keep &= 2 * np.pi / size * np.hypot(mx, my) < k_cut
    kx, ky = 2 * np.pi / size * mx[keep], 2 * np.pi / size * my[keep]
    phase = np.exp(1j * (np.multiply.outer(x, kx) + np.multiply.outer(y, ky)))
    return np.real(phase @ coeff[keep])


def test_aligned_world_grid_repeats_the_tile_exactly():
    tile = _seam_tile()
    n, c = tile.cells, tile.cell_m
    grid = Grid((-tile.size_m, 2 * tile.size_m - c), (c, -c), (3 * n, 3 * n))
    world = ocean_on_grid(tile, grid, 2.5)
    fields = tile.fields(2.5)
    rows = np.round(grid.y_m() / c).astype(int) % n
    cols = np.round(grid.x_m() / c).astype(int) % n
    np.testing.assert_array_equal(world.height_m, fields.height_m[np.ix_(rows, cols)])
    np.testing.assert_array_equal(world.dx_m, fields.dx_m[np.ix_(rows, cols)])
    foam = fields.foam(tile.params.foam_threshold, tile.params.foam_fade)
    np.testing.assert_array_equal(world.foam, foam[np.ix_(rows, cols)])


@pytest.mark.parametrize("excess", [True, False])
def test_compiled_fields_on_nodes_are_the_numpy_definitions_bits(excess):
    """Height, dx, dy and foam gathered at the nodes with J- and foam in one compiled pass:
    the bits of the numpy definition (gather, ``_j_minus``, ``foam_from_j_minus``), on
    random fields with zeros of both signs, infinities and NaN among them."""
    from shipwake_cli.physics.ocean.on_grid import TileSurface, ocean_from_surface
    from shipwake_cli.physics.ocean.periodic import take_nodes
    from shipwake_cli.physics.ocean.tile import _j_minus

    tile = _seam_tile()
    n, c = tile.cells, tile.cell_m
    rng = np.random.default_rng(7)
    f = rng.standard_normal((6, n, n)).astype(np.float32) * np.float32(0.6)
    special = np.array([0.0, -0.0, np.inf, -np.inf, np.nan, 1e-38, -1.0, 1.0], np.float32)
    f.reshape(6, -1)[:, :: n + 3] = np.resize(special, f.reshape(6, -1)[:, :: n + 3].shape[1])
    surface = TileSurface(*f, excess)
    grid = Grid((-2.4 * n * c, 0.7 * n * c), (c, -c), (n + 5, 2 * n - 3))
    got = ocean_from_surface(tile, grid, surface, grid_nodes(tile, grid))
    jxx, jyy = (1.0 + f[3], 1.0 + f[4]) if excess else (f[3], f[4])
    p = tile.params
    with np.errstate(invalid="ignore"):  # inf - inf among the special values
        want = take_nodes(np.stack([*f[:3], _j_minus(jxx, jyy, f[5])]), grid_nodes(tile, grid))
        foam = foam_from_j_minus(want[3], p.foam_threshold, p.foam_fade)
    for a, b in zip((got.height_m, got.dx_m, got.dy_m, got.foam), (*want[:3], foam), strict=True):
        np.testing.assert_array_equal(a.view(np.uint32), b.view(np.uint32))
    assert np.isnan(got.foam).any() and (got.foam == 1.0).any() and (got.foam == 0.0).any()


def test_compiled_tile_foam_and_normals_are_the_numpy_definitions_bits():
    """The tile's foam and unit normals (the Blender layout's maps) from compiled passes: the
    bits of ``foam_from_j_minus(j_minus())`` and of numpy's cross product, normalised, on
    a choppy sea and on fields with zeros, infinities and NaN among them."""
    from shipwake_cli.physics.ocean.surface import normals_from_tangents, normals_numpy

    params = OceanParams(
        spectrum="phillips", wind_speed_mps=16.0, tile_size_m=80.0, tile_cells=64,
        choppiness=1.6, seed=2,
    )  # fmt: skip
    tile = OceanTile(params)
    fields = tile.fields(1.25, shift_m=(0.5 * tile.cell_m, 0.5 * tile.cell_m))
    p = tile.params
    want = foam_from_j_minus(fields.j_minus(), p.foam_threshold, p.foam_fade)
    got = fields.foam(p.foam_threshold, p.foam_fade)
    np.testing.assert_array_equal(got.view(np.uint32), want.view(np.uint32))
    assert 0.0 < float(got.mean()) < 1.0
    tangents = ((fields.jxx, fields.jxy, fields.slope_x), (fields.jxy, fields.jyy, fields.slope_y))
    got, want = normals_from_tangents(*tangents), normals_numpy(*tangents)
    np.testing.assert_array_equal(got.view(np.uint32), want.view(np.uint32))
    rng = np.random.default_rng(11)
    parts = rng.standard_normal((6, 40, 70)).astype(np.float32)
    parts[:, 3, :] = 0.0  # no length: z = 1
    parts[0, 5, :7] = [np.inf, -np.inf, np.nan, 0.0, -0.0, 1e-30, 3e38]
    with np.errstate(invalid="ignore", over="ignore"):
        got = normals_from_tangents(tuple(parts[:3]), tuple(parts[3:]))
        want = normals_numpy(tuple(parts[:3]), tuple(parts[3:]))
    np.testing.assert_array_equal(got.view(np.uint32), want.view(np.uint32))


def test_grid_of_the_tiles_cell_off_its_nodes_is_the_tiles_interpolant():
    # the tile's own cell, 0.3 and 0.7 cells off its lattice: the spectrum is shifted
    # onto the grid's points, so each value is the tile's trigonometric series there
    tile = _seam_tile()
    n, c = tile.cells, tile.cell_m
    grid = Grid((-tile.size_m + 0.3 * c, 2 * tile.size_m - 0.7 * c), (c, -c), (2 * n, n + 5))
    world = ocean_on_grid(tile, grid, 2.5)
    fields = tile.fields(2.5)
    x, y = grid.mesh_m()
    for name in ("height_m", "dx_m", "dy_m"):
        exact = _fourier_series(getattr(fields, name), tile.size_m, x.ravel(), y.ravel())
        error = np.abs(getattr(world, name).ravel() - exact)
        assert error.max() < 1e-5 * np.ptp(exact)


@pytest.mark.parametrize("origin", [(-20.3, 20.1), (-3 * 64.0 - 20.3, 5 * 64.0 + 20.1)])
def test_no_seam_where_tiles_meet_on_any_grid(origin):
    tile = _seam_tile()
    size, t = tile.size_m, 1.7
    # 0.37 tile cells, off the lattice, across the seams x = mL and y = mL
    grid = Grid(origin, (0.37, -0.37), (150, 150))
    world = ocean_on_grid(tile, grid, t)
    x, y = grid.mesh_m()
    fields = tile.fields(t)
    near_seam = (np.abs((x + 0.5 * size) % size - 0.5 * size) < 1.0) | (
        np.abs((y + 0.5 * size) % size - 0.5 * size) < 1.0
    )
    assert near_seam.sum() > 1000
    for name in ("height_m", "dx_m", "dy_m"):
        exact = _fourier_series(getattr(fields, name), size, x.ravel(), y.ravel()).reshape(x.shape)
        error = np.abs(getattr(world, name) - exact)
        tolerance = 0.01 * np.ptp(exact)
        assert error.max() < tolerance
        assert error[near_seam].max() < tolerance
    # the field at x and at x + L (and y - L) is the same
    shifted = Grid((origin[0] + size, origin[1] - size), grid.cell_m, grid.shape)
    np.testing.assert_allclose(ocean_on_grid(tile, shifted, t).height_m, world.height_m, atol=1e-5)


def test_coarse_world_grid_is_antialiased():
    tile = _seam_tile(min_wavelength_m=None)  # waves down to 2 tile cells
    grid = Grid((0.3, 50.0), (4.0, -4.0), (40, 40))
    world = ocean_on_grid(tile, grid, 0.0)
    x, y = grid.mesh_m()
    h = tile.fields(0.0).height_m
    # the band the world grid can carry: |k| < pi / 4 m, 8 tile cells and longer
    band = _fourier_series(h, tile.size_m, x.ravel(), y.ravel(), np.pi / 4.0).reshape(x.shape)
    full = _fourier_series(h, tile.size_m, x.ravel(), y.ravel()).reshape(x.shape)
    error = np.abs(world.height_m - band).max()
    assert error < 0.02 * np.ptp(band)
    assert error < 0.2 * np.abs(full - band).max()  # point samples of the full sea would alias


def test_seeding_is_stable_across_tile_cells():
    coarse_p = OceanParams(spectrum="pierson-moskowitz", tile_size_m=400.0, tile_cells=64, seed=9)
    fine_p = OceanParams(spectrum="pierson-moskowitz", tile_size_m=400.0, tile_cells=256, seed=9)
    coarse, fine = OceanTile(coarse_p), OceanTile(fine_p)
    mx, my = mode_indices(64)
    kept = mx**2 + my**2 < 32**2
    np.testing.assert_array_equal(coarse.h0[kept], fine.h0[my[kept] % 256, mx[kept] % 256])
    # the fine tile restricted to the coarse band is the coarse tile, point for point
    k_cut = 2 * np.pi / 400.0 * 31.999
    for t in (0.0, 13.0):
        c, f = coarse.fields(t), fine.fields(t, max_wavenumber_rad_m=k_cut)
        for name in ("height_m", "dx_m", "dy_m", "jxx", "jxy"):
            ref = getattr(c, name)
            np.testing.assert_allclose(getattr(f, name)[::4, ::4], ref, atol=2e-6 * np.ptp(ref))


@pytest.mark.parametrize(
    ("spectrum", "spreading", "depth"),
    [
        ("phillips", "donelan-banner", None),
        ("pierson-moskowitz", "cos-2s", None),
        ("jonswap", "donelan-banner", None),
        ("jonswap", "mitsuyasu", None),
        ("tma", "cos-2s", 12.0),
    ],
)
def test_tile_built_in_blocks_is_the_whole_plane_definitions_bits(spectrum, spreading, depth):
    """The tile's variances, amplitudes and half-plane spectra (row blocks on threads,
    the opposite modes by reversal and roll) against the whole-plane numpy definition."""
    params = OceanParams(
        spectrum=spectrum, spreading=spreading, depth_m=depth, tile_size_m=180.0,
        tile_cells=128, wind_direction_deg=33.0, seed=6,
    )  # fmt: skip
    tile, n, half = OceanTile(params), 128, 65
    mx, my = mode_indices(n)
    dk = 2.0 * np.pi / 180.0
    density = directional_density(params, dk * mx, dk * my)
    variance = np.where(band_mask(params, mx, my), density * dk * dk, 0.0)
    xi_r, xi_i = mode_gaussians(params.seed, mx, my)
    h0 = (xi_r + 1j * xi_i) * np.sqrt(0.25 * variance)
    minus = np.conj(h0[(-my) % n, (-mx) % n][:, :half])
    expected = {
        "variance": (tile.mode_variance_m2, variance),
        "h0": (tile.h0, h0),
        "sum": (tile._sum, (h0[:, :half] + minus).astype(np.complex64)),
        "diff": (tile._diff, (-1j * (h0[:, :half] - minus)).astype(np.complex64)),
    }
    for name, (got, want) in expected.items():
        assert got.tobytes() == want.tobytes(), name


def test_same_seed_same_bytes_and_other_seeds_another_sea():
    params = OceanParams(spectrum="jonswap", tile_size_m=300.0, tile_cells=64, seed=4)
    a, b = OceanTile(params).fields(8.0), OceanTile(params).fields(8.0)
    for name in ("height_m", "dx_m", "dy_m", "slope_x", "jxx", "jyy", "jxy"):
        assert getattr(a, name).tobytes() == getattr(b, name).tobytes()
    tile = OceanTile(params)
    tile.fields(3.0)  # no hidden state: a frame is a function of its time only
    assert tile.fields(8.0, workers=1).height_m.tobytes() == a.height_m.tobytes()
    other = OceanTile(OceanParams(spectrum="jonswap", tile_size_m=300.0, tile_cells=64, seed=5))
    corr = np.corrcoef(a.height_m.ravel(), other.fields(8.0).height_m.ravel())[0, 1]
    assert abs(corr) < 0.3


def test_loop_period_repeats_the_sea():
    params = OceanParams(tile_size_m=200.0, tile_cells=32, loop_period_s=40.0)
    tile = OceanTile(params)
    np.testing.assert_allclose(tile.fields(53.0).height_m, tile.fields(13.0).height_m, atol=1e-5)


@pytest.mark.parametrize("params", [OceanParams(spectrum="none"), OceanParams(wind_speed_mps=0.0)])
def test_no_spectrum_or_no_wind_is_exactly_flat(params):
    tile = OceanTile(params)
    fields = tile.fields(12.0)
    assert tile.h0 is None and tile.variance_m2 == 0.0
    assert not fields.height_m.any() and not fields.dx_m.any() and not fields.jxy.any()
    assert np.all(fields.jxx == 1) and np.all(fields.normals() == [0, 0, 1])
    world = ocean_on_grid(tile, Grid.from_domain((0, 0), (100, 50), 1.0), 12.0)
    assert world.height_m.shape == (50, 100) and not world.height_m.any() and not world.foam.any()


def test_foam_fade_is_linear_from_threshold():
    j_minus = np.array([1.0, 0.3, 0.15, 0.0, -0.5])
    np.testing.assert_allclose(foam_from_j_minus(j_minus, 0.3, 0.3), [0, 0, 0.5, 1, 1])


def test_invalid_parameters_are_refused():
    for bad in (
        {"spectrum": "bretschneider"},
        {"tile_cells": 63},
        {"choppiness": -1.0},
        {"depth_m": 0.0},
        {"spreading": "cos2"},
    ):
        with pytest.raises(ValueError):
            OceanParams(**bad)
