"""The shipwake-layout EXR writer through the round-trip base."""

from __future__ import annotations

import numpy as np
import pytest

from shipwake_cli.io import exr
from tests.io.roundtrip import WriterRoundTrip


class TestExrRoundTrip(WriterRoundTrip):
    kind = "exr"
    outputs = "exr: {path: exr/ocean.####.exr}\nusd: {enabled: false}\n"

    def read_back(self, ctx, frame):
        return exr.from_bytes((ctx.outdir / f"exr/ocean.{frame:04d}.exr").read_bytes())

    def compare(self, original, read, ctx):
        for name, values in original.surface.channels().items():
            np.testing.assert_array_equal(read.channels[name], values)
        assert read.header["shipwake:frame"] == original.frame
        assert read.header["shipwake:origin"] == original.grid.origin_m
        assert read.header["shipwake:scenario"] == ctx.scenario.scenario_hash


def test_encoder_threads_change_no_byte():
    # OpenEXR's thread pool compresses line blocks side by side: the same file (its writer
    # makes the RLE and PIZ files, and is what the library's ZIP encoder is compared with)
    import ctypes

    import OpenEXR

    rng = np.random.default_rng(2)
    image = exr.ExrImage(
        {"shipwake:frame": 1},
        {name: rng.standard_normal((300, 500)).astype(np.float32) for name in ("a", "b", "c")},
    )
    lib = ctypes.CDLL(OpenEXR.__file__)
    setter = next(
        (getattr(lib, f"_ZN7Imf_3_{m}20setGlobalThreadCountEi", None) for m in range(9, 0, -1)
         if getattr(lib, f"_ZN7Imf_3_{m}20setGlobalThreadCountEi", None) is not None), None
    )  # fmt: skip
    if setter is None:
        return  # no pool to set: one thread, nothing to compare
    files = []
    for count in (0, 3):
        setter(ctypes.c_int(count))
        files.append(exr.openexr_bytes(image))
    setter(ctypes.c_int(2))
    assert files[0] == files[1]


@pytest.mark.parametrize("compression", sorted(exr.COMPRESSIONS))
@pytest.mark.parametrize("dtype", [np.float32, np.float16])
def test_every_compression_is_lossless_and_named_in_the_header(compression, dtype):
    rng = np.random.default_rng(5)
    channels = {n: rng.standard_normal((70, 90)).astype(dtype) for n in ("height", "dx")}
    image = exr.ExrImage({"shipwake:frame": 3}, channels, compression)
    read = exr.from_bytes(exr.to_bytes(image))
    assert read.header["compression"] == compression
    for name, values in channels.items():
        assert read.channels[name].dtype == dtype
        np.testing.assert_array_equal(read.channels[name], values)


@pytest.mark.parametrize("layout", ["shipwake", "blender"])
def test_outputs_exr_compression_is_written_and_checked(tmp_path, layout):
    from tests.conftest import run_cli, small_scenario, write_scenario

    data = small_scenario()
    data["time"]["frames"] = 2
    data["outputs"] = {"exr": {"half": True, "compression": "rle", "layout": layout}}
    if layout == "blender":
        data["ocean"]["tile_size"] = 64
    path = write_scenario(tmp_path / "s.yaml", data)
    out = tmp_path / "out"
    assert run_cli("run", path, "-o", out, "-q").returncode == 0
    files = sorted(out.rglob("*.exr"))
    assert files
    assert {exr.from_bytes(p.read_bytes()).header["compression"] for p in files} == {"rle"}
    result = run_cli("check", out)
    assert result.returncode == 0, result.stdout + result.stderr
