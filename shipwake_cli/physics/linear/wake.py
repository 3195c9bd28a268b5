"""Physically exact ship waves: linear theory of a moving pressure patch (wake model ``linear``).

Each ship is a pressure patch on the surface (:mod:`linear_pressure`) moving
along its :class:`~shipwake_cli.physics.track.Track`. The surface answers by
linear potential flow with a small Rayleigh damping, solved mode by mode in
Fourier space with the exact step of :mod:`linear_spectral`; curved tracks,
speed changes, finite depth and several ships (whose waves add) all follow from
the same equations. docs/validation/linear.md derives and checks it.

How a frame is made, per ship:

* **Straight track.** A ship that has run straight at constant speed forever
  (``Track.straight``) has an analytic steady state in Fourier space; every
  frame is that spectrum times the phase of the ship's position, then one
  inverse FFT. No time stepping, no pre-roll.
* **Any other track.** With ``extend_back`` the ship came along the straight
  line of its first velocity before its first waypoint (without, it lay at
  rest there), so the state at the first waypoint is analytic (exact). From
  there the state is stepped on a fixed grid of times t_a + j h up to the last
  waypoint; a frame between grid times takes one extra step from the grid
  state before it, which is not kept, and after the last waypoint, where the
  track is straight again, one exact step from the state at the last waypoint.
  So a frame depends on the scenario and its time only, not on which frames
  were computed before.
* **Cold start (a chunk of frames run alone).** Damping forgets the past as
  e^{-eps T}: the memory time is T_mem = ln(1/memory_tolerance)/eps. A chunk
  whose first frame is at t starts at the last grid time before t - T_mem (or
  at the first waypoint, exactly, if that is later) from the analytic steady
  state of the ship's motion at that instant, and steps to t: its frames
  differ from those of a full run by about memory_tolerance times the wake.
  The pre-roll costs at most T_mem / h + 1 steps.

The static depression -p/(rho g) under the hull is removed from the output by
default (the hull covers it; ``include_static_depression`` keeps it).
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np

from shipwake_cli.grid import Grid
from shipwake_cli.physics.constants import RHO_SEA_WATER, G
from shipwake_cli.physics.linear import domain as dom
from shipwake_cli.physics.linear.pressure import SHAPES, footprint_volume_pa_m2, pressure_transform
from shipwake_cli.physics.linear.spectral import (
    Lattice,
    exact_step,
    sample_field,
    steady_modes,
    surface_modes,
)
from shipwake_cli.physics.track import Track


@dataclass(frozen=True, kw_only=True)
class PressureShip:
    """One ship as a pressure patch.

    track : its kinematics
    length_m, beam_m : footprint length L (along the heading) and beam B, metres
    shape : ``"paraboloid"`` (p0 (1 - (2x'/L)^2 - (2y'/B)^2) where positive; the
        default: its sharp ends radiate like a hull) or ``"gaussian"``
        (p0 exp(-pi^2 ((x'/L)^2 + (y'/B)^2)); a long one makes almost no waves)
    p0_pa : peak pressure, Pa (``from_draught`` sets it to rho g draught)
    """

    track: Track
    length_m: float
    beam_m: float
    p0_pa: float
    shape: str = "paraboloid"

    def __post_init__(self) -> None:
        if self.shape not in SHAPES:
            raise ValueError(f"unknown pressure shape {self.shape!r}; expected one of {SHAPES}")
        if not (self.length_m > 0 and self.beam_m > 0):
            raise ValueError("a pressure patch needs a positive length and beam")

    @classmethod
    def from_draught(
        cls,
        track: Track,
        length_m: float,
        beam_m: float,
        draught_m: float,
        *,
        shape: str = "paraboloid",
        rho_kg_m3: float = RHO_SEA_WATER,
        g_mps2: float = G,
    ) -> PressureShip:
        """A patch whose peak pressure is rho g draught (the default p0)."""
        p0 = rho_kg_m3 * g_mps2 * draught_m
        return cls(track=track, length_m=length_m, beam_m=beam_m, p0_pa=p0, shape=shape)


@dataclass(frozen=True, kw_only=True)
class LinearParams:
    """Parameters of the linear wave model (all SI).

    damping_per_s : Rayleigh damping rate eps, 1/s. None (default) sets it from
        ``wake_decay_wavelengths``: eps = g / (4 pi n U) with U the fastest
        ship's top speed, so that its transverse waves decay by 1/e over n of
        their wavelengths 2 pi U^2/g (the decay along the track is
        e^{-2 eps x / U}). Not the eps_h of the height formula, nor the
        waterline beam ratio.
    wake_decay_wavelengths : n above (default 3).
    rho_kg_m3 : water density (1025).
    depth_m : water depth, metres; None (default) for deep water.
    include_static_depression : keep -p/(rho g) under the hull in the output
        (default False: the hull covers it).
    wrap_tolerance : a ship's FFT domain holds all its waves down to this
        fraction of their emitted amplitude (default 1e-3): it sets the domain
        size through the horizon ln(1/wrap_tolerance)/eps.
    memory_tolerance : a cold-started chunk forgets its approximate start to
        this fraction (default 1e-5): it sets the pre-roll
        T_mem = ln(1/memory_tolerance)/eps.
    max_phase_error_rad : on curved tracks, the largest phase error of the
        forcing within one step at the largest strongly forced wavenumber
        (default 0.05, about 1% of the peak height on a 100 m hull turning at
        2 deg/s); see :func:`linear_domain.auto_time_step_s`. The step is
        exact on straight runs whatever |k.U| h.
    max_step_s : upper bound on the step on curved tracks, seconds (default 1).
    resolve_tolerance : each ship's lattice holds every mode its footprint's
        transform forces above this fraction of its peak (default 1e-3): it sets
        the lattice cell (:func:`linear_domain.needed_cell_m`), a whole multiple
        of the output cell, and the field is resampled onto the output pixels.
    lattice_cell_m : the lattice cell instead, metres (rounded down to a whole
        multiple of the output cell, at least one); None (default): from
        ``resolve_tolerance``. For studies of the cut; not a scenario key.
    extra_padding_m : added to every side of each ship's FFT domain (default 0).
    max_fft_cells : largest FFT domain per axis before giving up; None (default): no cap.
    fft_workers : scipy.fft workers (default -1: all cores).
    g_mps2 : gravity (9.81).
    """

    damping_per_s: float | None = None
    wake_decay_wavelengths: float = 3.0
    rho_kg_m3: float = RHO_SEA_WATER
    depth_m: float | None = None
    include_static_depression: bool = False
    wrap_tolerance: float = 1e-3
    memory_tolerance: float = 1e-5
    max_phase_error_rad: float = 0.05
    max_step_s: float = 1.0
    resolve_tolerance: float = 1e-3
    lattice_cell_m: float | None = None
    extra_padding_m: float = 0.0
    max_fft_cells: int | None = None
    fft_workers: int = -1
    g_mps2: float = G


def resolve_damping_per_s(ships: Sequence[PressureShip], params: LinearParams) -> float:
    """The damping rate eps in use, 1/s (see ``LinearParams.damping_per_s``)."""
    if params.damping_per_s is not None:
        if params.damping_per_s <= 0:
            raise ValueError("damping_per_s must be positive")
        return float(params.damping_per_s)
    speed = max([dom.max_speed_mps(s.track) for s in ships], default=0.0)
    speed = max(speed, 0.5)
    return float(params.g_mps2 / (4.0 * np.pi * params.wake_decay_wavelengths * speed))


def memory_time_s(damping_per_s: float, tolerance: float) -> float:
    """Time after which the damping has forgotten a state to ``tolerance``: ln(1/tol)/eps."""
    return float(np.log(1.0 / tolerance) / damping_per_s)


HELD_BYTES_PER_MODE = 96
"""Kept per lattice mode by a ship on a curved track (measured 76: mode constants, decay
and forcing caches, the state), rounded up."""

HELD_BYTES_PER_MODE_STRAIGHT = 48
"""Kept per lattice mode by a ship on a straight track (measured 40)."""

WORK_BYTES_PER_MODE = 144
"""Temporaries per mode while a curved-track frame is stepped (measured 110-125)."""

WORK_BYTES_PER_MODE_STRAIGHT = 48
"""Temporaries per mode while a straight-track frame is made (measured 32-36)."""


@dataclass(frozen=True)
class LatticePlan:
    """One ship's periodic lattice, decided before anything is allocated.

    shape : (ny, nx) lattice cells
    refine : output cells per lattice cell (1: the lattice is the output grid's)
    cell_m : (dx, dy) lattice cell, metres (dy < 0, as on the world grid)
    horizon_s, factor, margin_m : the wave region's horizon, group factor and
        margin (:func:`linear_domain.influence_bounds_m`)
    straight : the track is one straight run (analytic frames, no stepping)
    """

    shape: tuple[int, int]
    refine: int
    cell_m: tuple[float, float]
    horizon_s: float
    factor: float
    margin_m: float
    straight: bool

    @property
    def modes(self) -> int:
        """Complex modes on the half plane of the real FFT."""
        return self.shape[0] * (self.shape[1] // 2 + 1)

    @property
    def held_bytes(self) -> int:
        """What the ship keeps between frames: per-mode constants, caches and its state."""
        return self.modes * (HELD_BYTES_PER_MODE_STRAIGHT if self.straight else HELD_BYTES_PER_MODE)

    def working_bytes(self, grid: Grid) -> int:
        """The temporaries of one frame: a step's or steady state's arrays, the resampling's."""
        per_mode = WORK_BYTES_PER_MODE_STRAIGHT if self.straight else WORK_BYTES_PER_MODE
        rows = min(grid.ny, self.refine * self.shape[0])
        half_plane = rows * (self.shape[1] // 2 + 1) * 8  # after the pass along y
        along_x = rows * (self.shape[1] + grid.nx) * 4  # one residue's pass, the block
        return self.modes * per_mode + half_plane + along_x


def linear_wake_bytes(plans: Sequence[LatticePlan], grid: Grid) -> int:
    """Peak bytes of the linear wake: every ship's lattice kept, one ship's frame at a time."""
    if not plans:
        return 0
    return sum(p.held_bytes for p in plans) + max(p.working_bytes(grid) for p in plans)


def plan_lattice(grid: Grid, ship: PressureShip, params: LinearParams, eps: float) -> LatticePlan:
    """The lattice a ship's waves need on ``grid`` (cheap: no lattice is allocated).

    The cell is the largest whole multiple of the grid's cell that still holds
    every mode the footprint forces above ``resolve_tolerance``
    (:func:`linear_domain.needed_cell_m`), or the grid's cell if that is finer
    than needed; the size holds the region the waves occupy. Raises
    :class:`linear_domain.LatticeTooLarge` beyond ``max_fft_cells`` per axis.
    """
    track = ship.track
    u_max = dom.max_speed_mps(track)
    k_t = dom.transverse_wavenumber(u_max, params.depth_m, params.g_mps2)
    wavelength = 2.0 * np.pi / k_t if k_t > 0 else 2.0 * np.pi * u_max**2 / params.g_mps2
    needed = params.lattice_cell_m
    if needed is None:
        needed = dom.needed_cell_m(ship.length_m, ship.beam_m, ship.shape, params.resolve_tolerance)
    refine = dom.lattice_refinement(needed, grid.cell_size_m)
    cell = refine * grid.cell_size_m
    factor = dom.group_factor(params.depth_m, u_max, params.g_mps2)
    horizon = memory_time_s(eps, params.wrap_tolerance)
    margin = 0.5 * max(ship.length_m, ship.beam_m) + wavelength + 2 * cell
    margin += params.extra_padding_m
    shape = dom.lattice_shape(track, cell, horizon, factor, margin, params.max_fft_cells)
    cell_m = (refine * grid.cell_m[0], refine * grid.cell_m[1])
    return LatticePlan(shape, refine, cell_m, horizon, factor, margin, dom.is_straight(track))


def plan_linear_wake(
    grid: Grid, ships: Sequence[PressureShip], params: LinearParams
) -> list[LatticePlan]:
    """Every ship's lattice (see :func:`plan_lattice`), with the damping the model will use."""
    eps = resolve_damping_per_s(ships, params)
    return [plan_lattice(grid, s, params, eps) for s in ships]


def damping_that_fits(
    grid: Grid, ship: PressureShip, params: LinearParams, eps: float
) -> float | None:
    """A damping rate at which the ship's lattice fits ``max_fft_cells``, 1/s (None: none does).

    The lattice's extent is affine in 1/eps, so scaling eps by the ratio of the
    cells needed to the limit approaches the smallest such rate from below.
    """
    trial = eps
    for _ in range(60):
        try:
            plan_lattice(grid, ship, params, trial)
            return trial
        except dom.LatticeTooLarge as exc:
            trial *= max(1.02, exc.cells / exc.max_cells)
    return None


class _ShipWake:
    """The waves of one ship on its own periodic lattice."""

    def __init__(self, grid: Grid, ship: PressureShip, params: LinearParams, eps: float) -> None:
        track = ship.track
        self.grid, self.ship, self.params = grid, ship, params
        self.plan = plan_lattice(grid, ship, params, eps)
        self.factor, self.horizon_s = self.plan.factor, self.plan.horizon_s
        self.margin_m = self.plan.margin_m
        self.lattice = Lattice(
            self.plan.shape, self.plan.cell_m, eps, params.depth_m, params.g_mps2
        )
        self.straight = self.plan.straight
        self.t_a, self.t_end = float(track.times_s[0]), float(track.times_s[-1])
        self.memory_s = memory_time_s(eps, params.memory_tolerance)
        self.n_steps, self.step_s = 0, 0.0
        if not self.straight:
            h = dom.auto_time_step_s(
                track,
                dom.forced_wavenumber(ship.length_m, ship.beam_m, self.lattice.k_max_rad_m),
                0.5 * max(ship.length_m, ship.beam_m),
                params.max_phase_error_rad,
                params.max_step_s,
            )
            self.n_steps = max(1, int(np.ceil((self.t_end - self.t_a) / h - 1e-9)))
            self.step_s = (self.t_end - self.t_a) / self.n_steps
        self._pq: dict[float, np.ndarray] = {}
        self._transfer: dict[tuple[float, float, float], np.ndarray] = {}
        self._j = -1
        self._state: tuple[np.ndarray, np.ndarray] | None = None
        self.steps_taken = 0

    # -- forcing ----------------------------------------------------------------

    def _forcing(self, heading_rad: float) -> np.ndarray:
        """-P^/(rho g) at a heading, with the k = 0 and Nyquist modes off: float32.

        The last two headings are kept (a step needs both of its ends).
        """
        if heading_rad not in self._pq:
            s, lat, p = self.ship, self.lattice, self.params
            pq = pressure_transform(
                lat.kx_m, lat.ky_m, heading_rad, s.length_m, s.beam_m, s.shape, s.p0_pa
            )
            pq *= lat.forcing_mask
            pq *= np.float32(-1.0 / (p.rho_kg_m3 * p.g_mps2))
            if len(self._pq) > 1:
                self._pq.pop(next(iter(self._pq)))
            self._pq[heading_rad] = pq
        return self._pq[heading_rad]

    def _q(self, t_s: float, heading_rad: float | None = None) -> np.ndarray:
        """zeta_eq^ at time t (heading at t unless given): complex64."""
        track = self.ship.track
        if heading_rad is None:
            heading_rad = float(track.heading_rad(t_s))
        return self._forcing(heading_rad) * self.lattice.phase(
            track.position_m(t_s), self.grid.origin_m
        )

    def _line_transfer(self, velocity: np.ndarray, heading_rad: float) -> np.ndarray:
        """zeta^ / phase(X) of a ship straight at ``velocity`` forever (output convention)."""
        key = (float(velocity[0]), float(velocity[1]), heading_rad)
        if key not in self._transfer:
            pq = self._forcing(heading_rad).astype(np.complex64)
            c, d = steady_modes(self.lattice, pq, velocity)
            zeta = surface_modes(c, d)
            if self.params.include_static_depression:
                zeta[0, 0] = self._static_mean()
            else:
                zeta -= pq
            if len(self._transfer) > 2:
                self._transfer.clear()
            self._transfer[key] = zeta
        return self._transfer[key]

    def _before_start_spectrum(self, t_s: float) -> np.ndarray:
        """zeta^ at a time on the ship's straight run (before its first waypoint, or always)."""
        track = self.ship.track
        t_line = min(t_s, self.t_a - 1.0) if not self.straight else t_s
        velocity = track.velocity_mps(t_line)
        transfer = self._line_transfer(velocity, float(track.heading_rad(t_line)))
        return transfer * self.lattice.phase(track.position_m(t_s), self.grid.origin_m)

    # -- stepping ----------------------------------------------------------------

    def _grid_time(self, j: int) -> float:
        return self.t_end if j >= self.n_steps else self.t_a + j * self.step_s

    def _step(
        self, state: tuple[np.ndarray, np.ndarray], t0: float, t1: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """One exact step from t0 to t1 (chord of the track, footprint linear in time)."""
        track = self.ship.track
        x0, x1 = track.position_m(t0), track.position_m(t1)
        heading0, heading1 = float(track.heading_rad(t0)), float(track.heading_rad(t1))
        if t0 == self.t_a:
            heading0 = float(track.heading_rad(self.t_a - 1.0))
        phase = self.lattice.phase(x1, self.grid.origin_m)
        q_end = self._forcing(heading1) * phase
        q_start = None if heading0 == heading1 else self._forcing(heading0) * phase
        self.steps_taken += 1
        return exact_step(
            self.lattice, state[0], state[1], q_end, (x1 - x0) / (t1 - t0), t1 - t0, q_start
        )

    def _cold_start(self, t_s: float) -> None:
        """Set the state at the grid time the pre-roll for a first frame at t starts from."""
        j = int(np.floor((t_s - self.memory_s - self.t_a) / self.step_s))
        j = min(max(j, 0), self.n_steps)
        track = self.ship.track
        t_j = self._grid_time(j)
        t_motion = self.t_a - 1.0 if j == 0 else t_j
        velocity = track.velocity_mps(t_motion)
        q = self._q(t_j, float(track.heading_rad(t_motion)))
        self._state = steady_modes(self.lattice, q, velocity)
        self._j = j

    def preroll_steps(self, t_s: float) -> int:
        """How many steps a cold start for a first frame at t takes before that frame."""
        if self.straight or t_s <= self.t_a:
            return 0
        j0 = min(
            max(int(np.floor((t_s - self.memory_s - self.t_a) / self.step_s)), 0), self.n_steps
        )
        j1 = min(int(np.floor((t_s - self.t_a) / self.step_s + 1e-9)), self.n_steps)
        return j1 - j0

    def _stepped_spectrum(self, t_s: float) -> np.ndarray:
        if self._state is None:
            self._cold_start(t_s)
        j_target = min(int(np.floor((t_s - self.t_a) / self.step_s + 1e-9)), self.n_steps)
        if j_target < self._j:
            raise ValueError("linear wake times must not decrease")
        while self._j < j_target:
            self._state = self._step(
                self._state, self._grid_time(self._j), self._grid_time(self._j + 1)
            )
            self._j += 1
        t_j = self._grid_time(self._j)
        state = self._state
        if t_s - t_j > 1e-9 * max(1.0, abs(t_s)):
            state = self._step(state, t_j, t_s)
        zeta = surface_modes(*state)
        if self.params.include_static_depression:
            zeta[0, 0] = self._static_mean()
        else:
            zeta -= self._q(t_s)
        return zeta

    def _static_mean(self) -> np.complex64:
        """The k = 0 mode of the static depression, -P^(0)/(rho g).

        The dynamics hold k = 0 at zero; the output that includes the static
        depression puts its mean back, so that it is the free ocean's (level
        unchanged far away) rather than raised by the displaced volume over the
        domain area.
        """
        s, p = self.ship, self.params
        volume = footprint_volume_pa_m2(s.length_m, s.beam_m, s.shape, s.p0_pa)
        return np.complex64(-volume / (p.rho_kg_m3 * p.g_mps2))

    # -- output ------------------------------------------------------------------

    def spectrum(self, t_s: float) -> np.ndarray:
        """zeta^ of this ship's waves at time t on its lattice (complex64, transform units)."""
        if self.straight or t_s <= self.t_a:
            return self._before_start_spectrum(t_s)
        return self._stepped_spectrum(t_s)

    def box(self, t_s: float) -> tuple[int, int]:
        """(row0, col0) on the world grid of the period-sized box that holds the waves at t."""
        bounds = dom.influence_bounds_m(
            self.ship.track, np.array([t_s]), self.horizon_s, self.factor, self.margin_m
        )[0]
        ny, nx = self.lattice.shape
        period = (ny * self.plan.refine, nx * self.plan.refine)
        return dom.box_offset(bounds, self.grid, period)

    def add_to(self, out: np.ndarray, t_s: float) -> None:
        """Add this ship's wave height at time t to ``out`` ((ny, nx) float32 on the grid)."""
        r0, c0 = self.box(t_s)
        ny, nx = self.lattice.shape
        m = self.plan.refine
        rows = np.arange(max(r0, 0), min(r0 + m * ny, out.shape[0]))
        cols = np.arange(max(c0, 0), min(c0 + m * nx, out.shape[1]))
        if rows.size == 0 or cols.size == 0:
            return
        field = sample_field(
            self.lattice, self.spectrum(t_s), m, rows, cols, self.params.fft_workers
        )
        out[int(rows[0]) : int(rows[-1]) + 1, int(cols[0]) : int(cols[-1]) + 1] += field


class LinearWake:
    """The linear wave height of several ships on a world grid, frame after frame.

    ``advance_to(t)`` returns the (ny, nx) float32 wake height at time t, metres
    (times must not decrease). Each ship's waves are computed on a periodic FFT
    lattice of their own, with the cell its footprint's waves need (a whole
    multiple of the grid's; see :mod:`linear_domain`), sampled at the grid's
    pixels by Fourier interpolation and added.
    """

    def __init__(
        self, grid: Grid, ships: Sequence[PressureShip], params: LinearParams | None = None
    ) -> None:
        self.grid = grid
        self.params = params or LinearParams()
        self.damping_per_s = resolve_damping_per_s(ships, self.params)
        self.memory_time_s = memory_time_s(self.damping_per_s, self.params.memory_tolerance)
        self._ships = [_ShipWake(grid, s, self.params, self.damping_per_s) for s in ships]
        self._t_last = -np.inf

    @property
    def lattice_shapes(self) -> list[tuple[int, int]]:
        """(ny, nx) of every ship's FFT lattice."""
        return [s.lattice.shape for s in self._ships]

    @property
    def time_steps_s(self) -> list[float]:
        """The step on each ship's curved track (0 for a straight one)."""
        return [s.step_s for s in self._ships]

    @property
    def steps_taken(self) -> int:
        """Exact steps taken so far (pre-roll, grid and side steps), all ships."""
        return sum(s.steps_taken for s in self._ships)

    def preroll_steps(self, t_s: float) -> int:
        """Steps a cold start for a first frame at t costs before that frame (all ships)."""
        return sum(s.preroll_steps(t_s) for s in self._ships)

    def advance_to(self, t_s: float) -> np.ndarray:
        """The wake height at time ``t_s``: (ny, nx) float32, metres."""
        t_s = float(t_s)
        if t_s < self._t_last:
            raise ValueError("linear wake times must not decrease")
        self._t_last = t_s
        out = np.zeros(self.grid.shape, dtype=np.float32)
        for ship in self._ships:
            ship.add_to(out, t_s)
        return out


def linear_wake_frames(
    grid: Grid,
    ships: Sequence[PressureShip],
    params: LinearParams | None,
    times_s: Sequence[float] | np.ndarray,
) -> Iterator[np.ndarray]:
    """The wake height at each of ``times_s`` (non-decreasing): (ny, nx) float32 per frame.

    Starts cold, so any run of frames equals the same frames of a full run to
    about ``memory_tolerance`` of the wake (exactly, on straight tracks and
    within T_mem of the first waypoint); call it once per chunk.
    """
    wake = LinearWake(grid, ships, params)
    for t in times_s:
        yield wake.advance_to(float(t))
