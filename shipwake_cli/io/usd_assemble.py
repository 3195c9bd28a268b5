"""``shipwake assemble OUTDIR [--flatten]``: rebuild value-clip stages from their per-frame layers.

The per-frame layers are found through the manifest (files of kind ``usd``
with a frame) and, where there is no manifest or it misses some, in the
``<stage>.clips/`` folders. Only clips stamped with the run's scenario hash
and shipwake version are stitched. ``--flatten`` then bakes the clips into
plain time samples in the stage file and removes its topology and manifest
layers. The output folder's manifest is updated to match.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath

from shipwake_cli.errors import RunError
from shipwake_cli.io import usd_clips
from shipwake_cli.io.context import describe
from shipwake_cli.io.manifest import Manifest, WrittenFile, read_manifest, replace_files
from shipwake_cli.io.usd_stage import StageSettings

KIND = "usd"


@dataclass
class AssembleReport:
    outdir: Path
    stages: dict[str, list[int]] = field(default_factory=dict)
    written: list[WrittenFile] = field(default_factory=list)
    removed: list[str] = field(default_factory=list)
    flattened: bool = False
    manifest_updated: bool = False


def _stage_of_clip_dir(clip_dir: PurePosixPath, known: set[str]) -> str:
    stem = clip_dir.name[: -len(usd_clips.CLIP_DIR_SUFFIX)]
    for suffix in (".usdc", ".usd", ".usda"):
        candidate = str(clip_dir.with_name(stem + suffix))
        if candidate in known:
            return candidate
    return str(clip_dir.with_name(stem + usd_clips.CLIP_SUFFIX))


def find_stages(outdir: Path, manifest: Manifest | None) -> list[str]:
    """Relative paths of the value-clip stages whose clips are here."""
    known = {f.path for f in manifest.files if f.frame is None} if manifest else set()
    dirs: set[PurePosixPath] = set()
    if manifest is not None:
        dirs |= {
            PurePosixPath(f.path).parent
            for f in manifest.files
            if f.kind == KIND and f.frame is not None
        }
    for path in outdir.rglob(f"*{usd_clips.CLIP_DIR_SUFFIX}"):
        if path.is_dir():
            dirs.add(PurePosixPath(path.relative_to(outdir).as_posix()))
    dirs = {d for d in dirs if d.name.endswith(usd_clips.CLIP_DIR_SUFFIX)}
    return sorted(_stage_of_clip_dir(d, known) for d in dirs)


def _clips_for(outdir: Path, stage_rel: str, manifest: Manifest | None) -> list[usd_clips.ClipInfo]:
    rels = set(usd_clips.clips_on_disk(outdir, stage_rel))
    if manifest is not None:
        folder = usd_clips.clip_dir_rel(stage_rel)
        rels |= {
            f.path
            for f in manifest.files
            if f.frame is not None
            and str(PurePosixPath(f.path).parent) == folder
            and (outdir / f.path).is_file()
        }
    infos = [i for r in sorted(rels) if (i := usd_clips.read_clip_info(outdir, r))]
    if not infos:
        return []
    scenario_hash = manifest.scenario_hash if manifest else infos[-1].scenario_hash
    version = manifest.shipwake_version if manifest else infos[-1].version
    return [i for i in infos if i.scenario_hash == scenario_hash and i.version == version]


def assemble(outdir: Path, flatten: bool = False) -> AssembleReport:
    """Re-stitch (and optionally flatten) every value-clip stage in ``outdir``."""
    if not outdir.is_dir():
        raise RunError(f"{outdir}: no such folder")
    manifest = read_manifest(outdir)
    report = AssembleReport(outdir, flattened=flatten)
    for stage_rel in find_stages(outdir, manifest):
        clips = _clips_for(outdir, stage_rel, manifest)
        if not clips:
            continue
        first = clips[0]
        settings = StageSettings(
            first.up_axis, first.fps, first.version, first.scenario_hash, first.seed
        )
        written = usd_clips.stitch(outdir, stage_rel, clips, settings)
        frames = sorted(c.frame for c in clips)
        if flatten:
            usd_clips.flatten(outdir, stage_rel, settings, frames)
            report.removed += usd_clips.companion_rels(stage_rel)
            written = [stage_rel]
        report.stages[stage_rel] = frames
        report.written += [describe(outdir, rel, KIND, None) for rel in written]
    if not report.stages:
        raise RunError(f"{outdir}: no per-frame USD layers (outputs.usd.clips) to assemble")
    report.manifest_updated = replace_files(outdir, report.written, report.removed) is not None
    return report
