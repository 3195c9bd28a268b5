"""The spray stage of a frame: scenario -> spray parameters and ships, droplets and landing foam.

Kept apart from :mod:`shipwake_cli.pipeline.compute` so the other physics
stages can change the surface without touching it: it needs only each
frame's ``height`` field, through a sampler of the surface at points
(:mod:`shipwake_cli.pipeline.surface`).
"""

from __future__ import annotations

import dataclasses
import math

from shipwake_cli.frame import SprayParticles, SurfaceFields
from shipwake_cli.grid import Grid
from shipwake_cli.physics import spray as sp
from shipwake_cli.physics.spray import add_landing_foam
from shipwake_cli.physics.track import Track
from shipwake_cli.pipeline.motion_stage import MotionStage
from shipwake_cli.pipeline.params import physics_params
from shipwake_cli.scenario.model import Scenario, SpraySpec, TimeSpec


def spray_params(spec: SpraySpec) -> sp.SprayParams:
    """The physics parameters of the scenario's ``spray:`` section."""
    return physics_params(
        sp.SprayParams,
        spec,
        renames={
            "bow_polar_deg": "bow_polar_angle",
            "bow_splay_deg": "bow_splay_angle",
            "side_polar_deg": "side_polar_angle",
            "side_splay_deg": "side_splay_angle",
            "stern_cone_deg": "stern_cone_angle",
        },
        ignore=("enabled",),
    )


def spray_ships(
    scenario: Scenario, tracks: dict[str, Track], motion: MotionStage | None = None
) -> tuple[sp.SprayShip, ...]:
    """The scenario's ships as the spray sees them; the index is the ship's place in the list.

    motion : the ships' motion in the waves, which the emitters ride (None: level hulls)
    """
    out = []
    for i, ship in enumerate(scenario.ships):
        assert ship.length is not None and ship.beam is not None and ship.draft is not None
        rides = motion.hull_motion(ship.name) if motion is not None else None
        out.append(
            sp.SprayShip(ship.name, i, tracks[ship.name], ship.length, ship.beam, ship.draft, rides)
        )
    return tuple(out)


def earlier_frames_sampled(params: sp.SprayParams, time: TimeSpec) -> int:
    """How many frames before its own one spray frame samples the surface of."""
    return math.ceil((params.lifetime_s + params.foam_fade_s) * time.fps)


def frames_looked_back(params: sp.SprayParams, time: TimeSpec) -> int:
    """How many frames' surfaces to keep for one spray frame: its own, those before, one spare."""
    return earlier_frames_sampled(params, time) + 2


class SprayStage:
    """Droplets and landing foam of every ship, frame by frame.

    Each frame is a function of the scenario and its number alone; the memo
    only saves work when frames come in order (a frame after the one before
    checks only its own frame time against the surface).
    """

    def __init__(
        self,
        scenario: Scenario,
        tracks: dict[str, Track],
        grid: Grid,
        heights: sp.HeightSampler,
        motion: MotionStage | None = None,
    ) -> None:
        self.params = spray_params(scenario.spray)
        self.ships = spray_ships(scenario, tracks, motion)
        self.seed = scenario.seed
        self.time = scenario.time
        self.grid = grid
        self.heights = heights
        self.memo = sp.SprayMemo()
        self.motion = motion

    def expect(self, frame: int) -> None:
        """Start, on a thread, the hull motions :meth:`apply` will ask at ``frame``: the whole
        look-back when the frame before was not computed (nothing else changes)."""
        if self.motion is None:
            return
        for ship in self.ships:
            times = sp.frame_times_ridden(ship, self.params, self.time, frame, self.memo)
            self.motion.prefetch(ship.name, times)

    def apply(
        self, frame: int, surface: SurfaceFields
    ) -> tuple[tuple[SprayParticles, ...], SurfaceFields]:
        """Every ship's droplets at ``frame``, and ``surface`` with their landing foam added."""
        t = self.time.time_s(frame)
        particles, landed = [], []
        for ship in self.ships:
            drops, landings = sp.spray_at_frame(
                ship, self.params, self.seed, self.time, frame, self.heights, self.memo
            )
            particles.append(drops)
            if len(landings):
                landed.append(landings)
        p = self.params
        foam = add_landing_foam(
            surface.foam, self.grid, landed, t, p.foam_splash_radius_m, p.foam_fade_s
        )
        return tuple(particles), dataclasses.replace(surface, foam=foam)
