"""Wall-clock time per pipeline stage, for ``--json`` and the benchmarks."""

from __future__ import annotations

import time
from collections import defaultdict
from collections.abc import Iterator, Mapping
from contextlib import contextmanager


class StageTimer:
    """Accumulates seconds per named stage, exclusive of the stages nested inside it.

    A stage entered while another runs (the ocean of a frame the spray looks
    back at, inside the spray stage) is charged to the inner stage only, so
    the stages add up to the time spent.
    """

    def __init__(self) -> None:
        self.seconds: dict[str, float] = defaultdict(float)
        self._nested: list[float] = []

    @contextmanager
    def stage(self, name: str) -> Iterator[None]:
        start = time.perf_counter()
        self._nested.append(0.0)
        try:
            yield
        finally:
            elapsed = time.perf_counter() - start
            inner = self._nested.pop()
            self.seconds[name] += elapsed - inner
            if self._nested:
                self._nested[-1] += elapsed

    def add(self, seconds: Mapping[str, float]) -> None:
        """Add another timer's totals (the stages of a task run elsewhere)."""
        for name, value in seconds.items():
            self.seconds[name] += float(value)

    def as_dict(self) -> dict[str, float]:
        return {k: round(v, 6) for k, v in sorted(self.seconds.items())}
