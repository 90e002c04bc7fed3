"""Cost per collision of the event loop: tournament tree against the thesis' O(N) scan."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import xarray as xr

from ..io import read_dataset
from ..rods.fit import pbeta_spec
from ..rods.ratios import parse_gamma
from . import simulation
from .queue import tree_arrays
from .ring import init_queue, run_events, run_events_scan
from .rules import RULES

__all__ = ["benchmark_density_modes", "benchmark_event_loop", "fitted_pbeta"]

# The thesis-form fit to the gamma = 4/5 Monte-Carlo of the default run (README), for
# benchmarks run before the workflow has made results/thesis/pbeta/fit_4-5.nc.
DEFAULT_PBETA = {"form": "thesis", "a": 3.2166, "b": 40.451}


def fitted_pbeta(path):
    """The thesis form's (a, b) from a ``pbeta_fit`` output, or ``DEFAULT_PBETA``."""
    if not Path(path).exists():
        return dict(DEFAULT_PBETA)
    return pbeta_spec(read_dataset(path), "thesis")


def _state(n, seed, gamma):
    ratio = parse_gamma(gamma)
    x, v, bath, mass, short = simulation._initial_state(n, ratio, "equilibrium", 10,
                                                        np.random.default_rng(seed))  # fmt: skip
    return x, v, bath, mass, short


def _warm_up(approx, exact, rule, gamma, seed):
    """Compile both kernels before anything is timed."""
    x, v, bath, mass, _ = _state(8, seed, gamma)
    state = np.ascontiguousarray(np.stack([x, np.zeros(8), v, bath], axis=1))
    masses = np.array([mass[0], mass[1]])
    size, tree, times = tree_arrays(8)
    init_queue(state, 8.0, 0.0, times, tree, size)
    counters = np.zeros(3, dtype=np.int64)
    run_events(
        state.copy(),
        masses,
        times,
        tree,
        size,
        8.0,
        np.zeros(2),
        np.inf,
        10,
        10,
        0.0,
        rule,
        0.8,
        approx,
        exact,
        counters,
        np.zeros(0, dtype=np.int64),
        0.0,
        0.0,
        10**15,
    )
    run_events_scan(state.copy(), masses, 8.0, np.zeros(2), np.inf, 10, 10, rule, 0.8, approx,
                    exact, np.zeros(3, dtype=np.int64))  # fmt: skip


def _rate(n, algorithm, seed, gamma, rule, approx, exact, min_seconds):
    """Collisions per second of one timing from the equilibrium state of N = n."""
    x, v, bath, mass, _ = _state(n, seed, gamma)
    state = np.ascontiguousarray(np.stack([x, np.zeros(n), v, bath], axis=1))
    masses = np.array([mass[0], mass[1]])
    clock = np.zeros(2)
    counters = np.zeros(3, dtype=np.int64)
    budget = 1000 if algorithm == "tree" else 20
    done, elapsed = 0, 0.0
    if algorithm == "tree":
        size, tree, times = tree_arrays(n)
        init_queue(state, float(n), 0.0, times, tree, size)
    simulation._seed_numba(seed)
    while elapsed < min_seconds or (algorithm == "scan" and done < 200):
        budget *= 2
        t0 = time.perf_counter()
        if algorithm == "tree":
            run_events(state, masses, times, tree, size, float(n), clock, np.inf, done + budget,
                       10, 0.0, rule, 0.8, approx, exact, counters, np.zeros(0, dtype=np.int64),
                       0.0, 0.0, 10**15)  # fmt: skip
        else:
            run_events_scan(state, masses, float(n), clock, np.inf, done + budget, 10, rule, 0.8,
                            approx, exact, counters)  # fmt: skip
        elapsed += time.perf_counter() - t0
        done = int(counters[0])
        if elapsed > 5 * min_seconds:
            break
    return done / elapsed


def benchmark_event_loop(sizes, *, pbeta, gamma="4/5", seed=0, min_seconds=0.5, repeats=3,
                         log=None):  # fmt: skip
    """Collisions per second of both algorithms with the approximate rule, per N.

    Both start from the same equilibrium state; the tree runs for at least
    ``min_seconds``, the scan for at least ``min_seconds`` or 200 collisions;
    the median of ``repeats`` timings is kept. The approximate rule's table
    draw (sampling) is included in the cost.
    """
    table = simulation.pbeta_table(parse_gamma(gamma), pbeta)
    approx = simulation._approx_tuple(table)
    exact = simulation._dummy_exact()
    rule = RULES["approximate"]
    rates = {"tree": [], "scan": []}
    _warm_up(approx, exact, rule, gamma, seed)
    for n in sizes:
        for algorithm in ("tree", "scan"):
            # The median of `repeats` timings: single ones scatter by ~10 % on a shared VM.
            rates[algorithm].append(float(np.median([
                _rate(n, algorithm, seed, gamma, rule, approx, exact, min_seconds)
                for _ in range(repeats)])))  # fmt: skip
        if log is not None:
            log(f"N = {n}: tree {rates['tree'][-1]:.3g}/s, scan {rates['scan'][-1]:.3g}/s, "
                f"ratio {rates['tree'][-1] / rates['scan'][-1]:.3g}")  # fmt: skip
    sizes = np.asarray(sizes, dtype=np.int64)
    tree_rate, scan_rate = np.array(rates["tree"]), np.array(rates["scan"])
    return xr.Dataset(
        {
            "collisions_per_second": (("algorithm", "n_particles"),
                                      np.stack([tree_rate, scan_rate]), {"units": "1/s",
                                      "long_name": "collisions per second on one thread"}),
            "cost_per_collision": (("algorithm", "n_particles"),
                                   1e9 / np.stack([tree_rate, scan_rate]), {"units": "ns",
                                   "long_name": "wall time per collision, sampling included"}),
        },
        coords={
            "algorithm": ("algorithm", ["tree", "scan"], {"units": "1", "long_name":
                          "tree: O(log N) tournament tree; scan: the thesis' O(N) search"}),
            "n_particles": ("n_particles", sizes, {"units": "1", "long_name": "N"}),
        },
        attrs={"rule": "approximate", "gamma": str(gamma)},
    )  # fmt: skip


def benchmark_density_modes(mode_counts, *, pbeta, n_particles=10_000, t_max=2000.0,
                            sample_interval=1.0, gamma="4/5", seed=0, log=None):  # fmt: skip
    """Cost of recording ρ_k(t) in-run (ch. 3.5.1): per sample and as a share of the run.

    Runs the equilibrium gas (approximate rule) once per entry of ``mode_counts``
    (0 = no density modes) and times the accumulation kernel alone, N particles
    × n_k modes per sample.
    """
    common = dict(rule="approximate", pbeta=pbeta, gamma=gamma, t_max=t_max, seed=seed,
                  initial="equilibrium", n_log_times=2, n_linear_times=2)  # fmt: skip
    simulation.simulate(100, **common, density_modes=2, sample_interval=sample_interval)  # compile
    walls, kernel = [], []
    state = np.ascontiguousarray(np.stack([np.sort(np.random.default_rng(seed).uniform(
        0, n_particles, n_particles)), np.zeros(n_particles), np.ones(n_particles),
        np.ones(n_particles)], axis=1))  # fmt: skip
    for n_k in mode_counts:
        extra = {"density_modes": int(n_k), "sample_interval": sample_interval} if n_k else {}
        ds = simulation.simulate(n_particles, **common, **extra)
        walls.append(float(ds.attrs["wall_time_s"]))
        if n_k:
            out = np.zeros(int(n_k), dtype=np.complex128)
            simulation._density_modes(state, 0.0, float(n_particles), out)
            t0 = time.perf_counter()
            for _ in range(50):
                simulation._density_modes(state, 0.0, float(n_particles), out)
            kernel.append((time.perf_counter() - t0) / 50)
        else:
            kernel.append(0.0)
        if log is not None:
            log(f"n_k = {n_k}: run {walls[-1]:.3g} s, kernel {kernel[-1] * 1e3:.3g} ms/sample")
    walls, kernel = np.array(walls), np.array(kernel)
    samples = int(t_max / sample_interval) + 1
    return xr.Dataset(
        {
            "wall_time": ("density_modes", walls, {"units": "s",
                          "long_name": "wall time of the run, one thread"}),
            "kernel_time_per_sample": ("density_modes", kernel, {"units": "s",
                                       "long_name": "accumulation of rho_k, one sample"}),
            "kernel_time_per_particle_mode": ("density_modes", kernel / (n_particles *
                np.maximum(np.asarray(mode_counts), 1)), {"units": "s",
                "long_name": "accumulation cost per particle and mode"}),
            "share_of_run": ("density_modes", kernel * samples / walls, {"units": "1",
                             "long_name": "share of the run spent accumulating rho_k"}),
        },
        coords={"density_modes": ("density_modes", np.asarray(mode_counts), {"units": "1",
                "long_name": "number of modes k recorded"})},
        attrs={"n_particles": n_particles, "t_max": t_max, "sample_interval": sample_interval},
    )  # fmt: skip
