"""Water surface heights of any frame, for the parts that look at the surface (the spray).

:class:`HeightFieldCache` keeps the per-frame ``height`` fields (ocean plus
ship waves) the frame computer produced or computes them on demand, in a
least-recently-used cache, and samples them at world points: it is the
spray's :class:`~shipwake_cli.physics.spray.HeightSampler`. A frame computed
alone therefore computes the surfaces of the frames its droplets' lives span;
in a sequential run every frame's surface is computed once.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable

import numpy as np

from shipwake_cli.grid import Grid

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
