"""Ship waves by the paper's Kelvin-crest model, and the stern's foam strip.

Modules (private to this package; import from ``shipwake_cli.physics.kelvin``):

* ``geometry``: crest-line geometry and heights (eqs. 1-6), the exact inversion.
* ``wake``: a ship's Kelvin wake on a grid (:func:`kelvin_wakes_m`): crest lines,
  the samples between them, splatted onto the grid.
* ``cull``: which crest lines can reach the area evaluated.
* ``pattern``: the wake of a straight constant-speed track computed once in
  the ship's frame and moved with the ship (:class:`KelvinShip`).
* ``stern_foam``: the turbulent foam strip behind each stern; it is drawn
  under every wake model (``wake.stern_foam``), not only this one.
"""

from shipwake_cli.physics.kelvin.geometry import open_sea_height_m
from shipwake_cli.physics.kelvin.pattern import KelvinShip, is_stationary
from shipwake_cli.physics.kelvin.stern_foam import SternFoamParams, SternFoamShip, stern_foam
from shipwake_cli.physics.kelvin.wake import (
    KelvinParams,
    kelvin_layers,
    kelvin_samples,
    kelvin_wake_m,
    kelvin_wakes_m,
)

__all__ = [
    "KelvinParams",
    "KelvinShip",
    "SternFoamParams",
    "SternFoamShip",
    "is_stationary",
    "kelvin_layers",
    "kelvin_samples",
    "kelvin_wake_m",
    "kelvin_wakes_m",
    "open_sea_height_m",
    "stern_foam",
]
