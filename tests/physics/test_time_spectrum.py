"""The compiled spectrum at a time and the fields' spectra are their numpy definitions,
bit for bit: times of both signs, zero, large and not finite; shifted spectra; seas with
and without choppiness, a loop period, a finite depth."""

from __future__ import annotations

import numpy as np
import pytest

from shipwake_cli.physics.ocean import OceanParams, OceanTile
from shipwake_cli.physics.ocean import time_spectrum as ts

SEAS = {
    "phillips, choppy": OceanParams(
        spectrum="phillips", wind_speed_mps=10.0, tile_size_m=200.0, tile_cells=128, seed=3
    ),
    "jonswap, shallow, looped": OceanParams(
        spectrum="jonswap", wind_speed_mps=14.0, tile_size_m=300.0, tile_cells=64,
        depth_m=12.0, loop_period_s=20.0, seed=7,
    ),  # fmt: skip
    "pm, no choppiness": OceanParams(
        spectrum="pierson-moskowitz", wind_speed_mps=8.0, tile_size_m=150.0, tile_cells=96,
        choppiness=0.0, seed=11,
    ),  # fmt: skip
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


@pytest.mark.parametrize("sea", sorted(SEAS))
def test_field_spectra_are_the_numpy_definition_bit_for_bit(sea):
    tile = OceanTile(SEAS[sea])
    factors = tile._multipliers
    assert ts.real_or_imaginary(factors).all()  # what the compiled products rely on
    every = tuple(range(len(factors)))
    for t in (-3.25, 0.0, 7.0):
        h_t = tile.spectrum_at(t)
        for spectrum in (h_t, tile.shifted(h_t, (0.5 * tile.cell_m, 0.5 * tile.cell_m))):
            for rows in (every, (0,), every[::-1][:2]):
                expected = ts.field_spectra_numpy(factors, rows, spectrum)
                got = ts.field_spectra(factors, rows, spectrum, tile._exact)
                assert _same(got, expected), (t, rows)


def _special_products(values: np.ndarray, n: int = 4096):
    rng = np.random.default_rng(5)
    spectrum = np.empty(n, np.complex64)
    spectrum.real, spectrum.imag = rng.choice(values, n), rng.choice(values, n)
    real = rng.choice(values, n).astype(np.complex64)  # imaginary part +0
    imaginary = np.empty(n, np.complex64)
    imaginary.real, imaginary.imag = rng.choice([0.0, -0.0], n), rng.choice(values, n)
    factors = np.stack([real, imaginary]).reshape(2, 64, 64)
    exact = ts.real_or_imaginary(factors)
    assert exact.all()
    with np.errstate(all="ignore"):
        expected = ts.field_spectra_numpy(factors, (0, 1), spectrum.reshape(64, 64))
        got = ts.field_spectra(factors, (0, 1), spectrum.reshape(64, 64), exact)
    return got, expected


def test_products_round_as_numpys_fused_ones_signed_zeros_underflow_and_overflow_included():
    # 1e-30 * 1e-30 underflows: numpy's fused product keeps the sign of the zero
    values = np.array([0.0, -0.0, 1e-30, -1e-30, 1e-44, 3.0, -2.5e38, 0.7], np.float32)
    got, expected = _special_products(values)
    assert _same(got, expected)


def test_products_of_infinities_and_nan_are_nan_where_numpys_are():
    values = np.array([0.0, -0.0, np.inf, -np.inf, np.nan, 3.0], np.float32)
    got, expected = _special_products(values)
    nan = np.isnan(expected.real) | np.isnan(expected.imag)
    assert nan.any()
    assert np.array_equal(np.isnan(got.real) | np.isnan(got.imag), nan)
    assert _same(got[~nan], expected[~nan])  # NaN's payloads aside


def test_a_factor_with_two_nonzero_parts_is_left_to_numpy():
    rng = np.random.default_rng(2)
    factors = (rng.normal(size=(2, 16, 16)) + 1j * rng.normal(size=(2, 16, 16))).astype(
        np.complex64
    )
    spectrum = (rng.normal(size=(16, 16)) + 1j * rng.normal(size=(16, 16))).astype(np.complex64)
    exact = ts.real_or_imaginary(factors)
    assert not exact.any()
    got = ts.field_spectra(factors, (1, 0), spectrum, exact)
    assert _same(got, ts.field_spectra_numpy(factors, (1, 0), spectrum))
