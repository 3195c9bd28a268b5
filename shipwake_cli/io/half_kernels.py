"""The compiled loop of :func:`shipwake_cli.io.half.to_half`."""

from __future__ import annotations

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic

_U32 = np.uint32
_TO_INF = np.float32(2.0**112)
_TO_ZERO = np.float32(2.0**-110)


@intrinsic
def _float_of_bits(typingctx, bits):
    """The float32 whose bits are the uint32 ``bits``."""

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.FloatType())

    return types.float32(types.uint32), codegen


@intrinsic
def _bits_of_float(typingctx, value):
    """The bits of the float32 ``value`` as a uint32."""

    def codegen(context, builder, signature, args):
        return builder.bitcast(args[0], ir.IntType(32))

    return types.uint32(types.float32), codegen


@njit(cache=True, nogil=True)
def float32_to_half_bits(src, dst):
    """``dst[i]`` = the IEEE half bits of float32 ``src[i]`` (round half to even)."""
    for i in range(src.shape[0]):
        f = src[i]
        base = (abs(f) * _TO_INF) * _TO_ZERO  # rounds the significand where a half would
        w = _bits_of_float(f)
        shl1 = _U32((w + w) & np.uint64(0xFFFFFFFF))  # the bits without the sign
        sign = w & _U32(0x80000000)
        bias = shl1 & _U32(0xFF000000)
        if bias < _U32(0x71000000):
            bias = _U32(0x71000000)
        base = _float_of_bits((bias >> _U32(1)) + _U32(0x07800000)) + base
        bits = _bits_of_float(base)
        finite = ((bits >> _U32(13)) & _U32(0x7C00)) + (bits & _U32(0x0FFF))
        half = _U32(0x7E00) if shl1 > _U32(0xFF000000) else finite
        dst[i] = np.uint16((sign >> _U32(16)) | half)
