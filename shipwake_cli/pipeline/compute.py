"""Compute one frame: a pure function of (scenario, frame number).

:class:`FrameComputer` holds what is built once per run (the grid, the
tracks, the ocean tile's spectrum) and computes any frame on request, in any
order, with the same bytes each time.
"""

from __future__ import annotations

import numpy as np

from shipwake_cli.frame import Frame, ShipState, SurfaceFields
from shipwake_cli.pipeline.motion_stage import MotionStage, ship_states
from shipwake_cli.pipeline.ocean_stage import OceanStage
from shipwake_cli.pipeline.ships import build_tracks
from shipwake_cli.pipeline.spray_stage import (
    SprayStage,
    earlier_frames_sampled,
    frames_looked_back,
    spray_params,
)
from shipwake_cli.pipeline.surface import HeightFieldCache, LandingSurface, cache_size
from shipwake_cli.pipeline.timing import StageTimer
from shipwake_cli.pipeline.wake_stage import WakeStage
from shipwake_cli.scenario.model import Scenario

SIMULATED = "simulated"
OFF = "off"


def simulated_parts(scenario: Scenario) -> dict[str, str]:
    """Status of each physical part: simulated, or off (by the scenario)."""
    s = scenario
    ocean_off = (s.ocean.spectrum == "none" or s.ocean.wind_speed == 0) and not s.ocean.swell
    return {
        "ocean": OFF if ocean_off else SIMULATED,
        "wake": OFF if s.wake.model == "none" or not s.ships else SIMULATED,
        "spray": OFF if not s.spray.enabled or not s.ships else SIMULATED,
        "motion": OFF
        if ocean_off or not any(ship.motion.enabled for ship in s.ships)
        else SIMULATED,
    }


class FrameComputer:
    """Frames of one scenario.

    fft_workers : threads per inverse FFT (-1: every core; a task of a
        distributed run sharing a machine with others uses fewer)
    lookback_waves : whether the surfaces of the frames before the first one
        computed, which the spray looks back at, include the ship waves (runs:
        always). ``False`` (previews) takes the ocean alone there: a few
        milliseconds per frame instead of a wake evaluation per ship, and
        droplets born before the first frame launch and land as if on the sea
        without the ships' waves.
    """

    def __init__(
        self,
        scenario: Scenario,
        timer: StageTimer | None = None,
        fft_workers: int = -1,
        *,
        lookback_waves: bool = True,
    ) -> None:
        self.scenario = scenario
        self.lookback_waves = lookback_waves
        self.grid = scenario.domain.grid()
        self.tracks = build_tracks(scenario.ships)
        self.timer = timer or StageTimer()
        exr = scenario.outputs.exr
        self.blender_tile = exr.enabled and exr.layout == "blender"
        self.ocean = OceanStage(scenario.ocean, scenario.seed, fft_workers)
        self.ocean.tile_maps = self.blender_tile
        self.motion = MotionStage(scenario, self.tracks, self.ocean.tile, self.ocean.swell)
        self.wake = WakeStage(scenario, self.tracks)
        self.spray: SprayStage | None = None
        self._last_frame = -(2**62)
        if self.parts()["spray"] == SIMULATED:
            params = spray_params(scenario.spray)
            self.lookback = earlier_frames_sampled(params, scenario.time)
            self.heights: HeightFieldCache | LandingSurface = self._landing_surface(params)
            self.spray = SprayStage(scenario, self.tracks, self.grid, self.heights, self.motion)

    def _landing_surface(self, params) -> HeightFieldCache | LandingSurface:
        """What the droplets land on: cells evaluated alone where the waves allow, else a
        cache of whole surfaces (the stepped ``linear`` wake)."""
        wanted = frames_looked_back(params, self.scenario.time)
        if self.wake.pure:
            if len(self.scenario.ships) > 1:  # each ship's droplets look at the same frames
                cells = self.scenario.ocean.tile_cells
                self.ocean.heights_kept = max(cache_size(wanted, (cells, cells)), 8)
                self.ocean.readers = len(self.scenario.ships)
            self.ocean.keeps_frame_heights = True
            return LandingSurface(self.grid, self.height_at_cells)
        keep = cache_size(wanted, self.grid.shape)
        return HeightFieldCache(self.grid, self.height_field, keep)

    def parts(self) -> dict[str, str]:
        """Status of each physical part: simulated, or off (by the scenario)."""
        return simulated_parts(self.scenario)

    def ship_states(self, t_s: float) -> tuple[ShipState, ...]:
        """Every ship at ``t_s``: its track position, heading, velocity and motion in the waves."""
        with self.timer.stage("motion"):
            return ship_states(self.scenario, self.tracks, self.motion, t_s)

    def _waves(self, frame: int) -> np.ndarray:
        with self.timer.stage("wake"):
            return self.wake.waves_m(self.grid, self.scenario.time.time_s(frame))

    def surface_fields(self, frame: int) -> SurfaceFields:
        """The water surface of ``frame`` (ocean plus ship waves), before spray foam."""
        t = self.scenario.time.time_s(frame)
        with self.timer.stage("ocean"):
            ocean = self.ocean.on_grid(self.grid, t)
        wake = self._waves(frame)
        with self.timer.stage("wake"):
            foam = self.wake.foam(self.grid, t, ocean.foam)
        return SurfaceFields(
            height=ocean.height_m + wake,
            wake=wake,
            dx=ocean.dx_m,
            dy=ocean.dy_m,
            foam=foam,
        )

    def height_field(self, frame: int) -> np.ndarray:
        """The spray's look-back: the height (ocean plus waves) of another frame.

        The same values as ``surface_fields(frame).height``, without the ocean's
        displacement and foam nobody looks at (one inverse FFT, not six); the
        ocean alone when ``lookback_waves`` is off.
        """
        t = self.scenario.time.time_s(frame)
        with self.timer.stage("ocean"):
            ocean = self.ocean.height_on_grid(self.grid, t)
        return ocean + self._waves(frame) if self.lookback_waves else ocean

    def height_at_cells(self, frame: int, rows: np.ndarray, cols: np.ndarray) -> np.ndarray:
        """The height the spray lands on at cells (rows, cols) of ``frame``: the ocean's
        and the ship waves' grid values there (the same bits as ``height_field``)."""
        t = self.scenario.time.time_s(frame)
        with self.timer.stage("ocean"):
            ocean = self.ocean.height_at_cells(self.grid, t, rows, cols)
        if not self.lookback_waves:
            return ocean
        with self.timer.stage("wake"):
            return ocean + self.wake.waves_at_cells_m(self.grid, t, rows, cols)

    def _prefetch(self, frame: int) -> bool:
        """Whether to compute the look-back surfaces before ``frame``, oldest first.

        Not when ``frame`` follows the frame computed last: the spray then
        resumes and needs only that frame's surface, which the cache holds.
        Not when the cache cannot hold the whole look-back either: the spray
        fetches the surfaces oldest first itself, and fetching them here too
        would compute each twice (and every frame again, the cache thrashing).
        """
        if frame == self._last_frame + 1:
            return False
        return self.heights.maxsize > self.lookback

    def _look_back(self, frame: int) -> None:
        """The surfaces the droplets' lives span, oldest first (a stepped wave model
        then only moves forward), over helper processes when that pays."""
        assert isinstance(self.heights, HeightFieldCache)
        for earlier in range(frame - self.lookback, frame):
            self.heights.height(earlier)

    def compute(self, frame: int) -> Frame:
        """Everything for ``frame``."""
        t = self.scenario.time.time_s(frame)
        cached = isinstance(getattr(self, "heights", None), HeightFieldCache)
        if self.spray is not None and cached and self._prefetch(frame):
            self._look_back(frame)
        elif self.spray is not None and frame != self._last_frame + 1:
            times = [self.scenario.time.time_s(k) for k in range(frame - self.lookback, frame)]
            self.ocean.expect_heights(self.grid, times)
        self._last_frame = frame
        if self.spray is not None:
            self.spray.expect(frame)
        surface = self.surface_fields(frame)
        spray = ()
        if self.spray is not None:
            self.heights.put(frame, surface.height)
            with self.timer.stage("spray"):
                spray, surface = self.spray.apply(frame, surface)
        tile = None
        if self.blender_tile:
            with self.timer.stage("ocean"):
                tile = self.ocean.tile_fields(t)
        return Frame(
            frame=frame,
            time_s=t,
            grid=self.grid,
            surface=surface,
            ships=self.ship_states(t),
            spray=spray,
            simulated=self.parts(),
            ocean_tile=tile,
        )
