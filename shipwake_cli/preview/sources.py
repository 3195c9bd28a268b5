"""Where preview frames come from: a scenario computed on a coarse grid, or an output folder.

:class:`ScenarioSource`
    Loads the scenario and computes frames with the pipeline's
    :class:`~shipwake_cli.pipeline.compute.FrameComputer` on a coarser cell
    (:func:`preview_cell_m`: the scenario's cell, or the cell that keeps the
    grid at about :data:`~shipwake_cli.preview.render.MAX_PREVIEW_VERTICES`
    vertices, whichever is larger; ``--cell`` overrides it). Hulls are proxies
    sized from each ship's length, beam and draught.

:class:`OutdirSource`
    Renders what a run already wrote: ``manifest.json`` lists the EXR frames
    (decoded by :mod:`shipwake_cli.io.exr`); if the manifest lists a USD stage,
    ships and spray are read from it with :mod:`.usd_scene`.

:class:`FrameListSource`
    Frames a script already holds (validation pages, notebooks).
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

import numpy as np

from shipwake_cli.errors import RunError, UsageError
from shipwake_cli.frame import SURFACE_CHANNELS, Frame, HullMesh, ShipState, SurfaceFields
from shipwake_cli.grid import Grid
from shipwake_cli.io import exr
from shipwake_cli.io.manifest import MANIFEST_NAME, read_manifest
from shipwake_cli.pipeline.compute import FrameComputer
from shipwake_cli.pipeline.limits import check_limits
from shipwake_cli.pipeline.ships import hull_meshes
from shipwake_cli.preview.render import MAX_PREVIEW_VERTICES
from shipwake_cli.scenario.loader import load_scenario
from shipwake_cli.scenario.messages import round_up_2_digits
from shipwake_cli.scenario.model import DomainSpec, Scenario, TimeSpec

if TYPE_CHECKING:
    from shipwake_cli.preview.usd_scene import UsdScene

USD_SUFFIXES = (".usd", ".usdc", ".usda", ".usdz")


class FrameSource(Protocol):
    """What the preview needs from a source of frames."""

    label: str
    time: TimeSpec

    def available(self) -> tuple[int, ...]:
        """The frames this source can give, ascending."""
        ...

    def frame(self, number: int) -> Frame:
        """Everything of one frame."""
        ...

    def ship_states(self, number: int) -> tuple[ShipState, ...]:
        """The ships at one frame (cheap: for framing a movie's camera)."""
        ...

    def hulls(self) -> dict[str, HullMesh]:
        """Each ship's hull in its ship frame."""
        ...

    def notes(self) -> list[str]:
        """One-line remarks for the user (parts not simulated, no USD stage)."""
        ...


def preview_cell_m(domain: DomainSpec, max_vertices: int = MAX_PREVIEW_VERTICES) -> float:
    """The default preview cell: the scenario's, or coarser to keep about ``max_vertices``."""
    needed = math.sqrt(domain.size[0] * domain.size[1] / max_vertices)
    return max(domain.cell, round_up_2_digits(needed))


class ScenarioSource:
    """Frames of a scenario, computed on a (coarse) preview cell."""

    def __init__(self, path: Path, cell_m: float | None = None) -> None:
        scenario = load_scenario(path)
        self.cell_m = cell_m if cell_m is not None else preview_cell_m(scenario.domain)
        domain = dataclasses.replace(scenario.domain, cell=self.cell_m)
        self.scenario: Scenario = dataclasses.replace(scenario, domain=domain)
        check_limits(self.scenario, frames=0)  # at the preview's cell; it writes no frames
        self.computer = FrameComputer(self.scenario, lookback_waves=False)
        self.time = scenario.time
        grid = self.computer.grid
        self.label = f"{path} ({grid.nx} x {grid.ny} grid of {self.cell_m:g} m cells)"

    def available(self) -> tuple[int, ...]:
        return tuple(self.time.frame_numbers)

    def frame(self, number: int) -> Frame:
        return self.computer.compute(number)

    def ship_states(self, number: int) -> tuple[ShipState, ...]:
        return self.computer.ship_states(self.time.time_s(number))

    def hulls(self) -> dict[str, HullMesh]:
        return hull_meshes(self.scenario)

    def notes(self) -> list[str]:
        return []


class OutdirSource:
    """Frames already written to an output folder (EXR files, and the USD stage if any)."""

    def __init__(self, outdir: Path) -> None:
        manifest = read_manifest(outdir)
        if manifest is None:
            raise UsageError(
                f"{outdir}: no readable {MANIFEST_NAME}; give a scenario file or a folder "
                "written by `shipwake run`"
            )
        self.outdir = outdir
        self.exr_files = {
            f.frame: outdir / f.path
            for f in manifest.files
            if f.kind == "exr" and f.frame is not None
        }
        if not self.exr_files:
            raise UsageError(f"{outdir}: the manifest lists no EXR frames to preview")
        self.time = TimeSpec(manifest.fps, manifest.frame_count, manifest.start_frame)
        self.label = f"{outdir} ({manifest.scenario}, {len(self.exr_files)} EXR frames)"
        stage = _stage_path(outdir, [f.path for f in manifest.files if f.frame is None])
        self.usd = _open_usd(stage, manifest.fps) if stage is not None else None
        self._notes = [] if self.usd else [f"{outdir}: no USD stage; ships and spray not drawn"]

    def available(self) -> tuple[int, ...]:
        return tuple(sorted(self.exr_files))

    def frame(self, number: int) -> Frame:
        path = self.exr_files[number]
        try:
            image = exr.from_bytes(path.read_bytes())
        except Exception as exc:
            raise RunError(f"{path}: cannot read this EXR ({exc})") from None
        fields = {
            name: np.asarray(image.channels[name], np.float32) if name in image.channels else None
            for name in SURFACE_CHANNELS
        }
        shape = next(a.shape for a in fields.values() if a is not None)
        zeros = np.zeros(shape, np.float32)
        surface = SurfaceFields(**{k: zeros if v is None else v for k, v in fields.items()})
        origin = image.header.get("shipwake:origin", (0.0, 0.0))
        cell = image.header.get("shipwake:cell", (1.0, -1.0))
        grid = Grid((float(origin[0]), float(origin[1])), (float(cell[0]), float(cell[1])), shape)
        time_s = float(image.header.get("shipwake:time", self.time.time_s(number)))
        ships = self.usd.ship_states(number) if self.usd else ()
        spray = self.usd.spray(number) if self.usd else ()
        return Frame(number, time_s, grid, surface, ships, spray, {})

    def ship_states(self, number: int) -> tuple[ShipState, ...]:
        return self.usd.ship_states(number) if self.usd else ()

    def hulls(self) -> dict[str, HullMesh]:
        return self.usd.hulls() if self.usd else {}

    def notes(self) -> list[str]:
        return list(self._notes)


class FrameListSource:
    """Frames already in memory (for scripts and validation pages that computed them).

    frames : the frames, any order; fps : their clock; hulls : by ship name
    (ships without one get a 100 m proxy)
    """

    def __init__(
        self, frames: list[Frame], fps: float = 24.0, hulls: dict[str, HullMesh] | None = None
    ) -> None:
        if not frames:
            raise ValueError("FrameListSource needs at least one frame")
        self._frames = {f.frame: f for f in frames}
        numbers = sorted(self._frames)
        self.time = TimeSpec(fps, numbers[-1] - numbers[0] + 1, numbers[0])
        self.label = f"{len(frames)} frames in memory"
        self._hulls = dict(hulls or {})

    def available(self) -> tuple[int, ...]:
        return tuple(sorted(self._frames))

    def frame(self, number: int) -> Frame:
        return self._frames[number]

    def ship_states(self, number: int) -> tuple[ShipState, ...]:
        return self._frames[number].ships

    def hulls(self) -> dict[str, HullMesh]:
        return dict(self._hulls)

    def notes(self) -> list[str]:
        return []


def _stage_path(outdir: Path, whole_run_files: list[str]) -> Path | None:
    """The USD stage the manifest lists (a whole-run file with a USD suffix)."""
    for rel in whole_run_files:
        if Path(rel).suffix.lower() in USD_SUFFIXES and (outdir / rel).is_file():
            return outdir / rel
    return None


def _open_usd(path: Path, fps: float) -> UsdScene:
    from shipwake_cli.preview.usd_scene import UsdScene

    return UsdScene(path, fps)


def open_source(path: Path, cell_m: float | None) -> FrameSource:
    """A scenario file or an output folder."""
    if path.is_dir():
        if cell_m is not None:
            raise UsageError(
                f"--cell: {path} is an output folder; its frames are drawn at the cell they "
                "were written with (--cell applies to a scenario)"
            )
        return OutdirSource(path)
    if not path.exists():
        raise UsageError(f"{path}: no such scenario file or output folder")
    return ScenarioSource(path, cell_m)
