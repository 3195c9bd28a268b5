"""Frame ranges, the manifest's merge, atomic writes and the memory budget."""

from pathlib import Path

import pytest

from shipwake_cli import budget
from shipwake_cli.errors import UsageError
from shipwake_cli.io.atomic import atomic_output, is_temp_name
from shipwake_cli.io.context import frame_path
from shipwake_cli.io.manifest import Manifest, WrittenFile, merge
from shipwake_cli.pipeline.frames import contiguous_chunks, parse_frame_range
from shipwake_cli.scenario.model import TimeSpec

CLOCK = TimeSpec(fps=24, frames=100, start_frame=1)


@pytest.mark.parametrize(
    ("text", "frames"),
    [
        ("5", (5,)),
        ("1-4", (1, 2, 3, 4)),
        ("1-10x3", (1, 4, 7, 10)),
        ("1-3,8-9", (1, 2, 3, 8, 9)),
        ("9-7", (7, 8, 9)),
        ("3,1,2,3", (1, 2, 3)),
    ],
)
def test_frame_ranges(text, frames):
    assert parse_frame_range(text, CLOCK) == frames


def test_negative_frames_when_the_scenario_starts_below_zero():
    clock = TimeSpec(fps=24, frames=10, start_frame=-5)
    assert parse_frame_range("-5--3", clock) == (-5, -4, -3)


@pytest.mark.parametrize("text", ["1-10:3", "1-10y2", "1@", "#", "1-", "x", "1.5"])
def test_fileseq_traps_are_refused(text):
    with pytest.raises(UsageError):
        parse_frame_range(text, CLOCK)


def test_chunks():
    assert contiguous_chunks((1, 2, 3, 7, 8, 10)) == [(1, 2, 3), (7, 8), (10,)]


def test_frame_path_padding_is_one_digit_per_hash():
    assert frame_path("exr/ocean.####.exr", 7) == "exr/ocean.0007.exr"
    assert frame_path("o.#.exr", 12) == "o.12.exr"
    assert frame_path("o.%05d.exr", 3) == "o.00003.exr"


def _manifest(files, scenario="h1"):
    return Manifest("0.1", scenario, "s.yaml", 0, 24.0, 1, 4, (), tuple(files))


def test_manifest_merge_keeps_same_scenario_entries():
    a = WrittenFile("exr/a.0001.exr", "exr", 1, "x", 1)
    b = WrittenFile("exr/a.0002.exr", "exr", 2, "y", 2)
    merged = merge(merge(None, _manifest([a]), [1]), _manifest([b]), [2])
    assert [f.path for f in merged.files] == [a.path, b.path]
    assert merged.frames == (1, 2)
    other = merge(merged, _manifest([b], scenario="h2"), [2])
    assert [f.path for f in other.files] == [b.path]


def test_manifest_json_round_trip():
    m = _manifest([WrittenFile("scene.usdc", "usd", 10, "z")])
    assert Manifest.from_json(m.to_json()) == m


def test_atomic_output_leaves_nothing_on_failure(tmp_path: Path):
    final = tmp_path / "sub" / "x.exr"
    with pytest.raises(RuntimeError), atomic_output(final) as tmp:
        tmp.write_bytes(b"partial")
        assert is_temp_name(tmp) and tmp.suffix == ".exr"
        raise RuntimeError
    assert list((tmp_path / "sub").iterdir()) == []
    with atomic_output(final) as tmp:
        tmp.write_bytes(b"whole")
    assert final.read_bytes() == b"whole"
    assert list((tmp_path / "sub").iterdir()) == [final]


def test_memory_limit_from_the_environment(monkeypatch):
    monkeypatch.setenv("SHIPWAKE_MEMORY_LIMIT", "2GiB")
    assert budget.available_bytes() == 2 * 2**30
    monkeypatch.setenv("SHIPWAKE_MEMORY_LIMIT", "512MB")
    assert budget.available_bytes() == 512 * 2**20


def test_estimate_grows_with_cells_and_usd_frames():
    small = budget.estimate(100, 64, 10, usd_in_memory=True)
    large = budget.estimate(1000, 64, 10, usd_in_memory=True)
    flat = budget.estimate(1000, 64, 10, usd_in_memory=False)
    assert large.total_bytes > small.total_bytes > 0
    assert flat.usd_bytes == 0
