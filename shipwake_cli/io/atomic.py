"""Atomic file output: write to a temp file in the same folder, then rename.

A killed run never leaves a truncated file under a final name: the data goes
to ``.<name>.<pid>.<token>.tmp<suffix>`` beside the target (the suffix is kept
so format libraries that choose by extension still work) and is moved over
the final name with :func:`os.replace` only once complete. Temp files of a run
that is interrupted by SIGINT or SIGTERM are removed on the way out; only
SIGKILL can leave one behind, and never under a final name.
"""

from __future__ import annotations

import os
import secrets
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from pathlib import Path

from shipwake_cli.faults import reported

_LIVE_TEMPS: set[Path] = set()
_TAG: ContextVar[str] = ContextVar("shipwake_temp_tag", default="")


@contextmanager
def temp_tag(tag: str) -> Iterator[None]:
    """Put ``tag`` into the temp names made in this context (``.<name>.<tag>-<pid>...``).

    A task of a distributed run tags its temp files with the run's tag, so
    the run's client can remove those a killed task left behind
    (:func:`remove_tagged_temps`) without touching another run's. The tag is
    a context variable: each thread of a Dask worker has its own, and work
    handed to another thread in a copied context (the frame loop's writer)
    keeps it.
    """
    token = _TAG.set(f"{tag}-")
    try:
        yield
    finally:
        _TAG.reset(token)


def temp_path_for(final: Path) -> Path:
    """A unique hidden temp name beside ``final`` that keeps its suffix."""
    token = secrets.token_hex(4)
    tag = _TAG.get()
    return final.with_name(f".{final.stem}.{tag}{os.getpid()}.{token}.tmp{final.suffix}")


def remove_tagged_temps(folder: Path, tag: str) -> list[Path]:
    """Delete the temp files under ``folder`` whose names carry ``tag``; return them."""
    removed = []
    for path in folder.rglob(f".*.{tag}-*.tmp*") if folder.is_dir() else ():
        if path.is_file() and is_temp_name(path):
            path.unlink(missing_ok=True)
            removed.append(path)
    return removed


def is_temp_name(path: Path) -> bool:
    """True for names :func:`temp_path_for` makes."""
    return path.name.startswith(".") and ".tmp" in path.name


@contextmanager
def atomic_output(final: Path) -> Iterator[Path]:
    """Yield a temp path to write; on success it replaces ``final``, on failure it vanishes.

    A file-system or USD error inside (a full disk, a read-only folder) is
    raised as one :class:`~shipwake_cli.errors.FileFault` naming ``final``.
    """
    with reported(final):
        final.parent.mkdir(parents=True, exist_ok=True)
    tmp = temp_path_for(final)
    _LIVE_TEMPS.add(tmp)
    try:
        with reported(final):
            yield tmp
            os.replace(tmp, final)
    finally:
        _LIVE_TEMPS.discard(tmp)
        if tmp.exists():
            tmp.unlink()


def check_writable(folder: Path) -> None:
    """Make ``folder`` and a file in it, so that a read-only folder fails before any work."""
    with reported(folder):
        folder.mkdir(parents=True, exist_ok=True)
        probe = temp_path_for(folder / "probe")
        try:
            probe.write_bytes(b"")
        finally:
            if probe.exists():
                probe.unlink()


def write_atomic(final: Path, write: Callable[[Path], object]) -> Path:
    """Run ``write(temp_path)`` and move the result to ``final``."""
    with atomic_output(final) as tmp:
        write(tmp)
    return final


def write_bytes_atomic(final: Path, data: bytes) -> Path:
    """Write ``data`` to ``final`` atomically."""
    return write_atomic(final, lambda tmp: tmp.write_bytes(data))


@contextmanager
def tracked_temps(paths: list[Path]) -> Iterator[list[Path]]:
    """Temp files another library names: removed on failure or a signal, as ours are.

    ``paths`` may grow inside the block; whatever is still there at the end is deleted.
    """
    try:
        yield paths
    finally:
        for tmp in paths:
            _LIVE_TEMPS.discard(tmp)
            tmp.unlink(missing_ok=True)


def track(path: Path) -> Path:
    """Mark ``path`` as a temp file being written (see :func:`tracked_temps`)."""
    _LIVE_TEMPS.add(path)
    return path


def remove_live_temps() -> None:
    """Delete every temp file still being written (called on the way out of a signal)."""
    for tmp in list(_LIVE_TEMPS):
        tmp.unlink(missing_ok=True)
        _LIVE_TEMPS.discard(tmp)
