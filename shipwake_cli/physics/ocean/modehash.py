"""Counter-based random numbers keyed by (seed, mx, my): the ocean's seeding.

Every wavenumber index ``(mx, my)`` of the FFT ocean gets its own pair of
standard normal numbers, computed from the integers alone: there is no
generator state, so the same mode gets the same numbers whatever the tile's
resolution, and a mode's numbers do not depend on which other modes exist.

The scheme, all in numpy ``uint64`` arithmetic (which wraps modulo 2^64):

* ``key = mix(mix(mix(seed) ^ mx) ^ my)``, with ``mix`` the splitmix64
  finaliser (Steele, Lea and Flood, OOPSLA 2014) applied to ``x + 0x9E37...``,
  and mx, my taken as two's-complement 64-bit integers;
* two uniforms from ``mix(key)`` and ``mix(key ^ 0xD1B54A32D192ED03)``, their
  top 53 bits scaled to ``[0, 1)``;
* Box-Muller, ``r = sqrt(-2 ln(1 - u1))``, ``(r cos 2 pi u2, r sin 2 pi u2)``.

The logarithm, sine and cosine here are short series written with IEEE-754
additions, multiplications, divisions and ``frexp`` only, so unlike libm or
numpy's SIMD paths they give the same bits on every machine; the Gaussian
pairs are therefore bit-identical across runs, machines and numpy builds.
"""

from __future__ import annotations

import math

import numpy as np

from shipwake_cli.physics.threads import in_parallel, row_blocks

_GOLDEN = np.uint64(0x9E3779B97F4A7C15)
_MUL1 = np.uint64(0xBF58476D1CE4E5B9)
_MUL2 = np.uint64(0x94D049BB133111EB)
_STREAM2 = np.uint64(0xD1B54A32D192ED03)
_LN2 = 0.6931471805599453
_SQRT_HALF = 0.7071067811865476
_HALF_PI = 1.5707963267948966
_ATANH_COEFFS = tuple(1.0 / (2 * n + 1) for n in range(12))
_SIN_COEFFS = tuple((-1.0) ** n / math.factorial(2 * n + 1) for n in range(12))
_COS_COEFFS = tuple((-1.0) ** n / math.factorial(2 * n) for n in range(13))


def splitmix64(x: np.ndarray) -> np.ndarray:
    """The splitmix64 output function of ``x + golden``, elementwise, uint64."""
    z = np.asarray(x, dtype=np.uint64) + _GOLDEN
    z = (z ^ (z >> np.uint64(30))) * _MUL1
    z = (z ^ (z >> np.uint64(27))) * _MUL2
    return z ^ (z >> np.uint64(31))


def _as_u64(values: np.ndarray | int) -> np.ndarray:
    """Signed integers as their two's-complement uint64 bit pattern."""
    return np.atleast_1d(np.asarray(values, dtype=np.int64)).view(np.uint64)


def _key_inputs(seed: int, mx: np.ndarray, my: np.ndarray) -> tuple[np.ndarray, ...]:
    """``mix(seed)`` (1,) and the indices as uint64 words, broadcast together."""
    seed_key = splitmix64(np.array([int(seed) % 2**64], dtype=np.uint64))
    mx64, my64 = np.broadcast_arrays(_as_u64(mx), _as_u64(my))
    return seed_key, mx64, my64


def mode_keys(seed: int, mx: np.ndarray, my: np.ndarray) -> np.ndarray:
    """64-bit key of each mode ``(mx, my)`` under ``seed``: uint64, broadcast shape."""
    seed_key, mx64, my64 = _key_inputs(seed, mx, my)
    return splitmix64(splitmix64(seed_key ^ mx64) ^ my64)


def _unit_interval(bits: np.ndarray) -> np.ndarray:
    """Top 53 bits of uint64 words as float64 in ``[0, 1)`` (exact)."""
    return (bits >> np.uint64(11)).astype(np.float64) * (1.0 / 2.0**53)


def _horner(x: np.ndarray, coeffs: tuple[float, ...]) -> np.ndarray:
    """``sum c_n x^n`` by Horner's rule, one IEEE operation at a time."""
    acc = np.full_like(x, coeffs[-1])
    for c in coeffs[-2::-1]:
        acc = acc * x
        acc = acc + c
    return acc


def portable_log(x: np.ndarray) -> np.ndarray:
    """Natural logarithm of positive float64 with IEEE basic operations only.

    ``x = m 2^e`` (frexp, exact), m moved into ``[sqrt(1/2), sqrt(2))``, then
    ``ln m = 2 atanh(s)``, ``s = (m - 1) / (m + 1)``, by its series to s^23
    (|s| <= 0.172: truncation below 1e-18). Accurate to a few ulp.
    """
    mant, expo = np.frexp(np.asarray(x, dtype=np.float64))
    low = mant < _SQRT_HALF
    mant = np.where(low, mant * 2.0, mant)
    expo = np.where(low, expo - 1, expo).astype(np.float64)
    s = (mant - 1.0) / (mant + 1.0)
    series = _horner(s * s, _ATANH_COEFFS)
    return (2.0 * s) * series + expo * _LN2


def portable_sincos_2pi(u: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(cos 2 pi u, sin 2 pi u)`` for u in ``[0, 1)`` with IEEE basic operations only.

    Quadrant ``q = floor(4u)`` and fraction ``f = 4u - q`` are exact; the Taylor
    series of sin and cos at ``theta = f pi / 2`` (< pi/2) to degree 23/24
    truncate below 1e-18; the quadrant rotates the pair.
    """
    v = np.asarray(u, dtype=np.float64) * 4.0
    q = np.floor(v)
    theta = (v - q) * _HALF_PI
    t2 = theta * theta
    s = theta * _horner(t2, _SIN_COEFFS)
    c = _horner(t2, _COS_COEFFS)
    qi = q.astype(np.int64) % 4
    cos_out = np.choose(qi, [c, -s, -c, s])
    sin_out = np.choose(qi, [s, c, -s, -c])
    return cos_out, sin_out


def mode_gaussians(seed: int, mx: np.ndarray, my: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two independent standard normal float64 arrays, one pair per mode (mx, my).

    The pair depends only on ``(seed, mx, my)`` and is bit-identical everywhere:
    :func:`mode_gaussians_numpy`'s operations, compiled
    (:mod:`~shipwake_cli.physics.ocean.modehash_kernels`; 0.5 s -> 0.08 s for a 1024^2
    tile), in blocks of modes on threads side by side (each mode's pair is its own).
    """
    from shipwake_cli.physics.ocean.modehash_kernels import gaussians  # numba starts on use

    seed_key, mx64, my64 = _key_inputs(seed, mx, my)
    shape = mx64.shape
    flat_x, flat_y = (np.ascontiguousarray(a).reshape(-1) for a in (mx64, my64))
    out_r, out_i = np.empty(flat_x.shape[0]), np.empty(flat_x.shape[0])
    consts = np.array([_SQRT_HALF, _LN2, _HALF_PI, 1.0 / 2.0**53])
    coeffs = tuple(np.array(c) for c in (_ATANH_COEFFS, _SIN_COEFFS, _COS_COEFFS))

    def block(rows: tuple[int, int]) -> None:
        part = slice(*rows)
        gaussians(seed_key[0], flat_x[part], flat_y[part], _STREAM2, consts, *coeffs,
                  out_r[part], out_i[part])  # fmt: skip

    in_parallel(block, row_blocks(flat_x.shape[0]))
    return out_r.reshape(shape), out_i.reshape(shape)


def mode_gaussians_numpy(
    seed: int, mx: np.ndarray, my: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`mode_gaussians` in numpy operations on whole arrays: its definition."""
    key = mode_keys(seed, mx, my)
    u1 = _unit_interval(splitmix64(key))
    u2 = _unit_interval(splitmix64(key ^ _STREAM2))
    radius = np.sqrt(-2.0 * portable_log(1.0 - u1))
    cos_2pi, sin_2pi = portable_sincos_2pi(u2)
    return radius * cos_2pi, radius * sin_2pi
