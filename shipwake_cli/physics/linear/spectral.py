"""Fourier-space core of the linear wave model: dispersion, exact step, steady state.

Linear potential flow under a surface pressure p(x, t), per Fourier mode k
(method.md, "Notes for the physically exact wave model"), with Rayleigh damping
rate eps (``damping_per_s``) and zeta_eq = -p^/(rho g):

    d zeta^/dt = (w^2/g) phi^ - eps (zeta^ - zeta_eq)
    d phi^/dt  = -g (zeta^ - zeta_eq) - eps phi^,        w^2 = g k tanh(k h).

With p^ held, the solution over dt is method.md's exact step. Here the two
complex amplitudes c = zeta^ + i (w/g) phi^ and d = zeta^ - i (w/g) phi^ carry
the state; they decouple,

    dc/dt = -mu+ (c - zeta_eq),   dd/dt = -mu- (d - zeta_eq),   mu+- = eps +- i w,

and zeta^ = (c + d)/2. Over a step [t0, t1] of length h the ship is taken on
its chord (the straight line between its exact end positions, velocity V,
Doppler frequency Omega = k.V) and its footprint's transform varies linearly
in time between its values A0, A1 at the two ends (a first-order hold, so a
turning hull is not lagged by half a step). Then zeta_eq(t0 + s) =
[A0 + (A1 - A0) s/h] E1 e^{i Omega (h - s)}, E1 = e^{-i k.X(t1)}, and with
a = mu+ - i Omega the forced solution is exact:

    c(t1) = e^{-mu+ h} c(t0) + mu+ [Q1 g1 + (Q0' - Q1) g2],
    g1 = (1 - e^{-a h}) / a,   g2 = (g1 - h e^{-a h}) / (a h),
    Q1 = A1 E1,  Q0' = A0 E1,

and the same for d with mu-. It is exact for any h while the ship runs
straight at constant speed, whatever |k.V| h (there Q0' = Q1); only the
curvature of the track (the chord) and the turning of the footprint within a
step limit h. The steady state of a ship that has run straight at V forever
is the fixed point of that step,

    c = mu+ Q / (mu+ - i Omega),   d = mu- Q / (mu- - i Omega),

i.e. zeta^ = Q (w^2 + eps^2 - i eps Omega) / (w^2 + eps^2 - Omega^2 - 2 i eps Omega),
method.md's steady limit to first order in eps. The k = 0 mode is held at zero
(the mean level does not drift) and the Nyquist modes are not forced.

Arrays live on the half-plane of a real FFT: rows are ky (all of them), columns
kx >= 0. Fields are float32, spectra complex64.
"""

from __future__ import annotations

import numpy as np
import scipy.fft

from shipwake_cli.physics.constants import G


def angular_frequency(k_rad_m: np.ndarray, depth_m: float | None, g_mps2: float = G) -> np.ndarray:
    """Gravity-wave angular frequency w(k) = sqrt(g k tanh(k h)), rad/s (deep if h is None)."""
    k = np.asarray(k_rad_m, dtype=np.float64)
    if depth_m is None:
        return np.sqrt(g_mps2 * k)
    return np.sqrt(g_mps2 * k * np.tanh(k * depth_m))


class Lattice:
    """The periodic computational domain of one ship and its per-mode constants.

    shape : (ny, nx) real-space cells; cell_m : (dx, dy) metres (dy may be
    negative, as on the world grid: then ky follows world y). ``kx_m`` (nkx,) and
    ``ky_m`` (ny,) are float64; ``omega`` (ny, nkx) float32; ``mu_plus`` =
    eps + i w complex64; ``forcing_mask`` float32 is 0 on the k = 0 and Nyquist
    modes, 1 elsewhere.
    """

    def __init__(
        self,
        shape: tuple[int, int],
        cell_m: tuple[float, float],
        damping_per_s: float,
        depth_m: float | None = None,
        g_mps2: float = G,
    ) -> None:
        ny, nx = shape
        self.shape = (int(ny), int(nx))
        self.cell_m = (float(cell_m[0]), float(cell_m[1]))
        self.damping_per_s = float(damping_per_s)
        self.kx_m = 2.0 * np.pi * np.fft.rfftfreq(nx, self.cell_m[0])
        self.ky_m = 2.0 * np.pi * np.fft.fftfreq(ny, self.cell_m[1])
        k = np.hypot(self.kx_m[None, :], self.ky_m[:, None])
        self.omega = angular_frequency(k, depth_m, g_mps2).astype(np.float32)
        self.minus_omega = -self.omega
        self.mu_plus = (self.damping_per_s + 1j * self.omega).astype(np.complex64)
        self.mu_minus = np.conj(self.mu_plus)
        mask = np.ones((ny, self.kx_m.size), dtype=np.float32)
        mask[0, 0] = 0.0
        if nx % 2 == 0:
            mask[:, -1] = 0.0
        if ny % 2 == 0:
            mask[ny // 2, :] = 0.0
        self.forcing_mask = mask
        self.k_max_rad_m = float(k.max())
        self._decay: dict[float, np.ndarray] = {}

    @property
    def spectrum_shape(self) -> tuple[int, int]:
        return self.shape[0], self.kx_m.size

    @property
    def cell_area_m2(self) -> float:
        return abs(self.cell_m[0] * self.cell_m[1])

    def decay(self, h_s: float) -> np.ndarray:
        """e^{-mu+ h} for a step of h seconds (cached); e^{-mu- h} is its conjugate."""
        key = float(h_s)
        if key not in self._decay:
            if len(self._decay) > 2:
                self._decay.clear()
            angle = self.omega * np.float32(key)
            pair = np.empty((*angle.shape, 2), dtype=np.float32)
            np.cos(angle, out=pair[..., 0])
            np.sin(angle, out=pair[..., 1])
            pair[..., 1] *= np.float32(-1.0)
            pair *= np.float32(np.exp(-self.damping_per_s * key))
            self._decay[key] = pair.view(np.complex64)[..., 0]
        return self._decay[key]

    def phase(self, position_m: np.ndarray, reference_m: tuple[float, float]) -> np.ndarray:
        """e^{-i k.(X - x_ref)} on the lattice: (ny, nkx) complex64.

        The separable factors are formed in float64 after reducing X - x_ref
        modulo the period, so far-travelled ships keep their phase exact.
        """
        ex, ey = self._phase_factors(position_m, reference_m)
        return ey[:, None] * ex[None, :]

    def _phase_factors(
        self, position_m: np.ndarray, reference_m: tuple[float, float]
    ) -> tuple[np.ndarray, np.ndarray]:
        period_x = self.shape[1] * self.cell_m[0]
        period_y = self.shape[0] * self.cell_m[1]
        dx = np.mod(float(position_m[0]) - reference_m[0], period_x)
        dy = np.mod(float(position_m[1]) - reference_m[1], period_y)
        ex = np.exp(-1j * np.mod(self.kx_m * dx, 2.0 * np.pi)).astype(np.complex64)
        ey = np.exp(-1j * np.mod(self.ky_m * dy, 2.0 * np.pi)).astype(np.complex64)
        return ex, ey

    def doppler(self, velocity_mps: np.ndarray) -> np.ndarray:
        """Omega = k.V on the lattice, rad/s: (ny, nkx) float32."""
        vx, vy = float(velocity_mps[0]), float(velocity_mps[1])
        return (self.kx_m * vx).astype(np.float32)[None, :] + (self.ky_m * vy).astype(np.float32)[
            :, None
        ]

    def doppler_turn(self, velocity_mps: np.ndarray, h_s: float) -> np.ndarray:
        """e^{+i Omega h}: (ny, nkx) complex64, from separable float64 factors."""
        vx, vy = float(velocity_mps[0]) * h_s, float(velocity_mps[1]) * h_s
        ex = np.exp(1j * np.mod(self.kx_m * vx, 2.0 * np.pi)).astype(np.complex64)
        ey = np.exp(1j * np.mod(self.ky_m * vy, 2.0 * np.pi)).astype(np.complex64)
        return ey[:, None] * ex[None, :]


def _inverse_detuning(eps: float, detuning: np.ndarray) -> np.ndarray:
    """1 / (eps + i detuning) for a float32 array: complex64 (|.| <= 1/eps)."""
    den = detuning * detuning
    den += np.float32(eps * eps)
    np.reciprocal(den, out=den)
    pair = np.empty((*detuning.shape, 2), dtype=np.float32)
    np.multiply(den, np.float32(eps), out=pair[..., 0])
    np.multiply(den, detuning, out=pair[..., 1])
    np.negative(pair[..., 1], out=pair[..., 1])
    return pair.view(np.complex64)[..., 0]


def steady_modes(
    lattice: Lattice, q_hat: np.ndarray, velocity_mps: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """(c, d) of a ship that has run straight at ``velocity_mps`` forever.

    q_hat : (ny, nkx) complex64, zeta_eq^ = -p^/(rho g) at the present time.
    """
    eps = lattice.damping_per_s
    doppler = lattice.doppler(velocity_mps)
    out = []
    for sign in (1.0, -1.0):
        mu = lattice.mu_plus if sign > 0 else lattice.mu_minus
        detune = (lattice.omega if sign > 0 else lattice.minus_omega) - doppler
        out.append((mu * _inverse_detuning(eps, detune)) * q_hat)
    return out[0], out[1]


def exact_step(
    lattice: Lattice,
    c: np.ndarray,
    d: np.ndarray,
    q_end: np.ndarray,
    velocity_mps: np.ndarray,
    h_s: float,
    q_start: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Advance (c, d) by ``h_s`` under a ship moving at ``velocity_mps`` (new arrays).

    q_end : zeta_eq^ at the end of the step, A1 E1 (complex64).
    q_start : A0 E1, the footprint at the start of the step with the phase of
        its end position; None when the footprint does not change (straight
        runs), which saves the first-order-hold term.
    """
    eps = lattice.damping_per_s
    decay_plus = lattice.decay(h_s)
    turn = lattice.doppler_turn(velocity_mps, h_s)
    doppler = lattice.doppler(velocity_mps)
    change = None if q_start is None else q_start - q_end
    detune = np.empty_like(doppler)
    em = np.empty_like(turn)
    out = []
    for sign, state in ((1.0, c), (-1.0, d)):
        decay = decay_plus if sign > 0 else np.conj(decay_plus)
        mu = lattice.mu_plus if sign > 0 else lattice.mu_minus
        np.subtract(lattice.omega if sign > 0 else lattice.minus_omega, doppler, out=detune)
        inv_a = _inverse_detuning(eps, detune)
        np.multiply(decay, turn, out=em)  # e^{-a h}
        g1 = np.subtract(np.complex64(1.0), em)
        g1 *= inv_a
        if change is None:
            gain = np.multiply(g1, q_end)
        else:
            # first-order hold: Q1 g1 + dQ g2 = g1 (Q1 + X/h) - e^{-a h} X,  X = dQ/a
            x = np.multiply(change, inv_a)
            gain = np.multiply(x, np.float32(1.0 / h_s))
            gain += q_end
            gain *= g1
            x *= em
            gain -= x
        gain *= mu
        np.multiply(decay, state, out=em)
        gain += em
        out.append(gain)
    return out[0], out[1]


def surface_modes(c: np.ndarray, d: np.ndarray) -> np.ndarray:
    """zeta^ = (c + d)/2."""
    out = c + d
    out *= np.float32(0.5)
    return out


def _residues(
    indices: np.ndarray, refine: int, n_lattice: int
) -> list[tuple[int, slice, np.ndarray]]:
    """Per residue b = i mod refine: b, where those i sit in ``indices``, and their lattice index.

    ``indices`` are consecutive output-pixel indices; pixel i lies at lattice
    coordinate i / refine, so lattice index (i - b)/refine modulo the period.
    """
    out = []
    for b in range(refine):
        start = (b - int(indices[0])) % refine
        picked = indices[start::refine]
        if picked.size:
            out.append((b, slice(start, None, refine), ((picked - b) // refine) % n_lattice))
    return out


def _shift(k_rad_m: np.ndarray, offset_m: float) -> np.ndarray:
    """e^{i k offset}: evaluating the inverse transform ``offset_m`` further along (complex64)."""
    return np.exp(1j * np.mod(k_rad_m * offset_m, 2.0 * np.pi)).astype(np.complex64)


def sample_field(
    lattice: Lattice,
    spectrum: np.ndarray,
    refine: int,
    rows: np.ndarray,
    cols: np.ndarray,
    workers: int = -1,
) -> np.ndarray:
    """The real field of a spectrum at output pixels: (rows.size, cols.size) float32.

    spectrum : (ny, nkx) complex64, zeta^ on the lattice (transform units: the
        field is its inverse FFT over the cell area).
    refine : lattice cells are ``refine`` output cells; output pixel (i, j) lies
        at lattice coordinate (i / refine, j / refine) (both anchored on pixel 0).
    rows, cols : consecutive output-pixel indices, at most one period each.

    Band-limited (Fourier) interpolation: the inverse transform evaluated
    exactly at those points, as if the spectrum were zero-padded to ``refine``
    times the lattice, without forming that. Per residue b = i mod refine, one
    inverse FFT along y of the spectrum shifted by b output cells keeps the
    lattice rows it needs; then the same along x for the rows kept. The Nyquist
    modes are never forced (zero), so nothing aliases; with refine = 1 it is
    the lattice's own points.
    """
    ny, nx = lattice.shape
    dx_out, dy_out = lattice.cell_m[0] / refine, lattice.cell_m[1] / refine
    half = np.empty((rows.size, lattice.kx_m.size), dtype=np.complex64)
    for b, where, index in _residues(rows, refine, ny):
        shifted = spectrum if b == 0 else spectrum * _shift(lattice.ky_m, b * dy_out)[:, None]
        half[where] = scipy.fft.ifft(shifted, axis=0, workers=workers)[index]
    out = np.empty((rows.size, cols.size), dtype=np.float32)
    for a, where, index in _residues(cols, refine, nx):
        shifted = half if a == 0 else half * _shift(lattice.kx_m, a * dx_out)[None, :]
        out[:, where] = scipy.fft.irfft(shifted, n=nx, axis=1, workers=workers)[:, index]
    out *= np.float32(1.0 / lattice.cell_area_m2)
    return out
