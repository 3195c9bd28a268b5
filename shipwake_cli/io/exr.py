"""EXR height maps: one scanline file per frame, float32 or half, compressed as asked.

Channels (all on the world grid, row 0 = north):

=======  ======  =====================================================
height   m       ocean plus ship waves, positive up
wake     m       the ship waves alone
dx, dy   m       horizontal displacement of the vertex at the pixel centre
foam     0..1    foam coverage
=======  ======  =====================================================

Header attributes: ``shipwake:origin`` (v2f, world x, y of the centre of
pixel (0, 0)), ``shipwake:cell`` (v2f, world step per column and per row; the
row step is negative because rows run along -y), ``shipwake:time`` (float,
seconds), ``shipwake:frame`` (int), ``shipwake:version`` (string),
``shipwake:scenario`` (the scenario hash, string).

:func:`encode_frame` and :func:`to_bytes` never touch the file system; the
writer puts the bytes in place atomically (temp file, then rename). ZIP and
ZIPS files are encoded by :mod:`shipwake_cli.io.exr_zip` (OpenEXR's bytes, its
deflate, the rest of the work compiled and on threads), other compressions by
OpenEXR's own writer.
"""

from __future__ import annotations

import ctypes
import io
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import OpenEXR

from shipwake_cli.frame import SURFACE_CHANNELS, Frame
from shipwake_cli.io import exr_zip
from shipwake_cli.io.half import to_half
from shipwake_cli.physics.threads import in_parallel, usable_cores

HEADER_KEYS = (
    "shipwake:origin",
    "shipwake:cell",
    "shipwake:time",
    "shipwake:frame",
    "shipwake:version",
    "shipwake:scenario",
)


COMPRESSIONS = {
    "zip": OpenEXR.ZIP_COMPRESSION,
    "zips": OpenEXR.ZIPS_COMPRESSION,
    "rle": OpenEXR.RLE_COMPRESSION,
    "piz": OpenEXR.PIZ_COMPRESSION,
    "none": OpenEXR.NO_COMPRESSION,
}
"""``outputs.exr.compression``: the codecs every OpenEXR since 2.0 reads (Blender 3.4 and
Debian 12's tools among them; not ZSTD or HTJ2K, which older readers refuse)."""


def compression_name(value: Any) -> str | None:
    """The ``outputs.exr.compression`` name of a header's compression, or None if another."""
    for name, code in COMPRESSIONS.items():
        if value == code or str(value) == str(code):
            return name
    return None


@dataclass(frozen=True, eq=False)
class ExrImage:
    """What goes into one EXR file: header attributes, named (ny, nx) channels, and the
    compression (a :data:`COMPRESSIONS` name)."""

    header: dict[str, Any]
    channels: dict[str, np.ndarray]
    compression: str = "zip"


def frame_header(frame: Frame, version: str, scenario_hash: str) -> dict[str, Any]:
    """The shipwake header attributes of a frame (EXR types: v2f, float, int, string)."""
    return {
        "shipwake:origin": tuple(float(v) for v in frame.grid.origin_m),
        "shipwake:cell": tuple(float(v) for v in frame.grid.cell_m),
        "shipwake:time": float(frame.time_s),
        "shipwake:frame": int(frame.frame),
        "shipwake:version": str(version),
        "shipwake:scenario": str(scenario_hash),
    }


def encode_frame(
    frame: Frame, version: str, scenario_hash: str, half: bool, compression: str = "zip"
) -> ExrImage:
    """The EXR image of a frame's surface fields."""
    convert = to_half if half else (lambda a: np.ascontiguousarray(a, dtype=np.float32))
    channels = {name: convert(arr) for name, arr in frame.surface.channels().items()}
    return ExrImage(frame_header(frame, version, scenario_hash), channels, compression)


def to_bytes(image: ExrImage) -> bytes:
    """The EXR file of ``image`` (scanline, its compression) as bytes."""
    return to_bytes_many([image])[0]


def to_bytes_many(images: Sequence[ExrImage]) -> list[bytes]:
    """Several EXR files' bytes, compressed side by side on the machine's cores.

    ZIP and ZIPS files are encoded by :mod:`shipwake_cli.io.exr_zip` (every block of
    every file on its threads; OpenEXR's bytes), the rest by OpenEXR's writer, whose
    encoder releases the GIL, on threads.
    """
    asked = [(_header(image), image.channels, image.compression) for image in images]
    zipped = [z if exr_zip.encodable(*z) else None for z in asked]
    encoded = iter(exr_zip.encode_many([z for z in zipped if z is not None]))
    others = [image for image, z in zip(images, zipped, strict=True) if z is None]
    written = iter(in_parallel(openexr_bytes, others, "shipwake-openexr", most_threads=None))
    return [next(encoded) if z is not None else next(written) for z in zipped]


def _header(image: ExrImage) -> dict[str, Any]:
    """The image's own attributes (a read image's "compression" name left out)."""
    return {k: v for k, v in image.header.items() if k != "compression"}


_POOL_SET = False


def _encoder_threads() -> None:
    """Let OpenEXR compress a file's line blocks on its thread pool, one thread per core.

    The bytes do not depend on it (the blocks are compressed independently and
    written in order; ``tests/io/test_exr_roundtrip.py`` checks it). The Python
    binding's ``set_global_thread_count`` does not reach the pool its writer uses,
    so the library's own ``Imf::setGlobalThreadCount`` is called; where that symbol
    cannot be found, files are compressed on one thread as before.
    """
    global _POOL_SET
    if _POOL_SET:
        return
    _POOL_SET = True
    try:
        lib = ctypes.CDLL(OpenEXR.__file__)
    except (OSError, AttributeError, TypeError):
        return
    cores = usable_cores()
    for minor in range(9, 0, -1):  # Imf_3_<minor>: the library's versioned namespace
        setter = getattr(lib, f"_ZN7Imf_3_{minor}20setGlobalThreadCountEi", None)
        if setter is not None:
            setter(ctypes.c_int(cores))
            return


def openexr_bytes(image: ExrImage) -> bytes:
    """The EXR file of ``image`` as OpenEXR's own writer makes it (any compression)."""
    _encoder_threads()
    header = {
        **_header(image),
        "compression": COMPRESSIONS[image.compression],
        "type": OpenEXR.scanlineimage,
    }
    stream = io.BytesIO()
    # a copy: OpenEXR.File replaces the arrays of the dict it is given with Channel objects
    OpenEXR.File(header, dict(image.channels)).write(stream)
    return stream.getvalue()


def from_bytes(data: bytes, *, header_only: bool = False) -> ExrImage:
    """Decode an EXR file's bytes: shipwake header attributes and every channel.

    Raises whatever OpenEXR raises on a damaged file; a truncated file fails
    here because every channel is decoded.
    """
    with OpenEXR.File(io.BytesIO(data), separate_channels=True, header_only=header_only) as exr:
        raw = exr.header()
        header = {k: _plain(raw[k]) for k in raw if k.startswith("shipwake:")}
        header["compression"] = compression_name(raw.get("compression"))
        channels = (
            {}
            if header_only
            else {name: np.array(ch.pixels) for name, ch in exr.channels().items()}
        )
    return ExrImage(header, channels)


def _plain(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return tuple(float(v) for v in value)
    return value


def expected_channels() -> tuple[str, ...]:
    return SURFACE_CHANNELS
