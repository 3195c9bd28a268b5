"""The compiled byte pass of :mod:`shipwake_cli.io.exr_zip`: OpenEXR's ZIP pre-filter."""

from __future__ import annotations

import numpy as np
from numba import njit

_U8 = np.uint8
_U16 = np.uint16


@njit(cache=True, nogil=True)
def zip_prefilter(words, block_words, out):
    """``out`` = OpenEXR's ZIP pre-filter of each block of ``block_words`` byte pairs (the
    last block may be shorter): the block's even bytes then its odd bytes, each replaced
    by its difference from the byte before it plus 128, modulo 256; the first byte as is.

    words : (n,) uint16, the packed bytes in pairs (little-endian: the low byte is the even
    one); out : (2 n,) uint8. OpenEXR's ``internal_zip_deconstruct_bytes`` for blocks of
    an even number of bytes, as every block of half and float pixels is; read by pairs so
    the loop vectorises (``tests/io/test_exr_zip.py``).
    """
    n = words.shape[0]
    for start in range(0, n, block_words):
        w = min(block_words, n - start)
        src = words[start : start + w]
        even = out[2 * start : 2 * start + w]
        odd = out[2 * start + w : 2 * start + 2 * w]
        even[0] = _U8(src[0])
        # the first odd byte follows the block's last even byte
        odd[0] = _U8(_U8(src[0] >> _U16(8)) - _U8(src[w - 1]) + _U8(128))
        for k in range(1, w):
            now = src[k]
            before = src[k - 1]
            even[k] = _U8(_U8(now) - _U8(before) + _U8(128))
            odd[k] = _U8(_U8(now >> _U16(8)) - _U8(before >> _U16(8)) + _U8(128))
