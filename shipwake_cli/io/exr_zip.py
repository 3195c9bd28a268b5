"""ZIP and ZIPS scanline EXR files encoded here, block by block on threads: OpenEXR's bytes.

OpenEXR writes a ZIP file (ZIPS: the same, one scan line per block) by packing
each block of 16 scan lines (each line's channels in name order), splitting the
block's bytes into its even and its odd bytes, replacing each byte by its
difference from the one before (plus 128), and deflating that with libdeflate
at the library's default level; where that is no smaller, the packed block is
stored as is. Its C++ writer packs the lines and runs both byte loops one byte
at a time: of the 170 processor-milliseconds a 1024^2 frame of five half
channels takes, 70 are not the deflate.

Here the packing is one numpy concatenation, the pre-filter one compiled pass
(:mod:`shipwake_cli.io.exr_zip_kernels`), and each block's deflate is
OpenEXR's own ``exr_compress_buffer`` (the library's C API, in the Python
module it ships; ctypes releases the GIL while it runs), blocks side by side on
a thread per core. The header is OpenEXR's: its attributes sorted by name,
the defaults its writer adds, then the table of block offsets. So the files
are OpenEXR's bytes (``tests/io/test_exr_zip.py`` compares them for every kind
of image the library writes, odd sizes, incompressible blocks and every
attribute type included).

Only the images the library makes are encoded here (:func:`encodable`): half or
float channels of one shape, names of at most 31 bytes, and header values that
are ints, floats, strings or pairs of floats. Anything else, and any
compression but ZIP and ZIPS, goes through ``OpenEXR.File``.
"""

from __future__ import annotations

import ctypes
import math
import struct
import sys
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import OpenEXR

from shipwake_cli.physics.threads import in_parallel

LINES_PER_BLOCK = {"zip": 16, "zips": 1}
_COMPRESSION_CODE = {"zip": 3, "zips": 2}
_PIXEL_TYPE = {np.dtype(np.float16): 1, np.dtype(np.float32): 2}
_MAGIC_AND_VERSION = struct.pack("<ii", 20000630, 2)  # single-part scanline, short names
_MAX_NAME_BYTES = 31
_FLOAT32_MAX = float(np.finfo(np.float32).max)
_STANDARD = frozenset(
    {"channels", "compression", "dataWindow", "displayWindow", "lineOrder", "pixelAspectRatio",
     "screenWindowCenter", "screenWindowWidth", "type", "tiles", "chunkCount", "name",
     "version", "view", "multiView"}
)  # fmt: skip
"""Attributes this module writes itself, or that a scanline image of one part must not carry."""

Header = Mapping[str, Any]
Channels = Mapping[str, np.ndarray]
Image = tuple[Header, Channels, str]
"""An image to encode: header attributes, named (ny, nx) channels, compression name."""
Block = np.ndarray
"""A block's stored bytes: (n,) uint8."""

_JOB_BYTES = 128 * 1024
"""Bytes of blocks a thread deflates at a time: a ZIP block of 16 lines of 1024 pixels of
five halves is 160 KiB; ZIPS' one-line blocks go a dozen to a job."""

_THREAD_PREFIX = "shipwake-exr"
"""The blocks' own pool, apart from the compiled passes', so a frame's passes do not wait
behind the writer's blocks."""
_DEFLATE: Any = None  # the ctypes function, False where the library has none


def _deflate_function() -> Any:
    """OpenEXR's ``exr_compress_buffer`` through ctypes, or None where it cannot be found."""
    global _DEFLATE
    if _DEFLATE is None:
        _DEFLATE = False
        try:
            fn = ctypes.CDLL(OpenEXR.__file__).exr_compress_buffer
        except (OSError, AttributeError, TypeError):
            return None
        size_t = ctypes.c_size_t
        fn.argtypes = [ctypes.c_void_p, ctypes.c_int, ctypes.c_void_p, size_t,
                       ctypes.c_void_p, size_t, ctypes.POINTER(size_t)]  # fmt: skip
        fn.restype = ctypes.c_int
        _DEFLATE = fn
    return _DEFLATE or None


def _attribute_value(value: Any) -> tuple[str, bytes] | None:
    """(EXR type name, value bytes) as OpenEXR's Python binding writes ``value``, or None."""
    if isinstance(value, bool):
        return None
    if isinstance(value, int):
        return ("int", struct.pack("<i", value)) if -(2**31) <= value < 2**31 else None
    if isinstance(value, float):
        return ("float", struct.pack("<f", value)) if _fits_float32(value) else None
    if isinstance(value, str):
        return "string", value.encode("utf-8")
    pair = isinstance(value, tuple) and len(value) == 2 and all(type(v) is float for v in value)
    if pair and all(_fits_float32(v) for v in value):
        return "v2f", struct.pack("<2f", *value)
    return None


def _fits_float32(value: float) -> bool:
    return math.isfinite(value) and abs(value) <= _FLOAT32_MAX


def encodable(header: Header, channels: Channels, compression: str) -> bool:
    """Whether :func:`encode_many` writes this image (else ``OpenEXR.File`` does)."""
    if compression not in LINES_PER_BLOCK or not channels or sys.byteorder != "little":
        return False
    if _deflate_function() is None:
        return False
    shapes = {a.shape for a in channels.values()}
    if len(shapes) != 1 or len(next(iter(shapes))) != 2 or 0 in next(iter(shapes)):
        return False
    if any(a.dtype not in _PIXEL_TYPE for a in channels.values()):
        return False
    names = [*channels, *header]
    if any(not 0 < len(n.encode("utf-8")) <= _MAX_NAME_BYTES or "\0" in n for n in names):
        return False
    return all(k not in _STANDARD and _attribute_value(v) is not None for k, v in header.items())


def _header_bytes(header: Header, channels: Channels, compression: str) -> bytes:
    """The magic number, version and attributes of the file, as OpenEXR writes them."""
    ny, nx = next(iter(channels.values())).shape
    # each channel: its name, pixel type, linear flag, 3 reserved bytes, x and y sampling
    chlist = [
        n.encode("utf-8") + b"\0" + struct.pack("<iB3xii", _PIXEL_TYPE[channels[n].dtype], 0, 1, 1)
        for n in sorted(channels)
    ]
    window = struct.pack("<4i", 0, 0, nx - 1, ny - 1)
    attributes = {
        "channels": ("chlist", b"".join(chlist) + b"\0"),
        "compression": ("compression", bytes([_COMPRESSION_CODE[compression]])),
        "dataWindow": ("box2i", window),
        "displayWindow": ("box2i", window),
        "lineOrder": ("lineOrder", b"\0"),  # increasing y
        "pixelAspectRatio": ("float", struct.pack("<f", 1.0)),
        "screenWindowCenter": ("v2f", struct.pack("<2f", 0.0, 0.0)),
        "screenWindowWidth": ("float", struct.pack("<f", 1.0)),
        "type": ("string", b"scanlineimage"),
    }
    for key, value in header.items():
        attributes[key] = _attribute_value(value)  # type: ignore[assignment]
    parts = [_MAGIC_AND_VERSION]
    for key in sorted(attributes, key=lambda k: k.encode("utf-8")):
        type_name, data = attributes[key]
        name = key.encode("utf-8") + b"\0" + type_name.encode() + b"\0"
        parts.append(name + struct.pack("<i", len(data)) + data)
    parts.append(b"\0")
    return b"".join(parts)


def encode_many(images: Sequence[Image]) -> list[bytes]:
    """The files of images that :func:`encodable` accepts, every block of every image
    deflated side by side on the pool's threads."""
    jobs: list[tuple[np.ndarray, np.ndarray, list[tuple[int, int]]]] = []
    files = []
    for header, channels, compression in images:
        raw, block_bytes = _packed(channels, LINES_PER_BLOCK[compression])
        filtered = np.empty_like(raw)
        _prefilter(raw, block_bytes, filtered)
        spans = [(a, min(a + block_bytes, raw.size)) for a in range(0, raw.size, block_bytes)]
        per_job = max(1, _JOB_BYTES // block_bytes)  # ZIPS' one-line blocks a few to a job
        jobs += [(raw, filtered, spans[i : i + per_job]) for i in range(0, len(spans), per_job)]
        head = _header_bytes(header, channels, compression)
        files.append((head, LINES_PER_BLOCK[compression], len(spans)))
    deflated = in_parallel(_deflate_blocks, jobs, _THREAD_PREFIX, most_threads=None)
    blocks = iter([block for done in deflated for block in done])
    return [_file(head, lines, [next(blocks) for _ in range(n)]) for head, lines, n in files]


def _packed(channels: Channels, lines: int) -> tuple[np.ndarray, int]:
    """The image's scan lines one after another, each its channels' pixels in name order,
    as (n,) uint8; and the bytes of a block of ``lines`` lines (even: 2- or 4-byte pixels)."""
    ny = next(iter(channels.values())).shape[0]
    rows = [np.ascontiguousarray(channels[n]).view(np.uint8) for n in sorted(channels)]
    raw = np.concatenate([r.reshape(ny, -1) for r in rows], axis=1).reshape(-1)
    return raw, (raw.size // ny) * lines


def _prefilter(raw: np.ndarray, block_bytes: int, out: np.ndarray) -> None:
    from shipwake_cli.io.exr_zip_kernels import zip_prefilter  # numba starts on first use

    zip_prefilter(raw.view(np.uint16), block_bytes // 2, out)


def _deflate_blocks(job: tuple[np.ndarray, np.ndarray, list[tuple[int, int]]]) -> list[Block]:
    """Blocks' stored bytes: each block's pre-filtered bytes deflated, or the packed block
    where that is no smaller (as OpenEXR stores it). Views, copied once, into the file."""
    raw, filtered, spans = job
    size = ctypes.c_size_t(0)
    deflate = _deflate_function()
    stored: list[Block] = []
    for a, b in spans:
        n = b - a
        capacity = n + n // 64 + 4096  # libdeflate's zlib bound: n + 5 n / 16384 + 11
        out = np.empty(capacity, np.uint8)
        code = deflate(None, -1, filtered.ctypes.data + a, n, out.ctypes.data, capacity,
                       ctypes.byref(size))  # fmt: skip
        if code != 0:
            raise RuntimeError(f"OpenEXR could not deflate a block of {n} bytes (error {code})")
        stored.append(raw[a:b] if size.value >= n else out[: size.value])
    return stored


def _file(header: bytes, lines: int, blocks: list[Block]) -> bytes:
    """Header, the table of block offsets, then each block after its first line and size."""
    position = len(header) + 8 * len(blocks)
    offsets = []
    framed: list[bytes | Block] = []
    for i, data in enumerate(blocks):
        offsets.append(position)
        position += 8 + data.size
        framed += [struct.pack("<ii", i * lines, data.size), data]
    return b"".join([header, struct.pack(f"<{len(offsets)}Q", *offsets), *framed])
