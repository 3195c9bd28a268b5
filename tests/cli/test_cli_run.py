"""`shipwake run` end to end: outputs, manifest, --json, determinism, frame ranges, resume."""

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest

from shipwake_cli.io import exr
from shipwake_cli.io.manifest import Manifest
from tests.conftest import load_example_coarse, run_cli, tree, write_scenario


def test_run_writes_exr_frames_and_a_manifest(small: Path, tmp_path: Path):
    out = tmp_path / "out"
    result = run_cli("run", small, "-o", out)
    assert result.returncode == 0, result.stderr
    assert result.stdout == ""
    frames = sorted((out / "exr").glob("ocean.*.exr"))
    assert [p.name for p in frames] == [f"ocean.{f:04d}.exr" for f in range(1, 7)]
    manifest = Manifest.from_json((out / "manifest.json").read_bytes())
    assert manifest.frames == tuple(range(1, 7))
    assert manifest.seed == 3
    for entry in manifest.files:
        data = (out / entry.path).read_bytes()
        assert hashlib.sha256(data).hexdigest() == entry.sha256
        assert len(data) == entry.size


def test_exr_channels_and_header(small: Path, tmp_path: Path):
    out = tmp_path / "out"
    assert run_cli("run", small, "-o", out, "--frames", "4", "-q").returncode == 0
    image = exr.from_bytes((out / "exr" / "ocean.0004.exr").read_bytes())
    assert set(image.channels) == {"height", "wake", "dx", "dy", "foam"}
    assert all(a.dtype == np.float32 and a.shape == (32, 64) for a in image.channels.values())
    h = image.header
    assert h["shipwake:frame"] == 4
    assert h["shipwake:time"] == pytest.approx(0.3)
    assert h["shipwake:origin"] == pytest.approx((-30.0 - 63.0, 31.0))
    assert h["shipwake:cell"] == pytest.approx((2.0, -2.0))
    assert h["compression"] == "zip"
    manifest = json.loads((out / "manifest.json").read_text())
    assert h["shipwake:scenario"] == manifest["scenario_hash"]


def test_half_floats(tmp_path: Path):
    from tests.conftest import small_scenario

    data = small_scenario(outputs={"exr": {"half": True}})
    scenario = write_scenario(tmp_path / "half.yaml", data)
    assert run_cli("run", scenario, "-o", tmp_path / "out", "--frames", "1", "-q").returncode == 0
    image = exr.from_bytes((tmp_path / "out" / "exr" / "ocean.0001.exr").read_bytes())
    assert all(a.dtype == np.float16 for a in image.channels.values())


def test_json_report_lists_files_with_hashes(small: Path, tmp_path: Path):
    out = tmp_path / "out"
    result = run_cli("run", small, "-o", out, "--json", "--frames", "2-3")
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["frames_written"] == [2, 3]
    assert {f["path"] for f in report["files"]} == {"exr/ocean.0002.exr", "exr/ocean.0003.exr"}
    for f in report["files"]:
        assert hashlib.sha256((out / f["path"]).read_bytes()).hexdigest() == f["sha256"]
    assert set(report["seconds"]) >= {"exr", "manifest"}
    assert set(report["parts"]) == {"ocean", "wake", "spray", "motion"}


def test_same_scenario_same_bytes(small: Path, tmp_path: Path):
    assert run_cli("run", small, "-o", tmp_path / "a", "-q").returncode == 0
    assert run_cli("run", small, "-o", tmp_path / "b", "-q").returncode == 0
    assert tree(tmp_path / "a") == tree(tmp_path / "b")


def test_frame_ranges_equal_the_full_run(small: Path, tmp_path: Path):
    assert run_cli("run", small, "-o", tmp_path / "full", "-q").returncode == 0
    assert (
        run_cli("run", small, "-o", tmp_path / "part", "--frames", "2,4-6x2", "-q").returncode == 0
    )
    full, part = tree(tmp_path / "full"), tree(tmp_path / "part")
    exrs = {k: v for k, v in part.items() if k.endswith(".exr")}
    assert sorted(exrs) == ["exr/ocean.0002.exr", "exr/ocean.0004.exr", "exr/ocean.0006.exr"]
    for name, data in exrs.items():
        assert full[name] == data


def test_split_ranges_into_one_folder_give_the_full_manifest(small: Path, tmp_path: Path):
    assert run_cli("run", small, "-o", tmp_path / "full", "-q").returncode == 0
    out = tmp_path / "split"
    assert run_cli("run", small, "-o", out, "--frames", "1-3", "-q").returncode == 0
    assert run_cli("run", small, "-o", out, "--frames", "4-6", "-q").returncode == 0
    assert tree(out) == tree(tmp_path / "full")


def test_a_folder_of_another_scenario_is_refused(small: Path, tmp_path: Path):
    from tests.conftest import small_scenario

    out = tmp_path / "out"
    assert run_cli("run", small, "-o", out, "--frames", "1-3", "-q").returncode == 0
    other = write_scenario(tmp_path / "other.yaml", small_scenario(seed=9))
    result = run_cli("run", other, "-o", out, "--frames", "4-6")
    assert result.returncode == 2
    assert "manifest.json" in result.stderr


def test_resume_rewrites_only_missing_or_damaged_frames(small: Path, tmp_path: Path):
    out = tmp_path / "out"
    assert run_cli("run", small, "-o", out, "-q").returncode == 0
    before = tree(out)
    (out / "exr" / "ocean.0002.exr").unlink()
    damaged = out / "exr" / "ocean.0005.exr"
    damaged.write_bytes(damaged.read_bytes()[:200])
    result = run_cli("run", small, "-o", out, "--resume", "--json")
    assert result.returncode == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["frames_written"] == [2, 5]
    assert report["frames_skipped"] == [1, 3, 4, 6]
    assert tree(out) == before


def test_resume_recomputes_frames_of_another_scenario(small: Path, tmp_path: Path):
    out = tmp_path / "out"
    assert run_cli("run", small, "-o", out, "-q").returncode == 0
    from tests.conftest import small_scenario

    other = write_scenario(tmp_path / "other.yaml", small_scenario(seed=4))
    result = run_cli("run", other, "-o", out, "--resume", "--json")
    assert json.loads(result.stdout)["frames_written"] == [1, 2, 3, 4, 5, 6]


@pytest.mark.parametrize("example", ["one_ship.yaml", "two_ships.yaml"])
def test_examples_run_for_a_few_frames_at_a_coarse_cell(example: str, tmp_path: Path):
    scenario = write_scenario(tmp_path / example, load_example_coarse(example, cell=8.0, frames=3))
    out = tmp_path / "out"
    result = run_cli("run", scenario, "-o", out)
    assert result.returncode == 0, result.stderr
    assert len(list((out / "exr").glob("*.exr"))) == 3
    assert (out / "manifest.json").exists()
