"""Frame ranges as render farms write them, checked against the scenario's clock."""

from __future__ import annotations

import itertools
import re

import fileseq

from shipwake_cli.errors import UsageError
from shipwake_cli.scenario.model import TimeSpec

_RANGE = r"-?\d+(?:--?\d+(?:x\d+)?)?"
_FRAME_RANGE = re.compile(rf"^{_RANGE}(?:,{_RANGE})*$")
RANGE_HELP = "5, 1-100, 1-100x2 or 1-10,20-30"


def parse_frame_range(text: str, time: TimeSpec) -> tuple[int, ...]:
    """The frames named by ``text``, ascending and unique, all inside the scenario.

    Accepts ``5``, ``1-100``, ``1-100x2`` (every second frame) and comma lists.
    fileseq's other syntax is refused rather than misread: ``:`` (staggered
    order), ``y`` (inverted steps) and ``#``/``@`` padding have no meaning here.
    """
    return parse_frames_between(text, time.start_frame, time.last_frame)


def parse_frames_between(text: str, first: int, last: int) -> tuple[int, ...]:
    """:func:`parse_frame_range` against the frames ``first`` to ``last`` (inclusive)."""
    cleaned = text.replace(" ", "")
    if not _FRAME_RANGE.match(cleaned):
        raise UsageError(f"--frames: {text!r} is not a frame range (use {RANGE_HELP})")
    try:
        frames = sorted(set(fileseq.FrameSet(cleaned)))
    except fileseq.ParseException as exc:  # pragma: no cover - the regex admits only valid text
        raise UsageError(f"--frames: {text!r}: {exc}") from None
    outside = [f for f in frames if not first <= f <= last]
    if outside:
        raise UsageError(
            f"--frames: frame {outside[0]} is outside the scenario's frames {first}-{last}"
        )
    return tuple(int(f) for f in frames)


def all_frames(time: TimeSpec) -> tuple[int, ...]:
    return tuple(time.frame_numbers)


def contiguous_chunks(frames: tuple[int, ...]) -> list[tuple[int, ...]]:
    """Split ascending frames into runs of consecutive numbers."""
    chunks: list[list[int]] = []
    for f in frames:
        if chunks and f == chunks[-1][-1] + 1:
            chunks[-1].append(f)
        else:
            chunks.append([f])
    return [tuple(c) for c in chunks]


def split_chunks(frames: tuple[int, ...], count: int) -> list[tuple[int, ...]]:
    """Contiguous chunks of ``frames`` (ascending), about ``count`` of them, as even as can be.

    Every run of consecutive frames is one chunk or more; the longest are
    split (into near-equal parts) until there are ``count`` chunks or every
    chunk is one frame. Few long chunks keep the spray's look-back (the
    surfaces of the frames before a chunk's first) a small part of the work.
    """
    runs = [list(c) for c in contiguous_chunks(tuple(frames))]
    pieces = [1] * len(runs)
    while runs and sum(pieces) < count:
        i = max(range(len(runs)), key=lambda k: len(runs[k]) / pieces[k])
        if len(runs[i]) <= pieces[i]:
            break
        pieces[i] += 1
    chunks: list[tuple[int, ...]] = []
    for run, n in zip(runs, pieces, strict=True):
        bounds = [round(k * len(run) / n) for k in range(n + 1)]
        chunks += [tuple(run[a:b]) for a, b in itertools.pairwise(bounds) if b > a]
    return chunks
