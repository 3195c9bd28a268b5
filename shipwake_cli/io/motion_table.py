"""``outputs.motion``: one CSV table per ship of where it is and how it lies, every frame.

File ``outputs.motion.path`` with ``{ship}`` replaced by the ship's name
(default ``motion/<ship>.csv``), UTF-8, ``\\n`` line ends, a header line, then
one row per frame of the scenario, in frame order::

    frame,t_s,x_m,y_m,z_m,roll_deg,pitch_deg,yaw_deg

* ``t_s``: the frame's time, ``(frame - start_frame) / fps``;
* ``x_m, y_m, z_m``: the world position (Z up) of the ship's mid-waterline
  reference point: its track position plus surge and sway, and heave;
* ``roll_deg`` (+ starboard-down), ``pitch_deg`` (+ bow-down): the ship's
  attitude ``Rz(yaw) Ry(pitch) Rx(roll)`` about its own axes (x forward, y to
  port, z up), the same rotation the USD transform carries;
* ``yaw_deg``: heading plus yaw motion, counter-clockwise from +x, unwrapped
  along the table (it runs past 180 instead of jumping to -180).

Numbers are written as Python's shortest round-trip decimal of the float64
values, so a table is the same bytes whichever frames a run computed. The
table always covers every frame of the scenario: the motion is a function of
the scenario and time alone, so frames a run did not compute (``--frames``,
``--resume``, a farm task) are computed here, and every run of a scenario
writes the same file.
"""

from __future__ import annotations

import math

import numpy as np

from shipwake_cli.frame import Frame, ShipState
from shipwake_cli.io.context import RunContext, record
from shipwake_cli.io.manifest import WrittenFile

COLUMNS = ("frame", "t_s", "x_m", "y_m", "z_m", "roll_deg", "pitch_deg", "yaw_deg")
SHIP_TOKEN = "{ship}"


def table_path(pattern: str, ship: str) -> str:
    """``motion/{ship}.csv`` for ship ``alpha`` -> ``motion/alpha.csv``."""
    return pattern.replace(SHIP_TOKEN, ship)


def pose_row(state: ShipState) -> tuple[float, float, float, float, float, float]:
    """(x, y, z, roll, pitch, yaw) of a ship: metres and radians (yaw not unwrapped)."""
    position, _ = state.pose()
    m = state.motion
    x, y, z = (float(v) for v in position)
    return (x, y, z, m.roll_rad, m.pitch_rad, state.yaw_rad)


def encode_table(frames: list[int], times_s: list[float], poses: np.ndarray) -> bytes:
    """The CSV bytes: ``poses`` (n, 6) of (x, y, z, roll, pitch, yaw) in m and rad."""
    yaw = np.unwrap(poses[:, 5]) if len(poses) else poses[:, 5]
    lines = [",".join(COLUMNS)]
    for i, frame in enumerate(frames):
        x, y, z, roll, pitch = (float(v) for v in poses[i, :5])
        values = (times_s[i], x, y, z, math.degrees(roll), math.degrees(pitch))
        cells = [str(frame), *(repr(float(v)) for v in values), repr(math.degrees(yaw[i]))]
        lines.append(",".join(cells))
    return ("\n".join(lines) + "\n").encode("utf-8")


def decode_table(data: bytes) -> tuple[list[str], np.ndarray]:
    """(header, rows) of a motion table; rows (n, 8) float64. ValueError if it does not parse."""
    text = data.decode("utf-8")
    lines = text.split("\n")
    if not text.endswith("\n") or len(lines) < 2:
        raise ValueError("not a newline-terminated table with a header")
    header = lines[0].split(",")
    rows = [line.split(",") for line in lines[1:-1]]
    if any(len(r) != len(header) for r in rows):
        raise ValueError("rows do not all have the header's number of columns")
    return header, np.array([[float(v) for v in r] for r in rows], dtype=np.float64).reshape(
        len(rows), len(header)
    )


class MotionTableWriter:
    """``outputs.motion``: a CSV per ship, written when the run finishes."""

    kind = "motion"

    def __init__(self, ctx: RunContext) -> None:
        self.ctx = ctx
        self.spec = ctx.scenario.outputs.motion
        self._seen: dict[int, tuple[ShipState, ...]] = {}

    def paths(self) -> dict[str, str]:
        return {s.name: table_path(self.spec.path, s.name) for s in self.ctx.scenario.ships}

    def planned_files(self) -> list[str]:
        return list(self.paths().values())

    def shared_files(self) -> list[str]:
        """Every run of the scenario writes the same tables (farm tasks included)."""
        return self.planned_files()

    def frame_files(self, frame: int) -> list[str]:
        return []

    def frame_is_done(self, frame: int) -> bool:
        return True  # the tables are computed at the end for every frame

    def needs_all_frames(self) -> bool:
        return False

    def reads_frames(self) -> bool:
        """The tables come from the scenario alone: a run of only them computes no surface."""
        return False

    def write_frame(self, frame: Frame) -> list[WrittenFile]:
        self._seen[frame.frame] = frame.ships
        return []

    def _ships_at(self, frame: int) -> tuple[ShipState, ...]:
        """The ships of a frame: as the run computed them, or computed here."""
        if frame in self._seen:
            return self._seen[frame]
        if self.ctx.ship_states is None:
            raise ValueError(f"the run gives the motion tables no ship states for frame {frame}")
        return self.ctx.ship_states(self.ctx.scenario.time.time_s(frame))

    def finish(self) -> list[WrittenFile]:
        scenario = self.ctx.scenario
        if not scenario.ships:
            return []
        frames = list(scenario.time.frame_numbers)
        times = [scenario.time.time_s(f) for f in frames]
        poses = {s.name: np.zeros((len(frames), 6)) for s in scenario.ships}
        for i, frame in enumerate(frames):
            for state in self._ships_at(frame):
                poses[state.name][i] = pose_row(state)
        self._seen.clear()
        return [
            record(self.ctx.outdir, rel, encode_table(frames, times, poses[name]), self.kind, None)
            for name, rel in self.paths().items()
        ]
