"""The motion stage: scenario ``ships[].motion`` -> each ship's six motions in the waves.

Built once per run from the ocean tile's modes and the swell
(:mod:`shipwake_cli.physics.ocean.wave_modes`), it gives any ship's motion at any
time as a pure function of the scenario (:mod:`shipwake_cli.physics.motion`).
The spray's emitters ride the hull between frame times on cubic Hermite
curves through the motion (values and rates) at the frame times around them,
so a droplet's launch point is a function of the frames' motions alone.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor

import numpy as np

from shipwake_cli.frame import ShipMotion, ShipState
from shipwake_cli.physics.motion import (
    ClosedFormRao,
    HullMotion,
    RaoModel,
    SeaCoefficients,
    ShipHydro,
    ShipResponse,
    hermite,
    response_block,
)
from shipwake_cli.physics.ocean import OceanTile, WaveModes, concat, tile_modes
from shipwake_cli.physics.threads import MOTION_SETS_PREFIX, usable_cores
from shipwake_cli.physics.track import Track
from shipwake_cli.pipeline.params import physics_params
from shipwake_cli.scenario.model import Scenario, ShipSpec

RAO_MODELS: dict[str, Callable[[ShipHydro], RaoModel]] = {"closed-form": ClosedFormRao}
"""RAO sources by ``ships[].motion.rao`` name."""

NODE_CACHE = 512
"""Frame-time motions kept per ship (the spray looks back a few seconds)."""

AHEAD_NODES = 4
"""Frame times ahead whose motions a turning ship's stage starts on a thread."""

BLOCK_NODES = 16
"""Frame times whose motions a ship at one velocity gets in one pass over the sea's modes
(fixed blocks from frame time 0: a time's motion does not depend on which frames run)."""


def ship_hydro(ship: ShipSpec) -> ShipHydro:
    """The closed form's view of a ship (the loader has filled the type's defaults)."""
    return physics_params(
        ShipHydro,
        ship.motion,
        ignore=("enabled", "rao"),
        length_m=ship.length,
        beam_m=ship.beam,
        draft_m=ship.draft,
    )


def rao_model(ship: ShipSpec) -> RaoModel:
    """The ship's RAO source."""
    return RAO_MODELS[ship.motion.rao](ship_hydro(ship))


class MotionStage:
    """Every ship's motion in one sea, at any time; zero for ships with ``motion.enabled`` false."""

    def __init__(
        self, scenario: Scenario, tracks: dict[str, Track], tile: OceanTile, swell: WaveModes
    ) -> None:
        self.fps = float(scenario.time.fps)
        self.tracks = tracks
        self.modes = concat([tile_modes(tile), swell])
        sea = SeaCoefficients(self.modes)
        self.responses = {
            s.name: ShipResponse(rao_model(s), self.modes, sea)
            for s in scenario.ships
            if s.motion.enabled
        }
        self._values: dict[str, OrderedDict[float, tuple[np.ndarray, np.ndarray]]] = {
            name: OrderedDict() for name in self.responses
        }
        self._ahead: dict[tuple[str, float], Future] = {}
        self._blocks_ahead: dict[tuple[str, int], Future] = {}
        self._pool: ThreadPoolExecutor | None = None

    def moves(self, name: str) -> bool:
        return name in self.responses

    def at(self, name: str, t_s: float) -> tuple[np.ndarray, np.ndarray]:
        """(values, rates) of the six motions of ship ``name`` at ``t_s``: two (6,) float64."""
        if name not in self.responses:
            return np.zeros(6), np.zeros(6)
        memo = self._values[name]
        t = float(t_s)
        found = memo.get(t)
        if found is None:
            node = round(t * self.fps)
            on_node = node / self.fps == t
            if self.tracks[name].steady and on_node:
                self._block(name, node // BLOCK_NODES)
                return memo[t]
            ahead = self._ahead.pop((name, t), None)
            if ahead is not None:
                found = ahead.result()
            else:
                found = self.responses[name].on_track(self.tracks[name], t)
            self._keep(memo, t, found)
            if on_node:
                self._compute_ahead(name, node)
        return found

    def prefetch(self, name: str, times_s: list[float]) -> None:
        """Start the motions at frame times ``times_s`` on the motion thread, in order: a
        turning or accelerating ship's one by one, a steady track's in its blocks."""
        if name not in self.responses:
            return
        if self.tracks[name].steady:
            blocks = {round(float(t) * self.fps) // BLOCK_NODES for t in times_s}
            for block in sorted(blocks):
                self._submit_block(name, block)
            return
        for t in times_s:
            self._submit(name, float(t))

    def _pool_ahead(self) -> ThreadPoolExecutor:
        """The threads the motions ahead are computed on: one per core, each a whole set
        of coefficients at a time (:data:`~shipwake_cli.physics.threads.MOTION_SETS_PREFIX`:
        no set waits for another's blocks, and none leaves a core idle while its last
        blocks or its selection of the kept modes run alone)."""
        if self._pool is None:
            prefix = MOTION_SETS_PREFIX
            self._pool = ThreadPoolExecutor(usable_cores(), thread_name_prefix=prefix)
        return self._pool

    def _submit_block(self, name: str, block: int) -> None:
        """Compute a steady track's :meth:`_block` on the motion thread unless it is known or
        under way (its first frame time kept means the whole block is)."""
        first = block * BLOCK_NODES / self.fps
        if first in self._values[name] or (name, block) in self._blocks_ahead:
            return
        self._blocks_ahead[(name, block)] = self._pool_ahead().submit(
            self._block_values, name, block
        )

    def _submit(self, name: str, t: float) -> None:
        """Compute the motion at ``t`` on the motion thread unless it is known or under way."""
        if t in self._values[name] or (name, t) in self._ahead:
            return
        self._ahead[(name, t)] = self._pool_ahead().submit(
            self.responses[name].on_track, self.tracks[name], t
        )

    def _compute_ahead(self, name: str, node: int) -> None:
        """Start the motions of the next :data:`AHEAD_NODES` frame times of a ship whose
        track turns or changes speed (a set of coefficients each) on a thread: the
        compiled passes run beside the frame's other work; each is the value
        :meth:`at` would compute, whenever it is computed."""
        for k in range(1, AHEAD_NODES + 1):
            self._submit(name, (node + k) / self.fps)

    def _block(self, name: str, block: int) -> None:
        """Keep the motions at the frame times of ``block`` (:data:`BLOCK_NODES` frames from
        frame time ``block * BLOCK_NODES / fps``) of a ship at one velocity."""
        ahead = self._blocks_ahead.pop((name, block), None)
        values, rates = self._block_values(name, block) if ahead is None else ahead.result()
        first = block * BLOCK_NODES
        memo = self._values[name]
        for k in range(BLOCK_NODES):
            self._keep(memo, (first + k) / self.fps, (values[k], rates[k]))

    def _block_values(self, name: str, block: int) -> tuple[np.ndarray, np.ndarray]:
        """(values, rates) at the frame times of ``block``, (BLOCK_NODES, 6) each, in one pass."""
        track, first = self.tracks[name], block * BLOCK_NODES
        t0 = first / self.fps
        pos = track.position_m(t0)
        coefficients = self.responses[name].coefficients(
            float(track.heading_rad(t0)), float(track.speed_mps(t0))
        )
        return response_block(
            coefficients, (float(pos[0]), float(pos[1])), t0, 1.0 / self.fps, BLOCK_NODES
        )

    @staticmethod
    def _keep(memo: OrderedDict, t: float, found: tuple[np.ndarray, np.ndarray]) -> None:
        memo[t] = found
        if len(memo) > NODE_CACHE:
            memo.popitem(last=False)

    def motion(self, name: str, t_s: float) -> ShipMotion:
        """The ship's motion at ``t_s`` (zeros when off)."""
        values, _ = self.at(name, t_s)
        return ShipMotion(*(float(v) for v in values))

    def hull_motion(self, name: str) -> HullMotion | None:
        """What the spray emitters of ship ``name`` ride (None when its motion is off)."""
        if name not in self.responses:
            return None

        def between_frames(t_s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            t = np.asarray(t_s, dtype=np.float64).reshape(-1)
            scaled = t * self.fps
            node = np.floor(scaled).astype(np.int64)
            nodes = np.unique(np.concatenate([node, node + 1]))
            at_nodes = [self.at(name, int(n) / self.fps) for n in nodes]  # a few frame times
            values = np.array([v for v, _ in at_nodes]).reshape(-1, 6)
            rates = np.array([r for _, r in at_nodes]).reshape(-1, 6)
            i0 = np.searchsorted(nodes, node)
            i1 = np.searchsorted(nodes, node + 1)
            return hermite(
                scaled - node, 1.0 / self.fps, values[i0], values[i1], rates[i0], rates[i1]
            )

        return between_frames


def ship_states(
    scenario: Scenario, tracks: dict[str, Track], motion: MotionStage, t_s: float
) -> tuple[ShipState, ...]:
    """Every ship at ``t_s``: its track position, heading, velocity and motion in the waves."""
    states = []
    for ship in scenario.ships:
        track = tracks[ship.name]
        pos = track.position_m(t_s)
        vel = track.velocity_mps(t_s)
        states.append(
            ShipState(
                ship.name,
                (float(pos[0]), float(pos[1])),
                float(track.heading_rad(t_s)),
                (float(vel[0]), float(vel[1])),
                motion.motion(ship.name, t_s),
            )
        )
    return tuple(states)


def scenario_ship_states(scenario: Scenario) -> Callable[[float], tuple[ShipState, ...]]:
    """``states(t_s)``: the ships of a scenario at any time, without computing any surface.

    The sea's modes and the ships' responses are built on the first call (a run
    whose motion tables hold only frames it computed never builds them).
    """
    built: list[tuple[dict, MotionStage]] = []

    def states(t_s: float) -> tuple[ShipState, ...]:
        if not built:
            from shipwake_cli.pipeline.ocean_stage import OceanStage
            from shipwake_cli.pipeline.ships import build_tracks

            tracks = build_tracks(scenario.ships)
            ocean = OceanStage(scenario.ocean, scenario.seed)
            built.append((tracks, MotionStage(scenario, tracks, ocean.tile, ocean.swell)))
        tracks, motion = built[0]
        return ship_states(scenario, tracks, motion, t_s)

    return states
