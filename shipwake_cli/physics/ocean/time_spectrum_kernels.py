"""Compiled passes of :mod:`~shipwake_cli.physics.ocean.time_spectrum`: the phases, the
spectrum from the cosines and sines, and the fields' spectra.

Each repeats the numpy definition's float operations in its order, so the same bits.
numpy multiplies complex64 arrays with fused multiply-adds (its SIMD loop for
processors with FMA): ``re = fma(a.re, b.re, -(a.im b.im))``,
``im = fma(a.re, b.im, a.im b.re)``, the second products rounded first.
:func:`_fma` is that fused multiply-add wherever its addend or product is an exact
zero, which is the case for every product here (see the module this serves): the
float32 product is exact in float64 and adding a zero rounds nothing, so the one
rounding is float64's to float32, signed zeros and underflow included.
"""

from __future__ import annotations

import numpy as np
from numba import njit

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}


@njit(**_JIT, inline="always")
def _fma(a, b, c):
    """``a b + c`` rounded once to float32, for float32 ``a``, ``b``, ``c`` of which
    ``a b`` or ``c`` is an exact zero (numba has no fused multiply-add of its own)."""
    return np.float32(np.float64(a) * np.float64(b) + np.float64(c))


@njit(**_JIT, inline="always")
def _times(a, b_re, b_im):
    """numpy's complex64 product ``a (b_re + b_im i)`` as (re, im) float32."""
    return _fma(a.real, b_re, -(a.imag * b_im)), _fma(a.real, b_im, a.imag * b_re)


@njit(**_JIT)
def phases_into(omega, t_s, two_pi, out):
    """out[k] = float32 of ``p - 2 pi floor(p / 2 pi)``, ``p = omega[k] t_s`` (float64;
    numba fuses no multiply-add without fast-math)."""
    for k in range(omega.shape[0]):
        p = omega[k] * t_s
        p = p - two_pi * np.floor(p / two_pi)  # np.floor keeps -0.0 (math.floor would not)
        out[k] = np.float32(p)


@njit(**_JIT)
def combine_into(cos_part, sin_part, cosine, sine, out):
    """out[k] = cos_part[k] (cosine[k] + 0i) + sin_part[k] (sine[k] + 0i), complex64."""
    zero = np.float32(0.0)
    for k in range(out.shape[0]):
        re1, im1 = _times(cos_part[k], cosine[k], zero)
        re2, im2 = _times(sin_part[k], sine[k], zero)
        out[k] = complex(re1 + re2, im1 + im2)


@njit(**_JIT)
def products_into(spectrum, factors, rows, out):
    """out[i, k] = factors[rows[i], k] spectrum[k], complex64, each factor real or imaginary."""
    for i in range(rows.shape[0]):
        factor = factors[rows[i]]
        field = out[i]
        for k in range(spectrum.shape[0]):
            h = spectrum[k]
            re, im = _times(factor[k], h.real, h.imag)
            field[k] = complex(re, im)
