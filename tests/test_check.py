"""``shipwake check``: a clean run passes; a truncated, edited, missing or bad file fails, named."""

from __future__ import annotations

import io
import json
import shutil
from contextlib import redirect_stdout
from pathlib import Path

import numpy as np
import OpenEXR
import pytest
from pxr import Usd, UsdGeom, Vt

from shipwake_cli import check_usd
from shipwake_cli.check import check_outdir
from shipwake_cli.cli.app import main
from shipwake_cli.digest import sha256_file
from shipwake_cli.io.context import describe
from shipwake_cli.io.manifest import read_manifest, replace_files
from tests.io.roundtrip import BASE_SCENARIO

OUTPUTS = """\
  exr: {path: exr/ocean.####.exr}
  usd: {path: scene.usdc, clips: %s}
"""


def run(tmp_path: Path, clips: bool = False, name: str = "out") -> Path:
    text = BASE_SCENARIO.format(frames=3, start=1, outputs=OUTPUTS % str(clips).lower())
    scenario = tmp_path / f"{name}.yaml"
    scenario.write_text(text)
    outdir = tmp_path / name
    assert main(["run", str(scenario), "-o", str(outdir), "-q"]) == 0
    return outdir


@pytest.fixture(scope="module")
def clean(tmp_path_factory) -> dict[bool, Path]:
    base = tmp_path_factory.mktemp("check")
    return {clips: run(base, clips, f"clips{int(clips)}") for clips in (False, True)}


@pytest.fixture
def outdir(clean, tmp_path, request) -> Path:
    copy = tmp_path / "copy"
    shutil.copytree(clean[getattr(request, "param", False)], copy)
    return copy


def check_json(outdir: Path) -> tuple[int, dict]:
    buf = io.StringIO()
    with redirect_stdout(buf):
        status = main(["check", str(outdir), "--json"])
    return status, json.loads(buf.getvalue())


def failed_files(outdir: Path) -> set[str]:
    status, doc = check_json(outdir)
    assert status == (0 if doc["ok"] else 1)
    return {f["file"] for f in doc["failures"]}


@pytest.mark.parametrize("outdir", [False, True], indirect=True)
def test_clean_run_passes(outdir):
    status, doc = check_json(outdir)
    assert status == 0 and doc["ok"] and doc["failures"] == []
    assert doc["frames"] == 3 and doc["files_checked"] >= 4


def test_truncated_exr_fails_naming_it(outdir):
    path = outdir / "exr/ocean.0002.exr"
    path.write_bytes(path.read_bytes()[: path.stat().st_size // 2])
    report = check_outdir(outdir)
    problems = [f.problem for f in report.failures if f.file == "exr/ocean.0002.exr"]
    assert any("size" in p for p in problems) and any("decode" in p for p in problems)


def test_edited_stage_fails_naming_it(outdir):
    path = outdir / "scene.usdc"
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF
    path.write_bytes(bytes(data))
    assert "scene.usdc" in failed_files(outdir)


@pytest.mark.parametrize("outdir", [True], indirect=True)
def test_missing_clip_fails_naming_it(outdir):
    (outdir / "scene.clips/scene.0003.usdc").unlink()
    assert "scene.clips/scene.0003.usdc" in failed_files(outdir)


def test_missing_frame_file_is_named_even_if_the_manifest_forgot_it(outdir):
    (outdir / "exr/ocean.0001.exr").unlink()
    replace_files(outdir, [], ["exr/ocean.0001.exr"])
    report = check_outdir(outdir)
    assert any(f.file == "exr/ocean.0001.exr" and "missing" in f.problem for f in report.failures)


def test_missing_manifest_fails(outdir):
    (outdir / "manifest.json").unlink()
    assert failed_files(outdir) == {"manifest.json"}


def test_nan_in_exr_fails_naming_it(outdir):
    rel = "exr/ocean.0002.exr"
    path = outdir / rel
    with OpenEXR.File(str(path), separate_channels=True) as f:
        header = {k: v for k, v in f.header().items() if k.startswith("shipwake:")}
        channels = {k: np.array(v.pixels) for k, v in f.channels().items()}
    channels["height"][3, 4] = np.nan
    header["compression"] = OpenEXR.ZIP_COMPRESSION
    OpenEXR.File(header, channels).write(str(path))
    replace_files(outdir, [describe(outdir, rel, "exr", 2)], [])  # hash matches: only NaN is wrong
    report = check_outdir(outdir)
    assert [(f.file, "NaN" in f.problem) for f in report.failures] == [(rel, True)]


def test_text_output_lists_failures(outdir, capsys):
    (outdir / "exr/ocean.0003.exr").unlink()
    assert main(["check", str(outdir)]) == 1
    captured = capsys.readouterr()
    assert "FAIL exr/ocean.0003.exr: missing" in captured.out
    assert "check" in captured.err and "failed" in captured.err


def _bad_stage(path: Path) -> Usd.Stage:
    stage = Usd.Stage.CreateNew(str(path))
    UsdGeom.SetStageUpAxis(stage, "Y")
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    world = UsdGeom.Xform.Define(stage, "/World")
    stage.SetDefaultPrim(world.GetPrim())
    mesh = UsdGeom.Mesh.Define(stage, "/World/M")
    mesh.CreateFaceVertexCountsAttr([4])
    mesh.CreateFaceVertexIndicesAttr([0, 1, 2, 5])
    pts = mesh.CreatePointsAttr()
    pts.Set(Vt.Vec3fArray([(0, 0, 0), (1, 0, 0), (1, 1, 0), (0, 1, 0)]), 1)
    pts.Set(Vt.Vec3fArray([(0, 0, 0), (1, 0, 0), (1, 1, 0)]), 2)
    mesh.CreateExtentAttr().Set(Vt.Vec3fArray([(0, 0, 0), (0.5, 0.5, 0)]), 1)
    inst = UsdGeom.PointInstancer.Define(stage, "/World/I")
    inst.CreatePrototypesRel().SetTargets(["/World/M"])
    inst.CreatePositionsAttr().Set(Vt.Vec3fArray([(0, 0, 0), (1, 1, 1)]), 1)
    inst.CreateVelocitiesAttr().Set(Vt.Vec3fArray([(0, 0, 0)]), 1)
    inst.CreateProtoIndicesAttr().Set(Vt.IntArray([0, 3]), 1)
    inst.CreateIdsAttr().Set(Vt.Int64Array([7, 7]), 1)
    return stage


def test_animated_data_checks_catch_what_validation_skips(tmp_path):
    problems = check_usd.check_stage(_bad_stage(tmp_path / "bad.usda"))
    text = "\n".join(problems)
    assert "/World/M: point count changes" in text
    assert "/World/M: faceVertexIndices point outside" in text
    assert "/World/M: extent at time 1 does not hold its points" in text
    assert "/World/M: no extent sample at time 2" in text
    assert "/World/I: at time 1 velocities has 1 entries for 2 positions" in text
    assert "/World/I: at time 1 protoIndices outside the 1 prototypes" in text
    assert "/World/I: at time 1 ids are not unique" in text
    assert not [p for p in problems if p.startswith("UsdValidation")]


def test_manifest_hashes_match_the_files(clean):
    manifest = read_manifest(clean[False])
    assert manifest is not None
    for f in manifest.files:
        assert sha256_file(clean[False] / f.path) == f.sha256


def test_frames_option_checks_a_partial_run(tmp_path, capsys):
    """A run of some frames passes `check --frames` for them, and fails for the rest."""
    text = BASE_SCENARIO.format(frames=6, start=1, outputs=OUTPUTS % "false")
    scenario = tmp_path / "part.yaml"
    scenario.write_text(text)
    outdir = tmp_path / "part"
    assert main(["run", str(scenario), "-o", str(outdir), "--frames", "2-3", "-q"]) == 0
    assert main(["check", str(outdir)]) == 1
    assert "4 frames not complete: 1, 4, 5, 6" in capsys.readouterr().out
    assert main(["check", str(outdir), "--frames", "2-3"]) == 0
    assert main(["check", str(outdir), "--frames", "2-4"]) == 1
    assert "1 frames not complete: 4" in capsys.readouterr().out
    assert main(["check", str(outdir), "--frames", "5-9"]) == 2
    assert "outside the scenario's frames 1-6" in capsys.readouterr().err
