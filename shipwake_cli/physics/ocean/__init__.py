"""The ambient sea: Tessendorf's FFT ocean on a periodic tile, and the swell.

Modules (private to this package; import from ``shipwake_cli.physics.ocean``):

* ``tile``: the periodic tile (spectrum drawn once, evaluated at any time).
* ``on_grid``: the sea on a world grid (:func:`ocean_on_grid`).
* ``height_rows``: the tile's height with its rows transformed when read (what
  the spray's landing test reads).
* ``spectra``: wave spectra, directional spreading, the dispersion relation.
* ``modehash``: counter-based random numbers per wavenumber (the seeding).
* ``periodic``, ``periodic_kernels``: periodic Catmull-Rom sampling of the tile.
* ``surface``: normals of a displaced surface.
* ``wave_modes``: the sea as a list of travelling waves (the tile's modes and the
  swell), what the ship motions respond to.
* ``swell``: regular swell evaluated exactly at every world point.
"""

from shipwake_cli.physics.ocean.height_rows import HeightRows
from shipwake_cli.physics.ocean.on_grid import (
    OceanFields,
    grid_nodes,
    grid_wavenumber_cut,
    ocean_height_on_grid,
    ocean_on_grid,
)
from shipwake_cli.physics.ocean.periodic import TileNodes, sample_periodic_at, tap_rows
from shipwake_cli.physics.ocean.surface import surface_normals
from shipwake_cli.physics.ocean.swell import sea_height_on_grid, sea_on_grid, swell_height_at
from shipwake_cli.physics.ocean.tile import (
    OceanParams,
    OceanTile,
    TileFields,
    foam_from_j_minus,
    mode_indices,
)
from shipwake_cli.physics.ocean.wave_modes import (
    SwellComponent,
    WaveModes,
    concat,
    swell_modes,
    tile_modes,
    wavenumber_rad_m,
)

__all__ = [
    "HeightRows",
    "OceanFields",
    "OceanParams",
    "OceanTile",
    "SwellComponent",
    "TileFields",
    "TileNodes",
    "WaveModes",
    "concat",
    "foam_from_j_minus",
    "grid_nodes",
    "grid_wavenumber_cut",
    "mode_indices",
    "ocean_height_on_grid",
    "ocean_on_grid",
    "sample_periodic_at",
    "sea_height_on_grid",
    "sea_on_grid",
    "surface_normals",
    "swell_height_at",
    "swell_modes",
    "tap_rows",
    "tile_modes",
    "wavenumber_rad_m",
]
