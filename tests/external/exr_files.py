"""EXR files of both layouts, written through the writers, for the external readers."""

from __future__ import annotations

from pathlib import Path

from shipwake_cli.io.context import RunContext
from shipwake_cli.io.writers import WRITERS
from tests.io.roundtrip import make_scenario, synthetic_frame


def write_exrs(tmp_path: Path) -> list[Path]:
    """One frame in the shipwake layout and the blender layout; the files written."""
    paths = []
    for layout in ("shipwake", "blender"):
        folder = tmp_path / layout
        folder.mkdir()
        scenario = make_scenario(
            folder, f"exr: {{layout: {layout}}}\nusd: {{enabled: false}}\n", frames=1
        )
        writer = WRITERS["exr"](RunContext(scenario, folder, (1,)))
        files = writer.write_frame(synthetic_frame(scenario, 1))
        paths += [folder / f.path for f in files]
    return paths
