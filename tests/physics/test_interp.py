"""``interp_rows`` is ``np.interp`` of each row, bit for bit, with one search per point."""

from __future__ import annotations

import numpy as np
import pytest

from shipwake_cli.physics.interp import interp_rows


def _tables(rng: np.random.Generator, size: int, ties: bool) -> tuple[np.ndarray, np.ndarray]:
    xp = np.sort(rng.uniform(0.0, 100.0, size))
    if ties:
        xp = np.unique(np.round(xp))
    fp = rng.normal(size=(3, len(xp))) * rng.choice([1.0, 1e9, 1e-9])
    return xp, fp


@pytest.mark.parametrize("seed", range(12))
def test_rows_are_np_interp_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    xp, fp = _tables(rng, int(rng.integers(2, 80)), ties=seed % 2 == 0)
    if seed % 3 == 0 and len(xp) > 3:
        fp[0, 2:] = np.inf  # inf - inf: numpy's NaN fallbacks
        fp[1, 1] = np.nan
    x = np.concatenate(
        [
            rng.uniform(-20.0, 120.0, 2000),
            xp,  # on the knots
            np.round(rng.uniform(0.0, 100.0, 200)),
            [np.nan, -np.inf, np.inf, xp[0], xp[-1], np.nextafter(xp[-1], np.inf)],
        ]
    )
    got = interp_rows(x, xp, fp)
    for row in range(3):
        want = np.interp(x, xp, fp[row])
        assert np.array_equal(want.view(np.uint64), got[row].view(np.uint64))


def test_any_shape_of_points_and_a_one_entry_table():
    rng = np.random.default_rng(3)
    xp, fp = _tables(rng, 30, ties=False)
    x = rng.uniform(-5.0, 105.0, (7, 11))
    got = interp_rows(x, xp, fp)
    assert got.shape == (3, 7, 11)
    assert np.array_equal(got[1], np.interp(x, xp, fp[1]))
    one = interp_rows(np.array([-1.0, 0.5, 2.0, np.nan]), np.array([0.5]), np.array([[4.0]]))
    assert np.array_equal(one[0], np.interp([-1.0, 0.5, 2.0, np.nan], [0.5], [4.0]))


def test_mismatched_tables_are_refused():
    with pytest.raises(ValueError, match="interp_rows"):
        interp_rows(np.zeros(3), np.arange(4.0), np.zeros((2, 5)))
    with pytest.raises(ValueError, match="interp_rows"):
        interp_rows(np.zeros(3), np.zeros(0), np.zeros((2, 0)))
