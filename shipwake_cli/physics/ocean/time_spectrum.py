"""The tile's spectrum at a time, and its fields' spectra: numpy definitions, compiled passes.

``h(k, t) = S(k) cos(w t) + D(k) sin(w t)`` on the half plane (S and D from the
amplitudes, :meth:`~shipwake_cli.physics.ocean.OceanTile._prepare`), then each
field's spectrum ``F_r(k) h(k, t)`` for the factors ``F_r`` of height, slopes,
displacements and Jacobian. The numpy definitions (:func:`spectrum_numpy`,
:func:`field_spectra_numpy`) make a dozen passes over the tile's 0.5 M modes with
as many temporaries; :func:`spectrum` and :func:`field_spectra` make one
(:mod:`~shipwake_cli.physics.ocean.time_spectrum_kernels`) and give the same bits:

* the phase ``w t`` reduced to ``[0, 2 pi)`` with the same float64 operations,
  then rounded to float32;
* its cosine and sine are numpy's own float32 functions, called as before;
* numpy multiplies a complex64 by a float32 as by ``c + 0i``, and each of the
  tile's factors is real or imaginary. A complex product with a zero part has
  one nonzero product in each part, so it rounds once whatever numpy fuses into
  FMA instructions (the compiled pass multiplies and adds in float32 without
  fusing, the zero's products included, so signed zeros and NaN follow too).

``tests/physics/test_time_spectrum.py`` compares the two bit for bit. A factor
with two nonzero parts would make numpy's rounding depend on its FMA, so
:func:`field_spectra` leaves such factors to numpy.
"""

from __future__ import annotations

import numpy as np

TWO_PI = 2.0 * np.pi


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
    float32 cosine and sine (the arrays must be C-contiguous)."""
    from shipwake_cli.physics.ocean.time_spectrum_kernels import combine_into, phases_into

    flat_omega = omega.reshape(-1)
    phase = np.empty(flat_omega.shape, np.float32)
    phases_into(flat_omega, float(t_s), TWO_PI, phase)
    cosine = np.cos(phase)
    sine = np.sin(phase, out=phase)
    out = np.empty(omega.shape, np.complex64)
    combine_into(cos_part.reshape(-1), sin_part.reshape(-1), cosine, sine, out.reshape(-1))
    return out


def field_spectra_numpy(
    factors: np.ndarray, rows: tuple[int, ...], spectrum_: np.ndarray
) -> np.ndarray:
    """``factors[r] * spectrum_`` for r in ``rows``: (len(rows), N, M) complex64; the definition.

    factors : (n, N, M) complex64; spectrum_ : (N, M) complex64.
    """
    out = np.empty((len(rows), *spectrum_.shape), np.complex64)
    for i, row in enumerate(rows):
        np.multiply(factors[row], spectrum_, out=out[i])
    return out


def real_or_imaginary(factors: np.ndarray) -> np.ndarray:
    """Whether each of ``factors`` ((n, N, M) complex) has a part that is zero everywhere:
    (n,) bool."""
    flat = factors.reshape(factors.shape[0], -1)
    return np.all(flat.real == 0, axis=1) | np.all(flat.imag == 0, axis=1)


def field_spectra(
    factors: np.ndarray, rows: tuple[int, ...], spectrum_: np.ndarray, exact: np.ndarray
) -> np.ndarray:
    """:func:`field_spectra_numpy`, the same bits, in one compiled pass over the modes.

    exact : :func:`real_or_imaginary` of ``factors``; if any of ``rows`` is not, numpy
    multiplies them all. ``factors`` and ``spectrum_`` must be C-contiguous.
    """
    if not all(exact[r] for r in rows):
        return field_spectra_numpy(factors, rows, spectrum_)
    from shipwake_cli.physics.ocean.time_spectrum_kernels import products_into

    out = np.empty((len(rows), *spectrum_.shape), np.complex64)
    products_into(
        spectrum_.reshape(-1),
        factors.reshape(factors.shape[0], -1),
        np.asarray(rows, np.int64),
        out.reshape(len(rows), -1),
    )
    return out
