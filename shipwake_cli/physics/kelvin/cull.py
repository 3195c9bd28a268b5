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


_CULL_BLOCKS = 64
"""Blocks of the track table the line culling bounds the track by."""
_BIN_WIDTH = float(np.deg2rad(1.2))
"""More than the widest theta bin of any sheet (radians)."""


def _block_boxes(table: kg.TrackTable) -> tuple[np.ndarray, np.ndarray]:
    """The track table cut into blocks by path offset: each block's offset range and box."""
    n = len(table.offset_m)
    edges = np.unique(np.linspace(0, n - 1, min(_CULL_BLOCKS, n - 1) + 1).astype(np.int64))
    lo, hi = edges[:-1], edges[1:] + 1
    pos = table.position_m
    box = np.stack(
        [
            np.minimum.reduceat(pos[:, 0], lo)[: len(lo)],
            np.maximum.reduceat(pos[:, 0], lo)[: len(lo)],
            np.minimum.reduceat(pos[:, 1], lo)[: len(lo)],
            np.maximum.reduceat(pos[:, 1], lo)[: len(lo)],
        ],
        axis=1,
    )
    # reduceat takes [lo_k, lo_{k+1}); widen each box by the next entry (its end point)
    nxt = pos[np.minimum(hi - 1, n - 1)]
    box[:, 0] = np.minimum(box[:, 0], nxt[:, 0])
    box[:, 1] = np.maximum(box[:, 1], nxt[:, 0])
    box[:, 2] = np.minimum(box[:, 2], nxt[:, 1])
    box[:, 3] = np.maximum(box[:, 3], nxt[:, 1])
    return np.stack([table.offset_m[lo], table.offset_m[np.minimum(hi - 1, n - 1)]], 1), box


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
    ``first``, cannot leave, as (pairs, 4) lows and highs (x at columns 0, 1; y at 2, 3),
    and the pairs kept whatever the box.

    A conservative bound, so the pairs left out have no live cell there: where a
    cell is live the wave is resolved at one of its corners, ``lambda cos^2 theta``
    above the cut, so ``cos theta >= c``; then (emission model) its crest points
    lie within ``offset + d / 2`` of the track point ``d = (s / 2) cos theta``
    behind the ship, ``d`` in ``[(s / 2) c, s / 2]``, plus the live test's and
    the splat's reach. The crest-line model's points lie within ``s + offset``
    of the line's track point.
    """
    lines = f.lines
    n0 = np.arange(first, len(lines) - 1)
    s_a, s_b = lines.path_m[n0], lines.path_m[n0 + 1]
    lam = np.maximum(kg.transverse_wavelength_m(lines.speed_mps[n0]),
                     kg.transverse_wavelength_m(lines.speed_mps[n0 + 1]))  # fmt: skip
    drift = float(np.hypot(*f.params.drift_mps)) * lines.age_s[n0 + 1]
    reach = 2.0 * lam + 0.01 * s_b + 6.0 * f.cell_m + drift + f.offset_m
    if f.params.turn_model == "crest-line":
        boxes = []
        for idx, s in ((n0, s_a), (n0 + 1, s_b)):
            p, r = lines.origin_m[idx], reach + s
            boxes.append(np.stack([p[:, 0] - r, p[:, 0] + r, p[:, 1] - r, p[:, 1] + r], 1))
        none = np.zeros(len(n0), bool)
        return np.minimum(boxes[0], boxes[1]), np.maximum(boxes[0], boxes[1]), none
    c = np.sqrt(np.clip(f.cut_wavelength_m / np.maximum(lam, 1e-12), 0.0, 1.0))
    c = np.cos(np.minimum(np.arccos(c) + _BIN_WIDTH, np.pi / 2))
    d_lo, d_hi = 0.5 * s_a * c, 0.5 * s_b
    span, box = _block_boxes(lines.table)
    used = (span[None, :, 1] >= d_lo[:, None]) & (span[None, :, 0] <= d_hi[:, None])
    r = reach[:, None] + 0.5 * np.minimum(span[None, :, 1], d_hi[:, None])
    inf = np.inf
    lo_x = np.where(used, box[None, :, 0] - r, inf).min(axis=1)
    hi_x = np.where(used, box[None, :, 1] + r, -inf).max(axis=1)
    lo_y = np.where(used, box[None, :, 2] - r, inf).min(axis=1)
    hi_y = np.where(used, box[None, :, 3] + r, -inf).max(axis=1)
    lows, highs = np.stack([lo_x, lo_x, lo_y, lo_y], 1), np.stack([hi_x, hi_x, hi_y, hi_y], 1)
    far = d_hi > lines.table.offset_m[-1]  # the line reaches past the table: keep it
    return lows, highs, far


def _meets(lows: np.ndarray, highs: np.ndarray, bounds: tuple) -> np.ndarray:
    """Whether boxes (x from lows[:, 0] to highs[:, 1], y from lows[:, 2] to highs[:, 3])
    meet the box ``bounds``."""
    xmin, xmax, ymin, ymax = bounds
    return (
        (highs[:, 1] >= xmin) & (lows[:, 0] <= xmax) & (highs[:, 3] >= ymin) & (lows[:, 2] <= ymax)
    )
