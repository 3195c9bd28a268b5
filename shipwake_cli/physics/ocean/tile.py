"""The ambient sea: Tessendorf's FFT ocean on a periodic tile, tiled over the world.

The tile
    A square of ``tile_size_m`` (L) metres and ``tile_cells`` (N) points a side.
    Tile arrays are indexed ``[iy, ix]``; pixel ``(iy, ix)`` samples the point
    ``x = ix L/N``, ``y = iy L/N`` of the world, in metres, so **row index grows
    with world +y (north)** and column index with +x (east) -- the transpose of
    an image's north-up row order. Tile pixel (0, 0) sits at world (0, 0) and
    the tile repeats with period L in x and y: world point (x, y) takes the tile
    value at ``(x mod L, y mod L)``.

The sea
    ``height(x, t) = sum_k h(k, t) exp(i k . x)`` over ``k = 2 pi (mx, my) / L``,
    ``h(k, t) = h0(k) exp(-i w t) + conj(h0(-k)) exp(+i w t)``,
    ``w^2 = g |k| tanh(|k| d)``. With this sign the component ``h0(k)``
    travels toward +k, so a spectrum drawn around the wind direction travels
    downwind (method.md pitfall 2). ``h0(k) = (xi_r + i xi_i) sqrt(F(k) dk^2 / 4)``
    with ``F`` the directional wavenumber density (m^4) and ``dk = 2 pi / L``:
    the variance ``sum_k (|h0(k)|^2 + |h0(-k)|^2)`` is then ``sum F dk^2``, the
    integral of the spectrum over the resolved band (pitfall 1). Frequency
    spectra become ``F(k, theta) = S(w(k)) c_g(k) D(theta) / k``.

Band
    Modes with ``m_min <= |(mx, my)| < m_max`` are kept, a ring in the k plane:
    ``m_max = L / min_wavelength_m`` (default N/2, the Nyquist circle: the
    square's corners are dropped, so resolution is the same in every direction),
    ``m_min = L / max_wavelength_m`` (default 1: all but the mean). The Nyquist
    row and column are never used, so the field is exactly real.

Shifted samples
    ``fields(t, shift_m=(sx, sy))`` samples the same sea at the points
    ``(x + sx, y + sy)`` of the tile grid: each mode is multiplied by
    ``exp(i k . s)`` before the inverse FFT, which is exact for a band-limited
    field (no interpolation). A Nyquist mode (mx or my = -N/2) cannot be
    shifted on an N-point grid (its samples would turn imaginary; a half-cell
    shift zeroes them), so its factor is 0: nothing is lost, because the band
    never holds it. The Blender cache samples the tile at cell centres, a
    shift of half a cell both ways (``OceanStage.tile_fields``).

Choppy displacement and foam
    ``(dx, dy) = sum_k i lambda (k / |k|) h(k, t) exp(i k . x)``, lambda =
    ``choppiness``. For one component ``a cos(k x - w t)`` this is
    ``dx = -lambda a sin(k x - w t)``: points move toward the crests, which
    sharpen, while troughs flatten (pitfall 3; osgOcean writes the same with a
    negative choppy factor). The surface point of tile pixel x is
    ``(x + dx, y + dy, height)``. The Jacobian of ``x -> x + d`` has entries
    ``jxx = 1 + d dx/dx``, ``jyy = 1 + d dy/dy``, ``jxy = d dx/dy = d dy/dx``;
    it folds (``J = jxx jyy - jxy^2 < 0``) where the smaller eigenvalue
    ``J- < 0``; for one component ``J_min = 1 - lambda k a``. Foam is
    ``clip((foam_threshold - J-) / foam_fade, 0, 1)``: 0 while the surface is
    compressed less than to ``foam_threshold`` of its length along its most
    compressed direction, rising linearly to 1 at ``foam_threshold - foam_fade``
    (defaults 0.8 and 0.3: foam starts at J- = 0.8 and is full from J- = 0.5,
    so every fold, J- < 0, is white). Blender's modifier maps J- the same way
    (``coverage - 0.005 J-``, clamped, squared) but accumulates foam over the
    frames it bakes; shipwake's foam is a function of the frame alone.

Seeding
    The Gaussian pair of mode (mx, my) comes from
    :func:`shipwake_cli.physics.ocean.modehash.mode_gaussians` keyed by
    (seed, mx, my): the same mode gets the same numbers whatever N, so a
    preview tile and a final tile of the same L show the same large waves.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.fft

from shipwake_cli.physics.ocean import spectra as spectra
from shipwake_cli.physics.ocean import time_spectrum
from shipwake_cli.physics.ocean.height_rows import HeightRows, column_pass
from shipwake_cli.physics.ocean.modehash import mode_gaussians
from shipwake_cli.physics.ocean.surface import normals_from_tangents
from shipwake_cli.physics.threads import in_parallel, row_blocks

SPECTRA = ("phillips", "pierson-moskowitz", "jonswap", "tma", "none")
SPREADINGS = ("donelan-banner", "cos-2s", "mitsuyasu")
FOAM_THRESHOLD = 0.8
"""Default J- below which foam starts (the surface compressed to 80 %)."""
FOAM_FADE = 0.3
"""Default drop of J- over which foam rises from 0 to 1 (full at J- = 0.5)."""


@dataclass(frozen=True)
class OceanParams:
    """Parameters of the ambient sea (SI units; defaults in brackets).

    spectrum : 'phillips' | 'pierson-moskowitz' | 'jonswap' | 'tma' | 'none'
    wind_speed_mps : U10, wind at 10 m, m/s [7]; 0 gives a flat sea
    wind_direction_deg : direction the wind blows toward, deg CCW from +x [0]
    tile_size_m : edge L of the periodic tile, m [500]
    tile_cells : points N along a tile edge, even, >= 8 [512]
    choppiness : horizontal displacement factor lambda >= 0 [1]
    depth_m : water depth, m, or None for deep water [None]
    fetch_m : fetch for jonswap and tma, m [100 km]
    seed : integer seed (taken modulo 2^64) [0]
    gamma, sigma_a, sigma_b : JONSWAP peak enhancement and widths [3.3, 0.07, 0.09]
    spreading : 'donelan-banner' | 'cos-2s' | 'mitsuyasu' (cos-2s with
        Mitsuyasu's s(w)), for the frequency spectra ['donelan-banner']
    spreading_s : exponent s of 'cos-2s' [10, Goda's value for wind sea]
    phillips_amplitude : Phillips A; None calibrates it to the
        Pierson-Moskowitz variance for the same U10 [None]
    phillips_small_wave_ratio : l / L of Phillips' small-wave cut [0.01, osgOcean]
    phillips_upwind_factor : factor on Phillips waves against the wind [0.25, osgOcean]
    min_wavelength_m, max_wavelength_m : band limits, m [None: 2 cells, L]
    foam_threshold, foam_fade : J- where foam starts, and the J- drop over
        which it rises to 1 [0.8, 0.3]
    loop_period_s : if set, w is rounded to a multiple of 2 pi / T (at least
        one), so the sea repeats after T seconds (Tessendorf sec. 4.3) [None]
    """

    spectrum: str = "pierson-moskowitz"
    wind_speed_mps: float = 7.0
    wind_direction_deg: float = 0.0
    tile_size_m: float = 500.0
    tile_cells: int = 512
    choppiness: float = 1.0
    depth_m: float | None = None
    fetch_m: float = 100_000.0
    seed: int = 0
    gamma: float = 3.3
    sigma_a: float = 0.07
    sigma_b: float = 0.09
    spreading: str = "donelan-banner"
    spreading_s: float = 10.0
    phillips_amplitude: float | None = None
    phillips_small_wave_ratio: float = 0.01
    phillips_upwind_factor: float = 0.25
    min_wavelength_m: float | None = None
    max_wavelength_m: float | None = None
    foam_threshold: float = FOAM_THRESHOLD
    foam_fade: float = FOAM_FADE
    loop_period_s: float | None = None

    def __post_init__(self) -> None:
        _validate(self)

    @property
    def is_flat(self) -> bool:
        """True when the sea is exactly flat (spectrum 'none' or no wind)."""
        return self.spectrum == "none" or self.wind_speed_mps == 0.0

    @property
    def cell_m(self) -> float:
        """Tile cell size L / N, m."""
        return self.tile_size_m / self.tile_cells


def _validate(p: OceanParams) -> None:
    """Raise ValueError on parameters outside their ranges."""
    problems = []
    if p.spectrum not in SPECTRA:
        problems.append(f"spectrum must be one of {SPECTRA}, not {p.spectrum!r}")
    if p.spreading not in SPREADINGS:
        problems.append(f"spreading must be one of {SPREADINGS}, not {p.spreading!r}")
    if p.tile_cells < 8 or p.tile_cells % 2:
        problems.append(f"tile_cells must be even and >= 8, not {p.tile_cells}")
    positive = {
        "tile_size_m": p.tile_size_m,
        "fetch_m": p.fetch_m,
        "sigma_a": p.sigma_a,
        "sigma_b": p.sigma_b,
        "spreading_s": p.spreading_s,
        "foam_fade": p.foam_fade,
        "depth_m": p.depth_m,
        "min_wavelength_m": p.min_wavelength_m,
        "max_wavelength_m": p.max_wavelength_m,
        "loop_period_s": p.loop_period_s,
        "phillips_amplitude": p.phillips_amplitude,
    }
    problems += [
        f"{k} must be > 0, not {v}" for k, v in positive.items() if v is not None and not v > 0
    ]
    non_negative = {
        "wind_speed_mps": p.wind_speed_mps,
        "choppiness": p.choppiness,
        "phillips_small_wave_ratio": p.phillips_small_wave_ratio,
        "phillips_upwind_factor": p.phillips_upwind_factor,
    }
    problems += [f"{k} must be >= 0, not {v}" for k, v in non_negative.items() if not v >= 0]
    if not p.gamma >= 1:
        problems.append(f"gamma must be >= 1, not {p.gamma}")
    if not math.isfinite(p.wind_direction_deg):
        problems.append("wind_direction_deg must be finite")
    if problems:
        raise ValueError("; ".join(problems))


def mode_indices(tile_cells: int) -> tuple[np.ndarray, np.ndarray]:
    """Integer wavenumber indices (mx, my) of the full FFT plane, two (N, N) int64.

    Axis 0 is my and axis 1 mx, both in FFT order (0, 1, ..., N/2-1, -N/2, ..., -1).
    """
    m = np.fft.fftfreq(tile_cells, d=1.0 / tile_cells).round().astype(np.int64)
    my, mx = np.meshgrid(m, m, indexing="ij")
    return mx, my


def negated_modes(values: np.ndarray) -> np.ndarray:
    """``values`` at the opposite modes: ``out[iy, ix] = values[-iy % N, -ix % N]`` for an
    (N, N) array in FFT order (a reversal and a roll: copies, no index arrays)."""
    return np.roll(values[::-1, ::-1], 1, axis=(0, 1))


def mode_variance(params: OceanParams, mx: np.ndarray, my: np.ndarray) -> np.ndarray:
    """The variance each mode (mx, my) carries, m^2: ``F dk^2`` inside the band, else 0.

    (N, N) float64, computed in row blocks on threads side by side: each mode's value is
    its own (elementwise operations), so the same bits as one pass over the whole plane.
    """
    dk = 2.0 * np.pi / float(params.tile_size_m)
    variance = np.empty(mx.shape)

    def block(rows: tuple[int, int]) -> None:
        part = slice(*rows)
        x, y = mx[part], my[part]
        density = directional_density(params, dk * x, dk * y)
        variance[part] = np.where(band_mask(params, x, y), density * dk * dk, 0.0)

    in_parallel(block, row_blocks(mx.shape[0]))
    return variance


def _amplitudes(xi_r: np.ndarray, xi_i: np.ndarray, variance: np.ndarray) -> np.ndarray:
    """``h0 = (xi_r + i xi_i) sqrt(variance / 4)``, (N, N) complex128, in row blocks on
    threads (elementwise: the same bits)."""
    h0 = np.empty(variance.shape, np.complex128)

    def block(rows: tuple[int, int]) -> None:
        part = slice(*rows)
        h0[part] = (xi_r[part] + 1j * xi_i[part]) * np.sqrt(0.25 * variance[part])

    in_parallel(block, row_blocks(variance.shape[0]))
    return h0


def band_mask(params: OceanParams, mx: np.ndarray, my: np.ndarray) -> np.ndarray:
    """Modes the tile keeps: ``m_min <= |m| < m_max`` (see the module notes), bool."""
    n = params.tile_cells
    m_max = n / 2
    if params.min_wavelength_m is not None:
        m_max = min(m_max, params.tile_size_m / params.min_wavelength_m)
    m_min = 1.0
    if params.max_wavelength_m is not None:
        m_min = max(m_min, params.tile_size_m / params.max_wavelength_m)
    m2 = (mx * mx + my * my).astype(np.float64)
    return (m2 >= m_min * m_min) & (m2 < m_max * m_max)


def _frequency_spectrum(params: OceanParams, omega: np.ndarray) -> tuple[np.ndarray, float]:
    """S(omega) (m^2 s/rad) of a frequency spectrum and its peak frequency (rad/s)."""
    u = params.wind_speed_mps
    if params.spectrum == "pierson-moskowitz":
        return spectra.pierson_moskowitz(omega, u), spectra.pierson_moskowitz_peak(u)
    shape = (params.gamma, params.sigma_a, params.sigma_b)
    peak = spectra.jonswap_peak(u, params.fetch_m)
    if params.spectrum == "jonswap":
        return spectra.jonswap(omega, u, params.fetch_m, *shape), peak
    return spectra.tma(omega, u, params.fetch_m, params.depth_m, *shape), peak


def _spreading(
    params: OceanParams, theta: np.ndarray, omega: np.ndarray, peak: float
) -> np.ndarray:
    """D(theta; omega), 1/rad, for the chosen spreading model."""
    if params.spreading == "donelan-banner":
        return spectra.donelan_banner_spreading(theta, omega / peak)
    if params.spreading == "mitsuyasu":
        s = spectra.mitsuyasu_s(omega, peak, params.wind_speed_mps)
        return spectra.cos_2s_spreading(theta, np.maximum(s, 1e-6))
    return spectra.cos_2s_spreading(theta, params.spreading_s)


def phillips_amplitude(params: OceanParams) -> float:
    """Phillips A in use: as given, or calibrated to the Pierson-Moskowitz variance."""
    if params.phillips_amplitude is not None:
        return params.phillips_amplitude
    return spectra.phillips_calibrated_amplitude(
        params.phillips_small_wave_ratio, params.phillips_upwind_factor
    )


def directional_density(
    params: OceanParams, kx_rad_m: np.ndarray, ky_rad_m: np.ndarray
) -> np.ndarray:
    """Variance density of the sea in the wavenumber plane, m^4 (0 at k = 0).

    Phillips directly; a frequency spectrum as ``S(w(k)) c_g(k) D(theta) / k``,
    theta the wave direction from the wind's, so ``integral F d^2k = m0``.
    """
    kx = np.asarray(kx_rad_m, dtype=np.float64)
    ky = np.asarray(ky_rad_m, dtype=np.float64)
    wind = math.radians(params.wind_direction_deg)
    if params.is_flat:
        return np.zeros(np.broadcast(kx, ky).shape)
    if params.spectrum == "phillips":
        return spectra.phillips(
            kx, ky, params.wind_speed_mps, wind, phillips_amplitude(params),
            params.phillips_small_wave_ratio, params.phillips_upwind_factor,
        )  # fmt: skip
    k = np.hypot(kx, ky)
    k_safe = np.where(k > 0, k, 1.0)
    omega = spectra.dispersion_omega(k_safe, params.depth_m)
    s_omega, peak = _frequency_spectrum(params, omega)
    theta = np.arctan2(ky, kx) - wind
    spread = _spreading(params, theta, omega, peak)
    density = s_omega * spectra.group_velocity(k_safe, params.depth_m) * spread / k_safe
    return np.where(k > 0, density, 0.0)


def foam_from_j_minus(j_minus: np.ndarray, threshold: float, fade: float) -> np.ndarray:
    """Foam coverage 0..1: ``clip((threshold - J-) / fade, 0, 1)``, float32."""
    foam = (np.float32(threshold) - np.asarray(j_minus, dtype=np.float32)) / np.float32(fade)
    return np.clip(foam, 0.0, 1.0).astype(np.float32, copy=False)


@dataclass(frozen=True, eq=False)
class TileFields:
    """One frame of the tile on its own periodic grid: (N, N) float32 arrays.

    Indexed ``[iy, ix]`` with row iy at ``y = iy L/N`` (north-going rows), see
    the module notes. The surface point of pixel (iy, ix) is
    ``(x + dx_m, y + dy_m, height_m)``.

    height_m : vertical displacement, m
    dx_m, dy_m : choppy horizontal displacement toward +x, +y, m
    slope_x, slope_y : d height / dx, d height / dy in the parameter plane, 1
    jxx, jyy, jxy : Jacobian entries of the horizontal map ``x -> x + d``, 1
    cell_m : tile cell L / N, m
    """

    height_m: np.ndarray
    dx_m: np.ndarray
    dy_m: np.ndarray
    slope_x: np.ndarray
    slope_y: np.ndarray
    jxx: np.ndarray
    jyy: np.ndarray
    jxy: np.ndarray
    cell_m: float

    def jacobian(self) -> np.ndarray:
        """Determinant ``J = jxx jyy - jxy^2``; folding where J < 0."""
        return self.jxx * self.jyy - self.jxy * self.jxy

    def j_minus(self) -> np.ndarray:
        """Smaller eigenvalue of the (symmetric) Jacobian matrix, J-."""
        return _j_minus(self.jxx, self.jyy, self.jxy)

    def normals(self) -> np.ndarray:
        """Unit normals of the displaced tile surface, (N, N, 3) float32 (x, y, z up)."""
        return normals_from_tangents(
            (self.jxx, self.jxy, self.slope_x), (self.jxy, self.jyy, self.slope_y)
        )

    def foam(self, threshold: float = FOAM_THRESHOLD, fade: float = FOAM_FADE) -> np.ndarray:
        """Foam 0..1 from J- (:func:`foam_from_j_minus`), (N, N) float32: a compiled pass,
        row blocks on threads, with the bits of those numpy operations."""
        from shipwake_cli.physics.ocean.surface_kernels import tile_foam

        out = np.empty(self.jxx.shape, np.float32)
        ramp = np.array([threshold, fade], np.float32)
        parts = [np.asarray(a, np.float32) for a in (self.jxx, self.jyy, self.jxy)]
        in_parallel(lambda b: tile_foam(*parts, ramp, *b, out), row_blocks(out.shape[0]))
        return out


def _j_minus(jxx: np.ndarray, jyy: np.ndarray, jxy: np.ndarray) -> np.ndarray:
    """Smaller eigenvalue of the symmetric matrix [[jxx, jxy], [jxy, jyy]]."""
    mean = 0.5 * (jxx + jyy)
    half_diff = 0.5 * (jxx - jyy)
    return mean - np.sqrt(half_diff * half_diff + jxy * jxy)


def _flat_fields(n: int, cell_m: float) -> TileFields:
    """Fields of still water (separate arrays, so callers may modify them)."""
    zeros = [np.zeros((n, n), dtype=np.float32) for _ in range(6)]
    ones = [np.ones((n, n), dtype=np.float32) for _ in range(2)]
    return TileFields(*zeros[:5], *ones, zeros[5], cell_m)


class OceanTile:
    """The periodic ocean tile of one OceanParams: amplitudes drawn once, frames on demand.

    Attributes: ``params``, ``size_m`` (L), ``cells`` (N), ``cell_m`` (L/N),
    ``mode_variance_m2`` ((N, N) float64, FFT order, the expected variance each
    mode carries, ``F dk^2`` for drawn seas), ``variance_m2`` (their sum, m^2),
    ``h0`` ((N, N) complex128 amplitudes, FFT order, or None when flat).
    """

    def __init__(self, params: OceanParams) -> None:
        self._init_geometry(params)
        if params.is_flat:
            self.h0 = None
            self.mode_variance_m2 = np.zeros((self.cells, self.cells))
            return
        mx, my = mode_indices(self.cells)
        variance = mode_variance(params, mx, my)
        xi_r, xi_i = mode_gaussians(params.seed, mx, my)
        self.mode_variance_m2 = variance
        self._prepare(_amplitudes(xi_r, xi_i, variance))

    @classmethod
    def from_amplitudes(cls, params: OceanParams, h0: np.ndarray) -> OceanTile:
        """A tile with given amplitudes h0(k): (N, N) complex, FFT order as :func:`mode_indices`.

        The band and spectrum of ``params`` are ignored (its time, depth,
        choppiness and loop period are used); modes on the Nyquist row and
        column are set to 0. Meant for single-component checks and custom seas.
        """
        tile = cls.__new__(cls)
        tile._init_geometry(params)
        amp = np.array(h0, dtype=np.complex128)
        if amp.shape != (tile.cells, tile.cells):
            raise ValueError(f"h0 must have shape {(tile.cells, tile.cells)}, not {amp.shape}")
        amp[tile.cells // 2, :] = 0.0
        amp[:, tile.cells // 2] = 0.0
        amp[0, 0] = 0.0
        tile.mode_variance_m2 = 2.0 * np.abs(amp) ** 2
        tile._prepare(amp)
        return tile

    def _init_geometry(self, params: OceanParams) -> None:
        self.params = params
        self.size_m = float(params.tile_size_m)
        self.cells = int(params.tile_cells)
        self.cell_m = self.size_m / self.cells
        self._shift_factors: dict[tuple[float, float], np.ndarray] = {}

    @property
    def variance_m2(self) -> float:
        """Expected variance of the height field, m^2 (``Hs = 4 sqrt``)."""
        return float(np.sum(self.mode_variance_m2))

    def _prepare(self, h0: np.ndarray) -> None:
        """Half-plane (rfft layout) amplitudes, frequencies and derivative multipliers."""
        n, half = self.cells, self.cells // 2 + 1
        self.h0 = h0
        mx, my = mode_indices(n)
        h0p, h0m = h0[:, :half], np.conj(negated_modes(h0)[:, :half])
        self._sum = (h0p + h0m).astype(np.complex64)
        self._diff = (-1j * (h0p - h0m)).astype(np.complex64)
        dk = 2.0 * np.pi / self.size_m
        kx, ky = dk * mx[:, :half], dk * my[:, :half]
        self._k = np.hypot(kx, ky)
        self._omega = _frame_frequencies(self._k, self.params)
        self._multipliers = _multipliers(kx, ky, self._k, self.params.choppiness)

    def spectrum_at(self, t_s: float) -> np.ndarray:
        """``h(k, t)`` on the half plane (kx >= 0), (N, N/2 + 1) complex64
        (:func:`~shipwake_cli.physics.ocean.time_spectrum.spectrum`)."""
        return time_spectrum.spectrum(self._omega, self._sum, self._diff, t_s)

    def fields(
        self,
        t_s: float,
        max_wavenumber_rad_m: float | None = None,
        workers: int = -1,
        spectrum: np.ndarray | None = None,
        shift_m: tuple[float, float] | None = None,
    ) -> TileFields:
        """The tile at time ``t_s`` (s): one batched real inverse FFT of all fields.

        max_wavenumber_rad_m : drop modes with |k| >= this (anti-aliasing for
            coarser sampling); None keeps the whole band.
        workers : threads for scipy.fft (-1: all cores). The result does not
            depend on it.
        spectrum : :meth:`spectrum_at` of ``t_s`` if the caller has it already.
        shift_m : (sx, sy), m: pixel (iy, ix) then holds the sea at
            ``x = ix L/N + sx``, ``y = iy L/N + sy`` (see "Shifted samples" in
            the module notes); None is no shift.
        """
        if self.h0 is None:
            return _flat_fields(self.cells, self.cell_m)
        h_t = self.spectrum_at(t_s) if spectrum is None else spectrum
        if shift_m is not None:
            h_t = self.shifted(h_t, shift_m)
        rows = tuple(range(len(self._multipliers)))
        out = self.transform(t_s, rows, max_wavenumber_rad_m, workers, h_t)
        return _assemble(out, self.cells, self.cell_m)

    def shifted(self, spectrum: np.ndarray, shift_m: tuple[float, float]) -> np.ndarray:
        """A half-plane ``spectrum`` whose samples are moved by ``shift_m`` (as in
        :meth:`fields`); each shift's factor is computed once."""
        if shift_m == (0.0, 0.0):
            return spectrum
        return spectrum * self._shift_factor(shift_m)

    def _shift_factor(self, shift_m: tuple[float, float]) -> np.ndarray:
        """:meth:`shift_factor`, computed once for each of the last few shifts."""
        factor = self._shift_factors.get(shift_m)
        if factor is None:
            if len(self._shift_factors) > 3:
                self._shift_factors.clear()
            factor = self._shift_factors[shift_m] = self.shift_factor(shift_m)
        return factor

    def shift_factor(self, shift_m: tuple[float, float]) -> np.ndarray:
        """``exp(i k . s)`` on the half plane, 0 on the Nyquist row and column,
        (N, N/2 + 1) complex64: the spectral factor that moves samples by ``s`` (m)."""
        n, half = self.cells, self.cells // 2 + 1
        mx, my = mode_indices(n)
        dk = 2.0 * np.pi / self.size_m
        phase = dk * (mx[:, :half] * float(shift_m[0]) + my[:, :half] * float(shift_m[1]))
        factor = np.exp(1j * phase)
        nyquist = -(n // 2)  # the half plane's last column and the full plane's row N/2
        factor[(mx[:, :half] == nyquist) | (my[:, :half] == nyquist)] = 0.0
        return factor.astype(np.complex64)

    def transform(
        self,
        t_s: float,
        rows: tuple[int, ...],
        max_wavenumber_rad_m: float | None = None,
        workers: int = -1,
        spectrum: np.ndarray | None = None,
    ) -> np.ndarray:
        """Some of the tile's fields at ``t_s``: (len(rows), N, N) float32.

        rows : which of :func:`_multipliers`' factors to transform (0 is the
            height); each costs one inverse FFT, and a row's values are the
            same bits whichever other rows are transformed with it.
        spectrum : :meth:`spectrum_at` of ``t_s`` if the caller has it already.
        """
        batch = self._batch(t_s, rows, max_wavenumber_rad_m, spectrum)
        out = scipy.fft.irfft2(
            batch, s=(self.cells, self.cells), axes=(-2, -1), norm="forward", workers=workers
        )
        return out.astype(np.float32, copy=False)

    def height_rows(
        self,
        t_s: float,
        max_wavenumber_rad_m: float | None = None,
        workers: int = 1,
        spectrum: np.ndarray | None = None,
    ) -> HeightRows:
        """The height, ``transform(t_s, (0,), ...)[0]``, with only the transform's pass down
        the columns done: each row is transformed when first read, to the same bits
        (:mod:`~shipwake_cli.physics.ocean.height_rows`)."""
        batch = self._batch(t_s, (0,), max_wavenumber_rad_m, spectrum)
        return HeightRows(column_pass(batch[0], workers), self.cells)

    def shifted_height_rows(
        self, t_s: float, shift_m: tuple[float, float], workers: int = 1
    ) -> HeightRows:
        """``height_rows(t_s, None, workers, shifted(spectrum_at(t_s), shift_m))``, the same
        bits, with the spectrum, its shift and the height's factor made in one pass
        (:func:`~shipwake_cli.physics.ocean.time_spectrum.shifted_height_spectrum`) and the
        columns transformed in its memory."""
        if self.h0 is None or shift_m == (0.0, 0.0):
            spectrum = self.shifted(self.spectrum_at(t_s), shift_m)
            return self.height_rows(t_s, None, workers, spectrum)
        spectrum = time_spectrum.shifted_height_spectrum(
            self._omega, self._sum, self._diff, t_s, self._shift_factor(shift_m)
        )
        return HeightRows(column_pass(spectrum, workers, overwrite=True), self.cells)

    def _batch(
        self,
        t_s: float,
        rows: tuple[int, ...],
        max_wavenumber_rad_m: float | None,
        spectrum: np.ndarray | None,
    ) -> np.ndarray:
        """The spectra :meth:`transform` transforms: (len(rows), N, N/2 + 1) complex64."""
        if self.h0 is None:
            raise ValueError("a flat tile has no spectrum to transform")
        h_t = self.spectrum_at(t_s) if spectrum is None else spectrum
        if max_wavenumber_rad_m is not None:
            h_t = np.where(self._k < max_wavenumber_rad_m, h_t, np.complex64(0))
        batch = np.empty((len(rows), *h_t.shape), np.complex64)
        for i, row in enumerate(rows):
            np.multiply(self._multipliers[row], h_t, out=batch[i])
        return batch


def _frame_frequencies(k: np.ndarray, params: OceanParams) -> np.ndarray:
    """w(k), rad/s, optionally rounded to multiples of 2 pi / loop_period (at least one)."""
    omega = spectra.dispersion_omega(k, params.depth_m)
    if params.loop_period_s is None:
        return omega
    base = 2.0 * np.pi / params.loop_period_s
    return base * np.maximum(1.0, np.round(omega / base))


def _multipliers(kx: np.ndarray, ky: np.ndarray, k: np.ndarray, chop: float) -> np.ndarray:
    """Spectral factors of height, slopes and (if chop > 0) displacement and Jacobian.

    Order: height, d/dx, d/dy, then dx, dy, jxx - 1, jyy - 1, jxy. (n, N, N/2+1) complex64,
    each factor computed in float64 on a thread of its own and rounded.
    """
    makers = [lambda: np.ones_like(kx), lambda: 1j * kx, lambda: 1j * ky]
    if chop > 0:
        inv_k = np.divide(1.0, k, out=np.zeros_like(k), where=k > 0)
        makers += [
            lambda: 1j * chop * kx * inv_k,
            lambda: 1j * chop * ky * inv_k,
            lambda: -chop * kx * kx * inv_k,
            lambda: -chop * ky * ky * inv_k,
            lambda: -chop * kx * ky * inv_k,
        ]
    out = np.empty((len(makers), *kx.shape), np.complex64)

    def fill(i: int) -> None:
        out[i] = makers[i]()

    in_parallel(fill, range(len(makers)))
    return out


def _assemble(out: np.ndarray, n: int, cell_m: float) -> TileFields:
    """TileFields from the batched inverse transform (see :func:`_multipliers`)."""
    if out.shape[0] == 3:
        flat = _flat_fields(n, cell_m)
        return TileFields(
            out[0], flat.dx_m, flat.dy_m, out[1], out[2], flat.jxx, flat.jyy, flat.jxy, cell_m
        )
    return TileFields(
        out[0], out[3], out[4], out[1], out[2], 1.0 + out[5], 1.0 + out[6], out[7], cell_m
    )
