"""Physics checks of the workflow configuration that a JSON schema cannot express.

``workflow/Snakefile`` validates the config against
``workflow/schemas/config.schema.yaml`` first (types, ranges, unknown keys) and
then calls :func:`check_config`, so that a bad value stops the run before any
job starts, with a message naming the key and the allowed range.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from .rods.ratios import parse_gamma

__all__ = ["ConfigError", "check_config", "beta_grid"]


class ConfigError(ValueError):
    """A configuration value is out of its allowed range."""


def _fail(key: str, message: str):
    raise ConfigError(f"config key '{key}': {message}")


def _gamma(key: str, value: Any):
    try:
        return parse_gamma(value)
    except ValueError as error:
        _fail(key, str(error))


def _resolution(key: str, value: Any, ratio) -> None:
    unit = ratio.p * ratio.s
    if value % unit:
        _fail(
            key,
            f"{value} grid points per unit time is not a multiple of p*s = {unit} for "
            f"gamma = {ratio}; every memory shift must land on the grid (eq. 2.18)",
        )


def beta_grid(beta_config: Mapping[str, Any]):
    """The log-spaced β grid of ``pbeta.beta`` = {min, max, count}."""
    import numpy as np

    lo, hi, count = float(beta_config["min"]), float(beta_config["max"]), int(beta_config["count"])
    if count == 1:
        return np.array([lo])
    return np.geomspace(lo, hi, count)


def check_config(config: Mapping[str, Any]) -> None:
    """Raise :class:`ConfigError` naming the first key whose value is physically invalid."""
    if "pbeta" in config:
        _check_pbeta(config["pbeta"])
    if "dsf" in config:
        dsf = config["dsf"]
        if dsf["n_particles"] % 2:
            _fail("dsf.n_particles", f"{dsf['n_particles']} must be even (rod types alternate)")
        samples = int(dsf["t_max"] / dsf["sample_interval"])
        if samples // dsf["segments"] < 16:
            _fail("dsf.segments", f"{dsf['segments']} segments of {samples} samples leave fewer "
                  "than 16 samples per segment; lengthen t_max or use fewer segments")  # fmt: skip
        if dsf["density_modes"] > dsf["n_particles"] // 2:
            _fail("dsf.density_modes", f"must be <= n_particles/2 = {dsf['n_particles'] // 2}")
    if "rod_modes" in config:
        _check_rod_modes(config["rod_modes"])
    if "spheres" in config:
        fig = config["spheres"]["fig_5_1"]
        if abs(fig["m"]) > fig["n"]:
            _fail(
                "spheres.fig_5_1.m", f"{fig['m']} must lie in [-n, n] = [{-fig['n']}, {fig['n']}]"
            )
    if "sound_peaks" in config:
        _check_sound_peaks(config["sound_peaks"], config.get("gas", {}).get("n_modes"))
        for name, spec in config["sound_peaks"]["systems"].items():
            if spec["rule"] == "approximate":
                _check_fitted(f"sound_peaks.systems.{name}.gamma", spec["gamma"], config)
    if "gas" in config:
        _check_gas(config["gas"])
        _check_fitted("gas.gamma", config["gas"]["gamma"], config)


def _check_fitted(key: str, gamma: Any, config: Mapping[str, Any]) -> None:
    """The approximate rule reads the p_beta fit of its gamma: it must be in pbeta.gammas."""
    fitted = [parse_gamma(g) for g in config.get("pbeta", {}).get("gammas", [])]
    if parse_gamma(gamma) not in fitted:
        _fail(key, f"{gamma} must be one of pbeta.gammas, whose fit the approximate rule reads")


def _check_gas(gas: Mapping[str, Any]) -> None:
    ratio = _gamma("gas.gamma", gas["gamma"])
    if ratio.p == ratio.s:
        _fail("gas.gamma", "gamma = 1 makes every collision elastic (eq. 2.38); use p < s")
    _resolution("gas.exact_resolution", gas["exact_resolution"], ratio)
    sizes = {f"gas.runs.{name}": run for name, run in gas["runs"].items()}
    sizes["gas.n_modes_sweep"] = gas["n_modes_sweep"]
    sizes["gas.ensemble"] = gas["ensemble"]
    for key, run in sizes.items():
        if run["n_particles"] % 2:
            _fail(f"{key}.n_particles", f"{run['n_particles']} must be even (rod types alternate)")
        for i, t in enumerate(run.get("snapshot_times", [])):
            if t > run["t_max"]:
                _fail(f"{key}.snapshot_times[{i}]", f"{t} lies beyond t_max = {run['t_max']}")
    for name in gas["runs"]:
        if not name.replace("_", "").isalnum():
            _fail(f"gas.runs.{name}", "run names may hold letters, digits and _ only")


def _check_pbeta(pbeta: Mapping[str, Any]) -> None:
    ratios = [_gamma(f"pbeta.gammas[{i}]", g) for i, g in enumerate(pbeta["gammas"])]
    if len({(r.p, r.s) for r in ratios}) != len(ratios):
        _fail("pbeta.gammas", f"lists the same length ratio twice ({pbeta['gammas']})")
    beta = pbeta["beta"]
    if not beta["min"] <= beta["max"]:
        _fail("pbeta.beta", f"min = {beta['min']} must be <= max = {beta['max']}")
    if beta["count"] == 1 and beta["min"] != beta["max"]:
        _fail("pbeta.beta.count", "is 1, so min and max must be equal")
    traj = pbeta["trajectory"]
    ratio = _gamma("pbeta.trajectory.gamma", traj["gamma"])
    _resolution("pbeta.trajectory.resolution", traj["resolution"], ratio)
    bench = pbeta["benchmark"]
    ratio = _gamma("pbeta.benchmark.gamma", bench["gamma"])
    if ratio.p == ratio.s:
        _fail("pbeta.benchmark.gamma", "gamma = 1 has no discretisation error to measure")
    ref = bench["reference_resolution"]
    _resolution("pbeta.benchmark.reference_resolution", ref, ratio)
    for i, res in enumerate(bench["resolutions"]):
        key = f"pbeta.benchmark.resolutions[{i}]"
        _resolution(key, res, ratio)
        if ref % res or res >= ref:
            _fail(key, f"{res} must divide reference_resolution = {ref} and be smaller "
                       "(the coarse noise is aggregated from the reference noise)")  # fmt: skip
    small = bench["small_beta"]
    ratio = _gamma("pbeta.benchmark.small_beta.gamma", small["gamma"])
    if ratio.p == ratio.s:
        _fail("pbeta.benchmark.small_beta.gamma", "gamma = 1 has no grid atom to measure")


def _check_sound_peaks(peaks: Mapping[str, Any], n_modes: int | None = None) -> None:
    """``n_modes``: the rods' N_mod where a system names none (``gas.n_modes``)."""
    import math

    from .gas.hydrodynamics import kpz_coupling, normal_modes
    from .gas.simulation import DEFAULT_N_MODES

    n_modes = DEFAULT_N_MODES if n_modes is None else n_modes

    n = peaks["n_particles"]
    if n % 2:
        _fail("sound_peaks.n_particles", f"{n} must be even (rod types alternate)")
    bins = n / peaks["bin_width"]
    if abs(bins - round(bins)) > 1e-9 or round(bins) % 2:
        _fail("sound_peaks.bin_width", f"{peaks['bin_width']} must divide n_particles = {n} "
              "into an even number of bins")  # fmt: skip
    steps = peaks["t_max"] / peaks["spacing"]
    if abs(steps - round(steps)) > 1e-9:
        _fail("sound_peaks.t_max", f"{peaks['t_max']} must be a multiple of spacing")
    for i, lag in enumerate(peaks["lags"]):
        k = lag / peaks["spacing"]
        if abs(k - round(k)) > 1e-9 or lag > peaks["t_max"]:
            _fail(f"sound_peaks.lags[{i}]", f"{lag} must be a multiple of spacing = "
                  f"{peaks['spacing']} and at most t_max = {peaks['t_max']}")  # fmt: skip
    for name, spec in peaks["systems"].items():
        key = f"sound_peaks.systems.{name}"
        ratio = _gamma(f"{key}.gamma", spec["gamma"])
        if spec["rule"] == "constant" and spec.get("epsilon", 1.0) != 1.0:
            _fail(f"{key}.epsilon", "only epsilon = 1 (elastic) has an equilibrium to correlate")
        if spec["rule"] != "constant" and ratio.p == ratio.s:
            _fail(f"{key}.gamma", "gamma = 1 makes every collision elastic; use p < s")
        heat_capacity = 0.5 if spec["rule"] == "constant" else 0.5 + spec.get("n_modes", n_modes)
        modes = normal_modes(0.5 * (ratio.period_short + ratio.period_long), 1.0, 1.0,
                             heat_capacity)  # fmt: skip
        lag = max(peaks["lags"])
        width = math.sqrt(0.510523) * (kpz_coupling(modes) * lag) ** (2 / 3)
        reach = modes.speeds[2] * lag + peaks["window"] * width
        if reach > n / 2:
            _fail("sound_peaks.lags", f"the largest lag {lag} carries the sound peak of {name} "
                  f"and its window to {reach:.0f} > L/2 = {n / 2:g}, where the two peaks "
                  "meet across the ring; use smaller lags or more particles")  # fmt: skip
    for i, name in enumerate(peaks.get("compare") or []):
        if name not in peaks["systems"]:
            _fail(f"sound_peaks.compare[{i}]", f"{name!r} is not one of sound_peaks.systems "
                  f"({', '.join(peaks['systems'])})")  # fmt: skip


def _check_rod_modes(rod_modes: Mapping[str, Any]) -> None:
    for key in ("quiet", "conjecture"):
        for i, g in enumerate(rod_modes[key]["gammas"]):
            _gamma(f"rod_modes.{key}.gammas[{i}]", g)
    conjecture = rod_modes["conjecture"]
    if len(conjecture["samples"]) != len(conjecture["n_modes"]):
        _fail("rod_modes.conjecture.samples", f"has {len(conjecture['samples'])} entries; it "
              f"needs one per entry of rod_modes.conjecture.n_modes "
              f"({len(conjecture['n_modes'])})")  # fmt: skip
    for i, g in enumerate(conjecture["gammas"]):
        _resolution(f"rod_modes.conjecture.reference_resolution (for gammas[{i}] = {g})",
                    conjecture["reference_resolution"], parse_gamma(g))  # fmt: skip
    for key in ("benchmark", "fixed_step"):
        _gamma(f"rod_modes.{key}.gamma", rod_modes[key]["gamma"])
    if min(rod_modes["benchmark"]["n_modes"]) < 1:
        _fail("rod_modes.benchmark.n_modes", "must be >= 1 (rigid rods have nothing to time)")
