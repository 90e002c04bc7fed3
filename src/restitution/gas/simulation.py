"""``simulate``: run the ring gas and record its observables as an xarray Dataset.

A run has three parts: :func:`prepare_run` validates the parameters and builds
the event loop's bundles (:class:`GasRun`), ``_drive`` runs the loop from one
observation time to the next and records the observables, and ``_assemble``
turns them into the dataset. The event-loop benchmark (:mod:`.benchmark`) times
the same :class:`GasRun`.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import logging
import math
import numbers
import time as _time
from typing import NamedTuple

import numba
import numpy as np
import xarray as xr

from ..rods.grid import BASE_RESOLUTION
from ..rods.ratios import parse_gamma
from . import observables
from .queue import EventQueue, tree_arrays
from .ring import (
    COLLAPSE,
    COLLISION_LIMIT,
    PRECISION_LIMIT,
    Progress,
    Ring,
    gaps_at,
    init_queue,
    run_events,
    to_gaps,
)
from .rules import RULES, CollisionRules, collision_rules

__all__ = ["DEFAULT_N_MODES", "GasRun", "accumulate_density_modes", "prepare_run", "rod_masses",
           "simulate"]  # fmt: skip

log = logging.getLogger(__name__)

#: Default number of vibrational modes per rod (not stated in the thesis).
#: Ten makes the equilibrium bath hold 20/21 of the energy (E_kin/E = 1/(2 N_mod + 1),
#: ch. 3.3.1), far from the elastic limit yet with T_B changing by O(E_tr/20) per
#: collision, the smallness the Markov description of ch. 2.1.3 assumes.
DEFAULT_N_MODES = 10
BINS = 100
_BETA_HIST = (-4.0, 5.0, 90)  # log10 β from 1e-4 to 1e5, 10 bins per decade


@numba.njit(cache=True)
def _seed_numba(seed):
    np.random.seed(seed)


@numba.njit(cache=True, nogil=True, fastmath={"reassoc", "nsz", "contract"})
def accumulate_density_modes(state, t, length, out):
    """ρ_k(t) = Σ_j e^{i k_n x_j(t)}, k_n = 2πn/L, n = 1 … len(out), by the recurrence
    e^{i k_{n+1} x} = e^{i k_n x} e^{i k_1 x}: one sine and cosine per particle.

    Modes outer, particles inner: each mode is a SIMD reduction over particles
    (reassociated sums, hence ``fastmath``), several times faster than accumulating all
    modes particle by particle.
    """
    n = state.shape[0]
    c = np.empty(n)
    s = np.empty(n)
    zr = np.empty(n)
    zi = np.empty(n)
    for j in range(n):
        phase = 2.0 * np.pi * (state[j, 0] + state[j, 2] * (t - state[j, 1])) / length
        c[j] = math.cos(phase)
        s[j] = math.sin(phase)
        zr[j] = c[j]
        zi[j] = s[j]
    for m in range(out.shape[0]):
        sr = 0.0
        si = 0.0
        for j in range(n):
            sr += zr[j]
            si += zi[j]
            r = zr[j] * c[j] - zi[j] * s[j]
            zi[j] = zr[j] * s[j] + zi[j] * c[j]
            zr[j] = r
        out[m] = complex(sr, si)


def rod_masses(n_particles, gamma):
    """Masses of the N rods on the ring, types alternating: Γ₁ (the shorter, even index)
    and Γ₂, in units of the reduced mass μ (ch. 3.2.1)."""
    ratio = parse_gamma(gamma)
    return np.where(np.arange(n_particles) % 2 == 0, ratio.period_short, ratio.period_long)


def _initial_state(n, ratio, initial, rng):
    mass = rod_masses(n, ratio)
    x = np.sort(rng.uniform(0.0, n, n))
    v = rng.standard_normal(n) / np.sqrt(mass)
    v -= np.sum(mass * v) / np.sum(mass)  # zero total momentum
    v *= np.sqrt(n / np.sum(mass * v**2))  # E_kin = N/2 exactly: unit granular temperature
    if initial == "cold":
        bath = np.zeros(n)
    elif initial == "equilibrium":
        bath = np.full(n, 1.0)  # equipartition with the translational temperature T = 1
    else:
        raise ValueError(f"initial must be 'cold' or 'equilibrium' (got {initial!r})")
    return x, v, bath, mass


class GasRun(NamedTuple):
    """A gas ready to run: the event loop's bundles and what the dataset records of it.

    Built by :func:`prepare_run`; :func:`simulate` drives it and the event-loop
    benchmark times the same object.
    """

    ring: Ring
    queue: EventQueue
    #: Code of the collision rule (``rules.RULES``).
    rule: int
    rules: CollisionRules
    progress: Progress
    #: The approximate rule's table (None for the other rules).
    table: object
    #: Mass of each particle.
    mass: np.ndarray
    #: E_kin + N_mod Σ T_B at t = 0.
    initial_energy: float
    #: The run's parameters, as recorded in the dataset's attributes.
    settings: dict


def _check_positive_int(name, value, minimum=1):
    if not (isinstance(value, numbers.Integral) and not isinstance(value, bool)
            and value >= minimum):  # fmt: skip
        raise ValueError(f"{name} must be an integer >= {minimum} (got {value!r})")
    return int(value)


def prepare_run(n_particles, *, rule, seed, gamma="4/5", n_modes=DEFAULT_N_MODES, epsilon=None,
                pbeta=None, damping_time=None, initial="cold", max_collisions=10**12,
                exact_resolution=BASE_RESOLUTION, bath_mixing=1.0):  # fmt: skip
    """Validate a run's parameters and build its :class:`GasRun` (arguments as in :func:`simulate`).

    The random streams are set here: the initial state is drawn from
    ``numpy.random.default_rng(seed)``, which then seeds numba's per-thread
    generator that the collision rules draw from.
    """
    n = _check_positive_int("n_particles", n_particles, 2)
    if n % 2:
        raise ValueError(f"n_particles must be even: the rod types alternate (got {n_particles})")
    if rule not in RULES:
        raise ValueError(f"rule must be one of {sorted(RULES)} (got {rule!r})")
    n_modes = _check_positive_int("n_modes", n_modes)
    if damping_time is not None and not damping_time > 0:
        raise ValueError(f"damping_time must be > 0 or None (got {damping_time!r})")
    if not 0.0 <= bath_mixing <= 1.0:
        raise ValueError(f"bath_mixing must lie in [0, 1] (got {bath_mixing!r}): the weight "
                         "of the pair's mean bath temperature in each rod's new one")  # fmt: skip
    ratio = parse_gamma(gamma)
    if epsilon is None:
        epsilon = ratio.gamma
    if rule == "constant" and not 0 < epsilon <= 1:
        # Eq. (3.5) gives the baths (1 − ε²) E_tr / (2 N_mod) per collision: for ε > 1 a
        # fixed ε takes energy from baths that may hold none, and T_B turns negative.
        raise ValueError(
            f"epsilon must be in (0, 1] for the constant rule (got {epsilon!r}): a constant "
            "epsilon > 1 takes (epsilon^2 - 1) E_tr from the baths at every collision and "
            "drives cold baths to negative temperatures (eq. 3.5)"
        )
    rules, table = collision_rules(rule, ratio, epsilon=epsilon, pbeta=pbeta,
                                   exact_resolution=exact_resolution)  # fmt: skip
    rng = np.random.default_rng(seed)
    x, v, bath, mass = _initial_state(n, ratio, initial, rng)
    _seed_numba(int(rng.integers(2**31)))
    state = np.ascontiguousarray(np.stack([x, np.zeros(n), v, bath], axis=1))
    masses = np.array([ratio.period_short, ratio.period_long])
    damping_rate = 0.0 if damping_time is None else 1.0 / damping_time
    ring = Ring(state, masses, float(n), n_modes, damping_rate, float(bath_mixing))
    queue = tree_arrays(n)
    init_queue(ring, queue, 0.0)
    lo, hi, nb = _BETA_HIST
    progress = Progress(np.zeros(2), np.zeros(4, dtype=np.int64), np.zeros(nb, dtype=np.int64),
                        lo, nb / (hi - lo), max(100_000, 20 * n), int(max_collisions))  # fmt: skip
    settings = {
        "rule": rule,
        "gamma": str(ratio),
        "n_particles": n,
        "n_modes": n_modes,
        "epsilon": float(epsilon) if rule == "constant" else np.nan,
        "damping_time": np.nan if damping_time is None else float(damping_time),
        "bath_mixing": float(bath_mixing),
        "initial": initial,
        "table_max_cdf_error": np.nan if table is None else table.max_cdf_error,
        "pbeta": "" if pbeta is None else repr(dict(pbeta)),
        "exact_resolution": int(exact_resolution) if rule == "exact" else 0,
        "state": "positions",  # simulate(state="gaps") converts after this
    }
    energy0 = 0.5 * np.sum(mass * v**2) + n_modes * np.sum(bath)
    return GasRun(ring, queue, RULES[rule], rules, progress, table, mass, float(energy0), settings)


class _Schedule(NamedTuple):
    """When a run is observed: time series, snapshots, density modes."""

    t_max: float
    observed: np.ndarray  # time series (and snapshot) times
    snapshots: np.ndarray
    mode_times: np.ndarray
    density_modes: int
    sample_interval: float


def _sample_times(t_max, n_log, n_linear):
    log_part = np.geomspace(min(0.1, t_max), t_max, n_log) if n_log else np.zeros(0)
    lin_part = np.linspace(0.0, t_max, n_linear) if n_linear else np.zeros(0)
    return np.unique(np.concatenate([[0.0], log_part, lin_part, [t_max]]))


def _schedule(t_max, snapshot_times, n_log_times, n_linear_times, density_modes, sample_interval):
    if not (isinstance(t_max, numbers.Real) and math.isfinite(t_max) and t_max > 0):
        raise ValueError(f"t_max must be a positive number (got {t_max!r})")
    t_max = float(t_max)
    snaps = np.unique(np.asarray(snapshot_times, dtype=float))
    if np.any(snaps < 0) or np.any(snaps > t_max):
        raise ValueError(f"snapshot_times must lie in [0, t_max = {t_max}]")
    if density_modes:
        density_modes = _check_positive_int("density_modes", density_modes)
        if sample_interval is None or not sample_interval > 0:
            raise ValueError("density_modes needs sample_interval > 0")
        mode_times = np.arange(0.0, t_max + 0.5 * sample_interval, sample_interval)
        mode_times = mode_times[mode_times <= t_max]
    else:
        mode_times = np.zeros(0)
    observed = np.unique(np.concatenate([_sample_times(t_max, n_log_times, n_linear_times),
                                         snaps]))  # fmt: skip
    interval = np.nan if sample_interval is None else float(sample_interval)
    return _Schedule(t_max, observed, snaps, mode_times, int(density_modes or 0), interval)


class _Trace(NamedTuple):
    """What :func:`_drive` recorded."""

    times: np.ndarray
    series: dict
    snapshots: list
    modes: np.ndarray
    reached: float
    status: str
    collapse_time: float
    wall_time_s: float


class _Frame(NamedTuple):
    """How to read positions off a ring whose state holds gaps (:func:`ring.to_gaps`):
    the centre of mass moves uniformly (momentum is conserved), so it fixes the
    translation that the gaps leave open."""

    centre: float
    velocity: float


def _positions(run, t, frame):
    """Positions at t (positions, or gaps and ``frame``); baths are not touched."""
    state = run.ring.state
    if frame is None:
        return state[:, 0] + state[:, 2] * (t - state[:, 1])
    pos = np.r_[0.0, np.cumsum(gaps_at(run.ring, t, gaps=True)[:-1])]
    return pos + frame.centre + frame.velocity * t - np.sum(run.mass * pos) / run.mass.sum()


def _drive(run, schedule, log_every_s, frame=None):
    """Run the event loop from one observation time to the next and record the observables
    (``frame``: the state holds gaps, :class:`_Frame`)."""
    ring, progress = run.ring, run.progress
    state, length, damping_rate = ring.state, ring.length, ring.damping_rate
    mass = run.mass
    gaps = frame is not None
    all_times = np.unique(np.concatenate([schedule.observed, schedule.mode_times]))
    observed_set = set(schedule.observed.tolist())
    snapshot_set = set(schedule.snapshots.tolist())
    mode_index = {float(tm): i for i, tm in enumerate(schedule.mode_times)}
    modes = np.zeros((schedule.mode_times.size, schedule.density_modes), dtype=np.complex128)
    series = {k: [] for k in ("kinetic_energy", "bath", "collisions", "momentum", "density",
                              "clusters")}  # fmt: skip
    snapshots, recorded = [], []
    status, collapse_time = "completed", np.nan
    clock, counters = progress.clock, progress.counters
    wall0 = last_log = _time.perf_counter()
    reached = -1.0  # the last time the run got to
    for t_out in all_times:
        code = run_events(ring, run.queue, run.rule, run.rules, progress, float(t_out),
                          gaps=gaps)  # fmt: skip
        if code in (COLLAPSE, PRECISION_LIMIT):
            status = "inelastic_collapse" if code == COLLAPSE else "precision_limit"
            collapse_time = float(clock[0])
            log.info("%s at t = %.6g after %d collisions", status, clock[0], counters[0])
            break
        if code == COLLISION_LIMIT:
            status = "collision_limit"
            break
        reached = t_out
        if t_out in mode_index:
            frozen = state
            if gaps:  # positions at t_out, frozen there
                frozen = np.zeros_like(state)
                frozen[:, 0] = _positions(run, float(t_out), frame)
                frozen[:, 1] = t_out
            accumulate_density_modes(frozen, float(t_out), length, modes[mode_index[t_out]])
        if t_out not in observed_set:
            continue
        # State at t_out (positions and baths advanced from each particle's last collision).
        _, last, v, bath = state.T
        dt = t_out - last
        pos = _positions(run, float(t_out), frame)
        baths = bath * np.exp(-damping_rate * dt) if damping_rate else bath
        recorded.append(t_out)
        series["kinetic_energy"].append(0.5 * np.sum(mass * v**2))
        series["bath"].append(baths.mean())
        series["collisions"].append(int(counters[0]))
        series["momentum"].append(np.sum(mass * v))
        series["density"].append(observables.coarse_density(pos, length, BINS))
        series["clusters"].append(observables.cluster_count(series["density"][-1]))
        if t_out in snapshot_set:
            snapshots.append((t_out, np.mod(pos, length), v.copy(), baths.copy()))
        now = _time.perf_counter()
        if now - last_log > log_every_s:
            last_log = now
            rate = counters[0] / (now - wall0)
            left = (schedule.t_max - t_out) / t_out * (now - wall0) if t_out > 0 else np.nan
            log.info("t = %.6g / %.6g (%.1f %%), %d collisions, %.3g collisions/s, about %.0f s "
                     "left", t_out, schedule.t_max, 100 * t_out / schedule.t_max, counters[0],
                     rate, left)  # fmt: skip
    wall = _time.perf_counter() - wall0
    return _Trace(np.array(recorded), series, snapshots, modes, reached, status, collapse_time,
                  wall)  # fmt: skip


#: Settings of :func:`prepare_run` that the dataset records as attributes as they are.
_RECORDED_SETTINGS = ("rule", "gamma", "n_particles", "n_modes", "epsilon", "damping_time",
                      "bath_mixing", "initial", "state")  # fmt: skip


def _assemble(run, schedule, trace):
    """The :func:`simulate` dataset of a driven run."""
    settings = run.settings
    n, n_modes = settings["n_particles"], settings["n_modes"]
    length = run.ring.length
    series = trace.series
    kinetic = np.array(series["kinetic_energy"])
    bath_mean = np.array(series["bath"])
    total = kinetic + n_modes * n * bath_mean
    lo, hi, nb = _BETA_HIST
    one = {"units": "1"}
    data = {
        "kinetic_energy": (("time",), kinetic, one | {"long_name":
            "translational kinetic energy E_kin = sum Gamma_i v_i^2 / 2 (eq. 3.12)"}),
        "bath_temperature_mean": (("time",), bath_mean, one | {"long_name":
            "mean bath temperature T_B (energy per vibrational mode)"}),
        "total_energy": (("time",), total, one | {"long_name":
            "E_kin + N_mod sum_i T_B^(i)"}),
        "momentum": (("time",), np.array(series["momentum"]), one | {"long_name":
            "total momentum sum Gamma_i v_i"}),
        "collisions": (("time",), np.array(series["collisions"], dtype=np.int64), one | {
            "long_name": "cumulative number of collisions"}),
        "density": (("time", "x"), np.array(series["density"]).reshape(-1, BINS), one | {
            "long_name": "coarse-grained density, particles per bin / mean (100 bins)"}),
        "clusters": (("time",), np.array(series["clusters"], dtype=np.int64), one | {
            "long_name": "number of clusters (runs of bins with coarse density > 2)"}),
        "beta_histogram": (("log10_beta",), run.progress.beta_histogram, one | {"long_name":
            "collisions per bin of log10 beta = E_tr / T_B (finite beta only)"}),
    }  # fmt: skip
    coords = {
        "time": ("time", trace.times, {"units": "L sqrt(mu/T0)/N", "long_name": "time"}),
        "x": ("x", (np.arange(BINS) + 0.5) * length / BINS, {"units": "L/N",
              "long_name": "position on the ring (bin centre)"}),
        "log10_beta": ("log10_beta", lo + (np.arange(nb) + 0.5) * (hi - lo) / nb, one | {
            "long_name": "log10 beta (bin centre)"}),
    }  # fmt: skip
    if schedule.density_modes:
        done = trace.modes[: np.searchsorted(schedule.mode_times, trace.reached, side="right")]
        data["density_modes"] = (("time_sample", "k"), done, one | {"long_name":
            "density modes rho_k(t) = sum_j exp(i k x_j(t))"})  # fmt: skip
        coords["time_sample"] = (
            "time_sample",
            schedule.mode_times[: done.shape[0]],
            {"units": "L sqrt(mu/T0)/N", "long_name": "sampling time of the density modes"},
        )
        coords["k"] = (
            "k",
            2 * np.pi * np.arange(1, schedule.density_modes + 1) / length,
            {"units": "N/L", "long_name": "wave number k = 2 pi n / N"},
        )
    if trace.snapshots:
        data.update(_snapshot_variables(trace.snapshots, run.mass, length))
        coords["snapshot_time"] = (
            "snapshot_time",
            np.array([s[0] for s in trace.snapshots]),
            {"units": "L sqrt(mu/T0)/N", "long_name": "snapshot time"},
        )
        coords["particle"] = ("particle", np.arange(n), one | {"long_name": "particle index"})
        coords["velocity_bin"] = (
            "velocity_bin",
            _VELOCITY_CENTRES,
            one | {"long_name": "velocity / sqrt(<v^2>) (bin centre)"},
        )
        coords["distance"] = (
            "distance",
            _DISTANCE_CENTRES,
            one | {"long_name": "distance along the ring (bin centre)"},
        )
    energy0 = run.initial_energy
    damped = np.isfinite(settings["damping_time"])
    drift = np.nan if damped else float((total[-1] - energy0) / energy0)
    counters, wall = run.progress.counters, trace.wall_time_s
    attrs = {
        "status": trace.status,
        "n_collisions": int(counters[0]),
        "energy_drift": drift,
        "wall_time_s": wall,
        "collisions_per_second": counters[0] / wall if wall > 0 else np.nan,
        "collapse_time": trace.collapse_time,
        **{k: settings[k] for k in _RECORDED_SETTINGS},
        "t_max": schedule.t_max,
        "table_fallbacks": int(counters[1]),
        "table_max_cdf_error": settings["table_max_cdf_error"],
        "pbeta": settings["pbeta"],
        "sample_interval": schedule.sample_interval,
        "exact_resolution": settings["exact_resolution"],
        "stationary_kinetic_energy": float(energy0 / (2 * n_modes + 1)),
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


def simulate(n_particles, *, rule, t_max, seed, gamma="4/5", n_modes=DEFAULT_N_MODES,
             epsilon=None, pbeta=None, damping_time=None, initial="cold", snapshot_times=(),
             n_log_times=100, n_linear_times=100, max_collisions=10**12,
             exact_resolution=BASE_RESOLUTION, density_modes=0, sample_interval=None,
             log_every_s=10.0, state="positions", bath_mixing=1.0):  # fmt: skip
    """Simulate N vibrating rods on a ring (thesis ch. 3).

    Parameters
    ----------
    n_particles : int
        N, even (rod types alternate, so that every collision has ratio γ).
    rule : {"exact", "approximate", "constant"}
        Where ε comes from (:mod:`.rules`).
    t_max : float
        End time (units L√(μ/T₀)/N, ch. 3.2.1).
    seed : int or numpy.random.SeedSequence
        Seed of the initial state and of the collisions' random numbers.
    gamma : str, Fraction or (int, int)
        Length ratio p/s.
    n_modes : int
        N_mod, vibrational modes per rod (default ``DEFAULT_N_MODES``).
    epsilon : float, optional
        The constant rule's ε, 0 < ε ≤ 1 (default γ). ε > 1 is refused: a fixed
        ε > 1 takes energy from the baths at every collision (eq. 3.5) and makes
        cold baths negative.
    pbeta : dict, optional
        The approximate rule's form and parameters, ``{"form": "thesis", "a": ...,
        "b": ...}`` (further parameters by name for other forms; from the fit,
        ``results/<run>/pbeta/fit_<p>-<s>.nc``, via ``rods.fit.pbeta_spec``).
    damping_time : float, optional
        Relaxation time τ of the bath temperatures (ch. 3.5.2); None: undamped.
    initial : {"cold", "equilibrium"}
        "cold": homogeneous (uniform random positions), Maxwellian velocities
        with unit granular temperature, T_B = 0 (the thesis' start);
        "equilibrium": the same with T_B = 1 (equipartition).
    snapshot_times : sequence of float
        Times at which the full state is stored (phase space, baths).
    n_log_times, n_linear_times : int
        Log- and linearly spaced sampling times of the time series.
    max_collisions : int
        Stop (status "collision_limit") after this many collisions.
    exact_resolution : int
        Grid points per unit τ of the exact rule's solver (default
        :data:`restitution.rods.grid.BASE_RESOLUTION`, the one
        ``rods.sample_exact`` uses at β ≥ 4/3).
    density_modes : int
        n_k: record ρ_k(t) = Σ_j exp(i k x_j(t)) for k = 2πn/N, n = 1 … n_k, every
        ``sample_interval`` (ch. 3.5.1), computed in-run (no trajectories stored).
    sample_interval : float, optional
        Δt between density-mode samples (required with ``density_modes``).
    log_every_s : float
        Seconds between progress lines (time reached, rate, time left) in the
        ``restitution.gas.simulation`` logger.
    state : {"positions", "gaps"}
        What the event loop holds per particle: its position, or its gap to the right
        neighbour (:func:`restitution.gas.ring.to_gaps`). Positions near x are rounded to
        ~1e-16 x, so a cluster's gaps below that round to zero; gaps are rounded relative
        to themselves. Use "gaps" where clusters contract (a collapse, damped rods);
        the observables are the same (positions from the gaps and the centre of mass).
    bath_mixing : float
        w in [0, 1]: after a collision each rod's bath temperature is
        (1 − w) T_B,own + w T̄_B + (1 − ε²) E_tr / (2 N_mod). w = 1 (default) is the
        thesis' eq. (3.5), both baths at the pair's mean; w = 0 keeps each rod's own
        bath, each receiving half the energy. The total energy is conserved for every w.

    Returns
    -------
    xarray.Dataset
        Time series ``kinetic_energy``, ``bath_temperature_mean``,
        ``total_energy``, ``momentum``, ``collisions``, ``density(time, x)``, ``clusters``;
        snapshots ``position``, ``velocity``, ``bath_temperature`` and their
        observables; attributes ``status``, ``n_collisions``, ``energy_drift``,
        ``wall_time_s``, ``collapse_time``. ``status`` is "completed",
        "collision_limit", "inelastic_collapse" (the collision rate diverged), or
        "precision_limit" (it diverged at approaching pairs whose gaps round-off made
        zero or negative: the floating-point floor, not a decision on a physical
        collapse; with ``state="positions"`` every collapse ends there, with
        ``state="gaps"`` only a round-off one does).
    """
    if state not in ("positions", "gaps"):
        raise ValueError(f"state must be 'positions' or 'gaps' (got {state!r})")
    schedule = _schedule(t_max, snapshot_times, n_log_times, n_linear_times, density_modes,
                         sample_interval)  # fmt: skip
    run = prepare_run(n_particles, rule=rule, seed=seed, gamma=gamma, n_modes=n_modes,
                      epsilon=epsilon, pbeta=pbeta, damping_time=damping_time, initial=initial,
                      max_collisions=max_collisions, exact_resolution=exact_resolution,
                      bath_mixing=bath_mixing)  # fmt: skip
    frame = None
    if state == "gaps":
        x, v = run.ring.state[:, 0], run.ring.state[:, 2]
        frame = _Frame(float(np.sum(run.mass * x) / run.mass.sum()),
                       float(np.sum(run.mass * v) / run.mass.sum()))  # fmt: skip
        to_gaps(run.ring, 0.0)
        init_queue(run.ring, run.queue, 0.0, gaps=True)
    run.settings["state"] = state
    trace = _drive(run, schedule, log_every_s, frame)
    return _assemble(run, schedule, trace)


_VELOCITY_EDGES = np.linspace(-5.0, 5.0, 81)
_VELOCITY_CENTRES = 0.5 * (_VELOCITY_EDGES[1:] + _VELOCITY_EDGES[:-1])
_DISTANCE_MAX, _DISTANCE_BINS = 20.0, 200
_DISTANCE_CENTRES = (np.arange(_DISTANCE_BINS) + 0.5) * _DISTANCE_MAX / _DISTANCE_BINS


def _snapshot_variables(states, mass, length):
    pos = np.array([s[1] for s in states])
    vel = np.array([s[2] for s in states])
    baths = np.array([s[3] for s in states])
    local_e, rho, hist_all, hist_cluster, g, size = [], [], [], [], [], []
    for p, v in zip(pos, vel, strict=True):
        scale = np.sqrt(np.mean(v**2)) or 1.0
        local_e.append(observables.local_kinetic_energy(p, v, mass, length, BINS))
        rho.append(observables.coarse_density(p, length, BINS))
        hist_all.append(np.histogram(v / scale, _VELOCITY_EDGES, density=True)[0])
        members = observables.cluster_members(p, length, BINS)
        size.append(members.size)
        if members.size > 1:
            vm = v[members] - v[members].mean()
            cs = np.sqrt(np.mean(vm**2)) or 1.0
            hist_cluster.append(np.histogram(vm / cs, _VELOCITY_EDGES, density=True)[0])
        else:
            hist_cluster.append(np.full(_VELOCITY_CENTRES.size, np.nan))
        g.append(observables.pair_correlation(p, length, _DISTANCE_MAX, _DISTANCE_BINS)[1])
    one = {"units": "1"}
    return {
        "position": (("snapshot_time", "particle"), pos, {"units": "L/N", "long_name":
            "particle position on the ring"}),
        "velocity": (("snapshot_time", "particle"), vel, one | {"long_name": "velocity v_i"}),
        "bath_temperature": (("snapshot_time", "particle"), baths, one | {"long_name":
            "bath temperature T_B of each rod"}),
        "snapshot_density": (("snapshot_time", "x"), np.array(rho), one | {"long_name":
            "coarse-grained density at the snapshot"}),
        "local_kinetic_energy": (("snapshot_time", "x"), np.array(local_e), one | {"long_name":
            "kinetic energy per particle in each bin"}),
        "velocity_distribution": (("snapshot_time", "velocity_bin"), np.array(hist_all), one | {
            "long_name": "distribution of v / rms(v), all particles"}),
        "cluster_velocity_distribution": (("snapshot_time", "velocity_bin"),
            np.array(hist_cluster), one | {"long_name":
            "distribution of (v - <v>) / rms inside the densest cluster"}),
        "cluster_size": (("snapshot_time",), np.array(size, dtype=np.int64), one | {
            "long_name": "particles in the densest cluster (bins with density > 2)"}),
        "pair_correlation": (("snapshot_time", "distance"), np.array(g), one | {"long_name":
            "pair correlation g(x), 1 for an ideal gas"}),
    }  # fmt: skip
