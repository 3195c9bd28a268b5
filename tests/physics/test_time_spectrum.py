"""The compiled spectrum at a time is its numpy definition, bit for bit: times of both
signs, zero, large and not finite; seas with and without choppiness, a loop period, a
finite depth; the products' signed zeros, underflow and overflow. The look-back's
spectrum at shifted samples (the shift and the height's factor in the same pass,
block by block) is numpy's ``ones * (spectrum * factor)``, bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

from shipwake_cli.physics.ocean import OceanParams, OceanTile
from shipwake_cli.physics.ocean import time_spectrum as ts


def _sea(spectrum: str, wind_mps: float, size_m: float, cells: int, seed: int, **more):
    return OceanParams(
        spectrum=spectrum, wind_speed_mps=wind_mps, tile_size_m=size_m, tile_cells=cells,
        seed=seed, **more,
    )  # fmt: skip


SEAS = {
    "phillips, choppy": _sea("phillips", 10.0, 200.0, 128, 3),
    "jonswap, shallow, looped": _sea(
        "jonswap", 14.0, 300.0, 64, 7, depth_m=12.0, loop_period_s=20.0
    ),
    "pm, no choppiness": _sea("pierson-moskowitz", 8.0, 150.0, 96, 11, choppiness=0.0),
}
TIMES = [0.0, -0.0, 1 / 24, -1 / 24, -4.0, 2.5, 1e-9, 12345.678, 1e7 / 3, -(2.0**40)]


def _bits(a: np.ndarray) -> np.ndarray:
    return a.view(np.uint32 if a.dtype in (np.float32, np.complex64) else np.uint64)


def _same(a: np.ndarray, b: np.ndarray) -> bool:
    return a.shape == b.shape and a.dtype == b.dtype and np.array_equal(_bits(a), _bits(b))


@pytest.mark.parametrize("sea", sorted(SEAS))
def test_spectrum_at_a_time_is_the_numpy_definition_bit_for_bit(sea):
    tile = OceanTile(SEAS[sea])
    times = TIMES + list(np.random.default_rng(1).uniform(-300.0, 300.0, 20))
    for t in times:
        expected = ts.spectrum_numpy(tile._omega, tile._sum, tile._diff, t)
        assert _same(ts.spectrum(tile._omega, tile._sum, tile._diff, t), expected), t


def test_spectrum_of_times_not_finite_is_the_definitions_nan():
    tile = OceanTile(SEAS["phillips, choppy"])
    for t in (np.nan, np.inf, -np.inf):
        with np.errstate(invalid="ignore"):
            expected = ts.spectrum_numpy(tile._omega, tile._sum, tile._diff, t)
            got = ts.spectrum(tile._omega, tile._sum, tile._diff, t)
        assert np.isnan(expected).any()
        assert np.array_equal(np.isnan(got), np.isnan(expected))
        assert np.array_equal(got[~np.isnan(got)], expected[~np.isnan(expected)])


def _special(values: np.ndarray, n: int = 4096) -> tuple[np.ndarray, ...]:
    """cos_part, sin_part (complex64) and cosine, sine (float32) drawn from ``values``."""
    rng = np.random.default_rng(5)
    parts = []
    for _ in range(2):
        part = np.empty(n, np.complex64)
        part.real, part.imag = rng.choice(values, n), rng.choice(values, n)
        parts.append(part)
    return (*parts, *(rng.choice(values, n).astype(np.float32) for _ in range(2)))


def _combined(cos_part, sin_part, cosine, sine) -> tuple[np.ndarray, np.ndarray]:
    """numpy's ``cos_part * cosine + sin_part * sine``, and the compiled pass's."""
    from shipwake_cli.physics.ocean.time_spectrum_kernels import combine_into

    got = np.empty_like(cos_part)
    with np.errstate(all="ignore"):
        expected = cos_part * cosine + sin_part * sine
        combine_into(cos_part, sin_part, cosine, sine, got)
    return got, expected


def test_products_round_as_numpys_fused_ones_signed_zeros_underflow_and_overflow_included():
    # 1e-30 * 1e-30 underflows: numpy's fused product keeps the sign of the zero
    values = np.array([0.0, -0.0, 1e-30, -1e-30, 1e-44, 3.0, -2.5e38, 0.7], np.float32)
    got, expected = _combined(*_special(values))
    assert _same(got, expected)


def test_products_of_infinities_and_nan_are_nan_where_numpys_are():
    values = np.array([0.0, -0.0, np.inf, -np.inf, np.nan, 3.0], np.float32)
    got, expected = _combined(*_special(values))
    nan = np.isnan(expected.real) | np.isnan(expected.imag)
    assert nan.any()
    assert np.array_equal(np.isnan(got.real) | np.isnan(got.imag), nan)
    assert _same(got[~nan], expected[~nan])  # NaN's payloads aside


def _shifted_numpy(tile: OceanTile, t: float, factor: np.ndarray) -> np.ndarray:
    """What the height's transform at shifted samples took before: numpy's products."""
    spectrum = ts.spectrum_numpy(tile._omega, tile._sum, tile._diff, t)
    return np.ones_like(factor) * (spectrum * factor)


@pytest.mark.parametrize("sea", sorted(SEAS))
def test_shifted_height_spectrum_is_numpys_products_bit_for_bit(sea):
    tile = OceanTile(SEAS[sea])
    assert ts.numpy_products_fused()  # numpy's SIMD loop on processors with FMA
    for shift in ((0.09765625, 0.09765625), (0.3, -0.7), (-12.5, 40.0)):
        factor = tile.shift_factor(shift)  # 0 on the Nyquist row and column: signed zeros
        for t in [*TIMES[:6], 123.456]:
            got = ts.shifted_height_spectrum(tile._omega, tile._sum, tile._diff, t, factor)
            assert _same(got, _shifted_numpy(tile, t, factor)), (shift, t)


def test_shifted_height_spectrum_blocks_and_their_tail(monkeypatch):
    """Blocks of any size, the last one short, give the whole array's bits."""
    tile = OceanTile(SEAS["jonswap, shallow, looped"])  # 64 x 33 modes
    factor = tile.shift_factor((1.25, -0.5))
    expected = _shifted_numpy(tile, 2.5, factor)
    for block in (1, 7, 1000, 2112, 10**6):
        monkeypatch.setattr(ts, "BLOCK_MODES", block)
        got = ts.shifted_height_spectrum(tile._omega, tile._sum, tile._diff, 2.5, factor)
        assert _same(got, expected), block


def test_shifted_height_spectrum_where_numpys_products_are_not_fused(monkeypatch):
    """On a processor where numpy's complex products round twice, numpy's own are taken."""
    tile = OceanTile(SEAS["phillips, choppy"])
    factor = tile.shift_factor((0.3, 0.7))
    monkeypatch.setattr(ts, "numpy_products_fused", lambda: False)
    got = ts.shifted_height_spectrum(tile._omega, tile._sum, tile._diff, -4.0, factor)
    assert _same(got, _shifted_numpy(tile, -4.0, factor))


def test_complex_products_round_once_as_numpys_signed_zeros_and_underflow_included():
    from shipwake_cli.physics.ocean.time_spectrum_kernels import times_into

    values = np.array([0.0, -0.0, 1e-30, -1e-30, 1e-44, 3.0, -2.5e38, 0.7, 1.0], np.float32)
    a, b, _, _ = _special(values)
    got = np.empty_like(a)
    times_into(a, b, got)
    with np.errstate(all="ignore"):
        assert _same(got, a * b)
