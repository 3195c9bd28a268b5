"""The scenario as frozen dataclasses: the data model every other part reads.

Field names are the YAML keys (schemas/scenario.schema.json is the source of
truth; ``tests/test_scenario_model.py`` checks the two agree). Units are SI
as in the schema. The loader (:mod:`shipwake_cli.scenario.loader`) fills the
defaults, checks the meaning, and builds these with :func:`from_plain`.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from shipwake_cli.grid import Grid


@dataclass(frozen=True)
class TimeSpec:
    """Frame clock: frame f is at t = (f - start_frame) / fps seconds."""

    fps: float
    frames: int
    start_frame: int = 1

    @property
    def frame_numbers(self) -> range:
        """Every frame of the scenario, in order."""
        return range(self.start_frame, self.start_frame + self.frames)

    @property
    def last_frame(self) -> int:
        return self.start_frame + self.frames - 1

    def time_s(self, frame: int) -> float:
        """Time of ``frame`` in seconds, computed from its index (never by summing)."""
        return (frame - self.start_frame) / self.fps


@dataclass(frozen=True)
class DomainSpec:
    """The world-space output grid (metres)."""

    size: tuple[float, float]
    center: tuple[float, float] = (0.0, 0.0)
    cell: float = 2.0

    def grid(self) -> Grid:
        return Grid.from_domain(self.center, self.size, self.cell)


@dataclass(frozen=True)
class SwellSpec:
    """``ocean.swell[]``: one regular wave (m, s, deg)."""

    amplitude: float
    period: float
    direction: float
    phase: float = 0.0


@dataclass(frozen=True)
class OceanSpec:
    """The ambient sea (see the schema for each key's meaning and unit)."""

    spectrum: str = "pierson-moskowitz"
    wind_speed: float = 7.0
    wind_direction: float = 0.0
    tile_size: float = 500.0
    tile_cells: int = 512
    choppiness: float = 1.0
    depth: float | None = None
    fetch: float = 100000.0
    gamma: float = 3.3
    sigma_a: float = 0.07
    sigma_b: float = 0.09
    spreading: str = "donelan-banner"
    spreading_s: float = 10.0
    phillips_amplitude: float | None = None
    phillips_small_wave_ratio: float = 0.01
    phillips_upwind_factor: float = 0.25
    min_wavelength: float | None = None
    max_wavelength: float | None = None
    foam_threshold: float = 0.8
    foam_fade: float = 0.3
    loop_period: float | None = None
    swell: tuple[SwellSpec, ...] = ()


@dataclass(frozen=True)
class WaypointSpec:
    t: float
    x: float
    y: float


@dataclass(frozen=True)
class TrackSpec:
    """Either ``waypoints`` or ``start``/``heading``/``speed``."""

    waypoints: tuple[WaypointSpec, ...] | None = None
    start: tuple[float, float] | None = None
    heading: float | None = None
    speed: float | None = None
    start_time: float = 0.0
    extend_back: bool = True


@dataclass(frozen=True)
class PressureSpec:
    """``ships[].pressure``: the ship as a pressure patch (wake model linear)."""

    shape: str = "paraboloid"
    p0: float | None = None


@dataclass(frozen=True)
class MotionSpec:
    """``ships[].motion``: the ship's motion in the waves.

    The loader fills ``block_coefficient``, ``gm`` (m) and ``roll_damping``
    from the ship type when the scenario leaves them null; ``roll_period``
    (s) stays None for the IMO formula.
    """

    enabled: bool = True
    rao: str = "closed-form"
    block_coefficient: float | None = None
    gm: float | None = None
    roll_damping: float | None = None
    roll_period: float | None = None
    horizontal: bool = True


@dataclass(frozen=True)
class ShipSpec:
    """One ship. ``length``, ``beam`` and ``draft`` are resolved (metres) by the loader."""

    name: str
    type: str
    track: TrackSpec
    length: float | None = None
    beam: float | None = None
    draft: float | None = None
    proportions: str = "real"
    hull: Path | None = None
    hull_up_axis: str | None = None
    hull_forward_axis: str | None = None
    hull_unit_scale: float = 1.0
    hull_waterline_z: float = 0.0
    pressure: PressureSpec = field(default_factory=PressureSpec)
    motion: MotionSpec = field(default_factory=MotionSpec)


@dataclass(frozen=True)
class KelvinSpec:
    """``wake.kelvin``: the Kelvin-crest model's settings."""

    theta_mapping: str = "exact"
    turn_model: str = "emission"
    height_formula: str = "open-sea"
    eps_h: float = 0.15
    channel_n: float = 7.0
    channel_depth: float = 5.0
    channel_side_distance: float | None = None
    lifetime: float | None = None
    decay: bool = True
    decay_time: float | None = None
    drift: tuple[float, float] = (0.0, 0.0)
    samples_per_wavelength: float = 16.0
    resolution_cells: float = 4.0
    min_wavelength: float = 0.0
    source_offset: float | None = None
    max_crest_lines: int = 512
    speed_floor: float = 1.0


@dataclass(frozen=True)
class SternFoamSpec:
    """``wake.stern_foam``: the turbulent foam strip behind each stern."""

    enabled: bool = True
    width_beams: float = 1.0
    spread_time: float = 60.0
    fade_time: float = 300.0
    full_speed: float = 5.0
    intensity: float = 1.0
    cutoff: float = 0.001


@dataclass(frozen=True)
class LinearSpec:
    """``wake.linear``: the linear pressure-patch model's settings."""

    damping: float | None = None
    wake_decay_wavelengths: float = 3.0
    rho: float = 1025.0
    include_static_depression: bool = False
    wrap_tolerance: float = 0.001
    memory_tolerance: float = 1e-05
    max_phase_error: float = 0.05
    max_step: float = 1.0
    extra_padding: float = 0.0
    max_fft_cells: int | None = None


@dataclass(frozen=True)
class WakeSpec:
    model: str = "kelvin"
    kelvin: KelvinSpec = field(default_factory=KelvinSpec)
    linear: LinearSpec = field(default_factory=LinearSpec)
    stern_foam: SternFoamSpec = field(default_factory=SternFoamSpec)


@dataclass(frozen=True)
class SpraySpec:
    """Spray particles (units as in the schema: m, s, m/s, deg; see docs/spray.md)."""

    enabled: bool = True
    waterline_k: float = 0.985
    min_speed: float = 2.0
    rate_exponent: float = 3.0
    bow_rate: float = 20.0
    side_rate: float = 10.0
    stern_rate: float = 8.0
    substeps: int = 4
    lifetime: float = 3.0
    bow_speed_fraction: tuple[float, float] = (0.5, 1.0)
    bow_polar_angle: tuple[float, float] = (20.0, 60.0)
    bow_splay_angle: tuple[float, float] = (10.0, 60.0)
    side_speed_fraction: tuple[float, float] = (0.2, 0.6)
    side_polar_angle: tuple[float, float] = (40.0, 75.0)
    side_splay_angle: tuple[float, float] = (20.0, 70.0)
    stern_speed_fraction: tuple[float, float] = (0.3, 0.8)
    stern_elevation: float = 35.0
    stern_cone_angle: float = 25.0
    drag: bool = False
    drag_terminal_speed: float = 6.5
    droplet_radius: tuple[float, float] = (0.02, 0.08)
    max_particles: int = 100000
    foam_splash_radius: float = 0.5
    foam_fade: float = 1.0


@dataclass(frozen=True)
class ExrOutputSpec:
    enabled: bool = True
    path: str = "exr/ocean.####.exr"
    half: bool = False
    compression: str = "zip"
    layout: str = "shipwake"
    blender_dir: str = "blender"


@dataclass(frozen=True)
class UsdOutputSpec:
    """``spray_prototype`` is resolved to an absolute path by the loader."""

    enabled: bool = True
    path: str = "scene.usdc"
    up_axis: str = "Y"
    clips: bool = False
    spray_as: str = "instancer"
    spray_prototype: Path | None = None


@dataclass(frozen=True)
class MotionOutputSpec:
    """``outputs.motion``: a CSV table of each ship's motion; ``{ship}`` in path is its name."""

    enabled: bool = True
    path: str = "motion/{ship}.csv"


@dataclass(frozen=True)
class OutputsSpec:
    exr: ExrOutputSpec = field(default_factory=ExrOutputSpec)
    usd: UsdOutputSpec = field(default_factory=UsdOutputSpec)
    motion: MotionOutputSpec = field(default_factory=MotionOutputSpec)


@dataclass(frozen=True)
class Scenario:
    """A loaded, checked scenario.

    source : the scenario file
    scenario_hash : SHA-256 (hex) of the normalised scenario and its hull files
    """

    version: int
    time: TimeSpec
    domain: DomainSpec
    seed: int = 0
    ocean: OceanSpec = field(default_factory=OceanSpec)
    ships: tuple[ShipSpec, ...] = ()
    wake: WakeSpec = field(default_factory=WakeSpec)
    spray: SpraySpec = field(default_factory=SpraySpec)
    outputs: OutputsSpec = field(default_factory=OutputsSpec)
    source: Path = Path("scenario.yaml")
    scenario_hash: str = ""

    def ship(self, name: str) -> ShipSpec:
        return next(s for s in self.ships if s.name == name)


def _convert(hint: Any, value: Any) -> Any:
    """Turn plain data into the type ``hint`` names (dataclasses, tuples, Path, unions)."""
    origin = typing.get_origin(hint)
    if origin in (typing.Union, types.UnionType):
        if value is None:
            return None
        options = [a for a in typing.get_args(hint) if a is not type(None)]
        return _convert(options[0], value)
    if dataclasses.is_dataclass(hint):
        return from_plain(hint, value)
    if origin is tuple:
        args = typing.get_args(hint)
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_convert(args[0], v) for v in value)
        return tuple(_convert(a, v) for a, v in zip(args, value, strict=True))
    if hint is Path:
        return Path(value)
    if hint is float and isinstance(value, int) and not isinstance(value, bool):
        return float(value)
    return value


def from_plain(cls: type, data: dict[str, Any]) -> Any:
    """Build dataclass ``cls`` from a dict of plain data, converting nested values."""
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls) if f.init}
    kwargs = {k: _convert(hints[k], v) for k, v in data.items() if k in names}
    return cls(**kwargs)
