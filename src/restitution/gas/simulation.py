"""``simulate``: run the ring gas and record its observables as an xarray Dataset."""

from __future__ import annotations

import functools
import logging
import math
import numbers
import time as _time

import numba
import numpy as np
import xarray as xr

from ..rods.analytic import N_THETA
from ..rods.memory_equation import REFINEMENT_TOLERANCE, grid_spec
from ..rods.ratios import parse_gamma
from ..rods.refinement import _work_arrays, bridge_factors
from ..rods.sampling import build_table
from . import observables
from .queue import tree_arrays
from .ring import COLLAPSE, COLLISION_LIMIT, init_queue, run_events
from .rules import RULES

__all__ = ["simulate", "DEFAULT_N_MODES", "EXACT_RESOLUTION"]

log = logging.getLogger(__name__)

#: Default number of vibrational modes per rod (not stated in the thesis).
#: Ten makes the equilibrium bath hold 20/21 of the energy (E_kin/E = 1/(2 N_mod + 1),
#: ch. 3.3.1), far from the elastic limit yet with T_B changing by O(E_tr/20) per
#: collision, the smallness the Markov description of ch. 2.1.3 assumes.
DEFAULT_N_MODES = 10
#: Resolution (points per unit τ) of the exact rule's memory-equation solver.
EXACT_RESOLUTION = 800
BINS = 100
_BETA_HIST = (-4.0, 5.0, 90)  # log10 β from 1e-4 to 1e5, 10 bins per decade


@numba.njit(cache=True)
def _seed_numba(seed):
    np.random.seed(seed)


@numba.njit(cache=True, nogil=True, fastmath={"reassoc", "nsz", "contract"})
def _density_modes(state, t, length, out):
    """ρ_k(t) = Σ_j e^{i k_n x_j(t)}, k_n = 2πn/L, n = 1 … len(out), by the recurrence
    e^{i k_{n+1} x} = e^{i k_n x} e^{i k_1 x}: one sine and cosine per particle.

    Modes outer, particles inner: each mode is a SIMD reduction over particles
    (reassociated sums, hence ``fastmath``), 4-5× faster than accumulating all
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


@functools.lru_cache(maxsize=8)
def _table(gamma, a, b, form, params):
    return build_table(gamma, a, b, form=form, **dict(params))


def pbeta_table(gamma, pbeta):
    """The (cached) quantile table of a ``pbeta`` spec ``{"form": …, "a": …, "b": …, …}``."""
    if not pbeta or not {"a", "b"} <= set(pbeta):
        raise ValueError("the approximate rule needs pbeta={'form': ..., 'a': ..., 'b': ...}")
    extra = tuple(sorted((k, float(v)) for k, v in pbeta.items() if k not in ("form", "a", "b")))
    return _table(str(gamma), float(pbeta["a"]), float(pbeta["b"]), pbeta.get("form", "thesis"),
                  extra)  # fmt: skip


def _approx_tuple(table):
    lb = table.log_beta
    ends, inv_du, cells, first = table.segments
    return (float(lb[0]), float(1.0 / (lb[1] - lb[0])), int(lb.size), ends.astype(float),
            inv_du.astype(float), cells.astype(np.int64), first.astype(np.int64), table.values,
            *table.kernel_args)  # fmt: skip


def _dummy_approx():
    z = np.zeros(2)
    zi = np.zeros(2, dtype=np.int64)
    # The same types as a real table's tuple, so that every rule shares one compiled loop.
    return (0.0, 1.0, 2, z, z, zi, zi, np.zeros((2, 2)), 0, (1.0,) * N_THETA, 0.5, 0.5, 0.5)


def _exact_tuple(ratio, resolution):
    from ..rods.memory_equation import coarse_grid

    grid = grid_spec(ratio, resolution)
    coarse = coarse_grid(grid)
    m = grid.steps_per_slab // coarse.steps_per_slab
    return (grid.step, int(m), float(ratio.period), -math.log(REFINEMENT_TOLERANCE), coarse.step,
            bridge_factors(m), np.empty(coarse.n_short), np.empty(coarse.n_long),
            # Room for a change of w at every fine point of the window: never overflows.
            _work_arrays(coarse.n_short, coarse.n_long, m, capacity=grid.n_window + 3),
            ratio.gamma)  # fmt: skip


def _dummy_exact():
    m = 2
    return (1.0, m, 2.0, 1.0, 2.0, bridge_factors(m), np.empty(1), np.empty(1),
            _work_arrays(1, 1, m), 1.0)  # fmt: skip


def _initial_state(n, ratio, initial, n_modes, rng):
    mass = np.where(np.arange(n) % 2 == 0, ratio.period_short, ratio.period_long)
    short = np.arange(n) % 2 == 0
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
    return x, v, bath, mass, short


def _sample_times(t_max, n_log, n_linear):
    log_part = np.geomspace(min(0.1, t_max), t_max, n_log) if n_log else np.zeros(0)
    lin_part = np.linspace(0.0, t_max, n_linear) if n_linear else np.zeros(0)
    return np.unique(np.concatenate([[0.0], log_part, lin_part, [t_max]]))


def simulate(n_particles, *, rule, t_max, seed, gamma="4/5", n_modes=DEFAULT_N_MODES,
             epsilon=None, pbeta=None, damping_time=None, initial="cold", snapshot_times=(),
             n_log_times=100, n_linear_times=100, max_collisions=10**12,
             exact_resolution=EXACT_RESOLUTION, density_modes=0, sample_interval=None,
             log_every_s=10.0):  # fmt: skip
    """Simulate N vibrating rods on a ring (thesis ch. 3).

    Parameters
    ----------
    n_particles : int
        N, even (rod types alternate, so that every collision has ratio γ).
    rule : {"exact", "approximate", "constant"}
        Where ε comes from (:mod:`.rules`).
    t_max : float
        End time (units L√(μ/T₀)/N, ch. 3.2.1).
    seed : int
        Seed of the initial state and of the collisions' random numbers.
    gamma : str, Fraction or (int, int)
        Length ratio p/s.
    n_modes : int
        N_mod, vibrational modes per rod (default 10, see ``DEFAULT_N_MODES``).
    epsilon : float, optional
        The constant rule's ε (default γ).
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
        Grid points per unit τ of the exact rule's solver.
    density_modes : int
        n_k: record ρ_k(t) = Σ_j exp(i k x_j(t)) for k = 2πn/N, n = 1 … n_k, every
        ``sample_interval`` (ch. 3.5.1), computed in-run (no trajectories stored).
    sample_interval : float, optional
        Δt between density-mode samples (required with ``density_modes``).

    Returns
    -------
    xarray.Dataset
        Time series ``kinetic_energy``, ``bath_temperature_mean``,
        ``total_energy``, ``momentum``, ``collisions``, ``density(time, x)``, ``clusters``;
        snapshots ``position``, ``velocity``, ``bath_temperature`` and their
        observables; attributes ``status`` ("completed", "inelastic_collapse"
        or "collision_limit"), ``n_collisions``, ``energy_drift``,
        ``wall_time_s``, ``collapse_time``.
    """
    if not isinstance(n_particles, numbers.Integral) or n_particles < 2 or n_particles % 2:
        raise ValueError(f"n_particles must be an even integer >= 2 (got {n_particles!r})")
    if rule not in RULES:
        raise ValueError(f"rule must be one of {sorted(RULES)} (got {rule!r})")
    if not (isinstance(n_modes, numbers.Integral) and n_modes >= 1):
        raise ValueError(f"n_modes must be an integer >= 1 (got {n_modes!r})")
    if not (math.isfinite(t_max) and t_max > 0):
        raise ValueError(f"t_max must be a positive number (got {t_max!r})")
    if damping_time is not None and not damping_time > 0:
        raise ValueError(f"damping_time must be > 0 or None (got {damping_time!r})")
    ratio = parse_gamma(gamma)
    if epsilon is None:
        epsilon = ratio.gamma
    if rule == "constant" and not epsilon > 0:
        raise ValueError(f"epsilon must be > 0 (got {epsilon!r})")
    if rule == "approximate":
        table = pbeta_table(ratio, pbeta)
        approx = _approx_tuple(table)
    else:
        table, approx = None, _dummy_approx()
    exact = _exact_tuple(ratio, exact_resolution) if rule == "exact" else _dummy_exact()

    n = int(n_particles)
    length = float(n)
    rng = np.random.default_rng(seed)
    x, v, bath, mass, short = _initial_state(n, ratio, initial, n_modes, rng)
    _seed_numba(int(rng.integers(2**31)))
    # One row per particle: position (at its last collision), time of that
    # collision, velocity, bath temperature (ring.X, LAST, V, BATH).
    state = np.ascontiguousarray(np.stack([x, np.zeros(n), v, bath], axis=1))
    masses = np.array([ratio.period_short, ratio.period_long])
    size, tree, pair_times = tree_arrays(n)
    init_queue(state, length, 0.0, pair_times, tree, size)
    clock = np.zeros(2)
    counters = np.zeros(3, dtype=np.int64)
    lo, hi, nb = _BETA_HIST
    beta_hist = np.zeros(nb, dtype=np.int64)
    damping_rate = 0.0 if damping_time is None else 1.0 / damping_time
    collapse_window = max(100_000, 20 * n)

    times = _sample_times(float(t_max), n_log_times, n_linear_times)
    snaps = np.unique(np.asarray(snapshot_times, dtype=float))
    if np.any(snaps < 0) or np.any(snaps > t_max):
        raise ValueError(f"snapshot_times must lie in [0, t_max = {t_max}]")
    if density_modes:
        if not (isinstance(density_modes, numbers.Integral) and density_modes >= 1):
            raise ValueError(f"density_modes must be an integer >= 1 (got {density_modes!r})")
        if sample_interval is None or not sample_interval > 0:
            raise ValueError("density_modes needs sample_interval > 0")
        mode_times = np.arange(0.0, t_max + 0.5 * sample_interval, sample_interval)
        mode_times = mode_times[mode_times <= t_max]
    else:
        mode_times = np.zeros(0)
    modes = np.zeros((mode_times.size, int(density_modes)), dtype=np.complex128)
    observed = np.unique(np.concatenate([times, snaps]))
    all_times = np.unique(np.concatenate([observed, mode_times]))
    observed_set = set(observed.tolist())
    mode_index = {float(tm): i for i, tm in enumerate(mode_times)}
    energy0 = 0.5 * np.sum(mass * v**2) + n_modes * np.sum(bath)
    del short  # the kernels take the rod type from the particle's parity

    series = {k: [] for k in ("kinetic_energy", "bath", "collisions", "momentum", "density",
                              "clusters")}  # fmt: skip
    snapshot_state = []
    status = "completed"
    collapse_time = np.nan
    wall0 = last_log = _time.perf_counter()
    recorded = []
    reached = -1.0  # the last time the run got to
    for t_out in all_times:
        code = run_events(state, masses, pair_times, tree, size, length, clock, float(t_out),
                          int(max_collisions), int(n_modes), damping_rate, RULES[rule],
                          float(epsilon), approx, exact, counters, beta_hist, lo, nb / (hi - lo),
                          collapse_window)  # fmt: skip
        if code == COLLAPSE:
            status, collapse_time = "inelastic_collapse", float(clock[0])
            log.info("inelastic collapse at t = %.6g after %d collisions", clock[0], counters[0])
            break
        if code == COLLISION_LIMIT:
            status = "collision_limit"
            break
        reached = t_out
        if t_out in mode_index:
            _density_modes(state, float(t_out), length, modes[mode_index[t_out]])
        if t_out not in observed_set:
            continue
        # State at t_out (positions and baths advanced from each particle's last collision).
        x, last, v, bath = state.T
        dt = t_out - last
        pos = x + v * dt
        baths = bath * np.exp(-damping_rate * dt) if damping_rate else bath
        recorded.append(t_out)
        series["kinetic_energy"].append(0.5 * np.sum(mass * v**2))
        series["bath"].append(baths.mean())
        series["collisions"].append(int(counters[0]))
        series["momentum"].append(np.sum(mass * v))
        series["density"].append(observables.coarse_density(pos, length, BINS))
        series["clusters"].append(observables.cluster_count(series["density"][-1]))
        if t_out in snaps:
            snapshot_state.append((t_out, np.mod(pos, length), v.copy(), baths.copy()))
        now = _time.perf_counter()
        if now - last_log > log_every_s:
            last_log = now
            log.info("t = %.6g / %.6g, %d collisions, %.3g collisions/s", t_out, t_max,
                     counters[0], counters[0] / (now - wall0))  # fmt: skip
    wall = _time.perf_counter() - wall0

    recorded = np.array(recorded)
    kinetic = np.array(series["kinetic_energy"])
    bath_mean = np.array(series["bath"])
    total = kinetic + n_modes * n * bath_mean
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
        "beta_histogram": (("log10_beta",), beta_hist, one | {"long_name":
            "collisions per bin of log10 beta = E_tr / T_B (finite beta only)"}),
    }  # fmt: skip
    coords = {
        "time": ("time", recorded, {"units": "L sqrt(mu/T0)/N", "long_name": "time"}),
        "x": ("x", (np.arange(BINS) + 0.5) * length / BINS, {"units": "L/N",
              "long_name": "position on the ring (bin centre)"}),
        "log10_beta": ("log10_beta", lo + (np.arange(nb) + 0.5) * (hi - lo) / nb, one | {
            "long_name": "log10 beta (bin centre)"}),
    }  # fmt: skip
    if density_modes:
        done = modes[: np.searchsorted(mode_times, reached, side="right")]
        data["density_modes"] = (("time_sample", "k"), done, one | {"long_name":
            "density modes rho_k(t) = sum_j exp(i k x_j(t))"})  # fmt: skip
        coords["time_sample"] = (
            "time_sample",
            mode_times[: done.shape[0]],
            {"units": "L sqrt(mu/T0)/N", "long_name": "sampling time of the density modes"},
        )
        coords["k"] = (
            "k",
            2 * np.pi * np.arange(1, int(density_modes) + 1) / length,
            {"units": "N/L", "long_name": "wave number k = 2 pi n / N"},
        )
    if snapshot_state:
        data.update(_snapshot_variables(snapshot_state, mass, length))
        coords["snapshot_time"] = (
            "snapshot_time",
            np.array([s[0] for s in snapshot_state]),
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
    drift = float((total[-1] - energy0) / energy0) if damping_time is None else np.nan
    attrs = {
        "status": status,
        "n_collisions": int(counters[0]),
        "energy_drift": drift,
        "wall_time_s": wall,
        "collisions_per_second": counters[0] / wall if wall > 0 else np.nan,
        "collapse_time": collapse_time,
        "rule": rule,
        "gamma": str(ratio),
        "n_particles": n,
        "n_modes": int(n_modes),
        "epsilon": float(epsilon) if rule == "constant" else np.nan,
        "damping_time": np.nan if damping_time is None else float(damping_time),
        "initial": initial,
        "t_max": float(t_max),
        "table_fallbacks": int(counters[1]),
        "table_max_cdf_error": np.nan if table is None else table.max_cdf_error,
        "pbeta": "" if pbeta is None else repr(dict(pbeta)),
        "sample_interval": np.nan if sample_interval is None else float(sample_interval),
        "exact_resolution": int(exact_resolution) if rule == "exact" else 0,
        "stationary_kinetic_energy": float(energy0 / (2 * n_modes + 1)),
    }
    return xr.Dataset(data, coords=coords, attrs=attrs)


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
