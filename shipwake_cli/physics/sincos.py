"""``sin_cos(x)``: the sine and cosine of one argument in compiled kernels.

Where the C library is glibc, its ``sincos`` computes both with one argument
reduction, in about half the time of ``sin`` and ``cos`` called apart, and gives
their bits (glibc computes all three with the same code; the test suite compares
them). Elsewhere ``sin_cos`` is ``math.sin`` and ``math.cos``.
"""

from __future__ import annotations

import ctypes
import math
import platform

from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic


def _glibc_sincos() -> bool:
    """Whether this process's C library is glibc and exports ``sincos``."""
    if platform.libc_ver()[0] != "glibc":
        return False
    try:
        return hasattr(ctypes.CDLL("libm.so.6"), "sincos")
    except OSError:
        return False


HAS_SINCOS = _glibc_sincos()
"""Whether :func:`sin_cos` calls glibc's ``sincos``."""


@intrinsic
def _sincos(typingctx, x):
    """glibc's ``sincos(x)`` as a (sin, cos) pair of float64."""
    if not isinstance(x, types.Float):
        return None
    sig = types.UniTuple(types.float64, 2)(types.float64)

    def codegen(context, builder, signature, args):
        dbl = ir.DoubleType()
        fnty = ir.FunctionType(ir.VoidType(), [dbl, dbl.as_pointer(), dbl.as_pointer()])
        fn = cgutils.get_or_insert_function(builder.module, fnty, "sincos")
        sin, cos = cgutils.alloca_once(builder, dbl), cgutils.alloca_once(builder, dbl)
        builder.call(fn, [args[0], sin, cos])
        values = [builder.load(sin), builder.load(cos)]
        return context.make_tuple(builder, signature.return_type, values)

    return sig, codegen


if HAS_SINCOS:

    @njit(cache=True, nogil=True, inline="always")
    def sin_cos(x):
        """(sin x, cos x) of a float64, from one call of glibc's ``sincos``."""
        return _sincos(x)

else:

    @njit(cache=True, nogil=True, inline="always")
    def sin_cos(x):
        """(sin x, cos x) of a float64."""
        return math.sin(x), math.cos(x)
