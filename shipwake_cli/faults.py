"""A file that cannot be written or read, said in one line.

Libraries report the same fault in their own ways: Python's ``OSError``
(``[Errno 28] No space left on device: '/out/.scene.123.ab.tmp.usdc'``),
USD's ``Tf.ErrorException`` (a dozen lines naming C++ source files),
OpenEXR's and trimesh's exceptions. :func:`reported` turns them into one
:class:`~shipwake_cli.errors.FileFault` that names the file the user knows
(never a temp name) and the cause in plain words (``no space left on
device``), and keeps the library's own text as its ``detail``, which
``--verbose`` prints.
"""

from __future__ import annotations

import errno
import os
import re
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from shipwake_cli.errors import FileFault, ShipwakeError

_STRERRORS = tuple(sorted({os.strerror(code) for code in errno.errorcode}, key=len, reverse=True))
"""Every errno text this system knows, longest first (so the most specific matches)."""

_USD_COMMENTARY = re.compile(
    r"Error in '[^']*' at line \d+ in file [^\n]*? : '(.*?)'\s*(?=Error in '|$)", re.DOTALL
)


def _is_usd_error(exc: BaseException) -> bool:
    tf = sys.modules.get("pxr.Tf")
    return tf is not None and isinstance(exc, tf.ErrorException)


def library_messages(exc: BaseException) -> list[str]:
    """The messages inside a library's exception: one per USD error, else its text."""
    text = str(exc).strip()
    if _is_usd_error(exc):
        found = [" ".join(m.group(1).split()) for m in _USD_COMMENTARY.finditer(text)]
        return found or [text]
    return [text] if text else [type(exc).__name__]


def cause_of(exc: BaseException) -> str:
    """The cause of a file fault in a few plain words (``no space left on device``)."""
    if isinstance(exc, OSError) and exc.errno:
        return os.strerror(exc.errno).lower()
    messages = library_messages(exc)
    for message in messages:
        for known in _STRERRORS:
            if known in message:
                return known.lower()
    first = messages[0].splitlines()[0]
    return first[:200]


def is_file_fault(exc: BaseException) -> bool:
    """An error of the file system or of a format library, not a bug of ours."""
    return isinstance(exc, OSError) or _is_usd_error(exc)


def fault(path: Path | str, action: str, exc: BaseException) -> FileFault:
    """The one-line fault ``PATH: cannot ACTION: cause``, with the library's text as detail."""
    detail = str(exc).strip()
    return FileFault(Path(path), action, cause_of(exc), detail)


@contextmanager
def reported(path: Path | str, action: str = "write") -> Iterator[None]:
    """Turn file-system and USD errors inside the block into one :class:`FileFault`."""
    try:
        yield
    except ShipwakeError:
        raise
    except Exception as exc:
        if not is_file_fault(exc):
            raise
        raise fault(path, action, exc) from exc
