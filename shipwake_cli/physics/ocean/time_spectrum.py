"""The tile's spectrum at a time: its numpy definition, and the same in compiled passes.

``h(k, t) = S(k) cos(w t) + D(k) sin(w t)`` on the half plane (S and D from the
amplitudes, :meth:`~shipwake_cli.physics.ocean.OceanTile._prepare`). The numpy
definition (:func:`spectrum_numpy`) makes a dozen passes over the tile's 0.5 M
modes with as many temporaries (7 ms at 1024^2; every frame computes one, and a
ship's spray one more for each of the 96 look-back times of a run's first frame).
:func:`spectrum` makes two compiled passes around numpy's own float32 cosine and
sine (:mod:`~shipwake_cli.physics.ocean.time_spectrum_kernels`, 3.7 ms) and gives
the same bits:

* the phase ``w t`` reduced to ``[0, 2 pi)`` with the same float64 operations,
  then rounded to float32;
* its cosine and sine are numpy's, called as before;
* numpy multiplies a complex64 by a float32 ``c`` as by ``c + 0i``, with fused
  multiply-adds on processors that have them; as one of each part's two products
  is then an exact zero, each part rounds once, which the compiled pass does
  too (signed zeros and underflow included: tested).

:func:`shifted_height_spectrum` is what the height's transform at shifted samples
multiplies next (``ones * (spectrum * factor)``: the shift, then the height's
spectral factor), in the same pass, block by block so the phases, cosines and
sines stay in the processor's cache: the same bits where numpy's complex
products are fused multiply-adds (checked once per process), and numpy's own
products elsewhere. The spray's look-back computes 96 of these at a run's first
frame, two threads at once, where the six passes over 4 MB arrays were bound by
memory.

``tests/physics/test_time_spectrum.py`` compares them bit for bit.
"""

from __future__ import annotations

from functools import cache

import numpy as np

TWO_PI = 2.0 * np.pi
BLOCK_MODES = 32768
"""Modes per block of :func:`shifted_height_spectrum`: its arrays' blocks, 1.5 MB, fit a
core's cache."""


def spectrum_numpy(
    omega: np.ndarray, cos_part: np.ndarray, sin_part: np.ndarray, t_s: float
) -> np.ndarray:
    """``cos_part cos(w t) + sin_part sin(w t)``: the definition.

    omega : w(k), (N, M) float64 rad/s; cos_part, sin_part : (N, M) complex64;
    t_s : s. Returns (N, M) complex64. The phase is reduced in float64 and its
    cosine and sine taken in float32 (vectorised: a tenth of the float64 cost;
    the phase error of the rounding is < 3e-7 rad).
    """
    phase = omega * float(t_s)
    phase -= TWO_PI * np.floor(phase / TWO_PI)
    phase32 = phase.astype(np.float32)
    return cos_part * np.cos(phase32) + sin_part * np.sin(phase32)


def spectrum(
    omega: np.ndarray, cos_part: np.ndarray, sin_part: np.ndarray, t_s: float
) -> np.ndarray:
    """:func:`spectrum_numpy`, the same bits, in one compiled pass each side of numpy's
    float32 cosine and sine."""
    from shipwake_cli.physics.ocean.time_spectrum_kernels import combine_into, phases_into

    flat_omega = np.ascontiguousarray(omega).reshape(-1)
    phase = np.empty(flat_omega.shape, np.float32)
    phases_into(flat_omega, float(t_s), TWO_PI, phase)
    cosine = np.cos(phase)
    sine = np.sin(phase, out=phase)
    out = np.empty(omega.shape, np.complex64)
    parts = (np.ascontiguousarray(p).reshape(-1) for p in (cos_part, sin_part))
    combine_into(*parts, cosine, sine, out.reshape(-1))
    return out


@cache
def numpy_products_fused() -> bool:
    """Whether numpy multiplies complex64 arrays with fused multiply-adds here (its SIMD
    loop on processors with FMA), as the compiled products do: checked on values whose
    products round differently unfused, and on an array with a tail."""
    from shipwake_cli.physics.ocean.time_spectrum_kernels import times_into

    rng = np.random.default_rng(0)
    a, b = (
        (rng.standard_normal(67) + 1j * rng.standard_normal(67)).astype(np.complex64)
        for _ in range(2)
    )
    out = np.empty_like(a)
    times_into(a, b, out)
    return bool(np.array_equal((a * b).view(np.uint32), out.view(np.uint32)))


def shifted_height_spectrum(
    omega: np.ndarray,
    cos_part: np.ndarray,
    sin_part: np.ndarray,
    t_s: float,
    factor: np.ndarray,
) -> np.ndarray:
    """``ones * (spectrum(omega, cos_part, sin_part, t_s) * factor)``, the same bits.

    factor : (N, M) complex64, the shift's spectral factor. Returns (N, M) complex64:
    the spectrum the height's transform at shifted samples takes.
    """
    if not numpy_products_fused():
        return np.ones_like(factor) * (spectrum(omega, cos_part, sin_part, t_s) * factor)
    from shipwake_cli.physics.ocean.time_spectrum_kernels import combine_shifted_into, phases_into

    w, s, d, f = (np.ascontiguousarray(a).reshape(-1) for a in (omega, cos_part, sin_part, factor))
    out = np.empty(omega.shape, np.complex64)
    flat = out.reshape(-1)
    phase = np.empty(min(BLOCK_MODES, len(w)), np.float32)
    cosine = np.empty_like(phase)
    for start in range(0, len(w), BLOCK_MODES):
        block = slice(start, min(start + BLOCK_MODES, len(w)))
        p, c = phase[: block.stop - start], cosine[: block.stop - start]
        phases_into(w[block], float(t_s), TWO_PI, p)
        np.cos(p, out=c)
        np.sin(p, out=p)
        combine_shifted_into(s[block], d[block], c, p, f[block], flat[block])
    return out
