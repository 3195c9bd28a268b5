"""float32 to IEEE half floats, compiled: the bits of numpy's cast, ten times faster.

Written after Marat Dukhan's FP16 library (``fp16_ieee_from_fp32_value``):
the float's magnitude is scaled so that the floating-point unit's own
round-to-nearest-even rounds the significand to half precision (subnormals
and overflow to infinity included), then the half's exponent and significand
are read off the bits. Without branches, so the loop is vectorised. Every
finite value and infinity gives numpy's ``astype(np.float16)`` bits (checked
over a sweep of float32 bit patterns in ``tests/io/test_half.py``); a NaN
gives the quiet NaN 0x7E00 with its sign (numpy keeps part of the payload).
"""

from __future__ import annotations

import numpy as np


def to_half(array: np.ndarray) -> np.ndarray:
    """``np.ascontiguousarray(array, dtype=np.float16)``, compiled for float32 arrays (any
    other dtype goes through numpy: float64 rounded to float32 first could round twice)."""
    if array.dtype != np.float32:
        return np.ascontiguousarray(array, dtype=np.float16)
    from shipwake_cli.io.half_kernels import float32_to_half_bits  # numba starts on first use

    src = np.ascontiguousarray(array)
    out = np.empty(src.shape, np.uint16)
    float32_to_half_bits(src.reshape(-1), out.reshape(-1))
    return out.view(np.float16)
