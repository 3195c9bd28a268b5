"""Compiled passes of :func:`~shipwake_cli.physics.ocean.time_spectrum.spectrum`: the
phases, and the spectrum from their cosines and sines.

Each repeats the numpy definition's float operations in its order, so the same bits.
numpy multiplies complex64 arrays with fused multiply-adds (its SIMD loop for
processors with FMA): ``re = fma(a.re, b.re, -(a.im b.im))``,
``im = fma(a.re, b.im, a.im b.re)``, the second products rounded first. Here ``b``
is ``c + 0i``, so in each part the product or the addend is an exact zero, and
:func:`_fma` is then that fused multiply-add: the float32 product is exact in
float64, adding a zero rounds nothing, and the one rounding is float64's to
float32, signed zeros and underflow included. :func:`combine_shifted_into` also
repeats two products of complex64 arrays, where neither part is a zero: there
:func:`_fma32` is LLVM's fused multiply-add (one rounding, on any processor), and
the caller checks that numpy's products are fused on this one
(:func:`~shipwake_cli.physics.ocean.time_spectrum.numpy_products_fused`).
"""

from __future__ import annotations

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}


@njit(**_JIT, inline="always")
def _fma(a, b, c):
    """``a b + c`` rounded once to float32, for float32 ``a``, ``b``, ``c`` of which
    ``a b`` or ``c`` is an exact zero (numba has no fused multiply-add of its own)."""
    return np.float32(np.float64(a) * np.float64(b) + np.float64(c))


@intrinsic
def _fma32(typingctx, a, b, c):
    """``a b + c`` for float32 ``a``, ``b``, ``c``, rounded once (LLVM's ``llvm.fma.f32``)."""
    f32 = ir.FloatType()

    def codegen(context, builder, signature, args):
        fma = builder.module.declare_intrinsic("llvm.fma", [f32], ir.FunctionType(f32, [f32] * 3))
        return builder.call(fma, args)

    return types.float32(types.float32, types.float32, types.float32), codegen


@njit(**_JIT, inline="always")
def _times(ar, ai, br, bi):
    """numpy's complex64 product ``(ar + ai i) (br + bi i)`` (its fused loop) as (re, im)."""
    return _fma32(ar, br, -(ai * bi)), _fma32(ar, bi, ai * br)


@njit(**_JIT)
def times_into(a, b, out):
    """out[k] = a[k] b[k] for complex64 arrays, as numpy's fused loop (for its check)."""
    for k in range(out.shape[0]):
        re, im = _times(a[k].real, a[k].imag, b[k].real, b[k].imag)
        out[k] = complex(re, im)


@njit(**_JIT, inline="always")
def _times_real(a, c):
    """numpy's complex64 product ``a (c + 0i)`` as (re, im) float32."""
    zero = np.float32(0.0)
    return _fma(a.real, c, -(a.imag * zero)), _fma(a.real, zero, a.imag * c)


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
    for k in range(out.shape[0]):
        re1, im1 = _times_real(cos_part[k], cosine[k])
        re2, im2 = _times_real(sin_part[k], sine[k])
        out[k] = complex(re1 + re2, im1 + im2)


@njit(**_JIT)
def combine_shifted_into(cos_part, sin_part, cosine, sine, factor, out):
    """out[k] = (1 + 0i) (h[k] factor[k]), h[k] as :func:`combine_into`'s: the spectrum,
    then ``spectrum * factor`` and ``ones * shifted`` as numpy multiplies them."""
    one, zero = np.float32(1.0), np.float32(0.0)
    for k in range(out.shape[0]):
        re1, im1 = _times_real(cos_part[k], cosine[k])
        re2, im2 = _times_real(sin_part[k], sine[k])
        sr, si = _times(re1 + re2, im1 + im2, factor[k].real, factor[k].imag)
        re, im = _times(one, zero, sr, si)
        out[k] = complex(re, im)
