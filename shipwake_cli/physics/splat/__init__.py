"""Scattered samples spread onto a grid: the smooth, normalised multi-level splat.

Shared by the Kelvin wake, the stern foam and the spray's landing foam.
Modules (private to this package; import from ``shipwake_cli.physics.splat``):

* ``pyramid``: the splat (:class:`SplatAccumulator`) and its theory.
* ``kernels``: its compiled kernels (numba, imported on first use).
* ``layout``: the pyramid's layout constants, shared by both.
"""

from shipwake_cli.physics.splat.pyramid import (
    SplatAccumulator,
    add_field_at_points,
    normalise,
    sample_levels,
    splat_field,
    splat_sums,
)

__all__ = [
    "SplatAccumulator",
    "add_field_at_points",
    "normalise",
    "sample_levels",
    "splat_field",
    "splat_sums",
]
