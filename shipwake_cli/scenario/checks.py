"""Checks of meaning that a JSON Schema cannot express.

Each check takes the plain (defaults-filled) data and the YAML positions and
raises one :class:`ScenarioError` pointing at the offending value.
"""

from __future__ import annotations

import math
from pathlib import Path, PurePosixPath
from typing import Any

from shipwake_cli import faults
from shipwake_cli.errors import ScenarioError
from shipwake_cli.scenario.messages import field_name
from shipwake_cli.scenario.yamldoc import YamlDocument
from shipwake_cli.ship_types import SHIP_TYPES

FRAME_TOKENS = ("#", "@", "%0", "%d", "$F")
SHIP_TOKEN = "{ship}"
"""Where ``outputs.motion.path`` puts the ship's name."""


def _fail(doc: YamlDocument, path: tuple, problem: str, allowed: str = "", key: bool = False):
    raise ScenarioError(doc.location(path, key=key), field_name(path), problem, allowed)


def check_finite(doc: YamlDocument, value: Any, path: tuple = ()) -> None:
    """No NaN or infinity anywhere."""
    if isinstance(value, dict):
        for k, v in value.items():
            check_finite(doc, v, (*path, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            check_finite(doc, v, (*path, i))
    elif isinstance(value, float) and not math.isfinite(value):
        _fail(doc, path, f"{value!r} is not a finite number", "a finite number")


def frame_count(doc: YamlDocument, time: dict[str, Any]) -> int:
    """The number of frames, from ``frames`` or ``duration`` x ``fps``."""
    if "frames" in time:
        return int(time["frames"])
    frames = round(time["duration"] * time["fps"])
    if frames < 1:
        _fail(
            doc,
            ("time", "duration"),
            f"{time['duration']} s at {time['fps']} fps is less than one frame",
            f"at least {1 / time['fps']:.6g} s",
        )
    return int(frames)


def check_ships(doc: YamlDocument, ships: list[dict[str, Any]]) -> None:
    """Unique names, increasing waypoint times, complete custom dimensions, sane ratios."""
    seen: dict[str, int] = {}
    for i, ship in enumerate(ships):
        name = ship["name"]
        if name in seen:
            first = doc.location(("ships", seen[name], "name")).line
            _fail(
                doc, ("ships", i, "name"), f"duplicate ship name {name!r}", f"first at line {first}"
            )
        seen[name] = i
        _check_waypoints(doc, i, ship["track"])
        if ship["type"] == "custom" and "hull" not in ship:
            for key in ("length", "beam", "draft"):
                if key not in ship:
                    _fail(
                        doc,
                        ("ships", i),
                        f"a custom ship needs {key!r}",
                        "give length, beam and draft, or a hull mesh",
                    )
        if ship["type"] == "custom" and ship.get("proportions") == "paper":
            _fail(
                doc,
                ("ships", i, "proportions"),
                "the paper gives no ratios for a custom ship",
                "real, or one of " + ", ".join(SHIP_TYPES),
            )


def _check_waypoints(doc: YamlDocument, i: int, track: dict[str, Any]) -> None:
    points = track.get("waypoints")
    if not points:
        return
    for j in range(1, len(points)):
        if points[j]["t"] <= points[j - 1]["t"]:
            _fail(
                doc,
                ("ships", i, "track", "waypoints", j, "t"),
                f"time {points[j]['t']} s is not after the previous waypoint's "
                f"{points[j - 1]['t']} s",
                "waypoint times strictly increasing",
            )


def check_dimensions(
    doc: YamlDocument,
    i: int,
    length: float,
    beam: float,
    draft: float,
    any_beam: bool = False,
) -> None:
    """Beam and draught smaller than the length (after presets and overrides).

    any_beam : accept beam >= length (a pressure patch under ``wake.model:
        linear`` without a hull mesh: L = B is Darmon's axisymmetric body). A
        hull mesh keeps the check, where it catches a wrong forward axis.
    """
    if beam >= length and not any_beam:
        _fail(
            doc,
            ("ships", i, "beam"),
            f"beam {beam} m is not less than length {length} m",
            "beam < length",
        )
    if draft >= length:
        _fail(
            doc,
            ("ships", i, "draft"),
            f"draft {draft} m is not less than length {length} m",
            "draft < length",
        )


def check_motion(doc: YamlDocument, i: int, ship: dict[str, Any], motion: dict[str, Any]) -> None:
    """GM below the beam; a positive IMO roll-period coefficient where the period is not given."""
    where = ("ships", i, "motion")
    if motion["gm"] >= ship["beam"]:
        _fail(
            doc,
            (*where, "gm") if "gm" in doc.data["ships"][i].get("motion", {}) else where,
            f"GM {motion['gm']:g} m is not less than the beam {ship['beam']:g} m",
            "gm < beam; a few per cent of the beam is usual",
        )
    if motion.get("roll_period") is None:
        from shipwake_cli.physics.motion import imo_roll_coefficient

        c = imo_roll_coefficient(ship["length"], ship["beam"], ship["draft"])
        if c <= 0:
            _fail(
                doc,
                where,
                f"the IMO roll-period coefficient C = {c:.3g} is not positive for length "
                f"{ship['length']:g} m, beam {ship['beam']:g} m, draft {ship['draft']:g} m",
                "give motion.roll_period",
            )


def check_swell(doc: YamlDocument, ocean: dict[str, Any]) -> None:
    """No swell steeper than a wave can be (H / lambda = 1/7, k a = pi / 7)."""
    from shipwake_cli.physics.ocean import wavenumber_rad_m

    for j, wave in enumerate(ocean.get("swell", [])):
        k = wavenumber_rad_m(2.0 * math.pi / wave["period"], ocean.get("depth"))
        steepness = k * wave["amplitude"]
        if steepness > math.pi / 7.0:
            _fail(
                doc,
                ("ocean", "swell", j, "amplitude"),
                f"amplitude {wave['amplitude']:g} m at period {wave['period']:g} s is steeper "
                f"(k a = {steepness:.3g}) than a wave can be",
                f"k a <= pi / 7, here amplitude <= {math.pi / 7.0 / k:.3g} m",
            )


def hull_path(doc: YamlDocument, i: int, value: str) -> Path:
    """The hull file, relative to the scenario's folder; it must exist and be a mesh."""
    path = Path(value)
    if not path.is_absolute():
        path = doc.file.resolve().parent / path
    where = ("ships", i, "hull")
    from shipwake_cli.hulls import SUFFIXES as HULL_SUFFIXES

    if path.suffix.lower() not in HULL_SUFFIXES:
        _fail(
            doc,
            where,
            f"{value!r} is not a mesh file type shipwake reads",
            "one of " + ", ".join(HULL_SUFFIXES),
        )
    if not path.is_file():
        _fail(doc, where, f"no such file: {path}", "a mesh file relative to the scenario")
    return path


def check_outputs(doc: YamlDocument, outputs: dict[str, Any]) -> None:
    """Output paths stay inside the output folder; EXR paths carry a frame number."""
    suffixes = {"exr": (".exr",), "usd": (".usd", ".usdc", ".usda"), "motion": (".csv",)}
    paths = {}
    for kind, spec in outputs.items():
        where = ("outputs", kind, "path")
        raw = spec["path"]
        pure = _inside_outdir(doc, where, raw)
        if kind == "exr" and spec.get("layout") == "blender":
            _inside_outdir(doc, ("outputs", kind, "blender_dir"), spec["blender_dir"])
        if pure.suffix.lower() not in suffixes[kind]:
            _fail(doc, where, f"{raw!r} has the wrong extension", " or ".join(suffixes[kind]))
        if kind == "exr" and not any(tok in raw for tok in FRAME_TOKENS):
            _fail(doc, where, f"{raw!r} has no frame number", "a run of # such as ocean.####.exr")
        if kind == "motion" and raw.count(SHIP_TOKEN) != 1:
            _fail(doc, where, f"{raw!r} does not name the ship once", "motion/{ship}.csv")
        paths[kind] = raw
    if len(set(paths.values())) < len(paths):
        _fail(doc, ("outputs",), "two outputs share one path", "a different path for each")


def check_blender_tile(doc: YamlDocument, data: dict[str, Any]) -> None:
    """Under ``layout: blender`` the tile's edge is a whole number of metres: the Ocean
    modifier's Spatial Size, which must equal it, is an integer in Blender."""
    exr = data["outputs"]["exr"]
    size = data["ocean"]["tile_size"]
    if exr.get("enabled", True) and exr.get("layout") == "blender" and size != round(size):
        _fail(
            doc,
            ("ocean", "tile_size"),
            f"{size} m is not a whole number: under outputs.exr.layout: blender it is the "
            "Ocean modifier's Spatial Size, an integer in Blender",
            f"whole metres, such as {max(1, round(size))}",
        )


def _inside_outdir(doc: YamlDocument, where: tuple, raw: str) -> PurePosixPath:
    """A relative path that stays inside the output folder."""
    pure = PurePosixPath(raw.replace("\\", "/"))
    if pure.is_absolute() or ".." in pure.parts:
        _fail(
            doc,
            where,
            f"{raw!r} leaves the output folder",
            "a relative path inside the output folder",
        )
    return pure


USD_SUFFIXES = (".usd", ".usda", ".usdc")


def spray_prototype_path(doc: YamlDocument, value: str) -> Path:
    """The spray prototype's USD file, relative to the scenario's folder; it must exist."""
    path = Path(value)
    if not path.is_absolute():
        path = doc.file.resolve().parent / path
    where = ("outputs", "usd", "spray_prototype")
    if path.suffix.lower() not in USD_SUFFIXES:
        _fail(doc, where, f"{value!r} is not a USD file", "one of " + ", ".join(USD_SUFFIXES))
    if not path.is_file():
        _fail(doc, where, f"no such file: {path}", "a USD file relative to the scenario")
    problem = usd_prototype_problem(path)
    if problem:
        _fail(doc, where, f"{path}: {problem}", "a USD file with a defaultPrim")
    return path


def usd_prototype_problem(path: Path) -> str:
    """Why USD cannot reference ``path``'s default prim as a prototype ('' if it can)."""
    from pxr import Sdf, Tf  # only for a scenario that names a prototype

    try:
        layer = Sdf.Layer.FindOrOpen(str(path))
    except Tf.ErrorException as exc:
        return f"USD cannot open it ({faults.library_messages(exc)[0]})"
    if layer is None:
        return "USD cannot open it"
    if not layer.defaultPrim or not layer.GetPrimAtPath(
        Sdf.Path.absoluteRootPath.AppendChild(layer.defaultPrim)
    ):
        return "it has no defaultPrim to reference"
    return ""


def check_outputs_named(doc: YamlDocument, data: dict[str, Any]) -> dict[str, Any]:
    """The outputs with every format the scenario's ``outputs:`` does not name turned off.

    Omitting ``outputs`` writes EXR, USD and the motion tables; giving it writes
    only the formats it names (and of those, only the ones not ``enabled: false``).
    """
    given = doc.data.get("outputs")
    if given is None:
        return data["outputs"]
    if not given:
        _fail(
            doc,
            ("outputs",),
            "names no output format",
            "one or more of exr, usd and motion; omit outputs to write all three",
        )
    return {
        kind: spec if kind in given else {**spec, "enabled": False}
        for kind, spec in data["outputs"].items()
    }


SPRAY_RANGES = (
    "bow_speed_fraction",
    "bow_polar_angle",
    "bow_splay_angle",
    "side_speed_fraction",
    "side_polar_angle",
    "side_splay_angle",
    "droplet_radius",
)


def check_spray(doc: YamlDocument, spray: dict[str, Any]) -> None:
    """Ranges [low, high] with low <= high; a stern cone that points above the horizon."""
    for key in SPRAY_RANGES:
        lo, hi = spray[key]
        if lo > hi:
            _fail(doc, ("spray", key), f"low {lo} is above high {hi}", "[low, high], low <= high")
    if spray["stern_cone_angle"] >= spray["stern_elevation"]:
        where = (
            "stern_cone_angle"
            if "stern_cone_angle" in doc.data.get("spray", {})
            else ("stern_elevation")
        )
        _fail(
            doc,
            ("spray", where),
            f"a stern cone of half-angle {spray['stern_cone_angle']} deg around an axis "
            f"{spray['stern_elevation']} deg above the horizon sends droplets downward",
            "stern_cone_angle < stern_elevation",
        )
