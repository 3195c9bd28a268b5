"""Compiled closed-form RAOs (:mod:`shipwake_cli.physics.motion.rao`) and the motion coefficients.

:func:`closed_form` is the closed form of one mode, written once: both
:meth:`~shipwake_cli.physics.motion.rao.ClosedFormRao.transfer` (any waves)
and :func:`response_coefficients_all` (the ``C = H A`` of every mode of a sea for
one heading and speed, :class:`~shipwake_cli.physics.motion.ResponseCoefficients`)
call it. A mode's value is one fixed sequence of float64 operations on its own
inputs, and every sum over modes runs over fixed blocks of modes in order, so
the result is the same bits however many threads compute the blocks.
"""

from __future__ import annotations

import math
import threading
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager

import numpy as np
from numba import njit

from shipwake_cli.physics.constants import G
from shipwake_cli.physics.sincos import sin_cos
from shipwake_cli.physics.threads import MOTION_SETS_PREFIX, usable_cores

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}

BLOCK = 32768
"""Modes per block of the coefficient passes (a block's sums are added in block order)."""


def hydro_vector(ship) -> np.ndarray:
    """A :class:`~shipwake_cli.physics.motion.rao.ShipHydro` as the kernels' float64 parameters:
    length, beam, draught, block coefficient, roll frequency, roll damping, horizontal."""
    return np.array(
        [
            ship.length_m,
            ship.beam_m,
            ship.draft_m,
            ship.block_coefficient,
            2.0 * math.pi / ship.natural_roll_period_s,
            ship.roll_damping,
            1.0 if ship.horizontal else 0.0,
        ]
    )


@njit(**_JIT, inline="always")
def _box(s):
    """``sinc(s)`` and ``P(s) = 3 (sin s - s cos s) / s^3`` of ``|s|`` (series below 1e-3)."""
    s = abs(s)
    if s < 1e-3:
        s2 = s * s
        return 1.0 - s2 / 6.0, 1.0 - s2 / 10.0
    sin, cos = sin_cos(s)
    return sin / s, 3.0 * (sin - s * cos) / (s * s * s)


@njit(**_JIT, inline="always")
def _draught_mean(k, draft_m, depth_m):
    """Horizontal particle displacement per unit height averaged over the draught (``chi``);
    ``depth_m`` NaN is deep water."""
    deep = math.isnan(depth_m)
    t = draft_m if deep else min(draft_m, depth_m)
    x = k * t
    if x < 1e-8:
        return 1.0 if deep else 1.0 / math.tanh(k * depth_m)
    if deep:
        rise = -math.expm1(-x)
    else:
        rise = 1.0 - math.exp(-x) * math.expm1(-2.0 * k * (depth_m - t)) / math.expm1(
            -2.0 * k * depth_m
        )
    return rise / x


@njit(**_JIT, inline="always")
def _jmo_oscillator(omega, we, breadth_m, draft_m):
    """Jensen, Mansour and Olsen's ``E / Q`` (real and imaginary parts), ``1 - k T`` as
    ``omega_e -> 0``."""
    kw = omega * omega / G  # the k of the dynamic terms: omega^2 / g
    alpha = we / omega if omega > 0.0 else 0.0
    x = 0.5 * kw * breadth_m * alpha * alpha  # k B alpha^2 / 2 = omega_e^2 B / (2 g)
    decay = math.exp(-2.0 * kw * draft_m * alpha * alpha)
    sx = math.sin(x) / x if x != 0.0 else 1.0
    d = 2.0 * x * sx * sx * decay  # A^2 / (k B alpha^2)
    d_over_alpha = kw * breadth_m * alpha * sx * sx * decay  # A^2 / (k B alpha^3)
    er, ei = 1.0 - kw * draft_m, -d_over_alpha  # the excitation E
    qr, qi = 1.0 - 2.0 * kw * draft_m * alpha * alpha, -d  # the oscillator Q
    norm = qr * qr + qi * qi
    return (er * qr + ei * qi) / norm, (ei * qr - er * qi) / norm  # E / Q


@njit(**_JIT)
def closed_form(k, omega, cb, sb, we, hydro, depth_m):
    """The six transfer functions of one wave met at ``omega_e = we >= 0``.

    k, omega : the wave's wavenumber and frequency; cb, sb : cos and sin of
    beta (wave direction minus heading); hydro : :func:`hydro_vector`;
    depth_m : NaN for deep water. Returns (surge, sway, heave, roll, pitch, yaw).
    """
    return _closed_form(k, omega, cb, sb, we, hydro, _draught_mean(k, hydro[2], depth_m))


@njit(**_JIT, inline="always")
def _closed_form(k, omega, cb, sb, we, hydro, mean):
    """:func:`closed_form` given the wave's :func:`_draught_mean` under the hull, ``mean``
    (the same for every heading and speed)."""
    qx, qy = k * cb, k * sb
    return _closed_form_of(qx, qy, omega, cb, sb, we, hydro, mean, _spatial(qx, qy, hydro))


@njit(**_JIT, inline="always")
def _spatial(qx, qy, hydro):
    """The transcendental factors of the wave's shape along and across the hull, of ``|qx|``
    and ``|qy|`` alone (so the same for ``-q``): sinc and P along, sinc and P across, and
    the decays ``exp(-|qx| T)``, ``exp(-|qy| T)``."""
    along, along_slope = _box(0.5 * abs(qx) * hydro[0])
    across, across_slope = _box(0.5 * abs(qy) * hydro[1])
    draft = hydro[2]
    return (
        along,
        along_slope,
        across,
        across_slope,
        math.exp(-abs(qx) * draft),
        math.exp(-abs(qy) * draft),
    )


@njit(**_JIT, inline="always")
def _closed_form_of(qx, qy, omega, cb, sb, we, hydro, mean, spatial):
    """:func:`_closed_form` of the wave ``(qx, qy) = k (cb, sb)`` given its :func:`_spatial`."""
    beam, draft, block = hydro[1], hydro[2], hydro[3]
    omega_roll, zeta = hydro[4], hydro[5]
    along, along_slope, across, across_slope, kappa, decay_y = spatial
    osc_r, osc_i = _jmo_oscillator(omega, we, block * beam, draft)
    f = kappa * along
    heave = complex(f * osc_r, f * osc_i)
    f = qx * kappa * along_slope
    pitch = complex(f * osc_i, -f * osc_r)  # -i qx kappa P(sigma) E / Q
    r = we / omega_roll
    slope = qy * decay_y * across_slope * along
    dr, di = 1.0 - r * r, -2.0 * zeta * r
    f = slope / (dr * dr + di * di)
    roll = complex(di * f, dr * f)  # i slope / (1 - r^2 - 2 i zeta r)
    surge = sway = yaw = 0j
    if hydro[6] != 0.0:
        chi = mean * across
        surge = complex(0.0, cb * chi * along)
        sway = complex(0.0, sb * chi * along)
        yaw = complex(-qx * sb * chi * along_slope, 0.0)
    return surge, sway, heave, roll, pitch, yaw


@njit(**_JIT)
def transfer_into(k, omega, beta, we, hydro, depth_m, out):
    """``out[:, j]`` = :func:`closed_form` of wave j: (6, n) complex128."""
    for j in range(k.shape[0]):
        h = closed_form(k[j], omega[j], math.cos(beta[j]), math.sin(beta[j]), we[j], hydro, depth_m)
        for m in range(6):
            out[m, j] = h[m]


@njit(**_JIT)
def draught_means(k, draft_m, depth_m):
    """:func:`_draught_mean` of every wavenumber ``k`` (n,) under a hull of draught ``draft_m``."""
    out = np.empty(k.shape[0])
    for j in range(k.shape[0]):
        out[j] = _draught_mean(k[j], draft_m, depth_m)
    return out


@njit(**_JIT, inline="always")
def _met(j, kx, ky, k, omega, c, s, speed):
    """How mode j is met on the heading (cos c, sin s) at ``speed``: the (cos, sin) of beta
    the closed form is asked at, ``|omega_e|``, omega_e, and whether the ship overtakes it.

    A wave the ship overtakes (``omega_e < 0``) is asked at ``|omega_e|`` for
    the reversed wave (beta + pi) and its answer conjugated
    (:func:`shipwake_cli.physics.motion.overtaken_as_met`).
    """
    kj = k[j]
    cb = (kx[j] * c + ky[j] * s) / kj  # cos(direction - heading)
    sb = (ky[j] * c - kx[j] * s) / kj
    omega_e = omega[j] - speed * (kx[j] * c + ky[j] * s)
    if omega_e < 0.0:
        return -cb, -sb, -omega_e, omega_e, True
    return cb, sb, omega_e, omega_e, False


@njit(**_JIT, inline="always")
def _times_amplitude(h, a, behind):
    """``H A`` of the six motions, ``H`` conjugated where the ship overtakes the wave."""
    if behind:
        return (
            h[0].conjugate() * a,
            h[1].conjugate() * a,
            h[2].conjugate() * a,
            h[3].conjugate() * a,
            h[4].conjugate() * a,
            h[5].conjugate() * a,
        )
    return (h[0] * a, h[1] * a, h[2] * a, h[3] * a, h[4] * a, h[5] * a)


@njit(**_JIT, inline="always")
def _coefficient(j, kx, ky, k, omega, amp, c, s, speed, hydro, mean):
    """``C_mj = H_m A_j`` of mode j for the heading (cos c, sin s) and speed, and omega_e."""
    cb, sb, we, omega_e, behind = _met(j, kx, ky, k, omega, c, s, speed)
    h = _closed_form(k[j], omega[j], cb, sb, we, hydro, mean[j])
    return _times_amplitude(h, amp[j], behind), omega_e


@njit(**_JIT)
def _coefficients(lo, hi, kx, ky, k, omega, amp, c, s, speed, hydro, mean, coef, omega_e, totals):
    """``coef[j] = C_:j`` and ``omega_e[j]`` over modes lo..hi, the sums of ``|C|^2`` into
    ``totals`` (6,)."""
    for m in range(6):
        totals[m] = 0.0
    for j in range(lo, hi):
        cj, we = _coefficient(j, kx, ky, k, omega, amp, c, s, speed, hydro, mean)
        omega_e[j] = we
        for m in range(6):
            coef[j, m] = cj[m]
            totals[m] += cj[m].real * cj[m].real + cj[m].imag * cj[m].imag


@njit(**_JIT)
def _paired(lo, hi, partner, kx, ky, k, omega, amp, c, s, speed, hydro, mean, coef, oe):
    """``coef[j] = C_:j`` and ``oe[j] = omega_e`` of modes lo..hi and of their partners.

    Mode j and its partner ``p = partner[j]`` (the wave ``-k``, :func:`partners`) are
    computed together by the lower of the two: where the partner's ``|qx|`` and ``|qy|``
    are the same float64 as j's, it takes j's :func:`_spatial` factors (two sines and
    cosines and two exponentials: the same inputs, so the same bits) instead of its own.
    """
    for j in range(lo, hi):
        p = partner[j]
        if 0 <= p < j:
            continue  # computed with its partner
        cb, sb, we, oe[j], behind = _met(j, kx, ky, k, omega, c, s, speed)
        qx, qy = k[j] * cb, k[j] * sb
        spatial = _spatial(qx, qy, hydro)
        h = _closed_form_of(qx, qy, omega[j], cb, sb, we, hydro, mean[j], spatial)
        cj = _times_amplitude(h, amp[j], behind)
        for m in range(6):
            coef[j, m] = cj[m]
        if p < 0:
            continue
        cb, sb, we, oe[p], behind = _met(p, kx, ky, k, omega, c, s, speed)
        px, py = k[p] * cb, k[p] * sb
        if not (abs(px) == abs(qx) and abs(py) == abs(qy)):
            spatial = _spatial(px, py, hydro)
        h = _closed_form_of(px, py, omega[p], cb, sb, we, hydro, mean[p], spatial)
        cj = _times_amplitude(h, amp[p], behind)
        for m in range(6):
            coef[p, m] = cj[m]


@njit(**_JIT)
def _power_sums(lo, hi, coef, totals):
    """The sums of ``|C|^2`` of modes lo..hi into ``totals`` (6,), in mode order."""
    for m in range(6):
        totals[m] = 0.0
    for j in range(lo, hi):
        for m in range(6):
            totals[m] += coef[j, m].real * coef[j, m].real + coef[j, m].imag * coef[j, m].imag


def partners(kx: np.ndarray, ky: np.ndarray) -> np.ndarray:
    """The index of each mode's opposite wave ``(-kx, -ky)``, or -1: an involution
    (``partners[partners[j]] == j``), found with a hash table of the components' bits.

    kx, ky : (n,) float64; ``0.0`` and ``-0.0`` are the same component, NaN has no opposite.
    """
    bits = [np.ascontiguousarray(v + 0.0, np.float64).view(np.uint64) for v in (kx, ky)]
    return _partners(*bits, np.isnan(kx) | np.isnan(ky))


@njit(**_JIT)
def _partners(bx, by, nan):
    """:func:`partners` from the components' bits (zeros as +0.0)."""
    n = bx.shape[0]
    size = 1
    while size < 2 * n:
        size *= 2
    table = np.full(size, -1, np.int64)
    found = np.full(n, -1, np.int64)
    for step in range(2):  # fill the table, then look each mode's opposite up
        for j in range(n):
            if nan[j]:
                continue
            x, y = bx[j], by[j]
            if step == 1:
                x, y = _negated(x), _negated(y)
            h = _pair_hash(x, y) & np.uint64(size - 1)
            while table[h] >= 0 and not (bx[table[h]] == x and by[table[h]] == y):
                h = (h + np.uint64(1)) & np.uint64(size - 1)
            if step == 0 and table[h] < 0:
                table[h] = j
            elif step == 1 and table[h] >= 0 and table[h] != j:
                found[j] = table[h]
    out = np.full(n, -1, np.int64)
    for j in range(n):
        p = found[j]
        if p >= 0 and found[p] == j:
            out[j] = p
    return out


@njit(**_JIT, inline="always")
def _negated(bits):
    """The bits of a float64's negation, zero kept as +0.0."""
    if bits == np.uint64(0):
        return bits
    return bits ^ np.uint64(0x8000000000000000)


@njit(**_JIT, inline="always")
def _pair_hash(x, y):
    """A hash of two 64-bit words (splitmix64's finaliser of their mix)."""
    h = x * np.uint64(0x9E3779B97F4A7C15) + y
    h = (h ^ (h >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    h = (h ^ (h >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return h ^ (h >> np.uint64(31))


@njit(**_JIT)
def _kept(coef, omega_e, floor):
    """The modes where some motion's ``|C|^2`` exceeds its floor, in their order: their
    indices, coefficients (6, m) real and imaginary parts and omega_e."""
    n = coef.shape[0]
    keep = np.empty(n, np.int64)
    m = 0
    for j in range(n):
        for d in range(6):
            c = coef[j, d]
            if c.real * c.real + c.imag * c.imag > floor[d]:
                keep[m] = j
                m += 1
                break
    real, imag, we = np.empty((6, m)), np.empty((6, m)), np.empty(m)
    for i in range(m):
        j = keep[i]
        we[i] = omega_e[j]
        for d in range(6):
            real[d, i] = coef[j, d].real
            imag[d, i] = coef[j, d].imag
    return keep[:m], real, imag, we


class ModeArrays:
    """A sea's modes as the kernels read them (computed once per sea)."""

    def __init__(self, modes) -> None:
        self.kx = np.ascontiguousarray(modes.kx_rad_m, dtype=np.float64)
        self.ky = np.ascontiguousarray(modes.ky_rad_m, dtype=np.float64)
        self.k = np.hypot(self.kx, self.ky)
        self.omega = np.ascontiguousarray(modes.omega_rad_s, dtype=np.float64)
        self.amplitude = np.ascontiguousarray(modes.amplitude_m, dtype=np.complex128)
        self.depth_m = math.nan if modes.depth_m is None else float(modes.depth_m)
        self._means: dict[float, np.ndarray] = {}
        self._partner: np.ndarray | None = None
        self._passes = 0

    def partner_after_first(self) -> np.ndarray | None:
        """Each mode's opposite wave (:func:`partners`), found once per sea, at its second
        full pass: a ship at one velocity needs one pass, which the map would not repay
        (80 to 180 ns a mode to find, 15 to 35 ns a mode saved in each later pass)."""
        with _PASS_LOCK:
            self._passes += 1
            if self._passes < 2:
                return None
        if self._partner is None:  # found twice at worst, the same either way
            self._partner = partners(self.kx, self.ky)
        return self._partner

    def draught_means(self, draft_m: float) -> np.ndarray:
        """Every mode's horizontal particle displacement averaged over a draught (kept)."""
        found = self._means.get(draft_m)
        if found is None:
            found = self._means[draft_m] = draught_means(self.k, draft_m, self.depth_m)
        return found

    def __len__(self) -> int:
        return int(self.k.shape[0])


_POOL: ThreadPoolExecutor | None = None
_PASS_LOCK = threading.Lock()


def _pool() -> ThreadPoolExecutor:
    global _POOL
    if _POOL is None:
        _POOL = ThreadPoolExecutor(usable_cores(), thread_name_prefix="shipwake-motion")
    return _POOL


SIDE_BY_SIDE_MODES = 2**20
"""Seas of at most this many modes (a 1024^2 tile's) have their sets computed side by side on
the sets' threads; each set in flight holds up to about 100 bytes a mode (100 MB here: a
turning destroyer on the 1024^2 tile peaked 53 MB higher for 10 % less time). A larger sea's
sets take turns, each with its blocks on the motion threads, so that its memory stays that
of one set."""

_TURNS = threading.Lock()
_ON_POOL = threading.local()


def _own_thread() -> bool:
    """Whether this thread runs its blocks itself (a sets' thread, not taking a turn)."""
    sets = threading.current_thread().name.startswith(MOTION_SETS_PREFIX)
    return sets and not getattr(_ON_POOL, "on", False)


@contextmanager
def set_turn(modes: int) -> Iterator[None]:
    """Around one set of coefficients: a sea of more than :data:`SIDE_BY_SIDE_MODES` modes
    waits its turn (whichever thread asks) and spreads its blocks on the pool."""
    if modes <= SIDE_BY_SIDE_MODES:
        yield
        return
    with _TURNS:
        _ON_POOL.on = True
        try:
            yield
        finally:
            _ON_POOL.on = False


def on_blocks(fn, items: list) -> list:
    """``[fn(x) for x in items]`` on the motion threads, or one after the other on a sets'
    thread (:data:`~shipwake_cli.physics.threads.MOTION_SETS_PREFIX`; each item's result
    is its own, so the same bits)."""
    if _own_thread():
        return [fn(x) for x in items]
    return list(_pool().map(fn, items))


def mode_blocks(n: int) -> list[tuple[int, int]]:
    """(lo, hi) of the blocks of :data:`BLOCK` modes covering ``n``."""
    return [(lo, min(n, lo + BLOCK)) for lo in range(0, n, BLOCK)]


def in_blocks(n: int, run) -> np.ndarray:
    """``run(lo, hi, sums)`` over :func:`mode_blocks` on the motion threads, each block's
    sums (6,) added in block order: the same bits on any number of threads."""
    blocks = mode_blocks(n)
    sums = np.zeros((len(blocks), 6))
    on_blocks(lambda b: run(*blocks[b], sums[b]), list(range(len(blocks))))
    total = np.zeros(6)
    for b in range(len(blocks)):
        total += sums[b]
    return total


def response_coefficients_all(
    arrays: ModeArrays,
    hydro: np.ndarray,
    heading_rad: float,
    speed_mps: float,
    dropped_variance: float,
) -> tuple[np.ndarray, ...]:
    """The kept modes' ``C = H A`` for one heading and speed (see ``ResponseCoefficients``),
    from every mode's closed form (:mod:`~shipwake_cli.physics.motion.screening` gives the
    same from the modes that can matter).

    Returns real, imag (6, m), kx, ky, omega, omega_e (m,) of the kept modes:
    those where some motion's ``|C|^2`` exceeds ``dropped_variance`` times that
    motion's total over the number of modes.
    """
    n = len(arrays)
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    args = (arrays.kx, arrays.ky, arrays.k, arrays.omega, arrays.amplitude, c, s)
    rest = (float(speed_mps), hydro, arrays.draught_means(float(hydro[2])))
    coef, omega_e = np.empty((n, 6), np.complex128), np.empty(n)
    partner = arrays.partner_after_first()
    if partner is None:
        total = in_blocks(
            n, lambda lo, hi, sums: _coefficients(lo, hi, *args, *rest, coef, omega_e, sums)
        )
    else:  # each pair of opposite waves together, then the sums in mode order: the same bits
        blocks = mode_blocks(n)
        on_blocks(lambda b: _paired(*b, partner, *args, *rest, coef, omega_e), blocks)
        total = in_blocks(n, lambda lo, hi, sums: _power_sums(lo, hi, coef, sums))
    keep, real, imag, kept_omega_e = _kept(coef, omega_e, dropped_variance * total / max(n, 1))
    return real, imag, arrays.kx[keep], arrays.ky[keep], arrays.omega[keep], kept_omega_e


@njit(**_JIT)
def motion_sums(real, imag, kx, ky, omega, omega_e, x_m, y_m, t_s, dt_s, values, rates):
    """``values[n, d] = sum_j Re[C_dj e^{i phi_j(t_n)}]`` and ``rates[n, d] = sum_j
    omega_e,j Im[C_dj e^{i phi_j(t_n)}]`` (rates as d/dt of the encountered phase) at
    ``t_n = t_s + n dt_s``, n < len(values), of a ship at ``(x_m, y_m)`` at ``t_s``:
    ``phi_j(t_s) = kx_j x + ky_j y - omega_j t_s``, and for a ship at one velocity each
    later time turns the phase by ``-omega_e,j dt_s`` (a complex product after one
    cosine and sine). One pass over the modes, in their order. values, rates :
    (count, 6), written."""
    count = values.shape[0]
    for n in range(count):
        for d in range(6):
            values[n, d] = 0.0
            rates[n, d] = 0.0
    for j in range(kx.shape[0]):
        phase = (kx[j] * x_m + ky[j] * y_m) - omega[j] * t_s
        zi, zr = sin_cos(phase)
        rr, ri = 1.0, 0.0
        if count > 1:
            ri, rr = sin_cos(-omega_e[j] * dt_s)
        we = omega_e[j]
        for n in range(count):
            for d in range(6):
                re, im = real[d, j], imag[d, j]
                values[n, d] += re * zr - im * zi
                rates[n, d] += (re * zi + im * zr) * we
            zr, zi = zr * rr - zi * ri, zr * ri + zi * rr
