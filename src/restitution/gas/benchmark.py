"""Cost per collision of the event loop: tournament tree against the thesis' O(N) scan."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import xarray as xr

from ..io import read_dataset
from ..rods.fit import pbeta_spec
from . import simulation
from .ring import run_events, run_events_scan

__all__ = [
    "benchmark_density_modes",
    "benchmark_event_loop",
    "benchmark_simulate",
    "fitted_pbeta",
]

# The thesis-form fit to the gamma = 4/5 Monte-Carlo of the default run
# (results/thesis/pbeta/fit_4-5.nc, docs/analytic-pbeta.md), for benchmarks run before
# the workflow has made that file.
DEFAULT_PBETA = {"form": "thesis", "a": 3.2166, "b": 40.451}


def fitted_pbeta(path):
    """The thesis form's (a, b) from a ``pbeta_fit`` output, or ``DEFAULT_PBETA``."""
    if not Path(path).exists():
        return dict(DEFAULT_PBETA)
    return pbeta_spec(read_dataset(path), "thesis")


def _run(n, seed, gamma, pbeta):
    """The equilibrium gas of N = n with the approximate rule, as :func:`simulate` sets it up."""
    return simulation.prepare_run(n, rule="approximate", seed=seed, gamma=gamma, pbeta=pbeta,
                                  initial="equilibrium")  # fmt: skip


def _advance(run, algorithm, max_collisions):
    progress = run.progress._replace(max_collisions=int(max_collisions))
    if algorithm == "tree":
        run_events(run.ring, run.queue, run.rule, run.rules, progress, np.inf)
    else:
        run_events_scan(run.ring, run.rule, run.rules, progress, np.inf)


def _rate(n, algorithm, seed, gamma, pbeta, min_seconds):
    """Collisions per second of one timing from the equilibrium state of N = n."""
    run = _run(n, seed, gamma, pbeta)
    budget = 1000 if algorithm == "tree" else 20
    done, elapsed = 0, 0.0
    while elapsed < min_seconds or (algorithm == "scan" and done < 200):
        budget *= 2
        t0 = time.perf_counter()
        _advance(run, algorithm, done + budget)
        elapsed += time.perf_counter() - t0
        done = int(run.progress.counters[0])
        if elapsed > 5 * min_seconds:
            break
    return done / elapsed


def benchmark_event_loop(sizes, *, pbeta, gamma="4/5", seed=0, min_seconds=0.5, repeats=3,
                         log=None):  # fmt: skip
    """Collisions per second of both algorithms with the approximate rule, per N.

    Both start from the same equilibrium state, set up by
    :func:`.simulation.prepare_run` as :func:`.simulate` sets it up (the record of
    β per collision included); the tree runs for at least ``min_seconds``, the scan
    for at least ``min_seconds`` or 200 collisions; the median of ``repeats``
    timings is kept. The approximate rule's table draw (sampling) is included in
    the cost.
    """
    rates = {"tree": [], "scan": []}
    for algorithm in ("tree", "scan"):  # compile both before anything is timed
        _advance(_run(8, seed, gamma, pbeta), algorithm, 10)
    for n in sizes:
        for algorithm in ("tree", "scan"):
            # The median of `repeats` timings: single ones scatter on a shared machine.
            rates[algorithm].append(float(np.median([
                _rate(n, algorithm, seed, gamma, pbeta, min_seconds)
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
            simulation.accumulate_density_modes(state, 0.0, float(n_particles), out)
            t0 = time.perf_counter()
            for _ in range(50):
                simulation.accumulate_density_modes(state, 0.0, float(n_particles), out)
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


#: What :func:`benchmark_simulate` times, in its order.
SIMULATE_VARIANTS = (
    "simulate",
    "simulate_no_series",
    "event_loop_whole_run",
    "event_loop_benchmark",
)


def benchmark_simulate(*, pbeta, n_particles=10_000, t_max=2000.0, gamma="4/5", seed=0,
                       repeats=3, log=None):  # fmt: skip
    """The throughput a user gets from :func:`.simulate` against the event-loop benchmark.

    One process, the variants interleaved in each of ``repeats`` rounds (medians kept),
    all from the equilibrium state of :func:`.simulation.prepare_run` with the
    approximate rule:

    * ``simulate``: ``n_collisions / wall_time_s`` of :func:`.simulate` to ``t_max``
      with its default time series (200 sampling times);
    * ``simulate_no_series``: the same with only t = 0 and ``t_max`` sampled;
    * ``event_loop_whole_run``: the bare event loop over the same run, timed around one
      call of :func:`.ring.run_events` to ``t_max``;
    * ``event_loop_benchmark``: :func:`benchmark_event_loop`'s tree rate at this N
      (a window of the run from its start, median of three).

    Their ratios show where a user's throughput goes: to the time series, to the part
    of the run that is timed, or to the driver.
    """
    common = dict(rule="approximate", pbeta=pbeta, gamma=gamma, seed=seed, initial="equilibrium")
    simulation.simulate(100, t_max=10.0, **common)  # compile
    rates = {name: [] for name in SIMULATE_VARIANTS}
    for _ in range(repeats):
        ds = simulation.simulate(n_particles, t_max=t_max, **common)
        rates["simulate"].append(ds.attrs["collisions_per_second"])
        ds = simulation.simulate(n_particles, t_max=t_max, n_log_times=0, n_linear_times=0,
                                 **common)  # fmt: skip
        rates["simulate_no_series"].append(ds.attrs["collisions_per_second"])
        run = simulation.prepare_run(n_particles, **common)
        t0 = time.perf_counter()
        run_events(run.ring, run.queue, run.rule, run.rules, run.progress, t_max)
        rates["event_loop_whole_run"].append(run.progress.counters[0] / (time.perf_counter() - t0))
        bench = benchmark_event_loop([n_particles], pbeta=pbeta, gamma=gamma, seed=seed)
        rates["event_loop_benchmark"].append(
            float(bench.collisions_per_second.sel(algorithm="tree").values[0]))  # fmt: skip
        if log is not None:
            log(", ".join(f"{k} {v[-1]:.3g}/s" for k, v in rates.items()))
    median = np.array([np.median(rates[k]) for k in SIMULATE_VARIANTS])
    return xr.Dataset(
        {
            "collisions_per_second": ("variant", median, {"units": "1/s", "long_name":
                                      "collisions per second on one thread, median"}),
            "ratio_to_benchmark": ("variant", median / median[-1], {"units": "1", "long_name":
                                   "collisions per second / the event-loop benchmark's"}),
            "rounds": (("round", "variant"), np.array([rates[k] for k in SIMULATE_VARIANTS]).T,
                       {"units": "1/s", "long_name": "collisions per second, each round"}),
        },
        coords={"variant": ("variant", list(SIMULATE_VARIANTS), {"units": "1", "long_name":
                            "what was timed (restitution.gas.benchmark.benchmark_simulate)"})},
        attrs={"n_particles": n_particles, "t_max": t_max, "rule": "approximate",
               "initial": "equilibrium"},
    )  # fmt: skip
