"""Value clips: one USD layer per frame, stitched into one stage (``outputs.usd.clips``).

Files, for ``outputs.usd.path: scene.usdc``::

    scene.clips/scene.0001.usdc   one layer per frame (its own start/end time code)
    scene.topology.usdc           what does not change (UsdUtils.StitchClips)
    scene.manifest.usdc           the clips' attribute manifest
    scene.usdc                    the stage: sublayer topology + clip metadata on /World

Every file is written under a temp name and renamed into place, so a killed
run leaves either the old file or the new one. Stitching takes the output
folder's lock, so processes that write different frames into one folder each
stitch every finished clip they find; ``shipwake assemble`` does the same
afterwards and ``--flatten`` bakes the clips into plain time samples.
"""

from __future__ import annotations

import os
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Any

from pxr import Gf, Sdf, Usd, UsdUtils, Vt

from shipwake_cli.errors import RunError
from shipwake_cli.io.atomic import temp_path_for, track, tracked_temps
from shipwake_cli.io.manifest import locked
from shipwake_cli.io.usd_stage import WORLD, StageSettings, stamp

CLIP_DIR_SUFFIX = ".clips"
CLIP_SUFFIX = ".usdc"


def clip_rel(stage_rel: str, frame: int) -> str:
    """``scene.usdc`` at frame 7 -> ``scene.clips/scene.0007.usdc``."""
    p = PurePosixPath(stage_rel)
    return str(p.with_name(p.stem + CLIP_DIR_SUFFIX) / f"{p.stem}.{frame:04d}{CLIP_SUFFIX}")


def clip_dir_rel(stage_rel: str) -> str:
    p = PurePosixPath(stage_rel)
    return str(p.with_name(p.stem + CLIP_DIR_SUFFIX))


def topology_rel(stage_rel: str) -> str:
    return UsdUtils.GenerateClipTopologyName(stage_rel)


def manifest_rel(stage_rel: str) -> str:
    return UsdUtils.GenerateClipManifestName(stage_rel)


def companion_rels(stage_rel: str) -> list[str]:
    """The files a stitched stage needs beside it."""
    return [topology_rel(stage_rel), manifest_rel(stage_rel)]


@dataclass(frozen=True)
class ClipInfo:
    """What a per-frame layer says about itself (its customLayerData)."""

    rel: str
    frame: int
    scenario_hash: str
    version: str
    seed: int
    up_axis: str
    fps: float


def read_clip_info(outdir: Path, rel: str) -> ClipInfo | None:
    """The clip's stamp, or None when the file is missing, damaged or not a shipwake clip."""
    try:
        layer = Sdf.Layer.OpenAsAnonymous(str(outdir / rel), True)
    except Exception:
        return None
    if layer is None:
        return None
    data = dict(layer.customLayerData).get("shipwake")
    if not data or data.get("role") != "clip":
        return None
    try:
        frame = int(str(data["frames"]))
    except (KeyError, ValueError):
        return None
    return ClipInfo(
        rel,
        frame,
        str(data.get("scenario_hash", "")),
        str(data.get("version", "")),
        int(data.get("seed", 0)),
        str(data.get("up_axis", "Y")),
        float(layer.timeCodesPerSecond),
    )


_CLIP_NAME = re.compile(r"^(?P<stem>.+)\.(?P<frame>-?\d+)\.usdc$")


def clips_on_disk(outdir: Path, stage_rel: str) -> list[str]:
    """Relative paths of the per-frame layers in the stage's clip folder, by frame."""
    folder = outdir / clip_dir_rel(stage_rel)
    stem = PurePosixPath(stage_rel).stem
    found = []
    for path in folder.glob(f"{stem}.*{CLIP_SUFFIX}") if folder.is_dir() else ():
        match = _CLIP_NAME.match(path.name)
        if match and match.group("stem") == stem:
            found.append((int(match.group("frame")), f"{clip_dir_rel(stage_rel)}/{path.name}"))
    return [rel for _, rel in sorted(found)]


def matching_clips(
    outdir: Path, rels: Sequence[str], scenario_hash: str, version: str
) -> list[ClipInfo]:
    """The clips among ``rels`` that belong to this scenario and shipwake version."""
    infos = [read_clip_info(outdir, rel) for rel in rels]
    return [i for i in infos if i and i.scenario_hash == scenario_hash and i.version == version]


def _set_companions(layer: Sdf.Layer, stage_rel: str, clips: Sequence[ClipInfo]) -> None:
    """Point the stitched layer at the final (not the temp) topology and manifest names,
    and list every clip (in frame order) in its clip metadata."""
    topo = "./" + PurePosixPath(topology_rel(stage_rel)).name
    manifest = "./" + PurePosixPath(manifest_rel(stage_rel)).name
    layer.subLayerPaths.clear()
    layer.subLayerPaths.append(topo)
    spec = layer.GetPrimAtPath(WORLD)
    info = dict(spec.GetInfo("clips"))
    default = dict(info["default"])
    default["manifestAssetPath"] = Sdf.AssetPath(manifest)
    folder = PurePosixPath(stage_rel).parent
    default["assetPaths"] = Sdf.AssetPathArray(
        [Sdf.AssetPath(f"./{PurePosixPath(c.rel).relative_to(folder)}") for c in clips]
    )
    default["active"] = Vt.Vec2dArray([Gf.Vec2d(c.frame, i) for i, c in enumerate(clips)])
    default["times"] = Vt.Vec2dArray([Gf.Vec2d(c.frame, c.frame) for c in clips])
    info["default"] = default
    spec.SetInfo("clips", info)


def stitch(
    outdir: Path, stage_rel: str, clips: Sequence[ClipInfo], settings: StageSettings
) -> list[str]:
    """Stitch ``clips`` into the value-clip stage at ``stage_rel``; return the files written."""
    if not clips:
        raise RunError(f"{stage_rel}: no finished per-frame USD layers to stitch")
    ordered = sorted(clips, key=lambda c: c.frame)
    frames = [c.frame for c in ordered]
    final = outdir / stage_rel
    finals = [outdir / r for r in (topology_rel(stage_rel), manifest_rel(stage_rel))]
    tmp = temp_path_for(final.with_suffix(CLIP_SUFFIX))
    temps = [Path(UsdUtils.GenerateClipTopologyName(str(tmp)))]
    temps.append(Path(UsdUtils.GenerateClipManifestName(str(tmp))))
    fresh = temp_path_for(final.with_suffix(CLIP_SUFFIX))
    with locked(outdir), tracked_temps([track(tmp), track(fresh), *(track(t) for t in temps)]):
        result = Sdf.Layer.New(Sdf.FileFormat.FindByExtension("usdc"), str(tmp))
        # Every clip holds the same prims and attributes, so StitchClips reads the
        # first alone for the topology and manifest (reading all N held N clips
        # in memory at once) and the clip list is written here.
        first = str(outdir / ordered[0].rel)
        if not UsdUtils.StitchClips(result, [first], WORLD, frames[0], frames[0]):
            raise RunError(f"{stage_rel}: UsdUtils.StitchClips failed")
        stage = Usd.Stage.Open(result, load=Usd.Stage.LoadNone)
        stamp(stage, settings, frames, "stage")
        del stage
        _set_companions(result, stage_rel, ordered)
        # Rewrite all three through canonical copies: saving the crate StitchClips
        # wrote keeps its token table (temp names included), and the order in
        # which crate layers list their specs and fields depends on the process's
        # history, so the same stitch would not give the same bytes everywhere.
        canonical_copy(result).Export(str(fresh))
        for src, dst in zip(temps, finals, strict=True):
            layer = canonical_copy(Sdf.Layer.OpenAsAnonymous(str(src)))
            if layer.HasStartTimeCode():  # the topology spans the frames, as StitchClips's would
                layer.startTimeCode, layer.endTimeCode = frames[0], frames[-1]
            layer.Export(str(src))
            os.replace(src, dst)
        _export_as(fresh, final)
    return [stage_rel, *companion_rels(stage_rel)]


def canonical_copy(source: Sdf.Layer) -> Sdf.Layer:
    """An in-memory copy of ``source`` built in a fixed order, whatever the source's.

    Specs are created in namespace order (properties, then child prims) and
    each spec's fields in sorted order, into a text-format (SdfData) layer,
    so exporting the copy gives the same bytes in any process.
    """
    copy = Sdf.Layer.CreateAnonymous(".usda")
    _copy_info(source.pseudoRoot, copy.pseudoRoot, {"subLayers", "subLayerOffsets"})
    for i, path in enumerate(source.subLayerPaths):
        copy.subLayerPaths.append(path)
        copy.subLayerOffsets[i] = source.subLayerOffsets[i]
    for prim in source.rootPrims:
        _copy_prim(prim, copy.pseudoRoot)
    return copy


def _copy_info(src: Sdf.Spec, dst: Sdf.Spec, skip: set[str]) -> None:
    for key in sorted(src.ListInfoKeys()):
        if key not in skip:
            dst.SetInfo(key, src.GetInfo(key))


def _copy_list(src: Any, dst: Any) -> None:
    if src.isExplicit:
        dst.explicitItems = list(src.explicitItems)
        return
    for name in ("deletedItems", "prependedItems", "appendedItems", "orderedItems", "addedItems"):
        items = list(getattr(src, name))
        if items:
            setattr(dst, name, items)


def _copy_prim(src: Sdf.PrimSpec, parent: Sdf.Spec) -> None:
    prim = Sdf.PrimSpec(parent, src.name, src.specifier, src.typeName)
    _copy_info(src, prim, {"specifier", "typeName"})
    for prop in src.properties:
        if isinstance(prop, Sdf.AttributeSpec):
            attr = Sdf.AttributeSpec(prim, prop.name, prop.typeName, prop.variability, prop.custom)
            _copy_info(prop, attr, {"typeName", "variability", "custom", "connectionPaths"})
            _copy_list(prop.connectionPathList, attr.connectionPathList)
        else:
            rel = Sdf.RelationshipSpec(prim, prop.name, prop.custom, prop.variability)
            _copy_info(prop, rel, {"custom", "variability", "targetPaths"})
            _copy_list(prop.targetPathList, rel.targetPathList)
    for child in src.nameChildren:
        _copy_prim(child, prim)


def _export_as(tmp: Path, final: Path) -> None:
    """Move the crate temp into place (re-exported when the stage's name is .usda/.usd)."""
    if final.suffix.lower() == CLIP_SUFFIX:
        os.replace(tmp, final)
        return
    layer = Sdf.Layer.OpenAsAnonymous(str(tmp))
    staged = temp_path_for(final)
    with tracked_temps([track(staged)]):
        layer.Export(str(staged))
        os.replace(staged, final)


def flatten(outdir: Path, stage_rel: str, settings: StageSettings, frames: list[int]) -> None:
    """Replace the value-clip stage by one with the clips baked into time samples."""
    final = outdir / stage_rel
    stage = open_fresh(final)
    tmp = temp_path_for(final)
    with tracked_temps([track(tmp)]):
        flat = stage.Flatten()
        flat_stage = Usd.Stage.Open(flat)
        stamp(flat_stage, settings, frames, "stage")
        flat.Export(str(tmp))
        os.replace(tmp, final)
    for rel in companion_rels(stage_rel):
        (outdir / rel).unlink(missing_ok=True)


def open_fresh(path: Path) -> Usd.Stage:
    """Open a stage, re-reading any of its layers this process still holds from an earlier open."""
    folder = str(path.resolve().parent)
    for layer in Sdf.Layer.GetLoadedLayers():
        real = layer.realPath
        if real and real.startswith(folder) and not layer.anonymous:
            try:
                layer.Reload(True)
            except Exception:  # its file is gone or damaged: opening will say so
                continue
    return Usd.Stage.Open(str(path))
