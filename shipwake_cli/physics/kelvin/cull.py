"""Which pairs of neighbouring crest lines can reach a box (the Kelvin wake's culling).

:func:`~shipwake_cli.physics.kelvin.wake._intervals` evaluates the crest points of
every pair of neighbouring crest lines at every theta bin; most of the 512
lines lie far from a small box (the cells around a ship's droplets) or from
the grid. The bound here is conservative: a pair it leaves out has no live
cell in the box, so the intervals are the same (``tests/physics/test_kelvin.py``
compares them).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from shipwake_cli.physics.kelvin import geometry as kg
from shipwake_cli.physics.kelvin.cull_kernels import line_boxes, range_tables


class _Params(Protocol):
    drift_mps: tuple[float, float]
    turn_model: str


class Frame(Protocol):
    """What the bound reads of one evaluation (the wake module's frame has it)."""

    culled: dict
    lines: kg.CrestLines
    params: _Params
    cell_m: float
    offset_m: float

    @property
    def cut_wavelength_m(self) -> float: ...


_BIN_WIDTH = float(np.deg2rad(1.2))
"""More than the widest theta bin of any sheet (radians)."""


def pairs_reaching(f: Frame, first: int, bounds: tuple) -> np.ndarray:
    """Pairs of neighbouring crest lines (n, n + 1) whose live cells may reach ``bounds``:
    (pairs,) bool for n from ``first``. The pairs' boxes (:func:`pair_boxes`) are kept in
    ``f.culled`` for the frame's other boxes (each ship's droplets test theirs)."""
    key = ("boxes", first)
    if key not in f.culled:
        f.culled[key] = pair_boxes(f, first)
    lows, highs, keep = f.culled[key]
    return _meets(lows, highs, bounds) | keep


def pair_boxes(f: Frame, first: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Boxes the live cells of each pair of neighbouring crest lines (n, n + 1), n from
    ``first``, cannot leave, as (pairs, groups, 4) lows and highs (x at 0, 1; y at 2, 3;
    a pair may reach a box only if one of its groups' boxes meets it), and the pairs kept
    whatever the box.

    A conservative bound, so the pairs left out have no live cell there: where a
    cell is live the wave is resolved at one of its corners, ``lambda cos^2 theta``
    above the cut, so ``|theta|`` is below ``theta_r = arccos(sqrt(cut / lambda))``
    plus a bin. The emission model's points are bounded per group of theta
    (:func:`emission_boxes`); the crest-line model's lie within ``s + offset`` of the
    line's track point. Each box is grown by the live test's margin.
    """
    lines = f.lines
    n0 = np.arange(first, len(lines) - 1)
    lam = np.maximum(kg.transverse_wavelength_m(lines.speed_mps[n0]),
                     kg.transverse_wavelength_m(lines.speed_mps[n0 + 1]))  # fmt: skip
    if f.params.turn_model == "crest-line":
        s_a, s_b = lines.path_m[n0], lines.path_m[n0 + 1]
        drift = float(np.hypot(*f.params.drift_mps)) * lines.age_s[n0 + 1]
        reach = 2.0 * lam + 0.01 * s_b + 6.0 * f.cell_m + drift + f.offset_m
        boxes = []
        for idx, s in ((n0, s_a), (n0 + 1, s_b)):
            p, r = lines.origin_m[idx], reach + s
            boxes.append(np.stack([p[:, 0] - r, p[:, 0] + r, p[:, 1] - r, p[:, 1] + r], 1))
        return (
            np.minimum(boxes[0], boxes[1])[:, None],
            np.maximum(boxes[0], boxes[1])[:, None],
            np.zeros(len(n0), bool),
        )
    c = np.sqrt(np.clip(f.cut_wavelength_m / np.maximum(lam, 1e-12), 0.0, 1.0))
    theta_r = np.minimum(np.arccos(c) + _BIN_WIDTH, np.pi / 2)  # per pair
    line_theta = np.zeros(len(lines))  # per line: the wider of its two pairs'
    line_theta[n0] = theta_r
    line_theta[n0 + 1] = np.maximum(line_theta[n0 + 1], theta_r)
    low, high = emission_boxes(f, line_theta)
    lows = np.minimum(low[n0], low[n0 + 1])
    highs = np.maximum(high[n0], high[n0 + 1])
    # the live test's margin: 6 sample spacings (each at most max(cell, lambda / samples
    # per wavelength), snapped down) and a tenth of a bin's chord (inside its group's box)
    with np.errstate(invalid="ignore"):
        size = np.hypot(high[..., 0] - low[..., 0], high[..., 1] - low[..., 1])
    chord = np.where(high[..., 0] >= low[..., 0], size, 0.0)
    chord = np.maximum(chord[n0], chord[n0 + 1])
    step = np.maximum(f.cell_m, lam / f.params.samples_per_wavelength) * (1.0 + 1e-9)
    margin = ((6.0 * step)[:, None] + 0.1 * chord)[..., None]
    lows, highs = (lows - margin)[..., [0, 0, 1, 1]], (highs + margin)[..., [0, 0, 1, 1]]
    # kept whatever the box: a pair with a NaN bound, or a non-empty box without a finite
    # end (an empty group's box is +inf to -inf, and meets nothing)
    bounded = ~np.isnan(lows) & ~np.isnan(highs) & (lows > -np.inf) & (highs < np.inf)
    return lows, highs, ~np.all(bounded, axis=(1, 2))


_GROUPS = 12
"""Groups of theta (-90 to 90 degrees, each grown by a bin) a line's points are bounded by."""


def emission_boxes(f: Frame, theta_r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Boxes holding the emission model's crest points of every line, by group of theta
    (:data:`_GROUPS` of -90 to 90 degrees, each grown by a bin on both sides, so that each
    bin lies in one), for ``|theta| <= theta_r`` (per line): (lines, groups, 2) lows and
    highs of (x, y); +inf and -inf where a group is empty
    (:func:`~shipwake_cli.physics.kelvin.cull_kernels.line_boxes`)."""
    table = f.lines.table
    rows = np.stack([table.position_m[:, 0], table.position_m[:, 1], table.heading_rad])
    low, high = range_tables(np.ascontiguousarray(rows, dtype=np.float64))
    groups = np.linspace(-np.pi / 2, np.pi / 2, _GROUPS + 1)
    shape = (len(f.lines), _GROUPS, 2)
    lows, highs = np.empty(shape), np.empty(shape)
    path = np.ascontiguousarray(f.lines.path_m, dtype=np.float64)
    offsets = np.ascontiguousarray(table.offset_m, dtype=np.float64)
    line_boxes(
        path, theta_r, float(f.offset_m), offsets, low, high, groups, _BIN_WIDTH, lows, highs
    )
    return lows, highs


def _meets(lows: np.ndarray, highs: np.ndarray, bounds: tuple) -> np.ndarray:
    """Whether some group's box of each pair (x from lows[..., 0] to highs[..., 1], y from
    lows[..., 2] to highs[..., 3]; (pairs, groups, 4)) meets the box ``bounds``."""
    xmin, xmax, ymin, ymax = bounds
    meets = (highs[..., 1] >= xmin) & (lows[..., 0] <= xmax)
    meets &= (highs[..., 3] >= ymin) & (lows[..., 2] <= ymax)
    return meets.any(axis=1)
