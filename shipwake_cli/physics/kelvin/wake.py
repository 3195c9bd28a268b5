"""Ship waves by the paper's Kelvin-crest model (method.md sections 2 to 8).

``kelvin_wake_m`` computes one ship's wave height on the world grid at one
time, a pure function of its arguments (the frame pipeline sums the ships and
adds the ocean):

1. Crest lines (:func:`~shipwake_cli.physics.kelvin.geometry.crest_lines`):
   track points every 4 transverse wavelengths of path behind the ship, each
   with the heading, speed and time the ship had there; line ``n`` is drawn
   from its own track point and heading, ``p0 + R(sigma0)(s + offset - x_P, y_P)``
   (method.md section 5), so on a turning track the wake bends with the path.
2. Wave directions: ``exact`` (default) draws every theta of eq. 1, both the
   transverse branch |theta| < 35.26 deg and the divergent one beyond it;
   ``paper`` uses the paper's theta* = 35 - (19.5 - alpha) deg for
   alpha in (0, 19.5 deg), leaving the sector within 13.5 deg of the track empty.
3. Ageing: a line of age tau keeps only |alpha| > alpha_max tau / T.
4. Heights: eq. 5 (or eq. 4 in a channel) with the ship's speed at the track
   point, divided by the age in seconds (t >= 1). In ``exact`` mode the height
   varies along a crest with Kelvin's stationary-phase amplitude, capped at the
   cusp caustic's Airy peak; ``paper`` keeps the uniform H.
5. Between neighbouring crest lines, along the same theta: ``exact`` samples
   the zero-mean profile (a cosine whose amplitude goes linearly from crest to
   crest); ``paper`` puts eq. 7's three points (z_A/2, -(z_A+z_B)/2, z_B/2).
6. The samples are splatted onto the grid (:mod:`shipwake_cli.physics.splat`),
   one sheet at a time (the transverse and divergent systems overlap and add).

Waves shorter than ``resolution_cells`` cells cannot be drawn on the grid;
they fade out between that and twice that wavelength, so nothing aliases.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Literal

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import G
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.kelvin import geometry as kg
from shipwake_cli.physics.kelvin.cull import pairs_reaching as _pairs_reaching
from shipwake_cli.physics.splat import SplatAccumulator, sample_levels
from shipwake_cli.physics.track import Track

_TRANSVERSE_BINS = 64
_DIVERGENT_BINS = 48
_PAPER_BINS = 32
_THETA_END = np.deg2rad(89.9)
_MAX_PER_SIDE = 2048
_CHUNK_SAMPLES = 1 << 16


@dataclass(frozen=True)
class KelvinParams:
    """Parameters of the Kelvin-crest wake (scenario ``wake.kelvin``).

    theta_mapping : 'exact' (invert alpha(theta), both branches) or 'paper'
    turn_model : where a crest point sits on a turning track (identical on a
        straight one): 'emission', emitted from the track point (s/2) cos(theta)
        back and carried along its birth direction; 'crest-line', the whole line
        drawn from its track point p0 with p0's heading, as method.md section 5
    height_formula : 'open-sea' (eq. 5) or 'channel' (eq. 4)
    eps_h : eq. 5's factor standing for eq. 4's exponential, 0 < eps_h <= 1
    channel_n : eq. 4's channel cross-section coefficient n (4 < n < 20)
    channel_depth_m : eq. 4's water depth h, metres
    channel_side_distance_m : eq. 4's distance s from the ship's side, metres;
        None: each crest point's own lateral distance from the hull side
    lifetime_s : crest-line lifetime T, seconds; None: ``default_lifetime_s(U)``
    decay : divide heights by the age (the paper's Z / t, t >= 1)
    decay_time_s : unit of that age, seconds; None: the age of the first crest
        line at the line's speed, 8 pi U / g (so lines carry H, H/2, H/3, ...);
        1.0 is the paper's literal seconds (H / 25.6 on the first line at 10 m/s)
    drift_mps : drift velocity (x', y') of crest points, m/s (the paper leaves it open)
    samples_per_wavelength : ``exact`` sampling density across the crests
    resolution_cells : shortest wave drawn, in grid cells (full strength at twice it)
    min_wavelength_m : shortest wave drawn, metres, whatever the grid
    source_offset_m : apex of the pattern ahead of the ship's reference point,
        metres; None: half the waterline length (the bow)
    max_crest_lines : crest lines drawn at most
    speed_floor_mps : track points passed slower than this make no waves
    """

    theta_mapping: Literal["exact", "paper"] = "exact"
    turn_model: Literal["emission", "crest-line"] = "emission"
    height_formula: Literal["open-sea", "channel"] = "open-sea"
    eps_h: float = 0.15
    channel_n: float = 7.0
    channel_depth_m: float = 5.0
    channel_side_distance_m: float | None = None
    lifetime_s: float | None = None
    decay: bool = True
    decay_time_s: float | None = None
    drift_mps: tuple[float, float] = (0.0, 0.0)
    samples_per_wavelength: float = 16.0
    resolution_cells: float = 4.0
    min_wavelength_m: float = 0.0
    source_offset_m: float | None = None
    max_crest_lines: int = 512
    speed_floor_mps: float = 1.0

    def __post_init__(self) -> None:
        checks = {
            "theta_mapping must be 'exact' or 'paper'": self.theta_mapping in ("exact", "paper"),
            "turn_model must be 'emission' or 'crest-line'": self.turn_model
            in ("emission", "crest-line"),
            "height_formula must be 'open-sea' or 'channel'": self.height_formula
            in ("open-sea", "channel"),
            "eps_h must be in (0, 1]": 0.0 < self.eps_h <= 1.0,
            "channel_n must be in (1, 100]": 1.0 < self.channel_n <= 100.0,
            "channel_depth_m must be > 0": self.channel_depth_m > 0.0,
            "channel_side_distance_m must be >= 0": self.channel_side_distance_m is None
            or self.channel_side_distance_m >= 0.0,
            "lifetime_s must be > 0": self.lifetime_s is None or self.lifetime_s > 0.0,
            "decay_time_s must be > 0": self.decay_time_s is None or self.decay_time_s > 0.0,
            "samples_per_wavelength must be in [4, 64]": 4.0 <= self.samples_per_wavelength <= 64,
            "resolution_cells must be in [2, 64]": 2.0 <= self.resolution_cells <= 64.0,
            "min_wavelength_m must be >= 0": self.min_wavelength_m >= 0.0,
            "max_crest_lines must be in [1, 4096]": 1 <= self.max_crest_lines <= 4096,
            "speed_floor_mps must be > 0": self.speed_floor_mps > 0.0,
        }
        for message, ok in checks.items():
            if not ok:
                raise ValueError(f"KelvinParams: {message}")


@dataclass(frozen=True)
class SheetSamples:
    """Samples of one sheet (wave system) ready to splat.

    x_m, y_m : (N,) world position, metres
    height_m : (N,) wave height, metres
    scale_m : (N,) local sample spacing, metres (the splat kernel's scale)
    area_m2 : (N,) area each sample stands for, m^2
    """

    x_m: np.ndarray
    y_m: np.ndarray
    height_m: np.ndarray
    scale_m: np.ndarray
    area_m2: np.ndarray


@dataclass(frozen=True)
class _Frame:
    """What one evaluation needs besides the bins: lines, hull, grid, params."""

    lines: kg.CrestLines
    hull: HullDims
    offset_m: float
    cell_m: float
    params: KelvinParams
    culled: dict = field(default_factory=dict, compare=False, repr=False)
    """Pairs of crest lines reaching a box, by box (see :func:`_pairs_reaching`)."""

    @property
    def paper(self) -> bool:
        return self.params.theta_mapping == "paper"

    @property
    def cut_wavelength_m(self) -> float:
        return max(self.params.resolution_cells * self.cell_m, self.params.min_wavelength_m)


def _sheets(paper: bool) -> list[tuple[np.ndarray, np.ndarray]]:
    """theta bins (lower, upper edges) of each sheet: sheets overlap and add."""
    if paper:
        port = kg.paper_theta(np.linspace(1e-6, kg.PAPER_ALPHA_MAX, _PAPER_BINS + 1))
        edges = np.concatenate([-port[::-1], port])
        lo, hi = edges[:-1], edges[1:]
        keep = np.arange(len(lo)) != _PAPER_BINS
        return [(lo[keep], hi[keep])]
    tr = np.linspace(-kg.THETA_CUSP, kg.THETA_CUSP, _TRANSVERSE_BINS + 1)
    dv = np.linspace(kg.THETA_CUSP, _THETA_END, _DIVERGENT_BINS + 1)
    return [
        (tr[:-1], tr[1:]),
        (np.concatenate([-dv[1:][::-1], dv[:-1]]), np.concatenate([-dv[:-1][::-1], dv[1:]])),
    ]


def _points(
    f: _Frame, idx: np.ndarray, theta: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """World (x, y) of crest points of lines ``idx`` and the heading that orients them."""
    lines = f.lines
    path = lines.path_m[idx]
    if f.params.turn_model == "crest-line":
        heading = lines.heading_rad[idx]
        x, y = kg.crest_points_m(lines.origin_m[idx], heading, path, f.offset_m, theta)
        return x, y, heading
    return kg.emitted_points_m(lines.table, path, f.offset_m, theta)


def first_line_age_s(speed_mps: np.ndarray) -> np.ndarray:
    """Age of the first crest line, 4 wavelengths of path back: 8 pi U / g, seconds."""
    return 8.0 * np.pi * np.maximum(np.asarray(speed_mps, dtype=np.float64), 1e-9) / G


def _line_heights_m(f: _Frame, idx: np.ndarray, theta: np.ndarray) -> np.ndarray:
    """Eq. 5 (or eq. 4) at the line's speed, with the age decay: crest height, metres."""
    p, lines = f.params, f.lines
    u = lines.speed_mps[idx]
    if p.height_formula == "open-sea":
        h = kg.open_sea_height_m(u, f.hull.draft_to_length, p.eps_h)
    else:
        side = p.channel_side_distance_m
        if side is None:
            _, yp = kg.crest_offsets_m(lines.path_m[idx], theta)
            side = np.maximum(np.abs(yp) - 0.5 * f.hull.beam_m, 0.0)
        h = kg.channel_height_m(u, f.hull.draft_to_length, p.channel_n, p.channel_depth_m, side)
    if p.decay:
        unit = first_line_age_s(u) if p.decay_time_s is None else p.decay_time_s
        h = h / np.maximum(lines.age_s[idx] / unit, 1.0)
    return np.where(u >= p.speed_floor_mps, h, 0.0)


def _theta_terms(f: _Frame, theta: np.ndarray) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """What :func:`_crest_amplitude_m` computes of ``theta`` alone: ``|alpha|`` (the
    paper's stand-in in its mode), Kelvin's stationary-phase gain (None in the paper's
    mode) and ``cos^2 theta``; both crest lines of a column share them."""
    if f.paper:
        return np.abs(theta) - kg.PAPER_THETA_SHIFT, None, np.cos(theta) ** 2
    return np.abs(kg.kelvin_alpha(theta)), kg.stationary_phase_gain(theta), np.cos(theta) ** 2


def _crest_amplitude_m(
    f: _Frame, idx: np.ndarray, theta: np.ndarray, terms: tuple | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Crest elevation of line ``idx`` at wave direction ``theta`` (metres), and
    whether the point still exists under the ageing rule (alpha > alpha_max tau / T).
    terms : :func:`_theta_terms` of ``theta``, if the caller has them."""
    lines, p = f.lines, f.params
    u, age = lines.speed_mps[idx], lines.age_s[idx]
    life = kg.default_lifetime_s(u) if p.lifetime_s is None else p.lifetime_s
    with np.errstate(divide="ignore", invalid="ignore"):
        aged = np.where(life > 0, age / life, np.inf)
    alpha, gain, cos2 = _theta_terms(f, theta) if terms is None else terms
    if f.paper:
        law = np.ones_like(theta)
        alive = alpha > kg.PAPER_ALPHA_MAX * aged
    else:
        ratio = kg.cusp_ratio(idx)
        law = np.where(idx > 0, np.minimum(gain, 0.5 * ratio) / ratio, 0)
        alive = (alpha > kg.ALPHA_CUSP * aged) | (idx == 0)
    wavelength = kg.transverse_wavelength_m(u) * cos2
    c = np.clip(wavelength / f.cut_wavelength_m - 1.0, 0.0, 1.0)
    resolved = c * c * (3.0 - 2.0 * c)
    return _line_heights_m(f, idx, theta) * law * resolved * alive, alive


def _snapped_spacing_m(target_m: np.ndarray, cell_m: float) -> np.ndarray:
    """The splat pyramid's node spacing cell * 2^l just below the target spacing.

    Sampling at a pyramid spacing makes the splat kernel exactly as wide as the
    sample spacing, so a wave keeps at least sinc^6(pi / m) of its amplitude at
    m samples per wavelength (0.96 for m = 16).
    """
    level = np.floor(np.log2(np.maximum(target_m / cell_m, 1.0)))
    return cell_m * np.exp2(level)


def _intervals(f: _Frame, lo: np.ndarray, hi: np.ndarray, bounds: tuple) -> dict:
    """Live (interval, bin) cells with their sample counts: a dict of (M,) arrays."""
    lines = f.lines
    n_lines = len(lines)
    first = 1 if f.paper else 0
    if n_lines - first < 2:
        return {}
    key = (first, *bounds)
    if key not in f.culled:
        f.culled[key] = np.arange(first, n_lines - 1)[_pairs_reaching(f, first, bounds)]
    n0 = f.culled[key]
    if len(n0) == 0:
        return {}
    # the lines of those pairs at the bins' edges, (line, edge) by broadcasting: what depends
    # on the line alone or on theta alone is computed once per line or per theta; a bin's
    # values are those at its two edges, and pairs are tested against the box first
    edges = np.unique(np.concatenate([lo, hi]))
    at_lo, at_hi = np.searchsorted(edges, lo), np.searchsorted(edges, hi)
    used = np.unique(np.concatenate([n0, n0 + 1]))
    px, py, _ = _points(f, used[:, None], edges[None, :])
    a = np.searchsorted(used, n0)
    b = a + 1
    chord = np.hypot(px[:, at_hi] - px[:, at_lo], py[:, at_hi] - py[:, at_lo])
    crest = np.maximum(chord[a], chord[b])
    u = np.minimum(lines.speed_mps[n0], lines.speed_mps[n0 + 1])[:, None]
    far = np.maximum(np.abs(lo), np.abs(hi))[None, :]
    local = kg.transverse_wavelength_m(u) * np.cos(far) ** 2
    spacing = _snapped_spacing_m(local / f.params.samples_per_wavelength, f.cell_m)
    margin = 6.0 * spacing + 0.1 * crest
    live = np.ones(margin.shape, bool)
    xmin, xmax, ymin, ymax = bounds
    for p, low, high in ((px, xmin, xmax), (py, ymin, ymax)):
        top = np.maximum(p[:, at_lo], p[:, at_hi])
        bottom = np.minimum(p[:, at_lo], p[:, at_hi])
        live &= np.maximum(top[a], top[b]) + margin >= low
        live &= np.minimum(bottom[a], bottom[b]) - margin <= high
    near = np.flatnonzero(live.any(axis=1))
    if len(near) == 0:
        return {}
    n0, a, b, live = n0[near], a[near], b[near], live[near]
    spacing, crest = spacing[near], crest[near]
    ray_edge = np.hypot(px[b] - px[a], py[b] - py[a])
    ray = np.maximum(ray_edge[:, at_lo], ray_edge[:, at_hi])
    kept = np.unique(np.concatenate([a, b]))  # the lines of the pairs near the box
    amp, _ = _crest_amplitude_m(f, used[kept][:, None], edges[None, :])
    amp = np.broadcast_to(amp, (len(kept), len(edges)))
    peak = np.maximum(amp[:, at_lo], amp[:, at_hi])
    ka, kb = np.searchsorted(kept, a), np.searchsorted(kept, b)
    live &= (np.maximum(peak[ka], peak[kb]) > 0.0) & (ray > 0.0)
    nr = np.clip(np.ceil(ray / spacing), 1, _MAX_PER_SIDE).astype(np.int64)
    nc = np.clip(np.ceil(crest / spacing), 1, _MAX_PER_SIDE).astype(np.int64)
    i, k = np.nonzero(live)
    return {"line": n0[i], "lo": lo[k], "hi": hi[k], "nr": nr[i, k], "nc": nc[i, k]}


def _ragged(counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """For counts c_k: the owner k of each of sum(c) items and its index within k."""
    owner = np.repeat(np.arange(len(counts)), counts)
    start = np.cumsum(counts) - counts
    return owner, np.arange(int(counts.sum())) - start[owner]


def _paper_profile(za: np.ndarray, zb: np.ndarray, frac: np.ndarray) -> np.ndarray:
    """Eq. 7 between crests A (f = 0) and B (f = 1), linear between its points.

    Quarter points z_A / 2, -(z_A + z_B) / 2, z_B / 2 at f = 1/4, 1/2, 3/4.
    """
    q = np.clip(frac * 4.0, 0.0, 4.0)
    seg = np.minimum(q.astype(np.int64), 3)
    t = q - seg
    knots = np.stack([za, 0.5 * za, -0.5 * (za + zb), 0.5 * zb, zb])
    left = np.take_along_axis(knots, seg[None, :], axis=0)[0]
    right = np.take_along_axis(knots, seg[None, :] + 1, axis=0)[0]
    return left + t * (right - left)


def _row_range(f: _Frame, col: dict, bounds: tuple) -> tuple[np.ndarray, np.ndarray]:
    """First row and row count of each column inside the (padded) grid box.

    Liang-Barsky clipping of the segment from crest A (f = 0) to crest B (f = 1)
    against the box grown by the splat's reach and any drift.
    """
    drift = float(np.hypot(*f.params.drift_mps))
    pad = 6.0 * np.maximum(col["scale"], f.cell_m) + drift * np.maximum(col["agea"], col["ageb"])
    f0, f1 = np.zeros_like(pad), np.ones_like(pad)
    for key, lo, hi in (("x", bounds[0], bounds[1]), ("y", bounds[2], bounds[3])):
        a, d = col[key + "a"], col[key + "b"] - col[key + "a"]
        with np.errstate(divide="ignore", invalid="ignore"):
            t_lo, t_hi = (lo - pad - a) / d, (hi + pad - a) / d
        flat = d == 0.0
        inside = (a >= lo - pad) & (a <= hi + pad)
        f0 = np.where(flat, np.where(inside, f0, 1.0), np.maximum(f0, np.minimum(t_lo, t_hi)))
        f1 = np.where(flat, np.where(inside, f1, 0.0), np.minimum(f1, np.maximum(t_lo, t_hi)))
    nr = col["nr"]
    first = np.maximum(np.ceil(f0 * nr - 0.5), 0.0).astype(np.int64)
    last = np.minimum(np.floor(f1 * nr - 0.5), nr - 1).astype(np.int64)
    return first, np.maximum(last - first + 1, 0)


def _columns(f: _Frame, cells: dict) -> dict:
    """Per theta column of every live cell: both crest points, tangents and heights."""
    cell, j = _ragged(cells["nc"])
    span = cells["hi"][cell] - cells["lo"][cell]
    theta = cells["lo"][cell] + (j + 0.5) / cells["nc"][cell] * span
    ia = cells["line"][cell]
    lines, out = f.lines, {"nr": cells["nr"][cell]}
    alive = np.zeros(len(theta), dtype=bool)
    terms = _theta_terms(f, theta)
    for key, idx in (("a", ia), ("b", ia + 1)):
        out["x" + key], out["y" + key], heading = _points(f, idx, theta)
        tx, ty = kg.crest_tangents_m(heading, lines.path_m[idx], theta)
        out["t" + key] = np.hypot(tx, ty) * span
        out["c" + key] = (tx, ty)
        out["z" + key], live = _crest_amplitude_m(f, idx, theta, terms)
        out["age" + key] = lines.age_s[idx]
        alive |= live
    dx, dy = out["xb"] - out["xa"], out["yb"] - out["ya"]
    n_cells = out["nr"] * cells["nc"][cell]
    for key in ("a", "b"):
        tx, ty = out.pop("c" + key)
        out["area" + key] = np.abs(dx * ty - dy * tx) * span / n_cells
    out["scale"] = np.maximum(
        np.hypot(dx, dy) / out["nr"], np.maximum(out["ta"], out["tb"]) / cells["nc"][cell]
    )
    return {k: v[alive] for k, v in out.items()}


def _rows(f: _Frame, col: dict) -> SheetSamples:
    """Samples of some columns: across from crest n (f = 0) to crest n+1 (f = 1)."""
    k, i_r = _ragged(col["count"])
    i_r = i_r + col["first"][k]
    frac = (i_r + 0.5) / col["nr"][k]

    def lerp(key: str) -> np.ndarray:
        a = col[key + "a"][k]
        return a + frac * (col[key + "b"][k] - a)

    x, y = lerp("x"), lerp("y")
    if f.params.drift_mps != (0.0, 0.0):
        age = lerp("age")
        x, y = x + f.params.drift_mps[0] * age, y + f.params.drift_mps[1] * age
    if f.paper:
        height = _paper_profile(col["za"][k], col["zb"][k], frac)
    else:
        height = lerp("z") * np.cos(2.0 * np.pi * frac)
    return SheetSamples(x, y, height, col["scale"][k], lerp("area"))


def _sheet_columns(f: _Frame, lo: np.ndarray, hi: np.ndarray, bounds: tuple) -> dict | None:
    """The columns of one sheet that have samples inside the (padded) bounds, in order."""
    cells = _intervals(f, lo, hi, bounds)
    if not cells or len(cells["nr"]) == 0:
        return None
    col = _columns(f, cells)
    col["first"], col["count"] = _row_range(f, col, bounds)
    col = {key: v[col["count"] > 0] for key, v in col.items()}
    return col if len(col["count"]) else None


def _sheet_chunks(
    f: _Frame, lo: np.ndarray, hi: np.ndarray, bounds: tuple
) -> Iterator[SheetSamples]:
    """Samples of one sheet, a few columns at a time (bounded temporaries)."""
    col = _sheet_columns(f, lo, hi, bounds)
    if col is None:
        return
    ends = np.cumsum(col["count"])
    cuts = np.searchsorted(ends, np.arange(_CHUNK_SAMPLES, ends[-1], _CHUNK_SAMPLES))
    edges = np.unique(np.concatenate([[0], cuts + 1, [len(ends)]]))
    for a, b in itertools.pairwise(edges):
        yield _rows(f, {key: v[a:b] for key, v in col.items()})


_COLUMN_KEYS = ("xa", "xb", "ya", "yb", "za", "zb", "areaa", "areab", "agea", "ageb")


def _splat_sheet(acc: SplatAccumulator, f: _Frame, lo: np.ndarray, hi: np.ndarray, bounds) -> None:
    """Generate one sheet's samples column by column straight into the splat (compiled)."""
    splat_columns(acc, f, _sheet_columns(f, lo, hi, bounds))


def splat_columns(acc: SplatAccumulator, f: _Frame, col: dict | None) -> None:
    """Deposit columns (world endpoints, with ``first`` and ``count``) into ``acc``."""
    if col is None:
        return
    columns = np.stack([np.asarray(col[k], np.float64) for k in _COLUMN_KEYS])
    finite = np.isfinite(columns).all(axis=0) & np.isfinite(col["scale"])
    columns = np.ascontiguousarray(columns[:, finite])
    level = sample_levels(col["scale"][finite], f.cell_m)
    rows = tuple(np.ascontiguousarray(col[k][finite], np.int64) for k in ("nr", "first", "count"))
    acc.add_columns(columns, level, rows, (f.paper, f.params.drift_mps))


def _concat(chunks: Iterator[SheetSamples]) -> SheetSamples:
    parts = list(chunks)
    if not parts:
        empty = np.zeros(0)
        return SheetSamples(empty, empty, empty, empty, empty)
    return SheetSamples(
        *(
            np.concatenate([getattr(p, name) for p in parts])
            for name in SheetSamples.__annotations__
        )
    )


def _frame(grid: Grid, track: Track, hull: HullDims, t_s: float, params: KelvinParams) -> _Frame:
    return frame_for_cell(grid.cell_size_m, track, hull, t_s, params)


def frame_for_cell(
    cell_m: float, track: Track, hull: HullDims, t_s: float, params: KelvinParams
) -> _Frame:
    """The crest lines of ``track`` at ``t_s`` and what sampling them needs (cell ``cell_m``)."""
    life = params.lifetime_s
    if life is None:
        life = float(kg.default_lifetime_s(kg.speed_bound_mps(track, params.speed_floor_mps)))
    lines = kg.crest_lines(
        track,
        float(t_s),
        max_lines=params.max_crest_lines,
        max_age_s=life,
        speed_floor_mps=params.speed_floor_mps,
    )
    offset = hull.half_length_m if params.source_offset_m is None else params.source_offset_m
    return _Frame(lines, hull, float(offset), float(cell_m), params)


def _setup(
    grid: Grid, track: Track, hull: HullDims, t_s: float, params: KelvinParams
) -> tuple[_Frame, tuple[float, float, float, float]]:
    f = _frame(grid, track, hull, t_s, params)
    xmin, xmax, ymin, ymax = grid.bounds_m()
    pad = 0.5 * grid.cell_size_m
    return f, (xmin - pad, xmax + pad, ymin - pad, ymax + pad)


def kelvin_samples(
    grid: Grid, track: Track, hull: HullDims, t_s: float, params: KelvinParams
) -> list[SheetSamples]:
    """The wake's samples, one set per sheet (``exact``: transverse, divergent)."""
    f, bounds = _setup(grid, track, hull, t_s, params)
    return [_concat(_sheet_chunks(f, lo, hi, bounds)) for lo, hi in _sheets(f.paper)]


def kelvin_layers(
    grid: Grid, track: Track, hull: HullDims, t_s: float, params: KelvinParams
) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each sheet's splat sums (sum w h, sum w): (ny, nx) float32 pairs; W ~ 1 inside."""
    f, bounds = _setup(grid, track, hull, t_s, params)
    layers = []
    for lo, hi in _sheets(f.paper):
        acc = SplatAccumulator(grid)
        _splat_sheet(acc, f, lo, hi, bounds)
        layers.append(acc.sums())
    return layers


def kelvin_wake_m(
    grid: Grid, track: Track, hull: HullDims, t_s: float, params: KelvinParams
) -> np.ndarray:
    """One ship's wave height on the grid at time ``t_s``: (ny, nx) float32, metres.

    A pure function of its arguments. Sum the ships' fields for several ships
    (the waves are linear and add) and add the ocean height.
    """
    out = np.zeros(grid.shape, dtype=np.float32)
    f, bounds = _setup(grid, track, hull, t_s, params)
    for lo, hi in _sheets(f.paper):
        acc = SplatAccumulator(grid)
        _splat_sheet(acc, f, lo, hi, bounds)
        acc.add_field_to(out)
    return out


def cell_bounds_m(grid: Grid, rows: np.ndarray, cols: np.ndarray) -> tuple[float, ...]:
    """The padded box of some cells' centres, inside the grid's own padded box."""
    ox, oy = grid.origin_m
    cx, cy = grid.cell_m
    pad = 0.5 * grid.cell_size_m
    xs = (ox + cx * np.min(cols), ox + cx * np.max(cols))
    ys = (oy + cy * np.min(rows), oy + cy * np.max(rows))
    return (min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad)


def kelvin_wake_at_cells_m(
    grid: Grid,
    track: Track,
    hull: HullDims,
    t_s: float,
    params: KelvinParams,
    rows: np.ndarray,
    cols: np.ndarray,
) -> np.ndarray:
    """``kelvin_wake_m(...)[rows, cols]``, the same bits, computing only what those cells need.

    Only the samples whose kernels reach the cells' box are generated (the
    samples left out deposit nothing there), in the order the whole grid has
    them, and only the pyramid tiles those cells read are collapsed.
    rows, cols : (n,) int cell indices inside the grid. Returns (n,) float32 metres.
    """
    out = np.zeros(len(rows), dtype=np.float32)
    if len(rows) == 0:
        return out
    f = _frame(grid, track, hull, t_s, params)
    bounds = cell_bounds_m(grid, rows, cols)
    for lo, hi in _sheets(f.paper):
        acc = SplatAccumulator(grid, (rows, cols))
        _splat_sheet(acc, f, lo, hi, bounds)
        acc.add_field_at(rows, cols, out)
    return out


def kelvin_wakes_m(
    grid: Grid,
    ships: Sequence[tuple[Track, HullDims]],
    t_s: float,
    params: KelvinParams,
) -> np.ndarray:
    """Several ships' waves on the grid: the sum of their fields, (ny, nx) float32, metres."""
    out = np.zeros(grid.shape, dtype=np.float32)
    for track, hull in ships:
        out += kelvin_wake_m(grid, track, hull, t_s, params)
    return out


__all__ = [
    "KelvinParams",
    "SheetSamples",
    "kelvin_layers",
    "kelvin_samples",
    "kelvin_wake_at_cells_m",
    "kelvin_wake_m",
    "kelvin_wakes_m",
]
