"""A track's position, velocity and speed at many times, compiled: the numpy definitions' bits.

:class:`~shipwake_cli.physics.track.Track` evaluates its cubic Hermite curve
between the waypoints and its straight lines before and after them at
thousands of times per crest-line table (a turning ship's, every frame and
every look-back time). numpy takes a dozen whole-array passes for it; here
each time is one loop iteration with the same float64 operations in the same
order (``Track``'s ``_*_numpy`` methods are the definition, and the tests
compare the two bit for bit): the same interval (numpy's ``searchsorted``,
NaN after every waypoint), the same Hermite basis sums, and the speed as
``np.linalg.norm`` takes it, ``sqrt(vx * vx + vy * vy)``.
"""

from __future__ import annotations

import math

from numba import njit

_JIT = {"cache": True, "nogil": True, "error_model": "numpy"}


@njit(**_JIT)
def curve_into(t, times, points, tangents, linear, extend_back, steady, derivative, out):
    """``out[i]`` = the track's position (or, with ``derivative``, velocity) at ``t[i]``.

    t : (n,) s; times : (k,) waypoint times; points, tangents : (k, 2); linear : (k - 1,)
    segments run at one velocity; steady : one velocity at all times (the line through
    the first waypoint everywhere); out : (n, 2), written.
    """
    k = times.shape[0]
    first, last = times[0], times[k - 1]
    lead = 1.0 if extend_back else 0.0
    for i in range(t.shape[0]):
        x = t[i]
        for c in range(2):
            if steady:
                if derivative:
                    out[i, c] = tangents[0, c]
                else:
                    out[i, c] = points[0, c] + tangents[0, c] * (x - first)
            elif x < first:
                if derivative:
                    out[i, c] = tangents[0, c] if extend_back else 0.0
                else:
                    out[i, c] = points[0, c] + lead * tangents[0, c] * (x - first)
            elif x > last:
                if derivative:
                    out[i, c] = tangents[k - 1, c]
                else:
                    out[i, c] = points[k - 1, c] + tangents[k - 1, c] * (x - last)
            else:
                out[i, c] = _hermite(x, times, points, tangents, linear, derivative, c)


@njit(**_JIT, inline="always")
def _segment(x, times):
    """numpy's ``clip(searchsorted(times, x, 'right') - 1, 0, k - 2)`` (NaN sorts last)."""
    k = times.shape[0]
    if x != x:
        return k - 2
    lo, hi = 0, k
    while lo < hi:
        mid = (lo + hi) >> 1
        if x >= times[mid]:
            lo = mid + 1
        else:
            hi = mid
    return min(max(lo - 1, 0), k - 2)


@njit(**_JIT, inline="always")
def _hermite(x, times, points, tangents, linear, derivative, c):
    """Component c of the Hermite curve (or its derivative) at x, as ``Track._hermite_numpy``."""
    idx = _segment(x, times)
    dt = times[idx + 1] - times[idx]
    u = (x - times[idx]) / dt
    p0, p1 = points[idx, c], points[idx + 1, c]
    m0, m1 = tangents[idx, c] * dt, tangents[idx + 1, c] * dt
    u2 = u * u
    if derivative:
        if linear[idx]:
            return tangents[idx, c]
        h00, h10 = 6 * u2 - 6 * u, 3 * u2 - 4 * u + 1
        h01, h11 = -6 * u2 + 6 * u, 3 * u2 - 2 * u
        return (h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1) / dt
    u3 = u2 * u
    h00, h10 = 2 * u3 - 3 * u2 + 1, u3 - 2 * u2 + u
    h01, h11 = -2 * u3 + 3 * u2, u3 - u2
    return h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1


@njit(**_JIT)
def speeds_into(velocity, out):
    """``out[i] = |velocity[i]|`` as ``np.linalg.norm(velocity, axis=-1)`` gives it."""
    for i in range(velocity.shape[0]):
        vx, vy = velocity[i, 0], velocity[i, 1]
        out[i] = math.sqrt(vx * vx + vy * vy)
