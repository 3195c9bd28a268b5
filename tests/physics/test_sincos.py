"""``sin_cos`` in compiled kernels gives the bits of ``sin`` and ``cos`` called apart
(the motion's closed form calls it: its files must not change with it)."""

import math

import numpy as np
from numba import njit

from shipwake_cli.physics.sincos import HAS_SINCOS, sin_cos


@njit(cache=False)
def _both(x, out):
    for i in range(x.shape[0]):
        s, c = sin_cos(x[i])
        out[0, i], out[1, i] = s, c


@njit(cache=False)
def _apart(x, out):
    for i in range(x.shape[0]):
        out[0, i], out[1, i] = math.sin(x[i]), math.cos(x[i])  # the C library's, called apart


def test_sin_cos_has_the_bits_of_sin_and_cos():
    rng = np.random.default_rng(3)
    x = np.concatenate(
        [
            rng.uniform(0.0, 10.0, 400_000),
            rng.uniform(-1e4, 1e4, 200_000),
            10.0 ** rng.uniform(-12, 6, 200_000),
            rng.standard_normal(100_000).view(np.uint64).view(np.float64),  # any bits
            [0.0, -0.0, 1e-3, np.pi / 4, np.pi / 2, np.pi, 2.0**27, 1e300, np.inf, np.nan],
        ]
    )
    out, want = np.empty((2, len(x))), np.empty((2, len(x)))
    _both(x, out)
    _apart(x, want)
    np.testing.assert_array_equal(out.view(np.uint64), want.view(np.uint64))


def test_sincos_is_used_where_glibc_has_it():
    import platform

    assert (platform.libc_ver()[0] == "glibc") == HAS_SINCOS
