"""Compiled :func:`~shipwake_cli.physics.ocean.modehash.mode_gaussians`: one loop over the modes.

The same uint64 words (splitmix64, wrapping modulo 2^64) and the same IEEE-754
additions, multiplications, divisions, ``frexp`` and ``sqrt`` in the same order as
the numpy definition in :mod:`~shipwake_cli.physics.ocean.modehash`, so the same
bits (``tests/physics/test_modehash.py`` compares them), without its two dozen
whole-tile temporaries.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MUL1 = np.uint64(0xBF58476D1CE4E5B9)
_MUL2 = np.uint64(0x94D049BB133111EB)
_S30, _S27, _S31, _S11 = np.uint64(30), np.uint64(27), np.uint64(31), np.uint64(11)


@njit(**_JIT, inline="always")
def _mix(x):
    z = x + _GOLDEN
    z = (z ^ (z >> _S30)) * _MUL1
    z = (z ^ (z >> _S27)) * _MUL2
    return z ^ (z >> _S31)


@njit(**_JIT, inline="always")
def _horner(x, coeffs):
    acc = coeffs[coeffs.shape[0] - 1]
    for n in range(coeffs.shape[0] - 2, -1, -1):
        acc = acc * x
        acc = acc + coeffs[n]
    return acc


@njit(**_JIT, inline="always")
def _log(x, atanh, sqrt_half, ln2):
    mant, expo = math.frexp(x)
    if mant < sqrt_half:
        mant = mant * 2.0
        expo = expo - 1
    s = (mant - 1.0) / (mant + 1.0)
    return (2.0 * s) * _horner(s * s, atanh) + np.float64(expo) * ln2


@njit(**_JIT)
def gaussians(seed_key, mx, my, stream2, consts, atanh, sin_c, cos_c, out_r, out_i):
    """out_r, out_i ``[k]``: the Gaussian pair of mode (mx[k], my[k]) (uint64 words)."""
    sqrt_half, ln2, half_pi, scale = consts[0], consts[1], consts[2], consts[3]
    for k in range(mx.shape[0]):
        key = _mix(_mix(seed_key ^ mx[k]) ^ my[k])
        u1 = np.float64(_mix(key) >> _S11) * scale
        u2 = np.float64(_mix(key ^ stream2) >> _S11) * scale
        radius = math.sqrt(-2.0 * _log(1.0 - u1, atanh, sqrt_half, ln2))
        v = u2 * 4.0
        q = math.floor(v)
        theta = (v - q) * half_pi
        t2 = theta * theta
        s = theta * _horner(t2, sin_c)
        c = _horner(t2, cos_c)
        quadrant = np.int64(q) % 4
        if quadrant == 0:
            cos_out, sin_out = c, s
        elif quadrant == 1:
            cos_out, sin_out = -s, c
        elif quadrant == 2:
            cos_out, sin_out = -c, -s
        else:
            cos_out, sin_out = s, -c
        out_r[k] = radius * cos_out
        out_i[k] = radius * sin_out
