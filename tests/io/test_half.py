"""The compiled float32 -> half conversion gives numpy's bits (round half to even)."""

from __future__ import annotations

import numpy as np

from shipwake_cli.io.half import to_half


def test_every_finite_value_and_infinity_rounds_as_numpy_does():
    # a sweep through the float32 bit patterns (every 97 * 1021-th, from 97 starts) and
    # the edges: zeros, subnormals of both formats, half's largest, overflow, infinities
    edges = np.array(
        [0.0, -0.0, 1e-45, 5.96e-8, 2.98e-8, 6.1e-5, 65504.0, 65519.99, 65520.0, 1e30, np.inf,
         -np.inf, 1.0 + 2.0**-11, 1.0 + 3 * 2.0**-11, -1.5 * 2.0**-24],
        dtype=np.float32,
    )  # fmt: skip
    patterns = [edges]
    for start in range(0, 97, 7):
        bits = np.arange(start, 1 << 32, 97 * 1021, dtype=np.uint64).astype(np.uint32)
        patterns.append(bits.view(np.float32))
    values = np.concatenate(patterns)
    values = values[~np.isnan(values)]
    with np.errstate(over="ignore", under="ignore"):
        expected = values.astype(np.float16).view(np.uint16)
    got = to_half(values).view(np.uint16)
    assert len(values) > 500_000
    np.testing.assert_array_equal(got, expected)


def test_a_nan_stays_a_nan_and_shapes_are_kept():
    grid = np.arange(12, dtype=np.float32).reshape(3, 4)[:, ::2]  # not contiguous
    half = to_half(grid)
    assert half.dtype == np.float16 and half.shape == (3, 2) and half.flags.c_contiguous
    np.testing.assert_array_equal(half, grid.astype(np.float16))
    assert np.isnan(to_half(np.array([np.nan, -np.nan], np.float32))).all()
    assert to_half(half) is not None and to_half(half).dtype == np.float16


def test_float64_is_rounded_once():
    # 1 + 2^-11 + 2^-40 lies just above a tie between two halves: numpy rounds it up;
    # rounded to float32 first it becomes the tie itself and rounds to even (down)
    value = np.array([1.0 + 2.0**-11 + 2.0**-40])
    assert to_half(value).view(np.uint16)[0] == value.astype(np.float16).view(np.uint16)[0]
    assert (
        to_half(value).view(np.uint16)[0]
        != value.astype(np.float32).astype(np.float16).view(np.uint16)[0]
    )
