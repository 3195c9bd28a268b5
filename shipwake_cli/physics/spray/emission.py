"""Spray emission: which droplets a ship launches, where, when and how fast.

Time is cut into emission steps of ``1 / (fps * substeps)`` seconds, step
``n`` covering ``[n dt, (n + 1) dt)`` (t = 0 at the clock's start frame;
steps before it are negative). Each (ship, emitter, step) has its own
counter-based random stream, numpy's Philox keyed by
``(seed, tag | ship index | emitter | step)``, so a step's droplets are the
same whichever frames were computed before, and one emitter's droplets do not
change when another emitter's rate does. The stream's first uniform rounds
the step's expected count ``R dt`` stochastically; the next six per droplet
give its birth time in the step, its place on the emitter, its launch speed,
polar angle, azimuth (splay, or the cone's two angles) and radius.

Steps are computed a frame interval (``substeps`` steps) at a time
(:func:`emit_block`); a window of births is the concatenation of its blocks.
"""

from __future__ import annotations

from collections.abc import Mapping, MutableMapping
from dataclasses import dataclass, fields

import numpy as np

from shipwake_cli.physics.motion import HullMotion, rigid_motion
from shipwake_cli.physics.spray import emitters as em
from shipwake_cli.physics.track import Track

INDEX_BITS, STEP_BITS, EMITTER_BITS, SHIP_BITS = 14, 36, 2, 11
"""Id layout, low to high: index in step, step + 2^35, emitter, ship index (63 bits)."""
MAX_PER_STEP = (1 << INDEX_BITS) - 1
"""Most droplets one emitter emits in one step."""
STEP_OFFSET = 1 << (STEP_BITS - 1)
MAX_SHIPS = 1 << SHIP_BITS
RNG_TAG = 0x53
"""High byte of the Philox key's second word: keeps spray streams apart from other users."""
CAP_TAG = 0x54
"""The same for the stream that picks which droplets a capped step keeps."""
UNIFORMS_PER_DROPLET = 6
REFERENCE_SPEED_MPS = 10.0


@dataclass(frozen=True, eq=False)
class SprayShip:
    """One ship as the spray sees it.

    index : stable ship index (0 .. 2047), part of every id and random key
    length_m, beam_m, draft_m : waterline length, waterline beam, draught, metres
    motion : the hull's motion in the waves at any time (values and rates of
        :data:`~shipwake_cli.physics.motion.rao.DOFS`), which the emitters ride;
        None for a level hull
    """

    name: str
    index: int
    track: Track
    length_m: float
    beam_m: float
    draft_m: float
    motion: HullMotion | None = None


@dataclass(frozen=True)
class SprayParams:
    """Spray parameters (SI units; angles in degrees). See docs/spray.md for the reasoning.

    waterline_k : a = k L / 2 (the paper's k)
    min_speed_mps : no spray below this ship speed
    rate_exponent : p in R = rate L (U / 10 m/s)^p
    bow_rate, side_rate, stern_rate : droplets per second per metre of ship length at
        10 m/s (side_rate for both sides together)
    substeps : emission steps per frame
    lifetime_s : longest life of a droplet
    *_speed_fraction : (lo, hi) launch speed relative to the hull, as a fraction of U
    *_polar_deg : (lo, hi) launch angle from the vertical (bow and sides)
    *_splay_deg : (lo, hi) angle of the launch azimuth from the hull's aft tangent, outward
    stern_elevation_deg, stern_cone_deg : the stern cone's axis above the aft horizon,
        and its half-angle
    drag : linear air drag; drag_terminal_speed_mps : its terminal speed
    droplet_radius_m : (lo, hi), radii log-uniform between them
    max_particles : most droplets of one ship alive at once
    foam_splash_radius_m, foam_fade_s : the foam patch a landing leaves and how long it lasts
    """

    waterline_k: float = 0.985
    min_speed_mps: float = 2.0
    rate_exponent: float = 3.0
    bow_rate: float = 20.0
    side_rate: float = 10.0
    stern_rate: float = 8.0
    substeps: int = 4
    lifetime_s: float = 3.0
    bow_speed_fraction: tuple[float, float] = (0.5, 1.0)
    bow_polar_deg: tuple[float, float] = (20.0, 60.0)
    bow_splay_deg: tuple[float, float] = (10.0, 60.0)
    side_speed_fraction: tuple[float, float] = (0.2, 0.6)
    side_polar_deg: tuple[float, float] = (40.0, 75.0)
    side_splay_deg: tuple[float, float] = (20.0, 70.0)
    stern_speed_fraction: tuple[float, float] = (0.3, 0.8)
    stern_elevation_deg: float = 35.0
    stern_cone_deg: float = 25.0
    drag: bool = False
    drag_terminal_speed_mps: float = 6.5
    droplet_radius_m: tuple[float, float] = (0.02, 0.08)
    max_particles: int = 100_000
    foam_splash_radius_m: float = 0.5
    foam_fade_s: float = 1.0

    def __post_init__(self) -> None:
        pairs = [v for k, v in vars(self).items() if isinstance(v, tuple)]
        if any(lo > hi for lo, hi in pairs):
            raise ValueError("every (lo, hi) range needs lo <= hi")
        if self.substeps < 1 or self.lifetime_s <= 0 or self.droplet_radius_m[0] <= 0:
            raise ValueError("substeps >= 1, lifetime_s > 0 and radii > 0 are required")

    def rates_per_s(self, length_m: float, speed_mps: np.ndarray) -> np.ndarray:
        """Emission rate of (bow, port, starboard, stern) at ship speeds: (..., 4) per second."""
        u = np.asarray(speed_mps, dtype=np.float64)
        law = np.where(u >= self.min_speed_mps, (u / REFERENCE_SPEED_MPS) ** self.rate_exponent, 0)
        per_m = np.array([self.bow_rate, self.side_rate / 2, self.side_rate / 2, self.stern_rate])
        return law[..., None] * per_m * length_m

    def step_s(self, fps: float) -> float:
        """Length of one emission step, seconds."""
        return 1.0 / (fps * self.substeps)

    def step_budget(self, fps: float) -> int:
        """Most droplets (all emitters) one step may emit under the ``max_particles`` cap."""
        spanned = int(np.ceil(self.lifetime_s / self.step_s(fps) - 1e-9)) + 1
        return self.max_particles // spanned


@dataclass(frozen=True, eq=False)
class Births:
    """Droplets as they leave their emitters, sorted by birth time.

    emitter : (n,) emitter ids (spray_emitters.BOW ...); u_rad : ellipse parameter (NaN at
    the stern); local_m : (n, 2) emitter point in the ship frame; position_m : (n, 2) world
    x, y; velocity_mps : (n, 3) world initial velocity; relative_mps : (n, 3) launch velocity
    relative to the hull, world axes; ship_speed_mps : (n,) U at birth
    """

    ids: np.ndarray
    emitter: np.ndarray
    time_s: np.ndarray
    u_rad: np.ndarray
    local_m: np.ndarray
    position_m: np.ndarray
    velocity_mps: np.ndarray
    relative_mps: np.ndarray
    ship_speed_mps: np.ndarray
    radii_m: np.ndarray

    def __len__(self) -> int:
        return int(self.ids.shape[0])

    @classmethod
    def concat(cls, parts: list[Births]) -> Births:
        """Births one after the other."""
        names = [f.name for f in fields(cls)]
        return cls(**{n: np.concatenate([getattr(p, n) for p in parts]) for n in names})

    def take(self, index: slice | np.ndarray) -> Births:
        """A subset, in the given order."""
        return Births(**{f.name: getattr(self, f.name)[index] for f in fields(self)})


# -- ids and random streams ----------------------------------------------------


def make_ids(ship: int, emitter: np.ndarray, step: np.ndarray, index: np.ndarray) -> np.ndarray:
    """Stable droplet ids (int64 >= 0) from (ship index, emitter, step, index in step)."""
    step = np.asarray(step, dtype=np.int64)
    if np.any(np.abs(step) >= STEP_OFFSET):
        raise ValueError("emission step out of the id range")
    if not 0 <= ship < MAX_SHIPS:
        raise ValueError(f"ship index must be in 0..{MAX_SHIPS - 1}")
    return (
        (np.int64(ship) << (EMITTER_BITS + STEP_BITS + INDEX_BITS))
        | (np.asarray(emitter, np.int64) << (STEP_BITS + INDEX_BITS))
        | ((step + STEP_OFFSET) << INDEX_BITS)
        | np.asarray(index, np.int64)
    )


def decode_ids(ids: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(ship index, emitter, step, index in step) of droplet ids."""
    ids = np.asarray(ids, dtype=np.int64)
    index = ids & MAX_PER_STEP
    step = ((ids >> INDEX_BITS) & ((1 << STEP_BITS) - 1)) - STEP_OFFSET
    emitter = (ids >> (STEP_BITS + INDEX_BITS)) & ((1 << EMITTER_BITS) - 1)
    ship = ids >> (EMITTER_BITS + STEP_BITS + INDEX_BITS)
    return ship, emitter, step, index


def _stream_key(seed: int, ship: int, emitter: int, step: int, tag: int) -> np.ndarray:
    """The Philox key of one (seed, ship, emitter, step) stream: (2,) uint64."""
    word = (
        (tag << 56)
        | (ship << (EMITTER_BITS + STEP_BITS))
        | (emitter << STEP_BITS)
        | (step + STEP_OFFSET)
    )
    return np.array([seed % (1 << 64), word], dtype=np.uint64)


def step_generator(
    seed: int, ship: int, emitter: int, step: int, tag: int = RNG_TAG
) -> np.random.Generator:
    """The random stream of one (seed, ship, emitter, step): Philox with a derived key."""
    return np.random.Generator(np.random.Philox(key=_stream_key(seed, ship, emitter, step, tag)))


_FRESH = np.zeros(4, np.uint64)


class StepStreams:
    """One ship's (emitter, step) streams, drawn one at a time from a single generator.

    :meth:`at` re-keys the generator and returns it at the start of that stream:
    the same numbers as :func:`step_generator`'s, without building a Philox per
    stream (30 us each, mostly the bit generator's set-up; re-keying takes 4 us).
    The generator returned is valid until the next call.
    """

    def __init__(self, seed: int, ship: int, tag: int = RNG_TAG) -> None:
        self.seed, self.ship, self.tag = seed, ship, tag
        self._bits = np.random.Philox(key=_stream_key(seed, ship, 0, 0, tag))
        self._generator = np.random.Generator(self._bits)

    def at(self, emitter: int, step: int) -> np.random.Generator:
        """The generator at the first number of stream (emitter, step)."""
        self._bits.state = {  # a new Philox's state: counter 0, buffer empty
            "bit_generator": "Philox",
            "state": {
                "counter": _FRESH,
                "key": _stream_key(self.seed, self.ship, emitter, step, self.tag),
            },
            "buffer": _FRESH,
            "buffer_pos": 4,
            "has_uint32": 0,
            "uinteger": 0,
        }
        return self._generator


# -- emission --------------------------------------------------------------------


def _draw_steps(
    ship: SprayShip, params: SprayParams, seed: int, steps: np.ndarray, dt_s: float, budget: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Counts and uniforms of each step: (emitter, step, index, uniforms (n, 6))."""
    speed = ship.track.speed_mps((steps + 0.5) * dt_s)
    expected = params.rates_per_s(ship.length_m, speed) * dt_s
    counts = np.zeros(expected.shape, np.int64)
    streams = StepStreams(seed, ship.index)
    live = [(int(i), int(e)) for i, e in zip(*np.nonzero(expected > 0), strict=True)]
    for i, e in live:
        u = streams.at(e, int(steps[i])).random()
        counts[i, e] = min(MAX_PER_STEP, int(np.floor(expected[i, e] + u)))
    for i in np.flatnonzero(counts.sum(axis=1) > budget):
        # keep `budget` of the step's droplets, each equally likely, in its own stream
        g = step_generator(seed, ship.index, 0, int(steps[i]), CAP_TAG)
        counts[i] = g.multivariate_hypergeometric(counts[i], budget)
    drawn = [(i, e) for i, e in live if counts[i, e]]
    if not drawn:
        empty = np.zeros(0, np.int64)
        return empty, empty, empty, np.zeros((0, UNIFORMS_PER_DROPLET))
    blocks = []
    for i, e in drawn:
        g = streams.at(e, int(steps[i]))
        g.random()  # the count's uniform, drawn above
        blocks.append(g.random((int(counts[i, e]), UNIFORMS_PER_DROPLET)))
    rows, emitters = (np.array(v, np.int64) for v in zip(*drawn, strict=True))
    n = counts[rows, emitters]
    first = np.repeat(np.cumsum(n) - n, n)
    index = np.arange(int(n.sum()), dtype=np.int64) - first
    step = np.repeat(steps[rows].astype(np.int64), n)
    return np.repeat(emitters, n), step, index, np.concatenate(blocks)


def _between(lo_hi: tuple[float, float], fraction: np.ndarray) -> np.ndarray:
    return lo_hi[0] + (lo_hi[1] - lo_hi[0]) * fraction


def _launch_local(
    ship: SprayShip, params: SprayParams, emitter: np.ndarray, rnd: np.ndarray, speed: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Ellipse parameter, ship-frame emitter point and launch velocity relative to the hull."""
    a, b = em.waterline_ellipse_m(ship.length_m, ship.beam_m, params.waterline_k)
    delta = em.bow_half_angle_rad(ship.beam_m / ship.length_m)
    n = len(emitter)
    u = np.full(n, np.nan)
    local = np.zeros((n, 2))
    rel = np.zeros((n, 3))
    names = ("bow", "side", "side", "stern")
    for e in (em.BOW, em.PORT, em.STARBOARD):
        m = emitter == e
        r = rnd[m]
        if e == em.BOW:
            u[m] = em.bow_arc_parameter(delta, r[:, 1])
        else:
            u[m] = em.side_arc_parameter(a, b, delta, r[:, 1], np.full(len(r), e == em.PORT))
        local[m] = em.ellipse_points_m(a, b, u[m])
        splay = np.deg2rad(_between(getattr(params, f"{names[e]}_splay_deg"), r[:, 4]))
        d = em.splay_direction(a, b, u[m], splay)
        polar = np.deg2rad(_between(getattr(params, f"{names[e]}_polar_deg"), r[:, 3]))
        v0 = speed[m] * _between(getattr(params, f"{names[e]}_speed_fraction"), r[:, 2])
        rel[m] = em.launch_velocity_mps(v0, polar, np.arctan2(d[:, 1], d[:, 0]))
    m = emitter == em.STERN
    r = rnd[m]
    local[m] = em.stern_points_m(a, b, r[:, 1])
    cone = em.stern_cone_directions(
        np.deg2rad(params.stern_elevation_deg), np.deg2rad(params.stern_cone_deg), r[:, 3], r[:, 4]
    )
    rel[m] = (speed[m] * _between(params.stern_speed_fraction, r[:, 2]))[:, None] * cone
    return u, local, rel


def yaw_rate_rad_s(track: Track, t_s: np.ndarray, h_s: float = 1e-3) -> np.ndarray:
    """Turn rate of the heading, rad/s: (v x a) / |v|^2, 0 where the ship is at rest."""
    v = track.velocity_mps(t_s)
    acc = (track.velocity_mps(t_s + h_s) - track.velocity_mps(t_s - h_s)) / (2 * h_s)
    v2 = np.sum(v * v, axis=-1)
    cross = v[..., 0] * acc[..., 1] - v[..., 1] * acc[..., 0]
    return np.divide(cross, v2, out=np.zeros_like(v2), where=v2 > 0)


def _ride_hull(
    ship: SprayShip, t_b: np.ndarray, local: np.ndarray, rel_local: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Emitter points, their velocity from the hull's motion, launch velocities: level frame.

    In the heading-aligned level frame (x along the heading, z up): the emitter
    points (n, 2) carried by surge, sway, roll, pitch and yaw; the velocity
    (n, 3) that motion gives them; the launch velocities relative to the hull
    (n, 3) turned with its attitude. A level hull gives back its inputs.
    """
    if ship.motion is None:
        return local, np.zeros((len(t_b), 3)), rel_local
    values, rates = ship.motion(t_b)
    points = np.column_stack([local, np.zeros(len(local))])
    moved, velocity, attitude = rigid_motion(points, values, rates)
    return moved[:, :2], velocity, np.einsum("nij,nj->ni", attitude, rel_local)


def _rotate(xy: np.ndarray, heading: np.ndarray) -> np.ndarray:
    c, s = np.cos(heading), np.sin(heading)
    return np.stack([c * xy[:, 0] - s * xy[:, 1], s * xy[:, 0] + c * xy[:, 1]], axis=-1)


def emit_blocks(
    ship: SprayShip, params: SprayParams, seed: int, fps: float, blocks: list[int]
) -> dict[int, Births]:
    """The droplets born in each frame interval ``[block / fps, (block + 1) / fps)``, by time.

    Computed together (one vectorised pass), returned block by block; a block's
    droplets are the same whichever blocks are computed with it.
    """
    dt = params.step_s(fps)
    sub = params.substeps
    steps = (np.asarray(blocks, np.int64)[:, None] * sub + np.arange(sub)).reshape(-1)
    births = _emit_steps(ship, params, seed, dt, steps, params.step_budget(fps))
    owner = np.floor_divide(decode_ids(births.ids)[2], sub)
    edges = np.searchsorted(owner, [*blocks, blocks[-1] + 1] if blocks else [], side="left")
    return {b: births.take(slice(int(edges[i]), int(edges[i + 1]))) for i, b in enumerate(blocks)}


def emit_block(ship: SprayShip, params: SprayParams, seed: int, fps: float, block: int) -> Births:
    """Every droplet born in the frame interval ``[block / fps, (block + 1) / fps)``, by time."""
    return emit_blocks(ship, params, seed, fps, [block])[block]


def _emit_steps(
    ship: SprayShip, params: SprayParams, seed: int, dt: float, steps: np.ndarray, budget: int
) -> Births:
    emitter, step, index, rnd = _draw_steps(ship, params, seed, steps, dt, budget)
    t_b = (step + rnd[:, 0]) * dt
    order = np.argsort(t_b, kind="stable")
    emitter, step, index, rnd, t_b = (
        emitter[order],
        step[order],
        index[order],
        rnd[order],
        t_b[order],
    )
    track = ship.track
    vel = track.velocity_mps(t_b).reshape(-1, 2)
    heading = track.heading_rad(t_b).reshape(-1)
    speed = np.hypot(vel[:, 0], vel[:, 1])
    u, local, rel_local = _launch_local(ship, params, emitter, rnd, speed)
    placed, riding, rel_local = _ride_hull(ship, t_b, local, rel_local)
    offset = _rotate(placed, heading)
    omega = yaw_rate_rad_s(track, t_b).reshape(-1)
    rel = np.concatenate([_rotate(rel_local[:, :2], heading), rel_local[:, 2:]], axis=1)
    hull = np.stack([vel[:, 0] - omega * offset[:, 1], vel[:, 1] + omega * offset[:, 0]], axis=1)
    if ship.motion is None:
        hull = np.concatenate([hull, np.zeros((len(t_b), 1))], axis=1)
    else:
        hull = np.concatenate([hull + _rotate(riding[:, :2], heading), riding[:, 2:]], axis=1)
    lo, hi = params.droplet_radius_m
    return Births(
        ids=make_ids(ship.index, emitter, step, index),
        emitter=emitter,
        time_s=t_b,
        u_rad=u,
        local_m=local,
        position_m=track.position_m(t_b).reshape(-1, 2) + offset,
        velocity_mps=rel + hull,
        relative_mps=rel,
        ship_speed_mps=speed,
        radii_m=(lo * (hi / lo) ** rnd[:, 5]).astype(np.float32),
    )


def _blocks_wanted(fps: float, t_lo_s: float, t_hi_s: float) -> range:
    """The frame intervals whose droplets :func:`emit` reads for births in ``(t_lo_s, t_hi_s]``."""
    return range(int(np.floor(t_lo_s * fps)) - 1, int(np.floor(t_hi_s * fps)) + 2)


def blocks_to_emit(
    fps: float, t_lo_s: float, t_hi_s: float, blocks: Mapping[int, Births] | None = None
) -> list[int]:
    """The frame intervals :func:`emit` computes for ``(t_lo_s, t_hi_s]``: those not in ``blocks``.

    Interval ``b`` covers ``[b / fps, (b + 1) / fps)``, so its emitters ride the hull
    motion at frame times ``b / fps`` and ``(b + 1) / fps``.
    """
    have = blocks if blocks is not None else {}
    return [b for b in _blocks_wanted(fps, t_lo_s, t_hi_s) if b not in have]


def emit(
    ship: SprayShip,
    params: SprayParams,
    seed: int,
    fps: float,
    t_lo_s: float,
    t_hi_s: float,
    blocks: MutableMapping[int, Births] | None = None,
) -> Births:
    """Every droplet of ``ship`` born in ``(t_lo_s, t_hi_s]``, sorted by birth time.

    blocks : optional store of :func:`emit_block` results by block number, read
        and filled here (a cache: the result is the same with or without it)
    """
    wanted = _blocks_wanted(fps, t_lo_s, t_hi_s)
    store: MutableMapping[int, Births] = blocks if blocks is not None else {}
    missing = blocks_to_emit(fps, t_lo_s, t_hi_s, store)
    if missing:
        store.update(emit_blocks(ship, params, seed, fps, missing))
    both = Births.concat([store[b] for b in wanted])
    lo = int(np.searchsorted(both.time_s, t_lo_s, side="right"))
    hi = int(np.searchsorted(both.time_s, t_hi_s, side="right"))
    return both.take(slice(lo, hi))
