"""Water surface heights of any frame, for the parts that look at the surface (the spray).

:class:`HeightFieldCache` keeps the per-frame ``height`` fields (ocean plus
ship waves) the frame computer produced or computes them on demand, in a
least-recently-used cache, and samples them at world points: it is the
spray's :class:`~shipwake_cli.physics.spray.HeightSampler`. A frame computed
alone therefore computes the surfaces of the frames its droplets' lives span;
in a sequential run every frame's surface is computed once. Where the
surface is a pure function of the frame (the ``kelvin`` wake, or none),
:class:`LandingSurface` evaluates the cells around the points alone.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable

import numpy as np

from shipwake_cli.grid import Grid, bilinear

CACHE_BYTES = 512 * 2**20
"""Most memory the height cache takes; past it a frame computed alone recomputes surfaces."""


def cache_size(frames_wanted: int, shape: tuple[int, int], budget_bytes: int = CACHE_BYTES) -> int:
    """Fields to keep: the look-back, as far as ``budget_bytes`` allows (at least 2).

    Two are enough for frames computed in order (a frame samples its own
    surface and the one before); the look-back saves recomputing surfaces when
    one spray frame is computed alone for several ships.
    """
    per_field = 4 * shape[0] * shape[1]
    return max(2, min(frames_wanted, budget_bytes // max(per_field, 1)))


class HeightFieldCache:
    """Per-frame (ny, nx) float32 height fields, computed on demand and kept LRU.

    compute_height : frame -> its height field (must not itself need this cache)
    maxsize : fields kept; at least the number of frames one spray frame looks back
    computed : how many fields were computed here (not handed in with :meth:`put`)
    """

    def __init__(
        self, grid: Grid, compute_height: Callable[[int], np.ndarray], maxsize: int
    ) -> None:
        self.grid = grid
        self._compute = compute_height
        self.maxsize = max(1, int(maxsize))
        self._fields: OrderedDict[int, np.ndarray] = OrderedDict()
        self.computed = 0

    def put(self, frame: int, height: np.ndarray) -> None:
        """Keep a field computed elsewhere (the frame being computed)."""
        self._fields[frame] = height
        self._fields.move_to_end(frame)
        while len(self._fields) > self.maxsize:
            self._fields.popitem(last=False)

    def __contains__(self, frame: int) -> bool:
        return frame in self._fields

    def height(self, frame: int) -> np.ndarray:
        """The height field of ``frame``."""
        if frame in self._fields:
            self._fields.move_to_end(frame)
            return self._fields[frame]
        field = self._compute(frame)
        self.computed += 1
        self.put(frame, field)
        return field

    def __call__(self, frame: int, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
        """Bilinear height at world points (clamped to the grid's edge outside it), metres."""
        return self.grid.sample_bilinear(self.height(frame), x_m, y_m)


CellValues = Callable[[int, np.ndarray, np.ndarray], np.ndarray]
"""(frame, rows, cols) -> (n,) float32 values of a field at those cells."""


class LandingSurface:
    """The spray's sampler where the surface is a pure function of the frame (no stored fields).

    At world points it gives the bilinear interpolation of the heights
    ``height_at_cells`` gives at the cells around them: the frame's ocean grid
    values plus the ship waves there (see
    :meth:`~shipwake_cli.pipeline.compute.FrameComputer.height_at_cells`). It
    evaluates only those cells, the same way for every frame, the frame being
    computed included, so a frame computed alone checks its droplets against
    the frames before it without computing their surfaces and gets the landings
    of a full run.

    height_at_cells : (frame, rows, cols) -> the height at those cells
    computed : how many frames' heights were evaluated here
    cells_evaluated : how many cells that took, over all frames
    """

    def __init__(self, grid: Grid, height_at_cells: CellValues) -> None:
        self.grid = grid
        self._at_cells = height_at_cells
        self.cells_evaluated = 0
        self._frames_evaluated: set[int] = set()

    @property
    def computed(self) -> int:
        return len(self._frames_evaluated)

    def put(self, frame: int, height: np.ndarray) -> None:
        """Nothing to keep: every frame is evaluated at its cells (the cache's interface)."""

    def __call__(self, frame: int, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
        """Bilinear height at world points (clamped to the grid's edge outside it), metres:
        :meth:`_sample_numpy`'s bits, its taps, cells and blend in compiled passes
        (:mod:`~shipwake_cli.pipeline.landing_kernels`) where the points are finite and
        their cells' window is small (droplets sit near their hull)."""
        from shipwake_cli.pipeline import landing_kernels as kernels

        g = self.grid
        x, y = (np.ascontiguousarray(v, np.float64).reshape(-1) for v in (x_m, y_m))
        n = len(x)
        r0, c0 = np.empty(n, np.int64), np.empty(n, np.int64)
        fr, fc = np.empty(n), np.empty(n)
        (ox, oy), (sx, sy) = g.origin_m, g.cell_m
        finite, r_lo, r_hi, c_lo, c_hi = kernels.taps_into(
            x, y, float(ox), float(oy), float(sx), float(sy), g.ny, g.nx, r0, c0, fr, fc
        )
        width = c_hi - c_lo + 1
        size = (r_hi - r_lo + 1) * width
        if n == 0 or not finite or _cheaper_sorted(size, 4 * n):  # as distinct_cells
            return self._sample_numpy(frame, x_m, y_m)
        marked = np.zeros(size, bool)
        kernels.mark_taps(r0, c0, g.ny, g.nx, r_lo, c_lo, width, marked)
        ids = np.flatnonzero(marked)
        index = np.empty(size, np.int64)
        index[ids] = np.arange(len(ids))
        values = self._evaluate(frame, ids // width + r_lo, ids % width + c_lo)
        out = np.empty(n)
        kernels.blend_into(values, index, r0, c0, fr, fc, g.ny, g.nx, r_lo, c_lo, width, out)
        return out

    def _sample_numpy(self, frame: int, x_m: np.ndarray, y_m: np.ndarray) -> np.ndarray:
        """The definition: the arithmetic of :meth:`Grid.sample_bilinear` at the distinct
        cells of the points' taps."""
        g = self.grid
        r0, r1, c0, c1, fr, fc = g.bilinear_taps(x_m, y_m)
        rows, cols, where = distinct_cells(np.concatenate([r0, r0, r1, r1]),
                                           np.concatenate([c0, c1, c0, c1]))  # fmt: skip
        values = self._evaluate(frame, rows, cols)[where].reshape(4, -1)
        return bilinear(*values, fr, fc)

    def _evaluate(self, frame: int, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        self.cells_evaluated += len(rows)
        self._frames_evaluated.add(frame)
        return self._at_cells(frame, rows, cols)


def _cheaper_sorted(window: int, cells: int) -> bool:
    """Whether ``cells`` in a window of ``window`` cells are spread so far apart that
    sorting them is cheaper than marking the window."""
    return window > 16 * cells + 4096


def distinct_cells(rows: np.ndarray, cols: np.ndarray) -> tuple[np.ndarray, ...]:
    """The distinct cells among (rows, cols) in row-major order, and where each input cell
    is among them: ``np.unique`` of the flat index, by marking a window around the cells
    (droplets sit near their hull) instead of sorting them."""
    if len(rows) == 0:
        empty = np.zeros(0, np.int64)
        return empty, empty, empty
    r_lo, c_lo = int(rows.min()), int(cols.min())
    width = int(cols.max()) - c_lo + 1
    local = (rows - r_lo) * width + (cols - c_lo)
    size = (int(rows.max()) - r_lo + 1) * width
    if _cheaper_sorted(size, len(rows)):
        ids, where = np.unique(local, return_inverse=True)
    else:
        marked = np.zeros(size, bool)
        marked[local] = True
        ids = np.flatnonzero(marked)
        index = np.empty(size, np.int64)
        index[ids] = np.arange(len(ids))
        where = index[local]
    return ids // width + r_lo, ids % width + c_lo, where
