"""Do finite-mode collisions converge to the memory equation? (thesis ch. 4.2)

The thesis derives eq. (2.18) by taking N_mod → ∞ before the hard-core limit α → ∞,
and the δ-collisions of ch. 4.1–4.3 by taking α → ∞ at finite N_mod; it believes,
without proof, that the two limits commute. If they do, the law of ε from
:func:`~restitution.rods.collide_modes` tends to that of
:func:`~restitution.rods.sample_exact` as N_mod grows, at every β, with no free
factor (the units agree, :mod:`.modes`). This module measures that: the two-sample
Kolmogorov–Smirnov distance, its sampling floor, and the differences of the first
two moments with their standard errors, per (γ, β, N_mod); and, for quiet rods
(β = ∞), the approach of ε to Saint-Venant's γ.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import time

import numpy as np
import xarray as xr
from scipy import stats

from .modes import collide_modes
from .ratios import parse_gamma

__all__ = ["conjecture_dataset", "convergence_rate", "ks_floor", "mode_samples", "quiet_table"]

_ONE = {"units": "1"}


def quiet_table(gamma, n_modes):
    """ε(N_mod) of rods at rest inside (β = ∞), one collision each (it is deterministic).

    Returns a Dataset over ``n_modes`` with ε, ε − γ, the δ-collisions, the duration
    and the wall time.
    """
    ratio = parse_gamma(gamma)
    rows = []
    for n in n_modes:
        t0 = time.perf_counter()
        ds = collide_modes(ratio, int(n), np.inf, 1, seed=0, details=True)
        rows.append((float(ds.restitution_coefficient[0]), int(ds.n_contacts[0]),
                     float(ds.duration[0]), float(ds.energy_error[0]),
                     time.perf_counter() - t0))  # fmt: skip
    eps, contacts, duration, energy, wall = (np.array(c) for c in zip(*rows, strict=True))
    return xr.Dataset(
        {
            "restitution_coefficient": ("n_modes", eps, _ONE | {"long_name":
                "epsilon of quiet rods (beta = inf)"}),
            "deviation_from_gamma": ("n_modes", eps - ratio.gamma, _ONE | {"long_name":
                "epsilon - gamma (Saint-Venant's limit, ch. 2.2.2)"}),
            "n_contacts": ("n_modes", contacts, _ONE | {"long_name": "delta-collisions"}),
            "duration": ("n_modes", duration, {"units": "l/c", "long_name":
                "first to last delta-collision"}),
            "energy_error": ("n_modes", energy, _ONE | {"long_name":
                "relative energy change over the collision"}),
            "wall_time": ("n_modes", wall, {"units": "s", "long_name":
                "wall time of the collision, one thread"}),
        },
        coords={"n_modes": ("n_modes", np.asarray(n_modes, dtype=np.int64), _ONE | {
            "long_name": "N_mod, modes per rod"})},
        attrs={"gamma": str(ratio)},
    )  # fmt: skip


def mode_samples(gamma, n_modes, beta, n, *, seed):
    """``n`` collisions of :func:`collide_modes` with their details and the wall time."""
    t0 = time.perf_counter()
    ds = collide_modes(gamma, n_modes, beta, n, seed=seed, details=True)
    wall = time.perf_counter() - t0
    ds.coords["collision"] = ("collision", np.arange(n), _ONE | {"long_name": "collision"})
    ds.attrs.update(wall_time_s=wall, collisions_per_second=n / wall)
    return ds


def ks_floor(n, m):
    """The KS distance two samples of sizes n, m from one law exceed with probability
    0.05 (asymptotic: 1.358 √((n + m)/(n m)))."""
    return 1.358 * np.sqrt((n + m) / (n * m))


def conjecture_dataset(samples, exact):
    """KS distance and moment differences of finite-mode samples to eq. (2.18).

    Parameters
    ----------
    samples : list of xarray.Dataset
        :func:`mode_samples` outputs (attributes gamma, n_modes, beta).
    exact : dict
        {(gamma string, beta): array of ε from ``sample_exact``}.

    Returns
    -------
    xarray.Dataset
        Over (gamma, beta, n_modes): ``ks_distance``, ``ks_floor`` (5 % level),
        ``mean_difference`` and ``variance_difference`` (finite-mode minus exact) with
        standard errors, the sample sizes, and collisions per second.
    """
    gammas = sorted({s.attrs["gamma"] for s in samples}, key=lambda g: parse_gamma(g).gamma)
    betas = sorted({float(s.attrs["beta"]) for s in samples})
    n_modes = sorted({int(s.attrs["n_modes"]) for s in samples})
    shape = (len(gammas), len(betas), len(n_modes))
    names = ("ks_distance", "ks_floor", "mean_difference", "mean_difference_err",
             "variance_difference", "variance_difference_err", "samples", "rate")  # fmt: skip
    out = {name: np.full(shape, np.nan) for name in names}
    for s in samples:
        i = gammas.index(s.attrs["gamma"])
        j = betas.index(float(s.attrs["beta"]))
        k = n_modes.index(int(s.attrs["n_modes"]))
        eps = s.restitution_coefficient.values
        ref = np.asarray(exact[(s.attrs["gamma"], float(s.attrs["beta"]))])
        out["ks_distance"][i, j, k] = stats.ks_2samp(eps, ref).statistic
        out["ks_floor"][i, j, k] = ks_floor(eps.size, ref.size)
        out["mean_difference"][i, j, k] = eps.mean() - ref.mean()
        out["mean_difference_err"][i, j, k] = np.sqrt(eps.var(ddof=1) / eps.size
                                                      + ref.var(ddof=1) / ref.size)  # fmt: skip
        out["variance_difference"][i, j, k] = eps.var(ddof=1) - ref.var(ddof=1)
        out["variance_difference_err"][i, j, k] = np.sqrt(
            _variance_of_variance(eps) + _variance_of_variance(ref)
        )
        out["samples"][i, j, k] = eps.size
        out["rate"][i, j, k] = s.attrs["collisions_per_second"]
    dims = ("gamma", "beta", "n_modes")
    long = {
        "ks_distance": "two-sample KS distance of finite-mode epsilon to eq. (2.18)",
        "ks_floor": "KS distance of two samples of one law at the 5 % level",
        "mean_difference": "<eps> finite modes - <eps> eq. (2.18)",
        "mean_difference_err": "standard error of mean_difference",
        "variance_difference": "Var eps finite modes - Var eps eq. (2.18)",
        "variance_difference_err": "standard error of variance_difference",
        "samples": "finite-mode collisions",
        "rate": "finite-mode collisions per second, one thread",
    }
    units = {"rate": "1/s"}
    data = {name: (dims, out[name], {"units": units.get(name, "1"), "long_name": long[name]})
            for name in names}  # fmt: skip
    data["reference_samples"] = (("gamma", "beta"), np.array(
        [[len(exact[(g, b)]) for b in betas] for g in gammas], dtype=float), _ONE | {
        "long_name": "samples of eq. (2.18)"})  # fmt: skip
    coords = {
        "gamma": ("gamma", gammas, _ONE | {"long_name": "length ratio p/s"}),
        "beta": ("beta", np.array(betas), _ONE | {"long_name": "beta = E_tr / T_B"}),
        "n_modes": ("n_modes", np.array(n_modes, dtype=np.int64), _ONE | {
            "long_name": "N_mod, modes per rod"}),
    }  # fmt: skip
    ds = xr.Dataset(data, coords=coords)
    ks_rate, ks_err, mean_rate, mean_err = convergence_rate(ds)
    for name, value, what in (
        ("ks_decay_exponent", ks_rate, "a of KS ~ N_mod^-a over the N_mod with KS > 2 floor"),
        ("ks_decay_exponent_err", ks_err, "standard error of ks_decay_exponent"),
        ("mean_decay_exponent", mean_rate,
         "a of |mean_difference| ~ N_mod^-a over the N_mod where it exceeds 3 sigma"),
        ("mean_decay_exponent_err", mean_err, "standard error of mean_decay_exponent"),
    ):  # fmt: skip
        ds[name] = (("gamma", "beta"), value, _ONE | {"long_name": what})
    return ds


def _variance_of_variance(x):
    """Sampling variance of the sample variance, (m4 − σ⁴ (n − 3)/(n − 1))/n."""
    n = x.size
    centred = x - x.mean()
    m4 = np.mean(centred**4)
    var = x.var(ddof=1)
    return (m4 - var**2 * (n - 3) / (n - 1)) / n


def _power_law(n, y, resolved):
    """Exponent a of y ∝ n^−a on the resolved points, its standard error (NaN from two)."""
    if resolved.sum() < 2:
        return np.nan, np.nan
    fit = stats.linregress(np.log(n[resolved]), np.log(y[resolved]))
    return -fit.slope, (fit.stderr if resolved.sum() > 2 else np.nan)


def convergence_rate(ds):
    """Exponents a of KS ∝ N_mod^−a and |Δ⟨ε⟩| ∝ N_mod^−a on the resolved N_mod.

    Resolved: KS above twice its 5 % floor, |Δ⟨ε⟩| above three standard errors.
    Returns (ks_rate, ks_err, mean_rate, mean_err), each of shape (gamma, beta); NaN
    where fewer than two N_mod are resolved (and the error where fewer than three).
    """
    shape = ds.ks_distance.shape[:2]
    out = [np.full(shape, np.nan) for _ in range(4)]
    n = ds.n_modes.values.astype(float)
    for i in range(shape[0]):
        for j in range(shape[1]):
            ks = ds.ks_distance.values[i, j]
            out[0][i, j], out[1][i, j] = _power_law(n, ks, ks > 2 * ds.ks_floor.values[i, j])
            if "mean_difference" in ds:
                dm = np.abs(ds.mean_difference.values[i, j])
                ok = dm > 3 * ds.mean_difference_err.values[i, j]
                out[2][i, j], out[3][i, j] = _power_law(n, dm, ok)
    return tuple(out)
