"""The library's own ZIP encoder gives OpenEXR's bytes, file for file."""

from __future__ import annotations

import numpy as np
import pytest

from shipwake_cli.io import exr, exr_zip
from shipwake_cli.io.exr_zip_kernels import zip_prefilter

pytestmark = pytest.mark.skipif(
    not exr_zip.encodable({}, {"a": np.zeros((1, 1), np.float16)}, "zip"),
    reason="this OpenEXR has no exr_compress_buffer: every file goes through OpenEXR.File",
)

HEADER = {
    "shipwake:origin": (-99.90234375, 99.90234375),
    "shipwake:cell": (0.1953125, -0.1953125),
    "shipwake:time": 0.4583333333333333,
    "shipwake:frame": 12,
    "shipwake:version": "0.1.0",
    "shipwake:scenario": "2ca6e12ed534ef8ebd9972633d867cbedac1b8e855dd72e017816bf189c03369",
}


def _openexr(header, channels, compression):
    return exr.openexr_bytes(exr.ExrImage(header, channels, compression))


def _assert_same_as_openexr(header, channels, compression="zip"):
    assert exr_zip.encodable(header, channels, compression)
    ours = exr_zip.encode_many([(header, channels, compression)])[0]
    assert ours == _openexr(header, channels, compression)


def _sea(shape, dtype, seed):
    """Smooth fields with noise on top, as a frame's channels are (they compress a little)."""
    rng = np.random.default_rng(seed)
    y, x = np.indices(shape)
    smooth = np.sin(x / 7.0) * np.cos(y / 11.0) + 0.01 * rng.standard_normal(shape)
    return smooth.astype(dtype)


def _reference_prefilter(raw: np.ndarray, block_bytes: int) -> np.ndarray:
    """OpenEXR's ``internal_zip_deconstruct_bytes``, byte after byte, per block."""
    out = np.empty_like(raw)
    for a in range(0, raw.size, block_bytes):
        block = raw[a : a + block_bytes]
        split = np.concatenate([block[0::2], block[1::2]]).astype(np.int64)
        filtered = split.copy()
        filtered[1:] = (split[1:] - split[:-1] + 384) % 256
        out[a : a + block.size] = filtered
    return out


@pytest.mark.parametrize("block_bytes", [2, 6, 1000, 16 * 5 * 2 * 37])
def test_the_prefilter_is_openexrs_byte_loop(block_bytes):
    rng = np.random.default_rng(block_bytes)
    raw = rng.integers(0, 256, 16 * 5 * 2 * 37 * 3 + 2 * 7, dtype=np.uint8)  # a short last block
    out = np.empty_like(raw)
    zip_prefilter(raw.view(np.uint16), block_bytes // 2, out)
    np.testing.assert_array_equal(out, _reference_prefilter(raw, block_bytes))


@pytest.mark.parametrize("compression", ["zip", "zips"])
@pytest.mark.parametrize("dtype", [np.float16, np.float32])
def test_a_frames_channels_are_openexrs_bytes(compression, dtype):
    names = ("height", "wake", "dx", "dy", "foam")
    channels = {n: _sea((96, 130), dtype, i) for i, n in enumerate(names)}
    _assert_same_as_openexr(HEADER, channels, compression)


@pytest.mark.parametrize("shape", [(1, 1), (1, 7), (15, 3), (16, 16), (17, 5), (33, 1025)])
def test_any_size_is_openexrs_bytes(shape):
    # a last block of fewer than 16 lines, single lines, odd widths
    channels = {"R": _sea(shape, np.float16, 1), "G": _sea(shape, np.float32, 2)}
    _assert_same_as_openexr({"shipwake:frame": 1}, channels)


def test_incompressible_and_constant_blocks_are_openexrs_bytes():
    # random bits do not deflate smaller: OpenEXR stores those blocks packed, as is
    rng = np.random.default_rng(3)
    noise = rng.integers(0, 2**16, (40, 64), dtype=np.uint16).view(np.float16)
    noise[noise != noise] = 0  # NaN bit patterns kept out of the comparison's way
    flat = np.zeros((40, 64), np.float16)
    flat[32:] = rng.standard_normal((8, 64))
    channels = {"noise": noise, "flat": flat}
    _assert_same_as_openexr({}, channels)
    _assert_same_as_openexr({}, {"noise": noise})


def test_every_attribute_type_and_order_is_openexrs():
    header = {
        "zeta": 1,
        "Alpha": -(2**31),
        "b:int": 2**31 - 1,
        "c:float": -0.0,
        "d:tiny": 1e-45,
        "e:rounded": 0.1,
        "f:string": "ünïcode ∂",
        "g:empty": "",
        "h:pair": (-1.5, 3.0e38),
        "shipwake:tile_size": 200.0,
    }
    _assert_same_as_openexr(header, {"a": _sea((20, 20), np.float16, 4)})


@pytest.mark.parametrize(
    "header, channels, compression",
    [
        ({}, {"a": np.zeros((4, 4), np.float16)}, "rle"),
        ({}, {"a": np.zeros((4, 4), np.float16)}, "piz"),
        ({}, {"a": np.zeros((4, 4), np.float64)}, "zip"),
        ({}, {"a": np.zeros((4, 4), np.float16), "b": np.zeros((4, 5), np.float16)}, "zip"),
        ({"flag": True}, {"a": np.zeros((4, 4), np.float16)}, "zip"),
        ({"big": 2**31}, {"a": np.zeros((4, 4), np.float16)}, "zip"),
        ({"huge": 1e39}, {"a": np.zeros((4, 4), np.float16)}, "zip"),
        ({"pair": (1, 2)}, {"a": np.zeros((4, 4), np.float16)}, "zip"),
        ({"x" * 32: 1}, {"a": np.zeros((4, 4), np.float16)}, "zip"),
        ({"dataWindow": 1}, {"a": np.zeros((4, 4), np.float16)}, "zip"),
        ({}, {}, "zip"),
    ],
)
def test_what_it_does_not_write_is_left_to_openexr(header, channels, compression):
    assert not exr_zip.encodable(header, channels, compression)


def test_to_bytes_many_mixes_both_writers_in_order():
    images = [
        exr.ExrImage({"shipwake:frame": i}, {"a": _sea((20, 30), np.float16, i)}, compression)
        for i, compression in enumerate(["zip", "rle", "zips", "piz", "zip"])
    ]
    assert exr.to_bytes_many(images) == [exr.openexr_bytes(image) for image in images]


def test_a_read_images_compression_name_is_replaced_by_its_own():
    image = exr.ExrImage({**HEADER, "compression": "rle"}, {"a": _sea((20, 30), np.float16, 5)})
    assert exr.to_bytes(image) == exr.openexr_bytes(image)
    assert exr.from_bytes(exr.to_bytes(image)).header["compression"] == "zip"
