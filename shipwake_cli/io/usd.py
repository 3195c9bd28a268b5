"""The USD writer: one stage with the animated ocean, the ships and their spray.

Two modes (``outputs.usd.clips``):

* single stage (default): every frame is authored into one in-memory stage
  (``Usd.Stage.CreateInMemory``) and exported once at the end through a temp
  ``.usdc`` renamed into place. A stage must hold every frame of the run, so
  the writer asks to see all frames even when ``--resume`` keeps some.
* clips: each frame is its own layer, written atomically as it is computed;
  the end of the run stitches every finished clip of this scenario into a
  value-clip stage (:mod:`shipwake_cli.io.usd_clips`).

A run spread over processes (``RunContext.task``) cannot share one in-memory
stage: for a single stage each task writes every frame's layer under
``OUTDIR/.shipwake-parts/`` and the client, with :meth:`UsdWriter.absorb_parts`,
copies their time samples into its stage in frame order, so the stage it
exports has the same bytes as a single process's; then the parts are removed.
With clips the tasks write the clips and the client stitches them.

pxr objects stay inside this writer (they do not pickle).
"""

from __future__ import annotations

import shutil
from pathlib import Path, PurePosixPath

import fileseq
from pxr import Sdf, Usd

from shipwake_cli.errors import RunError
from shipwake_cli.frame import Frame, HullMesh
from shipwake_cli.io import usd_clips
from shipwake_cli.io.atomic import write_atomic
from shipwake_cli.io.context import RunContext, describe
from shipwake_cli.io.manifest import WrittenFile
from shipwake_cli.io.usd_stage import StageAuthor, StageSettings, stamp
from shipwake_cli.physics.hull import HullDims

PARTS_DIR = ".shipwake-parts"
"""Hidden folder (in the output folder) of the per-frame layers of a distributed single stage."""


def part_rel(stage_rel: str, frame: int) -> str:
    """``scene.usdc`` at frame 7 -> ``.shipwake-parts/scene.usdc/scene.0007.usdc``.

    A text stage gets text parts: crate stores a vector of whole numbers
    inline and drops the sign of a zero, which the text stage would print.
    """
    p = PurePosixPath(stage_rel)
    suffix = ".usda" if p.suffix.lower() == ".usda" else ".usdc"
    return f"{PARTS_DIR}/{stage_rel}/{p.stem}.{frame:04d}{suffix}"


def remove_parts(outdir: Path, stage_rel: str) -> None:
    """Delete a single stage's per-frame parts (and the parts folder once empty)."""
    shutil.rmtree(outdir / PARTS_DIR / stage_rel, ignore_errors=True)
    for folder in (outdir / PARTS_DIR / stage_rel).parents:
        if folder == outdir:
            break
        try:
            folder.rmdir()
        except OSError:
            break


def _sampled_paths(layer: Sdf.Layer) -> list[Sdf.Path]:
    """Every attribute path of ``layer`` that holds time samples."""
    found: list[Sdf.Path] = []

    def visit(path: Sdf.Path) -> None:
        if path.IsPropertyPath() and layer.GetNumTimeSamplesForPath(path):
            found.append(path)

    layer.Traverse(Sdf.Path.absoluteRootPath, visit)
    return found


def stage_settings(ctx: RunContext) -> StageSettings:
    spec = ctx.scenario.outputs.usd
    return StageSettings(
        up_axis=spec.up_axis,
        fps=ctx.scenario.time.fps,
        version=ctx.version,
        scenario_hash=ctx.scenario.scenario_hash,
        seed=ctx.scenario.seed,
        spray_as=spec.spray_as,
        spray_prototype=str(spec.spray_prototype) if spec.spray_prototype else None,
    )


def ship_hulls(ctx: RunContext) -> dict[str, HullMesh]:
    """Every ship's hull: the run's mesh where it has one, else a proxy of its dimensions."""
    hulls = {}
    for ship in ctx.scenario.ships:
        hull = ctx.hulls.get(ship.name)
        if hull is None:
            from shipwake_cli import hulls as meshes  # trimesh, only for a ship without a mesh

            assert ship.length is not None and ship.beam is not None and ship.draft is not None
            hull = meshes.proxy_hull(HullDims(ship.length, ship.beam, ship.draft)).mesh
        hulls[ship.name] = hull
    return hulls


def read_stamp(path: str) -> dict | None:
    """A layer's shipwake customLayerData, or None if it cannot be read."""
    try:
        layer = Sdf.Layer.OpenAsAnonymous(path, True)
    except Exception:
        return None
    if layer is None:
        return None
    data = dict(layer.customLayerData).get("shipwake")
    return dict(data) if data else None


class UsdWriter:
    """``outputs.usd``: a single stage, or per-frame clips plus a stitched stage."""

    kind = "usd"

    def __init__(self, ctx: RunContext) -> None:
        self.ctx = ctx
        self.spec = ctx.scenario.outputs.usd
        self.settings = stage_settings(ctx)
        spray_ships = [s.name for s in ctx.scenario.ships] if ctx.scenario.spray.enabled else []
        self.author = StageAuthor(
            self.settings, ctx.scenario.domain.grid(), ship_hulls(ctx), spray_ships
        )
        self._stage: Usd.Stage | None = None
        self._seen: list[int] = []
        self._done: set[int] | None = None

    # -- planning ----------------------------------------------------------------

    @property
    def clips(self) -> bool:
        return bool(self.spec.clips)

    @property
    def parts(self) -> bool:
        """A task of a distributed run writing a single stage's per-frame parts."""
        return self.ctx.task and not self.clips

    def planned_files(self) -> list[str]:
        if not self.clips:
            return [self.spec.path]
        per_frame = [usd_clips.clip_rel(self.spec.path, f) for f in self.ctx.frames]
        return [self.spec.path, *usd_clips.companion_rels(self.spec.path), *per_frame]

    def frame_files(self, frame: int) -> list[str]:
        return [usd_clips.clip_rel(self.spec.path, frame)] if self.clips else []

    def frame_is_done(self, frame: int) -> bool:
        if self.clips:
            info = usd_clips.read_clip_info(
                self.ctx.outdir, usd_clips.clip_rel(self.spec.path, frame)
            )
            return bool(
                info and self._ours(info.scenario_hash, info.version) and info.frame == frame
            )
        return frame in self._stage_frames()

    def _ours(self, scenario_hash: str, version: str) -> bool:
        return scenario_hash == self.settings.scenario_hash and version == self.settings.version

    def _stage_frames(self) -> set[int]:
        """Frames the existing single stage holds for this scenario (empty if none)."""
        if self._done is None:
            data = read_stamp(str(self.ctx.outdir / self.spec.path))
            ok = data and data.get("role") == "stage"
            ok = ok and self._ours(str(data.get("scenario_hash")), str(data.get("version")))
            self._done = set(fileseq.FrameSet(str(data["frames"]))) if ok else set()
        return self._done

    def needs_all_frames(self) -> bool:
        return not self.clips

    def shared_files(self) -> list[str]:
        """The value-clip stage and its companions: every farm task re-stitches them."""
        return [self.spec.path, *usd_clips.companion_rels(self.spec.path)] if self.clips else []

    # -- writing -----------------------------------------------------------------

    def _new_stage(self, frames: list[int], role: str) -> Usd.Stage:
        stage = Usd.Stage.CreateInMemory()
        self.author.define(stage)
        stamp(stage, self.settings, frames, role)
        return stage

    def write_frame(self, frame: Frame) -> list[WrittenFile]:
        if self.parts:
            stage = self._new_stage([frame.frame], "part")
            self.author.author_frame(stage, frame)
            part = self.ctx.outdir / part_rel(self.spec.path, frame.frame)
            write_atomic(part, lambda tmp: stage.GetRootLayer().Export(str(tmp)))
            return []
        if not self.clips:
            if self._stage is None:
                self._stage = self._new_stage(list(self.ctx.frames), "stage")
            self.author.author_frame(self._stage, frame)
            self._seen.append(frame.frame)
            return []
        stage = self._new_stage([frame.frame], "clip")
        self.author.author_frame(stage, frame)
        rel = usd_clips.clip_rel(self.spec.path, frame.frame)
        write_atomic(self.ctx.outdir / rel, lambda tmp: stage.GetRootLayer().Export(str(tmp)))
        return [describe(self.ctx.outdir, rel, self.kind, frame.frame)]

    def absorb_parts(self, frames: list[int]) -> None:
        """Author the frames a distributed run's tasks wrote as parts (in frame order).

        Copies each part's time samples into this writer's stage: the stage
        then holds what :meth:`write_frame` would have put there.
        """
        if self.clips:
            return
        for number in sorted(frames):
            path = self.ctx.outdir / part_rel(self.spec.path, number)
            layer = Sdf.Layer.OpenAsAnonymous(str(path))
            if layer is None:
                raise RunError(f"{path}: a task's USD part is missing")
            if self._stage is None:
                self._stage = self._new_stage(list(self.ctx.frames), "stage")
            target = self._stage.GetRootLayer()
            t = float(number)
            for attr in _sampled_paths(layer):
                target.SetTimeSample(attr, t, layer.QueryTimeSample(attr, t))
            self._seen.append(number)

    def finish(self) -> list[WrittenFile]:
        if self.clips:
            return self._stitch()
        missing = set(self.ctx.frames) - set(self._seen)
        if missing:
            if set(self.ctx.frames) <= self._stage_frames():
                return []  # --resume: the stage on disk already holds every frame
            raise RunError(
                f"{self.spec.path}: the stage needs every frame of the run; "
                f"{len(missing)} were not computed"
            )
        stage = self._stage
        assert stage is not None
        rel = self.spec.path
        write_atomic(self.ctx.outdir / rel, lambda tmp: stage.GetRootLayer().Export(str(tmp)))
        self._stage = None
        return [describe(self.ctx.outdir, rel, self.kind, None)]

    def _stitch(self) -> list[WrittenFile]:
        outdir = self.ctx.outdir
        rels = usd_clips.clips_on_disk(outdir, self.spec.path)
        clips = usd_clips.matching_clips(
            outdir, rels, self.settings.scenario_hash, self.settings.version
        )
        written = usd_clips.stitch(outdir, self.spec.path, clips, self.settings)
        return [describe(outdir, rel, self.kind, None) for rel in written]
