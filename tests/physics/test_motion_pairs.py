"""Opposite waves computed together give every mode's own closed form, bit for bit.

A sea's tile holds each wave ``k`` and its opposite ``-k``; the hull's
spatial factors (sinc and P along and across, the depth decays) are functions
of ``|k cos beta|`` and ``|k sin beta|`` alone, the same float64 for both.
:func:`~shipwake_cli.physics.motion.kernels.response_coefficients_all` computes
them once per pair from a sea's second set on. These tests compare the paired
pass with each mode on its own (``_coefficients``), on tiles with swell modes
that have no opposite, and check the pairing itself.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from shipwake_cli.physics.motion import ClosedFormRao, ShipHydro, ShipResponse
from shipwake_cli.physics.motion import kernels as mk
from shipwake_cli.physics.ocean import OceanParams, OceanTile, tile_modes
from shipwake_cli.physics.ocean.wave_modes import SwellComponent, concat, swell_modes

DESTROYER = ShipHydro(155.0, 18.0, 9.3, block_coefficient=0.5, gm_m=1.5)
CARGO = ShipHydro(294.0, 32.3, 12.0, block_coefficient=0.65, gm_m=2.0, horizontal=False)


def _modes(depth_m: float | None = None):
    """A JONSWAP tile's modes and two swell waves (no opposite among the modes)."""
    params = dict(spectrum="jonswap", wind_speed_mps=9.0, tile_size_m=400.0, tile_cells=128)
    if depth_m is not None:
        params.update(spectrum="tma", depth_m=depth_m)
    swell = swell_modes(
        [SwellComponent(0.8, 11.0, 30.0), SwellComponent(0.3, 7.0, -120.0, 45.0)], depth_m
    )
    return concat([tile_modes(OceanTile(OceanParams(**params))), swell])


def _unpaired(arrays, hydro, heading, speed):
    """Every mode on its own: the coefficients, omega_e and the sums of |C|^2."""
    n = len(arrays)
    coef, omega_e, sums = np.empty((n, 6), np.complex128), np.empty(n), np.zeros(6)
    mk._coefficients(
        0, n, arrays.kx, arrays.ky, arrays.k, arrays.omega, arrays.amplitude,
        math.cos(heading), math.sin(heading), float(speed), hydro,
        arrays.draught_means(float(hydro[2])), coef, omega_e, sums,
    )  # fmt: skip
    return coef, omega_e, sums


def _bits(a: np.ndarray) -> np.ndarray:
    return np.ascontiguousarray(a).view(np.uint64)


@pytest.mark.parametrize("depth_m", [None, 20.0], ids=["deep", "shallow"])
@pytest.mark.parametrize("ship", [DESTROYER, CARGO], ids=["destroyer", "cargo"])
def test_paired_pass_is_each_modes_own_closed_form_bit_for_bit(ship, depth_m):
    modes = _modes(depth_m)
    arrays, hydro = mk.ModeArrays(modes), mk.hydro_vector(ship)
    partner = mk.partners(arrays.kx, arrays.ky)
    n = len(arrays)
    rng = np.random.default_rng(5)
    cases = [(0.0, 0.0), (math.pi, 14.0), (0.5 * math.pi, 6.0)]
    cases += [(rng.uniform(-math.pi, math.pi), rng.uniform(0.0, 15.0)) for _ in range(5)]
    for heading, speed in cases:
        want, want_we, want_sums = _unpaired(arrays, hydro, heading, speed)
        coef, omega_e, sums = np.empty((n, 6), np.complex128), np.empty(n), np.zeros(6)
        args = (arrays.kx, arrays.ky, arrays.k, arrays.omega, arrays.amplitude)
        mean = arrays.draught_means(float(hydro[2]))
        rest = (math.cos(heading), math.sin(heading), float(speed), hydro, mean, coef, omega_e)
        mk._paired(0, n, partner, *args, *rest)
        mk._power_sums(0, n, coef, sums)
        assert np.array_equal(_bits(coef), _bits(want))
        assert np.array_equal(_bits(omega_e), _bits(want_we))
        assert np.array_equal(_bits(sums), _bits(want_sums))


def test_a_seas_sets_after_its_first_are_paired_and_the_same():
    response = ShipResponse(ClosedFormRao(DESTROYER), _modes())
    first = response.coefficients(0.4, 9.0)  # unpaired: one set needs no pairs
    arrays = response.sea._arrays
    assert arrays._partner is None
    hydro = mk.hydro_vector(DESTROYER)
    again = mk.response_coefficients_all(arrays, hydro, 0.4, 9.0, 1e-6)  # paired
    assert arrays._partner is not None
    got = (first.real, first.imag, first.kx_rad_m, first.ky_rad_m, first.omega_rad_s)
    for a, b in zip((*got, first.omega_e_rad_s), again, strict=True):
        assert np.array_equal(_bits(a), _bits(b))


def test_partners_are_the_opposite_waves_and_an_involution():
    modes = _modes()
    kx, ky = modes.kx_rad_m, modes.ky_rad_m
    partner = mk.partners(kx, ky)
    paired = np.flatnonzero(partner >= 0)
    assert len(paired) > 0.99 * (len(kx) - 2)  # every tile wave but the Nyquist row/column
    assert np.array_equal(partner[partner[paired]], paired)
    assert np.array_equal(kx[partner[paired]], -kx[paired])
    assert np.array_equal(ky[partner[paired]], -ky[paired])
    assert np.all(partner[-2:] == -1)  # the swell waves have no opposite
    # what has no opposite, or is not one mode's alone: zero, NaN, a repeated wave
    kx = np.array([0.0, -0.0, 1.0, np.nan, -1.0, 2.0, -2.0, 2.0, 3.0])
    ky = np.array([0.0, 0.0, 2.0, 1.0, -2.0, 1.0, -1.0, 1.0, 0.0])
    # 0.0 and -0.0 are one wave, its own opposite; the second (2, 1) is left unpaired
    assert mk.partners(kx, ky).tolist() == [-1, -1, 4, -1, 2, 6, 5, -1, -1]
