"""Scattered samples spread onto a grid: the smooth, normalised multi-level splat.

Shared by the Kelvin wake, the stern foam and the spray's landing foam.
Modules (private to this package; import from ``shipwake_cli.physics.splat``):

* ``pyramid``: the splat (:class:`SplatAccumulator`) and its theory.
* ``kernels``: its compiled kernels (numba, imported on first use).
* ``layout``: the pyramid's layout constants, shared by both.
* ``ship_frame``, ``ship_frame_kernels``: splats made once on a lattice in a ship's
  frame and evaluated at the world grid's cells wherever the ship is.
"""

from shipwake_cli.physics.splat.pyramid import (
    SplatAccumulator,
    add_field_at_points,
    normalise,
    sample_levels,
    splat_field,
    splat_sums,
)
from shipwake_cli.physics.splat.ship_frame import (
    EPOCH_S,
    EpochLattices,
    FrameLattice,
    box_in_frame,
    lattice_over,
)

__all__ = [
    "EPOCH_S",
    "EpochLattices",
    "FrameLattice",
    "SplatAccumulator",
    "add_field_at_points",
    "box_in_frame",
    "lattice_over",
    "normalise",
    "sample_levels",
    "splat_field",
    "splat_sums",
]
