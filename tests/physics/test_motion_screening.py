"""The motion coefficients from the modes that can matter are the full pass's, bit for bit.

:mod:`shipwake_cli.physics.motion.screening` bounds each mode's ``|H A|^2``
without its closed form and evaluates only the modes whose bound reaches the
floor of the kept modes. These tests compare it with every mode's closed form
(:func:`~shipwake_cli.physics.motion.kernels.response_coefficients_all`) on
fine and coarse tiles, deep and shallow water, ships with and without the
horizontal motions, at random headings and speeds, and check the bounds
themselves against every mode's exact ``|C|^2``.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from shipwake_cli.physics.motion import ClosedFormRao, ShipHydro, ShipResponse, screening
from shipwake_cli.physics.motion import kernels as mk
from shipwake_cli.physics.ocean import OceanParams, OceanTile, tile_modes

DESTROYER = ShipHydro(155.0, 18.0, 9.3, block_coefficient=0.5, gm_m=1.5)
CARGO = ShipHydro(294.0, 32.3, 12.0, block_coefficient=0.65, gm_m=2.0, horizontal=False)

SEAS = {
    # a destroyer's fine tile: about 1 % of the modes kept
    "fine": dict(spectrum="phillips", wind_speed_mps=10.0, tile_size_m=200.0, tile_cells=512),
    # a coarse tile of long waves: most modes kept
    "coarse": dict(spectrum="jonswap", wind_speed_mps=6.0, tile_size_m=800.0, tile_cells=128),
    "shallow": dict(
        spectrum="tma", wind_speed_mps=12.0, tile_size_m=400.0, tile_cells=256, depth_m=15.0
    ),
}


def _sea(name: str, ship: ShipHydro):
    """The compiled coefficients' inputs of a sea under a ship: ModeArrays and hydro vector."""
    response = ShipResponse(ClosedFormRao(ship), tile_modes(OceanTile(OceanParams(**SEAS[name]))))
    response.coefficients(0.0, 1.0)  # makes the sea's ModeArrays
    return response.sea._arrays, mk.hydro_vector(ship)


def _headings_and_speeds(seed: int, count: int):
    rng = np.random.default_rng(seed)
    fixed = [(0.0, 0.0), (math.pi, 12.0), (0.5 * math.pi, 6.0), (-0.25 * math.pi, 15.0)]
    return fixed + [(rng.uniform(-math.pi, math.pi), rng.uniform(0.0, 15.0)) for _ in range(count)]


@pytest.mark.parametrize("sea", sorted(SEAS))
@pytest.mark.parametrize("ship", [DESTROYER, CARGO], ids=["destroyer", "cargo"])
def test_screened_coefficients_are_the_full_pass_bit_for_bit(sea, ship):
    arrays, hydro = _sea(sea, ship)
    decided = 0
    for heading, speed in _headings_and_speeds(hash(sea) % 1000, 6):
        want = mk.response_coefficients_all(arrays, hydro, heading, speed, 1e-6)
        found, evaluated = screening.screened(
            arrays, hydro, math.cos(heading), math.sin(heading), speed, 1e-6
        )
        assert 0 < evaluated <= len(arrays)
        if found is None:
            continue
        decided += 1
        keep, real, imag, omega_e = found
        got = (real, imag, arrays.kx[keep], arrays.ky[keep], arrays.omega[keep], omega_e)
        for a, b in zip(want, got, strict=True):
            assert a.shape == b.shape
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64))
        # and what the pipeline calls gives the same, whichever way it goes
        through = screening.response_coefficients(arrays, hydro, heading, speed, 1e-6)
        for a, b in zip(want, through, strict=True):
            assert np.array_equal(a.view(np.uint64), b.view(np.uint64))
    assert decided >= 8  # the bounds decide nearly always (an undecided set runs the full pass)


@pytest.mark.parametrize("sea", sorted(SEAS))
def test_bounds_are_at_least_every_modes_power(sea):
    arrays, hydro = _sea(sea, DESTROYER)
    n, table = len(arrays), screening._sea_table(arrays)
    mean = arrays.draught_means(float(hydro[2]))
    for heading, speed in _headings_and_speeds(7, 4):
        c, s = math.cos(heading), math.sin(heading)
        bounds, sums = np.empty((6, n)), np.zeros(6)
        screening.bounds_into(0, n, table, mean, c, s, speed, hydro, bounds, sums)
        coef, omega_e = np.empty((n, 6), np.complex128), np.empty(n)
        mk._coefficients(
            0, n, arrays.kx, arrays.ky, arrays.k, arrays.omega, arrays.amplitude,
            c, s, speed, hydro, mean, coef, omega_e, np.zeros(6),
        )  # fmt: skip
        power = (coef.real * coef.real + coef.imag * coef.imag).T
        assert np.all(bounds >= power)
        assert np.allclose(sums, bounds.sum(axis=1), rtol=1e-12)


def test_a_fine_tile_is_screened_to_a_few_percent_of_its_modes():
    arrays, hydro = _sea("fine", DESTROYER)
    _, evaluated = screening.screened(arrays, hydro, 1.0, 0.0, 10.0, 1e-6)
    assert evaluated < 0.1 * len(arrays)


def test_an_undecided_mode_leaves_the_decision_to_the_full_pass():
    done = np.array([True, True, False])
    slot = np.array([0, 1, 0])
    coef = np.zeros((2, 6), np.complex128)
    coef[0, 2], coef[1, 2] = 2.0, 1.0  # |C|^2 4 (above the floor) and 1 (between its bounds)
    floor_low, floor_high = np.full(6, 0.5), np.full(6, 2.0)
    keep, real, _, _, decided = screening.kept_in_order(
        done, slot, coef, np.zeros(2), floor_low, floor_high
    )
    assert list(keep) == [0] and real[2, 0] == 2.0 and not decided
    floor_low[:] = 1.5  # now the second is below the floor for certain
    assert screening.kept_in_order(done, slot, coef, np.zeros(2), floor_low, floor_high)[4]
    coef[1, 4] = np.nan  # a NaN power: not kept, and the full pass decides
    keep, _, _, _, decided = screening.kept_in_order(
        done, slot, coef, np.zeros(2), floor_low, floor_high
    )
    assert list(keep) == [0] and not decided


def test_a_coarse_sea_goes_to_the_full_pass_until_retried(monkeypatch):
    arrays, hydro = _sea("coarse", CARGO)
    screening._HISTORY.pop(arrays, None)  # as if never tried
    calls = []
    real = screening.screened
    monkeypatch.setattr(screening, "screened", lambda *a: calls.append(1) or real(*a))
    for k in range(screening.RETRY + 4):
        screening.response_coefficients(arrays, hydro, 0.01 * k, 5.0, 1e-6)
    # the first set is the full pass's; the second tries the bounds, which leave most
    # modes to evaluate; the next RETRY sets skip them; then they are tried again
    _, evaluated = real(arrays, hydro, 1.0, 0.0, 5.0, 1e-6)
    assert evaluated > screening.WORTHWHILE * len(arrays)
    assert len(calls) == 2


def test_a_sea_with_one_set_makes_no_bounds(monkeypatch):
    arrays, hydro = _sea("fine", DESTROYER)  # its first set made already
    screening._HISTORY.pop(arrays, None)
    screening._TABLES.pop(arrays, None)
    screening.response_coefficients(arrays, hydro, 0.3, 9.0, 1e-6)
    assert arrays not in screening._TABLES  # a straight track's one set: the full pass
    screening.response_coefficients(arrays, hydro, 0.31, 9.0, 1e-6)
    assert arrays in screening._TABLES  # a turning ship's second: the bounds
