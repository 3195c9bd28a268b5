"""Scenario ships -> physics inputs: tracks, hull dimensions and hull meshes."""

from __future__ import annotations

import numpy as np

from shipwake_cli.frame import HullMesh
from shipwake_cli.physics.hull import HullDims
from shipwake_cli.physics.track import Track
from shipwake_cli.scenario.model import Scenario, ShipSpec, TrackSpec


def build_track(spec: TrackSpec) -> Track:
    """The kinematics of a scenario track."""
    if spec.waypoints is not None:
        times = np.array([w.t for w in spec.waypoints])
        points = np.array([[w.x, w.y] for w in spec.waypoints])
        return Track.from_waypoints(times, points, extend_back=spec.extend_back)
    assert spec.start is not None and spec.heading is not None and spec.speed is not None
    return Track.straight(
        spec.start,
        spec.heading,
        spec.speed,
        start_time_s=spec.start_time,
        extend_back=spec.extend_back,
    )


def build_tracks(ships: tuple[ShipSpec, ...]) -> dict[str, Track]:
    return {ship.name: build_track(ship.track) for ship in ships}


def hull_dims(ship: ShipSpec) -> HullDims:
    """The ship's resolved waterline length, beam and draught (the loader fills them)."""
    assert ship.length is not None and ship.beam is not None and ship.draft is not None
    return HullDims(ship.length, ship.beam, ship.draft)


def load_ship_hull(ship: ShipSpec):  # -> hulls.LoadedHull; trimesh is imported lazily
    """The ship's hull mesh read from its file with its axis and unit options."""
    from shipwake_cli import hulls

    assert ship.hull is not None
    return hulls.load_hull(
        ship.hull,
        up_axis=ship.hull_up_axis,
        forward_axis=ship.hull_forward_axis,
        unit_scale=ship.hull_unit_scale,
        waterline_z_m=ship.hull_waterline_z,
    )


def proxy_mesh(ship: ShipSpec) -> HullMesh:
    """A stand-in hull with the ship's length, beam and draught."""
    from shipwake_cli import hulls

    return hulls.proxy_hull(hull_dims(ship)).mesh


def hull_meshes(scenario: Scenario) -> dict[str, HullMesh]:
    """Every ship's hull for the writers and the preview: its mesh file, or a proxy."""
    return {
        ship.name: load_ship_hull(ship).mesh if ship.hull is not None else proxy_mesh(ship)
        for ship in scenario.ships
    }


def writer_hulls(scenario: Scenario) -> dict[str, HullMesh]:
    """The hulls for the writers: the ships' mesh files, and proxies only if a writer draws
    them (USD), since building a proxy imports the mesh library (half a second)."""
    if scenario.outputs.usd.enabled:
        return hull_meshes(scenario)
    return {ship.name: load_ship_hull(ship).mesh for ship in scenario.ships if ship.hull}
