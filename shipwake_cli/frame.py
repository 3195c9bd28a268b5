"""The data model in the middle: one computed frame, handed from the pipeline to the writers.

Writers (EXR, USD, previews) read only these classes; the physics never sees
them. All positions are world coordinates, right-handed, Z-up, metres.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from shipwake_cli.grid import Grid

SURFACE_CHANNELS = ("height", "wake", "dx", "dy", "foam")
"""The per-pixel fields of a frame, in the order the EXR writer lists them."""


@dataclass(frozen=True, eq=False)
class SurfaceFields:
    """Per-pixel fields on the world grid, each (ny, nx) float32.

    height : vertical displacement of the vertex at the pixel centre, metres
        (ocean plus ship waves, positive up)
    wake : the ship waves alone, metres
    dx, dy : horizontal (choppy) displacement of that vertex, metres
    foam : foam coverage, 0 to 1
    """

    height: np.ndarray
    wake: np.ndarray
    dx: np.ndarray
    dy: np.ndarray
    foam: np.ndarray

    @classmethod
    def zeros(cls, shape: tuple[int, int]) -> SurfaceFields:
        return cls(*(np.zeros(shape, np.float32) for _ in SURFACE_CHANNELS))

    def channels(self) -> dict[str, np.ndarray]:
        """The fields by EXR channel name."""
        return {name: getattr(self, name) for name in SURFACE_CHANNELS}


@dataclass(frozen=True, eq=False)
class HullMesh:
    """A hull in its ship frame: x forward (bow at +x), y to port, z up, metres.

    The waterline is z = 0 and the ship's reference point (where the track
    puts it) is the origin, mid-length on the centre line.

    vertices_m : (n, 3) float32; faces : (m, 3) int32 vertex indices, counter-clockwise
    seen from outside
    """

    vertices_m: np.ndarray
    faces: np.ndarray


def attitude_matrix(yaw_rad: np.ndarray, pitch_rad: np.ndarray, roll_rad: np.ndarray) -> np.ndarray:
    """``Rz(yaw) Ry(pitch) Rx(roll)``: (..., 3, 3) rotations (yaw here includes the heading).

    The attitude convention of :meth:`ShipState.pose` (x forward, y to port, z up;
    roll + starboard-down, pitch + bow-down), shared with the physics of ship motion.
    """
    cz, sz = np.cos(yaw_rad), np.sin(yaw_rad)
    cy, sy = np.cos(pitch_rad), np.sin(pitch_rad)
    cx, sx = np.cos(roll_rad), np.sin(roll_rad)
    rows = [
        [cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx],
        [sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx],
        [-sy, cy * sx, cy * cx],
    ]
    shape = np.broadcast(cz, cy, cx).shape
    return np.stack(
        [np.stack([np.broadcast_to(v, shape) for v in row], axis=-1) for row in rows], axis=-2
    )


@dataclass(frozen=True)
class ShipMotion:
    """A ship's motion in the waves about its track position (see docs/motion.md).

    surge_m, sway_m, heave_m : along the ship's x (forward), y (port) and the vertical, metres
    roll_rad, pitch_rad, yaw_rad : about x (+ starboard-down), y (+ bow-down), z (+ to port), rad
    """

    surge_m: float = 0.0
    sway_m: float = 0.0
    heave_m: float = 0.0
    roll_rad: float = 0.0
    pitch_rad: float = 0.0
    yaw_rad: float = 0.0


@dataclass(frozen=True)
class ShipState:
    """Where a ship is at a frame's time.

    position_m : world x, y of the ship's reference point (mid-waterline) on its track, metres
    heading_rad : direction of travel, counter-clockwise from +x
    velocity_mps : world velocity along the track, m/s
    motion : its motion in the waves about that point (zero when off)
    """

    name: str
    position_m: tuple[float, float]
    heading_rad: float
    velocity_mps: tuple[float, float]
    motion: ShipMotion = field(default_factory=ShipMotion)

    @property
    def speed_mps(self) -> float:
        return float(np.hypot(*self.velocity_mps))

    @property
    def yaw_rad(self) -> float:
        """Orientation about the vertical: heading plus yaw motion, rad."""
        return self.heading_rad + self.motion.yaw_rad

    def pose(self) -> tuple[np.ndarray, np.ndarray]:
        """World translation (3,) of the moving reference point and attitude (3, 3).

        A ship-frame point p (x forward, y to port, z up) is at ``t + R p``:
        ``R = Rz(heading + yaw) Ry(pitch) Rx(roll)``, ``t`` the track position
        plus surge and sway turned by the heading, and heave up.
        """
        m = self.motion
        c, s = np.cos(self.heading_rad), np.sin(self.heading_rad)
        x = self.position_m[0] + c * m.surge_m - s * m.sway_m
        y = self.position_m[1] + s * m.surge_m + c * m.sway_m
        rotation = attitude_matrix(self.yaw_rad, m.pitch_rad, m.roll_rad)
        return np.array([x, y, m.heave_m], dtype=np.float64), rotation


@dataclass(frozen=True, eq=False)
class SprayParticles:
    """The live spray droplets of one ship at a frame's time.

    ids : (n,) int64, stable across frames (a droplet keeps its id; ids never come back)
    positions_m : (n, 3) float32 world positions
    velocities_mps : (n, 3) float32 world velocities
    radii_m : (n,) float32 droplet radii
    """

    ship: str
    ids: np.ndarray
    positions_m: np.ndarray
    velocities_mps: np.ndarray
    radii_m: np.ndarray

    @classmethod
    def empty(cls, ship: str) -> SprayParticles:
        return cls(
            ship,
            np.zeros(0, np.int64),
            np.zeros((0, 3), np.float32),
            np.zeros((0, 3), np.float32),
            np.zeros(0, np.float32),
        )

    def __len__(self) -> int:
        return int(self.ids.shape[0])


@dataclass(frozen=True, eq=False)
class OceanTileFields:
    """The ambient ocean on its periodic tile at a frame's time (no ship waves).

    All arrays are (n, n) float32 (``normal`` is (n, n, 3)) on the tile's own
    grid, which repeats with period ``tile_size_m`` along world x and y:

    * index ``[i, j]`` (row i, column j) is the centre of tile cell (i, j), the
      point ``x = (j + 1/2) d``, ``y = (i + 1/2) d`` with ``d = tile_size_m / n``;
      rows run along **+y** (unlike :class:`~shipwake_cli.grid.Grid`, whose
      row 0 is north), columns along +x: the layout of ``numpy.fft``.
    * cell ``(0, 0)`` has its south-west corner on the world origin; the world
      point (x, y) lies in cell ``(floor((y mod S) / d), floor((x mod S) / d))``.
      (Blender's cache reader centres pixels in their cells; the world grid's
      tile, :class:`~shipwake_cli.physics.ocean.TileFields`, samples the
      corners ``(i d, j d)`` instead.)

    tile_size_m : the tile's edge S, metres
    height_m : vertical displacement, metres (positive up)
    dx_m, dy_m : horizontal (choppy) displacement along world x and y, metres
    foam : foam coverage, 0 to 1
    normal : unit surface normal in world axes (x, y, z), z > 0
    """

    tile_size_m: float
    height_m: np.ndarray
    dx_m: np.ndarray
    dy_m: np.ndarray
    foam: np.ndarray
    normal: np.ndarray

    @property
    def n(self) -> int:
        """Grid points along each tile edge."""
        return int(self.height_m.shape[0])

    @classmethod
    def flat(cls, tile_size_m: float, n: int) -> OceanTileFields:
        """Calm water: zero displacement and foam, normals straight up."""
        zero = np.zeros((n, n), np.float32)
        normal = np.zeros((n, n, 3), np.float32)
        normal[..., 2] = 1.0
        return cls(float(tile_size_m), zero, zero.copy(), zero.copy(), zero.copy(), normal)


@dataclass(frozen=True, eq=False)
class Frame:
    """Everything computed for one frame.

    frame : the frame number; time_s : (frame - start_frame) / fps, seconds
    simulated : which parts are simulated ("ocean", "wake", "spray"), by status
    ocean_tile : the ambient ocean tile's fields (filled when an output needs
        them, e.g. ``outputs.exr.layout: blender``), else None
    """

    frame: int
    time_s: float
    grid: Grid
    surface: SurfaceFields
    ships: tuple[ShipState, ...] = ()
    spray: tuple[SprayParticles, ...] = ()
    simulated: dict[str, str] = field(default_factory=dict)
    ocean_tile: OceanTileFields | None = None
