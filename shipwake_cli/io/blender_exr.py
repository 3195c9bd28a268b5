"""``outputs.exr.layout: blender``: maps Blender reads as they are.

Under ``outputs.exr.blender_dir`` (default ``blender/``), per frame f (four
digits at least, as Blender names its bake files):

* ``ocean/disp_####.exr``, ``ocean/normal_####.exr``, ``ocean/foam_####.exr``:
  the ambient ocean tile in the Ocean modifier's own bake layout, so the
  modifier can use the folder as its cache. One image covers the tile
  [-S/2, S/2)^2 around the ocean object's origin and wraps.
* ``world/disp_####.exr``, ``world/foam_####.exr``: the whole domain, wakes
  included, in the same channel layout, for a Displace modifier on a
  UV-mapped plane (the Ocean cache cannot hold a wake: it wraps one tile);
  ``world/grid.json`` says where their pixels are (docs/scripts/
  blender_world_displace.py builds that plane).

Every file is RGBA half float, scanline, A = 1, compressed as
``outputs.exr.compression`` says (ZIP by default, as Blender bakes). disp: R = dx, G = height,
B = dy (the Ocean modifier's Y-up order; it adds R to x, G to z and B to y
of Blender's Z-up world). normal: R, G, B = n_x, n_z, n_y. foam: R = G = B.

Tile pixel layout, where Blender 3.4's cache reader puts each pixel (measured
with Blender, tests/external/test_blender_ocean.py; docs/outputs.md): column c
holds the point x = -S/2 + (c + 1/2) S/n and EXR scanline r (top = 0) the
point y = -S/2 + (n - 1 - r + 1/2) S/n of the ocean object, the centres of
the tile's cells. The tile fields (:class:`~shipwake_cli.frame.OceanTileFields`,
cell (0, 0) with its corner at the world origin, rows along +y, sampled at
cell centres) are rolled by n/2 both ways and flipped: the pixel order of
Blender's own bake, which samples its cells' corners instead.
"""

from __future__ import annotations

import json
from typing import Any

import numpy as np

from shipwake_cli.frame import Frame, OceanTileFields
from shipwake_cli.io import exr
from shipwake_cli.io.context import RunContext, record
from shipwake_cli.io.half import to_half
from shipwake_cli.io.manifest import WrittenFile

TILE_MAPS = ("disp", "normal", "foam")
WORLD_MAPS = ("disp", "foam")
CHANNELS = ("R", "G", "B", "A")


def _rgba(r: np.ndarray, g: np.ndarray, b: np.ndarray) -> dict[str, np.ndarray]:
    """Half-float RGBA planes, A = 1; planes already half and contiguous are used as they are."""
    one = np.ones(r.shape, np.float16)
    return {"R": to_half(r), "G": to_half(g), "B": to_half(b), "A": one}


def tile_to_blender(field: np.ndarray) -> np.ndarray:
    """A tile array ([i, j] at y = (i + 1/2) d, x = (j + 1/2) d) in Blender's bake pixel
    order: column c at x = -S/2 + (c + 1/2) d, scanline 0 the northern row."""
    n = field.shape[0]
    return np.flipud(np.roll(field, (n // 2, n // 2), axis=(0, 1)))


def _tile_half(field: np.ndarray) -> np.ndarray:
    """``tile_to_blender`` as contiguous half floats (converted first: the same values, less
    memory moved)."""
    return to_half(tile_to_blender(to_half(field)))


def tile_maps(tile: OceanTileFields) -> dict[str, dict[str, np.ndarray]]:
    """disp, normal and foam RGBA channels of the Ocean modifier's cache."""
    t = _tile_half
    normal = tile.normal
    foam = t(tile.foam)
    return {
        "disp": _rgba(t(tile.dx_m), t(tile.height_m), t(tile.dy_m)),
        "normal": _rgba(t(normal[..., 0]), t(normal[..., 2]), t(normal[..., 1])),
        "foam": _rgba(foam, foam, foam),
    }


def world_maps(frame: Frame) -> dict[str, dict[str, np.ndarray]]:
    """disp and foam RGBA channels of the whole domain (row 0 = north = top, as the grid)."""
    s = frame.surface
    foam = to_half(s.foam)
    return {"disp": _rgba(s.dx, s.height, s.dy), "foam": _rgba(foam, foam, foam)}


def blender_frame_name(kind: str, frame: int) -> str:
    """Blender's bake file name: ``disp_0007.exr`` (at least four digits)."""
    return f"{kind}_{frame:04d}.exr"


class BlenderExrWriter:
    """EXR maps in Blender's layouts: the Ocean modifier cache and world displacement maps."""

    kind = "exr"

    def __init__(self, ctx: RunContext) -> None:
        self.ctx = ctx
        self.spec = ctx.scenario.outputs.exr
        self.base = self.spec.blender_dir.strip("/")

    def files_of(self, frame: int) -> dict[tuple[str, str], str]:
        """(part, map) -> relative path, part "ocean" or "world"."""
        out = {("ocean", m): f"{self.base}/ocean/{blender_frame_name(m, frame)}" for m in TILE_MAPS}
        out.update(
            {("world", m): f"{self.base}/world/{blender_frame_name(m, frame)}" for m in WORLD_MAPS}
        )
        return out

    @property
    def grid_json(self) -> str:
        return f"{self.base}/world/grid.json"

    def planned_files(self) -> list[str]:
        return [p for f in self.ctx.frames for p in self.frame_files(f)] + [self.grid_json]

    def frame_files(self, frame: int) -> list[str]:
        return list(self.files_of(frame).values())

    def shared_files(self) -> list[str]:
        return [self.grid_json]

    def frame_is_done(self, frame: int) -> bool:
        for rel in self.frame_files(frame):
            try:
                image = exr.from_bytes((self.ctx.outdir / rel).read_bytes())
            except Exception:
                return False
            ok = (
                image.header.get("shipwake:scenario") == self.ctx.scenario.scenario_hash
                and image.header.get("shipwake:version") == self.ctx.version
                and image.header.get("shipwake:frame") == frame
                and set(image.channels) == set(CHANNELS)
            )
            if not ok:
                return False
        return True

    def needs_all_frames(self) -> bool:
        return False

    def _tile(self, frame: Frame) -> OceanTileFields:
        if frame.ocean_tile is not None:
            return frame.ocean_tile
        ocean = self.ctx.scenario.ocean
        return OceanTileFields.flat(ocean.tile_size, ocean.tile_cells)

    def _headers(self, frame: Frame, tile: OceanTileFields) -> dict[str, dict[str, Any]]:
        scenario_hash = self.ctx.scenario.scenario_hash
        world = exr.frame_header(frame, self.ctx.version, scenario_hash)
        common = {k: world[k] for k in ("shipwake:time", "shipwake:frame")}
        common["shipwake:version"] = self.ctx.version
        common["shipwake:scenario"] = scenario_hash
        ocean = {**common, "shipwake:tile_size": float(tile.tile_size_m)}
        return {"ocean": ocean, "world": world}

    def write_frame(self, frame: Frame) -> list[WrittenFile]:
        tile = self._tile(frame)
        headers = self._headers(frame, tile)
        maps = {"ocean": tile_maps(tile), "world": world_maps(frame)}
        files = self.files_of(frame.frame)
        compression = self.spec.compression
        images = [
            exr.ExrImage(headers[part], maps[part][name], compression) for part, name in files
        ]
        encoded = exr.to_bytes_many(images)
        return [
            record(self.ctx.outdir, rel, data, self.kind, frame.frame)
            for rel, data in zip(files.values(), encoded, strict=True)
        ]

    def finish(self) -> list[WrittenFile]:
        """``world/grid.json``: where the world maps' pixels are, for the bpy setup script."""
        grid = self.ctx.scenario.domain.grid()
        time = self.ctx.scenario.time
        doc = {
            "origin_m": list(grid.origin_m),
            "cell_m": list(grid.cell_m),
            "shape": list(grid.shape),
            "first_frame": time.start_frame,
            "last_frame": time.last_frame,
            "fps": time.fps,
            "tile_size_m": self.ctx.scenario.ocean.tile_size,
            "tile_cells": self.ctx.scenario.ocean.tile_cells,
        }
        data = (json.dumps(doc, indent=2, sort_keys=True) + "\n").encode("utf-8")
        return [record(self.ctx.outdir, self.grid_json, data, self.kind, None)]
