"""Load a scenario file: YAML -> schema check -> defaults -> meaning checks -> dataclasses.

Every problem is raised as one :class:`~shipwake_cli.errors.ScenarioError`
(``FILE:LINE:COL: field: problem (allowed)``) before any output exists.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

from shipwake_cli.digest import sha256_file
from shipwake_cli.errors import Location, ScenarioError
from shipwake_cli.scenario import checks
from shipwake_cli.scenario.messages import first_schema_error
from shipwake_cli.scenario.model import Scenario, from_plain
from shipwake_cli.scenario.schema import apply_defaults
from shipwake_cli.scenario.yamldoc import YamlDocument, load_yaml
from shipwake_cli.ship_types import motion_preset, resolve_dimensions

HASH_FORMAT = 1
"""Bumped when what goes into the scenario hash changes."""


def scenario_hash(data: dict[str, Any], hull_digests: dict[str, str]) -> str:
    """SHA-256 of the normalised scenario (defaults filled) and its hull files' contents."""
    canonical = json.dumps(
        {"format": HASH_FORMAT, "scenario": data, "hulls": hull_digests},
        sort_keys=True,
        separators=(",", ":"),
        ensure_ascii=True,
    )
    return hashlib.sha256(canonical.encode("ascii")).hexdigest()


def _resolve_ship(
    doc: YamlDocument, i: int, ship: dict[str, Any], wake_model: str
) -> dict[str, Any]:
    """The ship with its hull path absolute and its length, beam and draught resolved.

    Under ``wake.model: linear`` a ship without a hull mesh is a pressure patch
    and may be as wide as it is long, or wider.
    """
    out = dict(ship)
    length, beam, draft = resolve_dimensions(
        ship["type"], ship["proportions"], ship.get("length"), ship.get("beam"), ship.get("draft")
    )
    if "hull" in ship:
        out["hull"] = str(checks.hull_path(doc, i, ship["hull"]))
        measured = _hull_dimensions(doc, i, out)
        length = ship.get("length", measured[0])
        beam = ship.get("beam", measured[1])
        draft = ship.get("draft", measured[2])
    if length is None or beam is None or draft is None:
        raise ScenarioError(
            doc.location(("ships", i)),
            f"ships[{i}]",
            "has no dimensions",
            "give length, beam and draft, or a hull mesh",
        )
    any_beam = wake_model == "linear" and "hull" not in ship
    checks.check_dimensions(doc, i, length, beam, draft, any_beam)
    out.update(length=float(length), beam=float(beam), draft=float(draft))
    out["motion"] = _resolve_motion(doc, i, out)
    return out


def _resolve_motion(doc: YamlDocument, i: int, ship: dict[str, Any]) -> dict[str, Any]:
    """``ships[i].motion`` with the type's block coefficient, GM and roll damping filled in."""
    motion = dict(ship["motion"])
    preset = motion_preset(ship["type"])
    if motion.get("block_coefficient") is None:
        motion["block_coefficient"] = preset.block_coefficient
    if motion.get("gm") is None:
        motion["gm"] = preset.gm_to_beam * ship["beam"]
    if motion.get("roll_damping") is None:
        motion["roll_damping"] = preset.roll_damping
    checks.check_motion(doc, i, ship, motion)
    return motion


def _hull_dimensions(doc: YamlDocument, i: int, ship: dict[str, Any]) -> tuple[float, float, float]:
    """Waterline length, beam and draught measured on the ship's hull mesh."""
    from shipwake_cli import hulls

    try:
        loaded = hulls.load_hull(
            ship["hull"],
            up_axis=ship["hull_up_axis"],
            forward_axis=ship["hull_forward_axis"],
            unit_scale=ship["hull_unit_scale"],
            waterline_z_m=ship["hull_waterline_z"],
        )
    except hulls.HullMeshError as exc:
        raise ScenarioError(
            doc.location(("ships", i, "hull")),
            f"ships[{i}].hull",
            str(exc),
            "a closed hull crossing the waterline; set hull_up_axis, hull_forward_axis "
            "or hull_unit_scale if the file's axes or units differ",
        ) from None
    dims = loaded.dims
    return dims.length_m, dims.beam_m, dims.draft_m


def _resolve_outputs(
    doc: YamlDocument, outputs: dict[str, Any], digests: dict[str, str]
) -> dict[str, Any]:
    """Outputs with the spray prototype's path made absolute (its digest joins the hash)."""
    usd = dict(outputs["usd"])
    if usd.get("spray_prototype") is not None:
        path = checks.spray_prototype_path(doc, usd["spray_prototype"])
        usd["spray_prototype"] = str(path)
        digests["outputs.usd.spray_prototype"] = sha256_file(path)
    return dict(outputs, usd=usd)


def _build(doc: YamlDocument, data: dict[str, Any]) -> Scenario:
    time = dict(data["time"])
    time["frames"] = checks.frame_count(doc, time)
    time.pop("duration", None)
    data = dict(data, outputs=checks.check_outputs_named(doc, data))
    checks.check_ships(doc, data["ships"])
    checks.check_outputs(doc, data["outputs"])
    checks.check_blender_tile(doc, data)
    checks.check_spray(doc, data["spray"])
    checks.check_swell(doc, data["ocean"])
    model = data["wake"]["model"]
    ships = [_resolve_ship(doc, i, s, model) for i, s in enumerate(data["ships"])]
    hulls = {s["name"]: sha256_file(Path(s["hull"])) for s in ships if "hull" in s}
    outputs = _resolve_outputs(doc, data["outputs"], hulls)
    built = dict(data, time=time, ships=ships, outputs=outputs)
    scenario = from_plain(Scenario, built)
    digest = scenario_hash(data, hulls)
    return Scenario(**{**scenario.__dict__, "source": doc.file, "scenario_hash": digest})


def _check_version(doc: YamlDocument) -> None:
    """The format version first: a newer file gets one clear message, not a dozen."""
    if "version" not in doc.data:
        raise ScenarioError(
            doc.location(()), "version", "missing required key 'version'", "version: 1"
        )
    version = doc.data["version"]
    if version != 1 or isinstance(version, bool):
        raise ScenarioError(
            doc.location(("version",)),
            "version",
            f"unsupported version {version!r}",
            "this shipwake reads version 1",
        )


def load_document(path: Path) -> tuple[YamlDocument, dict[str, Any]]:
    """The YAML document and its schema-checked, defaults-filled data."""
    doc = load_yaml(path)
    if not isinstance(doc.data, dict):
        raise ScenarioError(
            Location(path, *doc.values.get((), (1, 1))),
            "scenario",
            "the top level is not a mapping",
            "a mapping starting with version: 1",
        )
    _check_version(doc)
    error = first_schema_error(doc)
    if error is not None:
        raise error
    data = apply_defaults(doc.data)
    checks.check_finite(doc, data)
    return doc, data


def load_scenario(path: str | Path) -> Scenario:
    """Read, check and build the scenario in ``path``.

    What the scenario means is checked here; what a run of it needs of the
    machine (memory, the linear wake's lattices) is checked by
    :func:`shipwake_cli.pipeline.limits.load_checked`, which ``validate`` and
    ``run`` use.
    """
    doc, data = load_document(Path(path))
    return _build(doc, data)
