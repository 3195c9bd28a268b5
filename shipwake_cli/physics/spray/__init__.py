"""Bow, side and stern spray: emitters on the waterline, droplets in flight, their landings.

Modules (private to this package; import from ``shipwake_cli.physics.spray``):

* ``emitters``: the emitter geometry on the waterline ellipse.
* ``emission``: which droplets a ship launches, where, when and how fast
  (counter-based random streams; the emitters ride the moving hull).
* ``particles``: a frame's droplets (:func:`spray_at_frame`): flight, landing
  on the surface, and the cache that gives the same bytes.
* ``foam``: the landings and the foam they splash into the sea.
"""

from shipwake_cli.physics.spray.emission import (
    Births,
    SprayParams,
    SprayShip,
    decode_ids,
    emit,
    emit_block,
    make_ids,
)
from shipwake_cli.physics.spray.foam import Landings, add_landing_foam, combine_foam
from shipwake_cli.physics.spray.particles import (
    FlightState,
    FrameClock,
    HeightSampler,
    SprayMemo,
    ballistic_state,
    fly,
    frame_times_ridden,
    landing_foam,
    spray_at_frame,
)

__all__ = [
    "Births",
    "FlightState",
    "FrameClock",
    "HeightSampler",
    "Landings",
    "SprayMemo",
    "SprayParams",
    "SprayShip",
    "add_landing_foam",
    "ballistic_state",
    "combine_foam",
    "decode_ids",
    "emit",
    "emit_block",
    "fly",
    "frame_times_ridden",
    "landing_foam",
    "make_ids",
    "spray_at_frame",
]
