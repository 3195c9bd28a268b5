"""Motion coefficients of the modes that can matter, found without the closed form of the rest.

:func:`~shipwake_cli.physics.motion.kernels.response_coefficients_all` keeps the
modes whose ``|C|^2 = |H A|^2`` exceeds, for some motion, the floor
``dropped_variance * sum_j |C_j|^2 / n``. On a fine tile most modes are short
waves of tiny amplitude that the hull averages away: a 1024^2 tile of 200 m
under a destroyer keeps 1.4 % of its 822 000 modes. Yet each mode's closed
form (six transcendental functions, about 170 ns) is needed for the sum.

Here an upper bound ``U >= |C|^2`` of each mode comes first, from the same
inputs with no transcendental function (about 20 ns):

* ``|sinc s| <= min(1, 1/s)``, ``|P(s)| <= min(1, 3 (1 + s) / s^3)`` (and 1);
* ``exp(-y) <= 1 / (1 + y)`` for the depth decays;
* Jensen, Mansour and Olsen's ``|E/Q|^2 <= (er^2 + (kw B alpha)^2) / qr^2``,
  since ``|Q| >= |qr|`` and ``sin(x)^2 / x^2 <= min(1, 1/x^2)``;
* the roll's resonance denominator exactly.

Then the modes are taken in rounds: those whose bound exceeds the floor the
bounds allow, then, as their exact ``|C|^2`` raise the floor's lower bound,
every mode whose bound still exceeds it. What is left is below the floor for
certain. The floor lies between the evaluated sum and that sum plus the bounds
of the rest (with a margin for float64 summation in any order). Each evaluated
mode above the upper end is kept and each below the lower end dropped, exactly
as the full pass decides; the coefficients are the full pass's own (the same
compiled function per mode), so the result is the same bits. Should a mode's
``|C|^2`` fall between the ends (or anything be NaN), :func:`screened`
returns None and the caller runs the full pass.
"""

from __future__ import annotations

import math
import weakref

import numpy as np
from numba import njit

from shipwake_cli.physics.constants import G
from shipwake_cli.physics.motion.kernels import (
    _JIT,
    _coefficient,
    in_blocks,
    mode_blocks,
    on_blocks,
    response_coefficients_all,
    set_turn,
)

_SLACK = 1e-9
"""Relative margin on every bound (each is a few float64 roundings from its exact value)."""

_ROUNDS = 6
"""Rounds of evaluation before the rest of the modes that might matter is taken at once."""


def _sea_table(arrays) -> np.ndarray:
    """What the bounds read of a sea's modes, for every heading and speed: kx, ky, omega,
    1/k, omega^2 / g, 1/omega (0 where omega is 0) and |A|^2, rows of a (7, n) float64
    table (one array: the bounds pass reads it far quicker than seven), kept per sea."""
    found = _TABLES.get(arrays)
    if found is None:
        omega, amp = arrays.omega, arrays.amplitude
        inv_omega = np.divide(1.0, omega, out=np.zeros(len(arrays)), where=omega > 0)
        rows = (arrays.kx, arrays.ky, omega, 1.0 / arrays.k, omega * omega / G, inv_omega)
        found = np.stack([*rows, amp.real * amp.real + amp.imag * amp.imag])
        _TABLES[arrays] = found
    return found


_TABLES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


@njit(**_JIT, inline="always")
def _or_inf(u):
    """A bound, or inf where it is NaN (no bound)."""
    return u if u >= 0.0 else np.inf


@njit(**_JIT)
def bounds_into(lo, hi, table, mean, c, s, speed, hydro, out, sums):
    """``out[d, j] >= |C_dj|^2`` of :func:`~shipwake_cli.physics.motion.kernels._coefficient`
    for modes j in lo..hi (inf where no bound is found), and the sums of the finite ones
    into ``sums`` (6,).
    table : :func:`_sea_table`; mean : the modes' draught means."""
    length, beam, draft, breadth = hydro[0], hydro[1], hydro[2], hydro[3] * hydro[1]
    inv_roll, two_zeta = 1.0 / hydro[4], 2.0 * hydro[5]
    horizontal = 1.0 if hydro[6] != 0.0 else 0.0
    safe = (1.0 + _SLACK) ** 3
    for d in range(6):
        sums[d] = 0.0
    for j in range(lo, hi):
        kx, ky, omega, inv_k = table[0, j], table[1, j], table[2, j], table[3, j]
        kw, inv_omega, a2 = table[4, j], table[5, j], table[6, j] * safe
        proj = kx * c + ky * s
        qx, qy = abs(proj), abs(ky * c - kx * s)  # k |cos beta|, k |sin beta|
        sx, sy = 0.5 * qx * length, 0.5 * qy * beam
        ix, iy = 1.0 / sx, 1.0 / sy
        along, across = min(1.0, ix), min(1.0, iy)  # |sinc s| <= min(1, 1/s)
        along_slope = min(1.0, 3.0 * (1.0 + sx) * ix * ix * ix)  # |P(s)| <= min(1, 3(1+s)/s^3)
        across_slope = min(1.0, 3.0 * (1.0 + sy) * iy * iy * iy)
        we = abs(omega - speed * proj)
        alpha = we * inv_omega
        x = 0.5 * kw * breadth * alpha * alpha
        ixx = 1.0 / x
        ei = kw * breadth * alpha * min(1.0, ixx * ixx)
        er = 1.0 - kw * draft
        qr = 1.0 - 2.0 * kw * draft * alpha * alpha
        osc = (er * er + ei * ei) / (qr * qr)  # |E/Q|^2, as |Q| >= |qr|
        kappa = 1.0 / (1.0 + qx * draft)  # exp(-y) <= 1 / (1 + y)
        r = we * inv_roll
        dr, di = 1.0 - r * r, two_zeta * r
        slope = qy / (1.0 + qy * draft) * across_slope * along
        chi = horizontal * abs(mean[j]) * across * inv_k
        pitch = qx * kappa * along_slope
        yaw = qx * qy * chi * along_slope
        out[0, j] = _or_inf(qx * qx * chi * chi * along * along * a2)
        out[1, j] = _or_inf(qy * qy * chi * chi * along * along * a2)
        out[2, j] = _or_inf(kappa * kappa * along * along * osc * a2)
        out[3, j] = _or_inf(slope * slope / (dr * dr + di * di) * a2)
        out[4, j] = _or_inf(pitch * pitch * osc * a2)
        out[5, j] = _or_inf(yaw * yaw * a2)
        for d in range(6):
            if out[d, j] < np.inf:
                sums[d] += out[d, j]


@njit(**_JIT)
def exceeding(lo, hi, bounds, floor, done):
    """Indices of modes lo..hi not ``done`` whose bound exceeds ``floor`` (6,) for some motion."""
    out = np.empty(hi - lo, np.int64)
    m = 0
    for j in range(lo, hi):
        if done[j]:
            continue
        for d in range(6):
            if bounds[d, j] > floor[d]:
                out[m] = j
                m += 1
                break
    return out[:m]


@njit(**_JIT)
def bounds_left(lo, hi, bounds, done, sums):
    """The sums (6,) of the bounds of modes lo..hi not ``done`` into ``sums``."""
    for d in range(6):
        sums[d] = 0.0
    for j in range(lo, hi):
        if not done[j]:
            for d in range(6):
                sums[d] += bounds[d, j]


@njit(**_JIT)
def coefficients_at(index, lo, hi, kx, ky, k, omega, amp, c, s, speed, hydro, mean, coef, we, sums):
    """``coef[i] = C_:j`` and ``we[i] = omega_e,j`` of modes ``j = index[i]``, i in lo..hi,
    and the sums of their ``|C|^2`` into ``sums`` (6,)."""
    for d in range(6):
        sums[d] = 0.0
    for i in range(lo, hi):
        cj, w = _coefficient(index[i], kx, ky, k, omega, amp, c, s, speed, hydro, mean)
        we[i] = w
        for d in range(6):
            coef[i, d] = cj[d]
            sums[d] += cj[d].real * cj[d].real + cj[d].imag * cj[d].imag


@njit(**_JIT)
def kept_in_order(done, slot, coef, we, floor_low, floor_high):
    """The evaluated modes (``done``, their rows ``slot`` of coef and we) in index order that
    some motion's ``|C|^2`` puts above ``floor_high``: indices, real and imaginary parts
    (6, m) and omega_e; and whether every other lies at or below ``floor_low`` throughout."""
    n = done.shape[0]
    keep = np.empty(coef.shape[0], np.int64)
    m, decided = 0, True
    for j in range(n):
        if not done[j]:
            continue
        i = slot[j]
        above, below = False, True
        for d in range(6):
            p = coef[i, d].real * coef[i, d].real + coef[i, d].imag * coef[i, d].imag
            if p != p:  # NaN: the full pass decides
                decided = False
            elif p > floor_high[d]:
                above = True
            if not (p <= floor_low[d]):
                below = False
        if above:
            keep[m] = j
            m += 1
        elif not below:
            decided = False
    real, imag, kept_we = np.empty((6, m)), np.empty((6, m)), np.empty(m)
    for q in range(m):
        i = slot[keep[q]]
        kept_we[q] = we[i]
        for d in range(6):
            real[d, q] = coef[i, d].real
            imag[d, q] = coef[i, d].imag
    return keep[:m], real, imag, kept_we, decided


def response_coefficients(
    arrays, hydro: np.ndarray, heading_rad: float, speed_mps: float, dropped_variance: float
) -> tuple[np.ndarray, ...]:
    """:func:`~shipwake_cli.physics.motion.kernels.response_coefficients_all`'s result, the same
    bits, from the modes that can matter (:func:`screened`) where their bounds decide.

    A sea and hull's first set is the full pass's: a ship at one velocity needs no other,
    and the bounds' table (as large as seven of the sea's arrays) is made for a turning
    ship's sets, from its second on. Where a hull's bounds left most of a sea's modes to
    evaluate the last time they were tried (a long hull on a coarse tile keeps half its
    modes), the full pass is quicker and is run instead; the bounds are tried again every
    :data:`RETRY` sets. On the motion stage's sets' threads a sea larger than
    :data:`~shipwake_cli.physics.motion.kernels.SIDE_BY_SIDE_MODES` takes turns
    (:func:`~shipwake_cli.physics.motion.kernels.set_turn`).
    """
    with set_turn(len(arrays)):
        return _response_coefficients(arrays, hydro, heading_rad, speed_mps, dropped_variance)


def _response_coefficients(
    arrays, hydro: np.ndarray, heading_rad: float, speed_mps: float, dropped_variance: float
) -> tuple[np.ndarray, ...]:
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    history = _HISTORY.setdefault(arrays, {})
    key = hydro.tobytes()
    fraction, since = history.get(key, (1.0, RETRY - 1))  # the first: the full pass
    found = None
    if fraction <= WORTHWHILE or since >= RETRY:
        found, evaluated = screened(arrays, hydro, c, s, speed_mps, dropped_variance)
        history[key] = (evaluated / max(len(arrays), 1), 0)
    else:
        history[key] = (fraction, since + 1)
    if found is None:
        return response_coefficients_all(arrays, hydro, heading_rad, speed_mps, dropped_variance)
    keep, real, imag, omega_e = found
    return real, imag, arrays.kx[keep], arrays.ky[keep], arrays.omega[keep], omega_e


WORTHWHILE = 0.35
"""The fraction of a sea's modes the bounds may leave to evaluate for them to be worth trying."""

RETRY = 16
"""Sets of coefficients computed by the full pass before the bounds are tried again."""

_HISTORY: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def screened(arrays, hydro: np.ndarray, c: float, s: float, speed: float, dropped_variance: float):
    """(keep, real, imag, omega_e) as the full pass gives them, or None where the bounds do not
    decide every mode; and the number of modes evaluated. c, s : cos and sin of the heading."""
    n = len(arrays)
    if n == 0:
        return None, 0
    mean = arrays.draught_means(float(hydro[2]))
    bounds, table = np.empty((6, n)), _sea_table(arrays)
    bound_sum = in_blocks(
        n, lambda lo, hi, out: bounds_into(lo, hi, table, mean, c, s, speed, hydro, bounds, out)
    )
    modes = (arrays.kx, arrays.ky, arrays.k, arrays.omega, arrays.amplitude, c, s)
    rest = (float(speed), hydro, mean)
    margin = 4.0 * (n + 2) * 2.0**-53 + _SLACK  # float64 sums of n terms in any order, the floor
    scale = dropped_variance / n
    done, slot = np.zeros(n, bool), np.empty(n, np.int64)
    floor_low = bound_sum * scale  # the first round's start: the floor the finite bounds allow
    coefs, wes, total, count = [], [], np.zeros(6), 0
    for round_ in range(_ROUNDS + 1):
        floor = floor_low if round_ < _ROUNDS else np.zeros(6)
        blocks = mode_blocks(n)  # on the motion threads, as the rest of the motion
        index = np.concatenate(
            on_blocks(lambda b: exceeding(*b, bounds, floor, done), blocks)  # noqa: B023
        )
        if len(index) == 0:
            break
        coef, we = np.empty((len(index), 6), np.complex128), np.empty(len(index))
        total += in_blocks(
            len(index),
            lambda lo, hi, out: coefficients_at(index, lo, hi, *modes, *rest, coef, we, out),  # noqa: B023
        )
        done[index], slot[index] = True, np.arange(count, count + len(index))
        coefs.append(coef)
        wes.append(we)
        count += len(index)
        floor_low = total * scale * (1.0 - margin)
    if count == 0 or not np.all(np.isfinite(total)):  # a NaN or inf sum: the full pass decides
        return None, count
    left = in_blocks(n, lambda lo, hi, out: bounds_left(lo, hi, bounds, done, out))
    floor_high = (total + left) * scale * (1.0 + margin)
    keep, real, imag, omega_e, decided = kept_in_order(
        done, slot, np.concatenate(coefs), np.concatenate(wes), floor_low, floor_high
    )
    return ((keep, real, imag, omega_e) if decided else None), count
