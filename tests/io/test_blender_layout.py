"""The blender EXR layout through the round-trip base.

The expected pixel layout is where Blender 3.4's cache reader puts each pixel,
measured with Blender (docs/outputs.md, "How the Blender layout was verified"):
tile column c holds the ocean object's point x = -S/2 + (c + 1/2) S/n, EXR
scanline r (top = 0) the point y = -S/2 + (n - 1 - r + 1/2) S/n; disp R = dx,
G = height, B = dy. Here that is checked against the tile fields evaluated by
formula at those points, not by re-applying the writer's own roll and flip.
"""

from __future__ import annotations

import numpy as np

from shipwake_cli.frame import OceanTileFields
from shipwake_cli.io import exr
from shipwake_cli.io.blender_exr import tile_maps
from tests.io.roundtrip import WriterRoundTrip, synthetic_tile

HALF = dict(rtol=1e-3, atol=2e-3)


def tile_formula(frame: int, x: np.ndarray, y: np.ndarray, size_m: float = 40.0):
    """The synthetic tile of tests.io.roundtrip, at any (periodic) point."""
    k = 2 * np.pi / size_m
    h = np.sin(k * x + 0.1 * frame) + 0.5 * np.cos(2 * k * y)
    return h, 0.3 * np.cos(k * x), 0.2 * np.sin(k * y)


class TestBlenderLayout(WriterRoundTrip):
    kind = "exr"
    outputs = "exr: {layout: blender, blender_dir: bl}\nusd: {enabled: false}\n"

    def read_back(self, ctx, frame):
        out = {}
        for part, names in (("ocean", ("disp", "normal", "foam")), ("world", ("disp", "foam"))):
            for name in names:
                path = ctx.outdir / "bl" / part / f"{name}_{frame:04d}.exr"
                out[part, name] = exr.from_bytes(path.read_bytes())
        return out

    def compare(self, original, read, ctx):
        n, size = 16, 40.0
        d = size / n
        cols = -size / 2 + (np.arange(n) + 0.5) * d
        rows = -size / 2 + (n - 1 - np.arange(n) + 0.5) * d
        x, y = np.meshgrid(cols, rows)
        h, dx, dy = tile_formula(original.frame, x, y)
        disp = read["ocean", "disp"].channels
        for channel, want in (("R", dx), ("G", h), ("B", dy)):
            np.testing.assert_allclose(disp[channel].astype(float), want, **HALF)
        assert all(img.channels["A"].min() == 1 for img in read.values())
        assert all(ch.dtype == np.float16 for img in read.values() for ch in img.channels.values())
        assert all(img.header["compression"] == "zip" for img in read.values())
        world = read["world", "disp"].channels
        s = original.surface
        for channel, want in (("R", s.dx), ("G", s.height), ("B", s.dy)):
            np.testing.assert_allclose(world[channel].astype(float), want, **HALF)
        np.testing.assert_allclose(
            read["world", "foam"].channels["G"].astype(float), s.foam, **HALF
        )
        assert read["ocean", "disp"].header["shipwake:tile_size"] == size
        assert read["world", "disp"].header["shipwake:origin"] == original.grid.origin_m


def test_normal_channels_are_x_up_y():
    tile = synthetic_tile(0)
    maps = tile_maps(tile)
    # pixel of the tile's first cell (centre (d/2, d/2)): column n/2, scanline n - 1 - n/2
    n = tile.n
    r, c = n - 1 - n // 2, n // 2
    nx, ny, nz = tile.normal[0, 0]
    got = [float(maps["normal"][ch][r, c]) for ch in "RGB"]
    np.testing.assert_allclose(got, [nx, nz, ny], atol=1e-3)


def test_flat_tile_when_the_frame_has_none():
    flat = OceanTileFields.flat(100.0, 8)
    maps = tile_maps(flat)
    assert maps["disp"]["G"].shape == (8, 8) and not maps["disp"]["G"].any()
    assert (maps["normal"]["G"] == 1).all()
