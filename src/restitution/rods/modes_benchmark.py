"""Cost against accuracy of the finite-mode collisions (:mod:`.modes`).

* :func:`benchmark_modes`: collisions per second of the bounded contact search against
  N_mod, with what it costs (gap evaluations and δ-collisions per collision), and the
  exponent of the cost in N_mod.
* :func:`benchmark_fixed_step`: the thesis' fixed-step search against its step,
  paired with the bounded search on the same initial states: the fraction of
  collisions in which it steps over a contact, the error it makes in ε, and its speed.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import time

import numba
import numpy as np
import xarray as xr
from scipy import stats

from .modes import collide_modes, rod_modes

__all__ = ["benchmark_fixed_step", "benchmark_modes", "direct_evaluation_time", "fastest_period"]

_ONE = {"units": "1"}


def fastest_period(gamma, n_modes):
    """Period of the fastest mode, Γ₁/N_mod (the shorter rod's mode N_mod; units l/c)."""
    modes = rod_modes(gamma, n_modes)
    return 2 * np.pi / (modes.fundamental_short * n_modes)


@numba.njit(cache=True, nogil=True)
def _direct_sums(c_re, c_im, omega, times):
    """The baseline the kernel's phase recurrences replace: V and its first three
    derivatives, Re Σ (iω)^q c e^{iωt}, with one cosine and one sine per mode and time.
    Returns the sum over ``times`` of V + V̇ + V̈ + V⃛ (so that nothing is optimised
    away)."""
    total = 0.0
    for t in times:
        v0 = v1 = v2 = v3 = 0.0
        for j in range(omega.size):
            w = omega[j]
            cs, sn = np.cos(w * t), np.sin(w * t)
            re = c_re[j] * cs - c_im[j] * sn  # Re c e^{iωt}
            im = c_re[j] * sn + c_im[j] * cs  # Im c e^{iωt}
            v0 += re
            v1 -= w * im
            v2 -= w * w * re
            v3 += w * w * w * im
        total += v0 + v1 + v2 + v3
    return total


def direct_evaluation_time(gamma, n_modes, *, seed=0, evaluations=20_000):
    """Wall time (s) of one evaluation of the gap and three derivatives over both rods'
    modes by direct cosines and sines (:func:`_direct_sums`), best of three: the
    same-process baseline against which the kernel's cost is quoted, so that the speed
    is a ratio that does not depend on the machine's speed that hour."""
    modes = rod_modes(gamma, n_modes)
    rng = np.random.default_rng(seed)
    omega = np.concatenate([modes.omega_short.ravel()[:n_modes],
                            modes.omega_long.ravel()[:n_modes]])  # fmt: skip
    c_re, c_im = rng.standard_normal((2, omega.size)) / np.maximum(omega, 1.0)
    times = rng.uniform(0.0, 2.0, evaluations)
    _direct_sums(c_re, c_im, omega, times[:2])  # compile
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        _direct_sums(c_re, c_im, omega, times)
        best = min(best, time.perf_counter() - t0)
    return best / evaluations


def _timed(gamma, n_modes, beta, *, seed, min_seconds, repeats=5, **kwargs):
    """Rates of ``repeats`` batches of collisions on distinct seeds, each batch sized (by
    doubling) to take ``min_seconds / repeats``: (best rate, median rate, details of the
    last batch). The best of repeats estimates the speed of an otherwise idle core, as
    :mod:`timeit` does; the median shows the spread on a shared machine."""
    collide_modes(gamma, n_modes, beta, 1, seed=seed, **kwargs)  # compile, warm caches
    batch = 1
    while True:
        t0 = time.perf_counter()
        collide_modes(gamma, n_modes, beta, batch, seed=seed, **kwargs)
        if time.perf_counter() - t0 >= min_seconds / repeats:
            break
        batch *= 2
    rates = []
    for k in range(repeats):
        t0 = time.perf_counter()
        ds = collide_modes(gamma, n_modes, beta, batch, seed=seed + 1 + k * batch,
                           details=True, **kwargs)  # fmt: skip
        rates.append(batch / (time.perf_counter() - t0))
    return max(rates), float(np.median(rates)), ds


def benchmark_modes(gamma, beta, n_modes, *, seed=0, min_seconds=2.0, log=None):
    """Collisions per second of :func:`collide_modes` (bounded search) against N_mod.

    Returns a Dataset over ``n_modes``: collisions per second on one thread (best and
    median of five batches on distinct seeds, :func:`_timed`), gap
    evaluations and δ-collisions per collision, the wall time per evaluation and
    mode, and the cost of one collision in units of one direct evaluation timed in the
    same process (:func:`direct_evaluation_time`; a ratio, so comparable between
    machines and hours); attributes ``cost_exponent`` (and its error): the slope of
    log(cost) against log N_mod over N_mod ≥ 64, and of the evaluations and δ-collisions
    likewise.
    """
    rows = []
    for n in n_modes:
        rate, median, ds = _timed(gamma, int(n), beta, seed=seed, min_seconds=min_seconds)
        direct = direct_evaluation_time(gamma, int(n), seed=seed) if n > 0 else np.nan
        evaluations = float(ds.evaluations.mean())
        rows.append((rate, median, evaluations, float(ds.n_contacts.mean()),
                     1e9 / (rate * evaluations * 2 * max(int(n), 1)), 1e9 * direct,
                     1 / (median * direct)))  # fmt: skip
        if log is not None:
            log(f"N_mod = {n}: {rate:.4g} collisions/s (median {median:.4g}), "
                f"{evaluations:.4g} evaluations, {rows[-1][3]:.4g} delta-collisions per "
                f"collision; one collision costs {rows[-1][6]:.4g} direct evaluations")  # fmt: skip
    columns = (np.array(c) for c in zip(*rows, strict=True))
    rate, median, evaluations, contacts, per_mode, direct, relative = columns
    n = np.asarray(n_modes, dtype=float)
    attrs = {"gamma": str(gamma), "beta": float(beta)}
    big = n >= 64
    for name, y in (("cost", 1 / rate), ("evaluations", evaluations), ("contacts", contacts)):
        if big.sum() >= 2:
            fit = stats.linregress(np.log(n[big]), np.log(y[big]))
            attrs[f"{name}_exponent"] = float(fit.slope)
            attrs[f"{name}_exponent_err"] = float(fit.stderr) if big.sum() > 2 else np.nan
    return xr.Dataset(
        {
            "collisions_per_second": ("n_modes", rate, {"units": "1/s", "long_name":
                "collisions per second, bounded search, one thread (best of 5 batches)"}),
            "collisions_per_second_median": ("n_modes", median, {"units": "1/s",
                "long_name": "collisions per second, median of 5 batches"}),
            "evaluations": ("n_modes", evaluations, _ONE | {"long_name":
                "gap evaluations per collision"}),
            "n_contacts": ("n_modes", contacts, _ONE | {"long_name":
                "delta-collisions per collision"}),
            "time_per_mode_evaluation": ("n_modes", per_mode, {"units": "ns", "long_name":
                "wall time per evaluation and mode (both rods counted)"}),
            "direct_evaluation_time": ("n_modes", direct, {"units": "ns", "long_name":
                "wall time of one direct (cos/sin per mode) evaluation of the gap and "
                "three derivatives, both rods, same process"}),
            "cost_in_direct_evaluations": ("n_modes", relative, _ONE | {"long_name":
                "median wall time per collision / direct evaluation time"}),
        },
        coords={"n_modes": ("n_modes", np.asarray(n_modes, dtype=np.int64), _ONE | {
            "long_name": "N_mod, modes per rod"})},
        attrs=attrs,
    )  # fmt: skip


def benchmark_fixed_step(gamma, beta, n_modes, n, steps, *, seed=0, log=None):
    """The fixed-step search against its step, paired with the bounded search.

    ``steps`` are in units of the fastest mode's period (:func:`fastest_period`). Both
    searches start from the same thermal states (same seed). Returns a Dataset over
    ``step``: the fraction of collisions with at least one missed contact, the missed
    contacts per collision, the mean and largest |ε_fixed − ε_bounded|, and collisions
    per second; the bounded search's rate in the attributes.
    """
    period = fastest_period(gamma, n_modes)
    collide_modes(gamma, n_modes, beta, 1, seed=seed)
    t0 = time.perf_counter()
    bounded = collide_modes(gamma, n_modes, beta, n, seed=seed, details=True)
    bounded_rate = n / (time.perf_counter() - t0)
    rows = []
    for f in steps:
        fixed = {"search": "fixed", "fixed_step": f * period}
        t0 = time.perf_counter()  # the fixed search's own cost, without counting misses
        collide_modes(gamma, n_modes, beta, n, seed=seed, count_missed=False, **fixed)
        wall = time.perf_counter() - t0
        ds = collide_modes(gamma, n_modes, beta, n, seed=seed, details=True, **fixed)
        missed = ds.missed_contacts.values
        error = np.abs(ds.restitution_coefficient.values - bounded.restitution_coefficient.values)
        rows.append(((missed > 0).mean(), missed.mean(), np.nanmean(error), np.nanmax(error),
                     n / wall))  # fmt: skip
        if log is not None:
            log(f"step {f:g} T_min: missed in {100 * rows[-1][0]:.1f} % of collisions, "
                f"mean |d eps| {rows[-1][2]:.3g}")  # fmt: skip
    columns = (np.array(c) for c in zip(*rows, strict=True))
    fraction, per_collision, mean_err, max_err, rate = columns
    return xr.Dataset(
        {
            "missed_fraction": ("step", fraction, _ONE | {"long_name":
                "fraction of collisions with a missed contact"}),
            "missed_contacts": ("step", per_collision, _ONE | {"long_name":
                "missed contacts per collision"}),
            "mean_epsilon_error": ("step", mean_err, _ONE | {"long_name":
                "mean |eps_fixed - eps_bounded|"}),
            "max_epsilon_error": ("step", max_err, _ONE | {"long_name":
                "largest |eps_fixed - eps_bounded|"}),
            "collisions_per_second": ("step", rate, {"units": "1/s", "long_name":
                "collisions per second of the fixed-step search, one thread"}),
        },
        coords={"step": ("step", np.asarray(steps, dtype=float), _ONE | {"long_name":
            "fixed step / period of the fastest mode"})},
        attrs={"gamma": str(gamma), "beta": float(beta), "n_modes": int(n_modes),
               "collisions": int(n), "fastest_period": float(period),
               "bounded_collisions_per_second": float(bounded_rate)},
    )  # fmt: skip
