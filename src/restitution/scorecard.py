"""The scorecard: the thesis' claims, each held against the number this pipeline measures.

Every row is one :class:`Claim`: where the thesis makes it (section, equation, figure),
what it says, the thesis' value, the tolerance that counts as agreement, the result file
(a path under ``results/<run>/``) and a function that reads our value and its
uncertainty from that file. The verdict is computed, never typed (:func:`verdict`):

- ``agree`` if |ours − thesis| ≤ tolerance + 2·uncertainty;
- ``erratum`` if that fails for the printed value but holds for the corrected one
  (a misprinted formula whose corrected form we reproduce, e.g. the collision rate
  (3.14));
- ``disagree`` otherwise.

Qualitative claims (the constant-ε gas collapses, the stochastic one does not) are
values 1 (holds) or 0 (does not) with tolerance 0; the claim's text states the
criterion. Rows of our own findings that go beyond or against the thesis (the rate
(3.14), the conjecture of ch. 4.2, the limit of more sphere modes against Hertz, the
sound-peak scaling) carry in the ``thesis`` column the value the claim names (the
thesis' or a theory's) and say so in ``section``.

:func:`registry` builds the rows a configuration can check: a row whose result file the
configuration does not produce is left out and listed by key as "not in this run".
:func:`scorecard` evaluates them on a run's files and returns a
:class:`pandas.DataFrame` with the columns :data:`COLUMNS`; :func:`write_csv` and
:func:`write_markdown` write it atomically. ``docs/scorecard.md`` describes every row.

Tolerances follow one rule unless a row says otherwise: half a unit of the last digit
the thesis prints (its stated precision), 0 for exact values (bounds, counts, exponents
of a theory); where the thesis marks a number as approximate or read off a figure, the
row names the precision the thesis' method had.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import xarray as xr

from restitution.io import read_dataset, write_text
from restitution.rods.ratios import parse_gamma
from restitution.workflow_support import gas_run_by_role

__all__ = [
    "COLUMNS",
    "KS_SIGMA",
    "Claim",
    "NotMeasured",
    "fingerprint",
    "markdown",
    "registry",
    "scorecard",
    "sources",
    "verdict",
    "write_csv",
    "write_html",
    "write_markdown",
]

#: Columns of the scorecard, in order.
COLUMNS = ("key", "section", "claim", "thesis", "ours", "uncertainty", "tolerance",
           "verdict", "source")  # fmt: skip

#: √n times the "uncertainty" given to a Kolmogorov–Smirnov distance of n samples: twice
#: it, 1.358, is the 5 % critical value of √n D, so that "within 2σ of 0" is the KS test
#: at the 5 % level.
KS_SIGMA = 0.679

#: The fraction of a Gaussian within 2 standard deviations, erf(√2).
WITHIN_TWO_SIGMA = math.erf(math.sqrt(2.0))

_KEY = re.compile(r"^[a-z0-9][a-z0-9_.-]*$")

Extractor = Callable[[Sequence[xr.Dataset]], tuple[float, float]]


class NotMeasured(ValueError):
    """A result file holds no value for a claim (e.g. too coarse a grid to test it)."""


# --------------------------------------------------------------------------- the verdict


def verdict(ours, uncertainty, thesis, tolerance, corrected=None):
    """The verdict of one row, computed from its numbers.

    Parameters
    ----------
    ours : float
        Our value.
    uncertainty : float
        Its (one-standard-deviation) uncertainty, ≥ 0.
    thesis : float
        The value the thesis prints (or, for a row of ours, the value the claim names).
    tolerance : float
        How far apart still counts as agreement, ≥ 0; 0 for qualitative (1/0) claims.
    corrected : float, optional
        The corrected value of an erratum.

    Returns
    -------
    str
        ``"agree"`` if |ours − thesis| ≤ tolerance + 2·uncertainty, else ``"erratum"`` if
        |ours − corrected| ≤ tolerance + 2·uncertainty, else ``"disagree"``.

    Raises
    ------
    ValueError
        If a value is not finite, or the uncertainty or tolerance is negative.
    """
    values = {"ours": ours, "uncertainty": uncertainty, "thesis": thesis,
              "tolerance": tolerance}  # fmt: skip
    if corrected is not None:
        values["corrected"] = corrected
    for name, value in values.items():
        if not math.isfinite(float(value)):
            raise ValueError(f"{name} must be finite (got {value!r})")
    if uncertainty < 0 or tolerance < 0:
        raise ValueError(f"uncertainty and tolerance must be >= 0 (got {uncertainty!r}, "
                         f"{tolerance!r})")  # fmt: skip
    margin = tolerance + 2.0 * uncertainty
    if abs(ours - thesis) <= margin:
        return "agree"
    if corrected is not None and abs(ours - corrected) <= margin:
        return "erratum"
    return "disagree"


@dataclass(frozen=True)
class Claim:
    """One row of the scorecard.

    Attributes
    ----------
    key : str
        Short unique name (lower case, digits, ``_ . -``).
    section : str
        Where the thesis makes the claim (section, equation, figure); "(ours)" marks a
        finding of ours, "beyond the thesis" a comparison the thesis does not make.
    claim : str
        The claim in words, with the thesis' value, and what "ours" measures.
    thesis : float
        The thesis' value (for a row of ours: the value the claim names).
    tolerance : float
        Agreement within ``tolerance + 2·uncertainty`` (:func:`verdict`).
    sources : tuple of str
        The result files, paths relative to ``results/<run>/``, in the order the
        extractor receives them.
    extract : callable
        ``extract(datasets) -> (ours, uncertainty)`` on the datasets of ``sources``;
        raises :class:`NotMeasured` if they hold no value for the claim.
    corrected : float, optional
        The corrected value of an erratum.
    """

    key: str
    section: str
    claim: str
    thesis: float
    tolerance: float
    sources: tuple[str, ...]
    extract: Extractor
    corrected: float | None = None

    def __post_init__(self):
        if not _KEY.match(self.key):
            raise ValueError(f"claim key {self.key!r} must be lower case letters, digits "
                             "and _ . - (e.g. 'pbeta_bounds_4-5')")  # fmt: skip
        if not (math.isfinite(self.thesis) and math.isfinite(self.tolerance)
                and self.tolerance >= 0):  # fmt: skip
            raise ValueError(f"claim {self.key!r}: thesis value and tolerance must be "
                             f"finite, tolerance >= 0 (got {self.thesis!r}, "
                             f"{self.tolerance!r})")  # fmt: skip
        if not self.sources:
            raise ValueError(f"claim {self.key!r} names no result file")

    def evaluate(self, datasets):
        """The row of this claim on ``datasets`` (those of :attr:`sources`).

        Returns
        -------
        dict
            One value per column of :data:`COLUMNS`.

        Raises
        ------
        NotMeasured
            If the extractor finds no value, or a value or uncertainty that is not
            finite.
        """
        ours, uncertainty = (float(x) for x in self.extract(datasets))
        if not math.isfinite(ours):
            raise NotMeasured("the result file gives no finite value")
        if not math.isfinite(uncertainty) or uncertainty < 0:
            raise NotMeasured(f"the uncertainty is not a finite non-negative number "
                              f"({uncertainty!r})")  # fmt: skip
        return {
            "key": self.key,
            "section": self.section,
            "claim": self.claim,
            "thesis": float(self.thesis),
            "ours": ours,
            "uncertainty": uncertainty,
            "tolerance": float(self.tolerance),
            "verdict": verdict(ours, uncertainty, self.thesis, self.tolerance, self.corrected),
            "source": " ".join(self.sources),
        }


# --------------------------------------------------------------------------- helpers


def _qualitative(holds) -> tuple[float, float]:
    """(1, 0) if the claim holds, (0, 0) if not."""
    return (1.0 if bool(holds) else 0.0), 0.0


def _late_blocks(ds, values, *, fraction=0.5, blocks=10):
    """Time averages of ``values`` (on ``ds.time``) over ``blocks`` equal blocks of the
    last ``fraction`` of the run, by the trapezoidal rule between the samples."""
    t = np.asarray(ds.time.values, dtype=float)
    values = np.asarray(values, dtype=float)
    edges = np.linspace(t[-1] * (1 - fraction), t[-1], blocks + 1)
    if np.count_nonzero(t > edges[0]) < blocks:
        raise NotMeasured(f"fewer than {blocks} samples in the last {fraction:g} of the run")
    means = []
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        inside = t[(t > lo) & (t < hi)]
        tt = np.concatenate([[lo], inside, [hi]])
        means.append(np.trapezoid(np.interp(tt, t, values), tt) / (hi - lo))
    return np.array(means), edges


def _mean_and_error(samples):
    """Mean and standard error of independent samples (batch means)."""
    samples = np.asarray(samples, dtype=float)
    return float(samples.mean()), float(samples.std(ddof=1) / np.sqrt(samples.size))


def _gas_run(config, role):
    """The configured gas run that plays ``role`` (:func:`.workflow_support.gas_run_by_role`),
    or None if the configuration has no gas stage."""
    gas = config.get("gas")
    return gas_run_by_role(gas, role) if gas and gas.get("runs") else None


def _sphere_points(config):
    """Every point of ``spheres.sweeps`` (restitution.spheres.sweep.grid), once."""
    from restitution.spheres.sweep import grid

    points = {}
    for spec in ((config.get("spheres") or {}).get("sweeps") or {}).values():
        for point in grid(**spec):
            points[point.name] = point
    return list(points.values())


def _matching(points, coords):
    """The points at ``coords`` (values or predicates), head-on, equal spheres and no
    n_max unless ``coords`` says otherwise, as restitution.spheres.sweep.where selects."""
    want = {"b": 0.0, "radius_ratio": 1.0, "n_max": None, **coords}
    return [p for p in points
            if all(w is None or (w(getattr(p, k)) if callable(w) else getattr(p, k) == w)
                   for k, w in want.items())]  # fmt: skip


def _fmt(value, digits=4):
    return f"{value:.{digits}g}"


# --------------------------------------------------------------------------- ch. 2: p_beta


def _bounds_excursion(datasets):
    mc = datasets[0]
    xi = float(mc.attrs["xi"])
    below = xi - float(mc.min_epsilon.min())
    above = float(mc.max_epsilon.max()) - 1.0 / xi
    return max(below, above, 0.0), 0.0


def _cold_limit(gamma_value):
    def extract(datasets):
        mc = datasets[0]
        beta = mc.beta.values
        rms = np.sqrt(mc.var_epsilon.values + (mc.mean_epsilon.values - gamma_value) ** 2)
        cold = np.flatnonzero(beta >= 1.0)
        if cold.size < 2:
            raise NotMeasured("the beta grid has fewer than two beta >= 1")
        order = cold[np.argsort(beta[cold])]
        return _qualitative(np.all(np.diff(rms[order]) < 0))

    return extract


#: Relative half-width of the windows of the detailed-balance check and the least
#: probability either window must hold (five of the 1000 quantile intervals).
_DB_HALF_WIDTH = 0.02
_DB_MIN_PROBABILITY = 0.005


def _detailed_balance(datasets):
    """Both sides of (2.26) for each pair of neighbouring grid β, pooled.

    For β_i < β_j, ε₀ = √(β_j/β_i) is the ε that takes β_i to β_j = ε₀²β_i. The
    probability of ε ∈ ε₀[1 − h, 1 + h] at β_i and of ε ∈ [1/(ε₀(1 + h)), 1/(ε₀(1 − h))]
    at β_j (from the empirical distribution function of the stored 1001 quantiles),
    each over its width, give p_βi(ε₀) e^{−β_i} and p_βj(1/ε₀) e^{−β_j}. Their ratio, 1
    by (2.26), is pooled over the pairs (log-ratio weighted by its Poisson error;
    neighbouring pairs use disjoint windows of each β's sample).
    """
    mc = datasets[0]
    xi = float(mc.attrs["xi"])
    beta, n = mc.beta.values, mc.n_samples.values
    quantiles, levels = mc.epsilon_quantile.values, mc.probability.values
    h = _DB_HALF_WIDTH
    logs, weights = [], []
    for i in range(beta.size - 1):
        e0 = math.sqrt(beta[i + 1] / beta[i])
        lo, hi = e0 * (1 - h), e0 * (1 + h)
        if hi >= 1.0 / xi:
            continue
        forward = np.diff(np.interp([lo, hi], quantiles[i], levels))[0]
        reverse = np.diff(np.interp([1 / hi, 1 / lo], quantiles[i + 1], levels))[0]
        if min(forward, reverse) < _DB_MIN_PROBABILITY:
            continue
        lhs = forward / (hi - lo) * math.exp(-beta[i])
        rhs = reverse / (1 / lo - 1 / hi) * math.exp(-beta[i + 1])
        logs.append(math.log(lhs / rhs))
        weights.append(1.0 / (1.0 / (forward * n[i]) + 1.0 / (reverse * n[i + 1])))
    if not logs:
        raise NotMeasured(f"no neighbouring pair of grid beta has both windows above "
                          f"{_DB_MIN_PROBABILITY:g} of its samples (grid too coarse)")  # fmt: skip
    logs, weights = np.array(logs), np.array(weights)
    pooled = float(np.sum(weights * logs) / weights.sum())
    ratio = math.exp(pooled)
    return ratio, ratio / math.sqrt(weights.sum())


def _fit_quality(datasets):
    fit, mc = datasets
    ks = fit.ks_distance.sel(form="thesis")
    return float(ks.max()), KS_SIGMA / math.sqrt(float(mc.n_samples.min()))


def _positivity(datasets):
    cross = np.asarray(datasets[0].cross_derivative_at_fit.values, dtype=float)
    cross = cross[np.isfinite(cross)]
    if not cross.size:
        raise NotMeasured("no finite cross derivative on the grid")
    return _qualitative(cross.max() <= 1e-12 * np.abs(cross).max())


def _hot_limit(datasets):
    bench = datasets[0]
    smallest = bench.isel(beta=int(np.argmin(bench.beta.values)))
    finest = smallest.isel(steps_per_beta=int(np.argmax(smallest.steps_per_beta.values)))
    return float(finest.ks_uniform), KS_SIGMA / math.sqrt(float(bench.attrs["samples"]))


def _gamma_one(datasets):
    mc = datasets[0]
    return max(abs(float(mc.min_epsilon.min()) - 1), abs(float(mc.max_epsilon.max()) - 1)), 0.0


def _pbeta_claims(config) -> Iterator[Claim | str]:
    pbeta = config.get("pbeta") or {}
    gammas = [parse_gamma(g) for g in pbeta.get("gammas", [])]
    threshold = float((config.get("gas") or {}).get("pbeta_ks_threshold", 0.05))
    unequal = [g for g in gammas if g.tag != "1-1"]
    if not unequal:
        yield from ("pbeta_bounds", "pbeta_cold_limit", "pbeta_detailed_balance",
                    "pbeta_fit_quality", "pbeta_positivity")  # fmt: skip
    for ratio in unequal:
        tag, xi, g = ratio.tag, ratio.xi, ratio.gamma
        mc, fit, stability = (
            f"pbeta/mc_{tag}.nc",
            f"pbeta/fit_{tag}.nc",
            f"pbeta/stability_{tag}.nc",
        )
        yield Claim(
            f"pbeta_bounds_{tag}", "sec. 2.2.4, eqs. 2.32–2.35, 2.43",
            f"γ = {ratio}: every ε lies in [ξ, 1/ξ] = [{_fmt(xi)}, {_fmt(1 / xi)}], "
            "ξ = 1/(p + s − 1); ours: the largest excursion outside it of the Monte-Carlo's "
            "sample minimum and maximum over all β (tolerance: rounding)",
            0.0, 1e-12, (mc,), _bounds_excursion)  # fmt: skip
        yield Claim(
            f"pbeta_cold_limit_{tag}", "sec. 2.2.2, eq. 2.41",
            f"γ = {ratio}: p_β(ε) → δ(ε − γ) as β → ∞ (Saint-Venant's ε = γ); ours: 1 if the "
            "rms distance of ε from γ, √(Var ε + (⟨ε⟩ − γ)²), falls at every step of the "
            "Monte-Carlo's β grid from β = 1 up",
            1.0, 0.0, (mc,), _cold_limit(g))  # fmt: skip
        yield Claim(
            f"pbeta_detailed_balance_{tag}", "sec. 2.2.1, eq. 2.26 (2.44)",
            f"γ = {ratio}: p_β(ε) e^(−β) = p_(ε²β)(1/ε) e^(−ε²β); ours: the ratio of the two "
            "sides from the Monte-Carlo, ε = √(β_j/β_i) for neighbouring grid β, windows of "
            f"±{_DB_HALF_WIDTH:g} ε, pooled over the pairs",
            1.0, 0.0, (mc,), _detailed_balance)  # fmt: skip
        yield Claim(
            f"pbeta_fit_quality_{tag}", "sec. 2.4.2, eq. 2.68, Fig. 2.2",
            f"γ = {ratio}: one pair (a, b) of (2.68) matches the Monte-Carlo at every β "
            "('quite satisfactory'; the thesis tuned a, b by eye and prints no values); "
            "ours: the largest KS distance over β of the maximum-likelihood fit of (2.68) "
            "(a, b in the fit file), against 0 within the pipeline's "
            f"gas.pbeta_ks_threshold = {threshold:g}",
            0.0, threshold, (fit, mc), _fit_quality)  # fmt: skip
        yield Claim(
            f"pbeta_positivity_{tag}", "sec. 2.3.4, App. A.1",
            f"γ = {ratio}: (2.68) satisfies ∂²f/∂x∂y ≤ 0 ('numerical checks indicate that "
            "it holds'), which makes p_β ≥ 0; ours: 1 if at the fitted (a, b) the largest "
            "∂²f/∂x∂y on the stability grid is ≤ 0 (to 1e-12 of its largest magnitude)",
            1.0, 0.0, (stability,), _positivity)  # fmt: skip
    if any(g.tag == "1-1" for g in gammas):
        yield Claim(
            "pbeta_gamma_one", "sec. 2.2.5, eq. 2.38",
            "γ = 1: p_β(ε) = δ(ε − 1) at every β, equal rods collide elastically; ours: the "
            "largest |ε − 1| of the Monte-Carlo's sample minimum and maximum over all β "
            "(tolerance: rounding)",
            0.0, 1e-12, ("pbeta/mc_1-1.nc",), _gamma_one)  # fmt: skip
    else:
        yield "pbeta_gamma_one"
    small = (pbeta.get("benchmark") or {}).get("small_beta")
    if small:
        ratio = parse_gamma(small["gamma"])
        yield Claim(
            "pbeta_hot_limit", "sec. 2.2.2, eq. 2.42, App. A.4",
            f"p_β(ε) is uniform on [ξ, 1/ξ] as β → 0; ours: the KS distance to the uniform "
            f"law at γ = {ratio}, β = {_fmt(min(small['betas']))} on the finest grid "
            f"(Δτ = β/{max(small['steps_per_beta'])}); uncertainty {KS_SIGMA}/√n, so that "
            "agreement is the KS test at 5 %",
            0.0, 0.0, ("benchmarks/exact_small_beta.nc",), _hot_limit)  # fmt: skip
    else:
        yield "pbeta_hot_limit"


# --------------------------------------------------------------------------- ch. 3: the gas


def _stationary_energy(datasets):
    run = datasets[0]
    # E_kin(0)/(2 N_mod + 1), as the run records it (its total energy is E_kin(0)).
    default = float(run.kinetic_energy[0]) / (2 * int(run.attrs["n_modes"]) + 1)
    stationary = float(run.attrs.get("stationary_kinetic_energy", default))
    means, _ = _late_blocks(run, run.kinetic_energy.values)
    return _mean_and_error(means / stationary)


def _collision_rate(datasets):
    run = datasets[0]
    t = run.time.values
    _, edges = _late_blocks(run, run.collisions.values)
    counts = np.interp(edges, t, run.collisions.values.astype(float))
    rates = np.diff(counts) / np.diff(edges) / float(run.attrs["n_particles"])
    return _mean_and_error(rates)


def _completed(datasets):
    return _qualitative(datasets[0].attrs["status"] == "completed")


def _collapsed(datasets):
    return _qualitative(datasets[0].attrs["status"] in ("inelastic_collapse", "precision_limit"))


def _ensemble_agreement(datasets):
    summary = datasets[0]
    if "fraction_within_2_sigma" not in summary.attrs:
        raise NotMeasured("the ensemble has only one rule")
    z = summary.difference_in_stderr.values
    n = max(int(np.count_nonzero(np.isfinite(z))), 1)
    fraction = float(summary.attrs["fraction_within_2_sigma"])
    return fraction, math.sqrt(fraction * (1 - fraction) / n)


def _gas_claims(config) -> Iterator[Claim | str]:
    gas = config.get("gas") or {}
    n_modes = int(gas.get("n_modes", 0))
    exact = _gas_run(config, "exact")
    if exact is not None and gas["runs"][exact].get("initial", "cold") == "cold":
        source = (f"gas/{exact}.nc",)
        n = int(gas["runs"][exact]["n_particles"])
        printed = 1.0 / (2.0 * math.sqrt(math.pi) * (2 * n_modes + 1))
        derived = 1.0 / math.sqrt(2.0 * math.pi * (2 * n_modes + 1))
        yield Claim(
            "gas_stationary_energy", "sec. 3.3.1, Fig. 3.1",
            f"after a cold start E_kin settles at E_kin(0)/(2N_mod + 1) (equipartition); "
            f"ours: ⟨E_kin⟩ over the second half of the exact-rule run ({exact}: N = {n}, "
            f"N_mod = {n_modes}) in units of it, batch means over 10 blocks (tolerance 1/N: "
            "the conserved total momentum takes one translational degree of freedom, "
            "lowering E_kin by 2N_mod/((2N_mod + 1)N))",
            1.0, 1.0 / n, source, _stationary_energy)  # fmt: skip
        yield Claim(
            "gas_collision_rate", "eq. 3.14, Fig. 3.2 (erratum; ours)",
            f"the stationary collision rate per rod is printed as 1/(2√π(2N_mod + 1)) = "
            f"{_fmt(printed)} at N_mod = {n_modes}; kinetic theory gives √(T/2π), T = "
            f"1/(2N_mod + 1): {_fmt(derived)} (corrected); ours: the rate over the second "
            f"half of {exact}, batch means over 10 blocks (tolerance 3 % of the corrected "
            "value, to which tests/test_gas.py holds kinetic theory)",
            printed, 0.03 * derived, source, _collision_rate, corrected=derived)  # fmt: skip
        yield Claim(
            "gas_no_collapse_exact", "sec. 3.2.2, 3.3.1, Figs. 3.1–3.2",
            f"the stochastic ε of (2.18) prevents the inelastic collapse; ours: 1 if the "
            f"exact-rule run {exact} reaches its t_max (status 'completed')",
            1.0, 0.0, source, _completed)  # fmt: skip
    else:
        yield from ("gas_stationary_energy", "gas_collision_rate", "gas_no_collapse_exact")
    # Whether a run of each role reaches t_max (or, for the constant rule, breaks off).
    statuses = (
        ("approximate", "gas_no_collapse_approximate", "sec. 3.2.2, 3.4, Fig. 3.9",
         "the stochastic ε of the analytic p_β prevents the inelastic collapse; ours: 1 if the "
         "approximate-rule run {run} reaches its t_max (status 'completed')", _completed),
        ("constant", "gas_constant_collapse", "sec. 3.2.2, 3.3.1, Figs. 3.1–3.2",
         "with a constant ε the gas runs into the inelastic collapse; ours: 1 if the run {run} "
         "breaks off before t_max (status 'inelastic_collapse', or 'precision_limit', which is "
         "how a collapse ends with positions as the state)", _collapsed),
        ("damped", "gas_damped_no_collapse", "sec. 3.5.2, 3.6, Figs. 3.13–3.14",
         "damped baths do not bring back the inelastic collapse: the clusters stick until one "
         "is left; ours: 1 if the damped run {run} reaches its t_max (status 'completed')",
         _completed),
    )  # fmt: skip
    for role, key, section, text, extract in statuses:
        run = _gas_run(config, role)
        if run is None:
            yield key
        else:
            yield Claim(key, section, text.format(run=run), 1.0, 0.0, (f"gas/{run}.nc",), extract)
    ensemble = gas.get("ensemble") or {}
    if {"exact", "approximate"} <= set(ensemble.get("rules", [])) and ensemble.get("seeds", 0) > 1:
        yield Claim(
            "gas_exact_vs_approximate", "sec. 3.4, Fig. 3.8",
            "the gas with the analytic p_β cools as the gas with the exact (2.18) ('the curves "
            f"agree very well'); ours: the fraction of sampled times at which the two rules' "
            f"ensemble means of E_kin/N ({ensemble['seeds']} runs each, identical initial "
            f"states) lie within 2σ, against the {_fmt(WITHIN_TWO_SIGMA)} of agreeing means "
            "(tolerance 0.05; binomial uncertainty over the sampled times)",
            WITHIN_TWO_SIGMA, 0.05, ("gas/ensemble_summary.nc",), _ensemble_agreement)  # fmt: skip
    else:
        yield "gas_exact_vs_approximate"


# --------------------------------------------------------------------------- ch. 3.5: S(k, ω)


def _attribute_pair(value, error):
    def extract(datasets):
        attrs = datasets[0].attrs
        return float(attrs[value]), float(attrs[error])

    return extract


def _static_above_one(datasets):
    static = datasets[0].static_structure_factor.sel(system="vibrating").values
    mean, error = _mean_and_error(static)
    return _qualitative(mean - 2 * error > 1)


def _dsf_claims(config) -> Iterator[Claim | str]:
    if not config.get("dsf"):
        yield from ("dsf_sound_speed", "dsf_sound_speed_adiabatic", "dsf_width_exponent",
                    "dsf_static_structure_factor")  # fmt: skip
        return
    gas = config["gas"]
    n_modes, ratio = int(gas["n_modes"]), parse_gamma(gas["gamma"])
    g = ratio.gamma
    mean_mass = 0.5 * ((1 + g) + (1 + 1 / g))
    gamma_ad = (n_modes + 1.5) / (n_modes + 0.5)
    adiabatic = math.sqrt(gamma_ad / mean_mass)  # restitution.gas.brillouin, T = 1
    sound = ("dsf/sound.nc",)
    yield Claim(
        "dsf_sound_speed", "sec. 3.5.1, Fig. 3.12",
        "the Brillouin peak moves at c_s = √(1/2), 'the sound velocity of an ideal gas with "
        "c_p/c_v = 1'; ours: c_s from the fits of F(k, t) of the equilibrium rods",
        math.sqrt(0.5), 0.0, sound, _attribute_pair("sound_speed", "sound_speed_err"))  # fmt: skip
    yield Claim(
        "dsf_sound_speed_adiabatic", "sec. 3.5.1 (ours)",
        f"c_s is the adiabatic √(γ_ad T/⟨m⟩), γ_ad = (N_mod + 3/2)/(N_mod + 1/2), ⟨m⟩ = "
        f"(Γ₁ + Γ₂)/2, = {_fmt(adiabatic)} at T = 1, N_mod = {n_modes}, γ = {ratio}; ours: "
        "c_s from the fits of F(k, t)",
        adiabatic, 0.0, sound, _attribute_pair("sound_speed", "sound_speed_err"))  # fmt: skip
    yield Claim(
        "dsf_width_exponent", "sec. 3.5.1",
        "the Brillouin width grows like k² ('consistent with' it, 'too much scatter to draw "
        "a decisive conclusion'); ours: the exponent α of Γ ∝ k^α fitted over the sound "
        "modes of one run (its error from the fit, which the docs find 2–3 times too small)",
        2.0, 0.0, sound, _attribute_pair("width_exponent", "width_exponent_err"))  # fmt: skip
    yield Claim(
        "dsf_static_structure_factor", "sec. 3.5.1, Fig. 3.11b",
        "the rods' static density fluctuations exceed the ideal gas': S(k) > 1; ours: 1 if "
        "the mean of S(k) over the recorded modes exceeds 1 by more than two standard errors",
        1.0, 0.0, ("dsf/spectra.nc",), _static_above_one)  # fmt: skip


# --------------------------------------------------------------------------- sound peaks


def _sound_peak_exponent(datasets):
    attrs = datasets[0].attrs
    return float(attrs["dynamic_exponent"]), float(attrs["dynamic_exponent_err"])


def _diffusion_fits_as_well(datasets):
    attrs = datasets[0].attrs
    if "diffusive_chi2" not in attrs or "crossover_chi2" not in attrs:
        raise NotMeasured("the file has no fits of the widths")
    return _qualitative(float(attrs["diffusive_chi2"]) <= float(attrs["crossover_chi2"]))


def _sound_peak_claims(config) -> Iterator[Claim | str]:
    systems = (config.get("sound_peaks") or {}).get("systems") or {}
    if not systems:
        yield "sound_peaks"
        return
    for name, spec in systems.items():
        source = (f"sound_peaks/{name}.nc",)
        if spec["rule"] == "approximate":
            yield Claim(
                f"sound_peaks_{name}_z", "sec. 3.5.1 (ours: beyond the thesis)",
                f"the rods' sound is damped diffusively, width ∝ k², i.e. z = 2; ours: the "
                f"dynamic exponent z of the sound peak's width ∝ τ^(1/z) in real space, rods "
                f"at γ = {spec['gamma']} in equilibrium, over the configured lags",
                2.0, 0.0, source, _sound_peak_exponent)  # fmt: skip
            yield Claim(
                f"sound_peaks_{name}_diffusive", "sec. 3.5.1 (ours: beyond the thesis)",
                f"diffusive damping (width ∝ k²) describes the rods' sound peak; ours: 1 if "
                f"pure diffusion fits the widths (γ = {spec['gamma']}) at least as well (χ²) "
                "as NFH's KPZ coupling λ_s plus a diffusive term, the crossover law",
                1.0, 0.0, source, _diffusion_fits_as_well)  # fmt: skip
        elif spec["rule"] == "constant" and float(spec.get("epsilon", 1.0)) == 1.0:
            yield Claim(
                f"sound_peaks_{name}_z", "beyond the thesis: NFH (Spohn 2014)",
                f"the sound peak of the elastic alternating-mass gas (γ = {spec['gamma']}) "
                "is KPZ: width ∝ τ^(2/3), z = 3/2; ours: the dynamic exponent z in real space "
                "over the configured lags",
                1.5, 0.0, source, _sound_peak_exponent)  # fmt: skip


# --------------------------------------------------------------------------- ch. 4: rods


def _conjecture(datasets):
    ds = datasets[0]
    last = ds.isel(n_modes=int(np.argmax(ds.n_modes.values)))
    return _qualitative(bool((last.ks_distance <= last.ks_floor).all()))


def _equal_rods(datasets):
    quiet = datasets[0]
    last = quiet.isel(n_modes=int(np.argmax(quiet.n_modes.values)))
    return 1.0 - float(last.restitution_coefficient), abs(float(last.energy_error))


def _rod_modes_claims(config) -> Iterator[Claim | str]:
    rods = config.get("rod_modes") or {}
    conjecture = rods.get("conjecture")
    if conjecture:
        yield Claim(
            "rod_modes_conjecture", "sec. 4.2 (conjecture; ours)",
            "the limits N_mod → ∞ and hard core α → ∞ commute, so finite-mode rods collide as "
            "(2.18) says (the thesis' belief, unproven); ours: 1 if at the largest N_mod "
            f"({max(conjecture['n_modes'])}) the KS distance to samples of (2.18) is at its "
            "sampling floor at every configured (γ, β)",
            1.0, 0.0, ("rod_modes/conjecture.nc",), _conjecture)  # fmt: skip
    else:
        yield "rod_modes_conjecture"
    quiet = rods.get("quiet") or {}
    if any(parse_gamma(g).tag == "1-1" for g in quiet.get("gammas", [])):
        yield Claim(
            "rod_modes_equal_rods", "eq. 2.38 at finite N_mod, sec. 4.3 (ours)",
            "equal rods collide elastically, ε = 1 (exact for the continuum, eq. 2.38); ours: "
            f"1 − ε of quiet equal rods with N_mod = {max(quiet['n_modes'])} modes "
            "(uncertainty: the collision's relative energy error)",
            0.0, 1e-12, ("rod_modes/quiet_1-1.nc",), _equal_rods)  # fmt: skip
    else:
        yield "rod_modes_equal_rods"


# --------------------------------------------------------------------------- ch. 5: spheres

#: Mode counts |Ω_ωmax| of the thesis (Fig. 5.7 caption, sec. 5.3.2), σ = 1/3.
THESIS_MODE_COUNTS = {15.0: 393, 20.0: 860, 25.0: 1555}


def _mode_count(omega_max):
    def extract(datasets):
        return float(datasets[0].mode_count.sel(omega_max=omega_max)), 0.0

    return extract


def _t_slow(datasets):
    return float(datasets[0].attrs["lowest_period_larger_sphere"]), 0.0


def _summary_claim(name):
    def extract(datasets):
        summary = datasets[0]
        if "claim" not in summary.dims or name not in summary.claim.values:
            raise NotMeasured(f"spheres/summary.nc has no claim {name!r}")
        row = summary.sel(claim=name)
        spread = float(row.spread)
        return float(row.ours), spread if math.isfinite(spread) else 0.0

    return extract


def _hertz_duration(datasets):
    return float(datasets[0].hertz_duration), 0.0


def _hertz_limit(v):
    def extract(datasets):
        static = datasets[0].sel(v=v)
        limit, linear = float(static.deficit_limit), float(static.deficit_limit_p1)
        if not (math.isfinite(limit) and math.isfinite(linear)):
            raise NotMeasured(f"the extrapolation to omega_max -> infinity at v = {v:g} "
                              "did not converge (too few or too small mode sets)")  # fmt: skip
        return limit, abs(limit - linear)

    return extract


def _loss_with_modes(v):
    def extract(datasets):
        summary = datasets[0]
        mask = ((summary.model.values == "axisymmetric") & (summary.v.values == v)
                & (summary.b.values == 0) & (summary.radius_ratio.values == 1)
                & (summary.n_max.values == -1))  # fmt: skip
        rows = summary.isel(point=np.flatnonzero(mask))
        if rows.sizes["point"]:
            rows = rows.isel(point=np.flatnonzero(rows.seed.values == rows.seed.values.min()))
        if rows.sizes["point"] < 2:
            raise NotMeasured(f"fewer than two axisymmetric mode sets at v = {v:g}")
        order = np.argsort(rows.omega_max.values)
        loss = rows.dissipation.values[order]
        return _qualitative(loss[-1] > loss[0])

    return extract


def _sphere_claims(config) -> Iterator[Claim | str]:
    from restitution.spheres.comparison import THESIS

    spheres = config.get("spheres") or {}
    modes = spheres.get("modes") or {}
    for omega_max, count in THESIS_MODE_COUNTS.items():
        key = f"spheres_modes_omega{omega_max:g}"
        if omega_max in [float(w) for w in modes.get("omega_max", [])]:
            yield Claim(
                key, "sec. 5.1, 5.3.2, Fig. 5.7",
                f"the mode set Ω_{omega_max:g} (all spheroidal modes with ω ≤ {omega_max:g} "
                f"c_t/R, σ = 1/3, each (n, l) counted 2n + 1 times) has {count} modes; ours: "
                "the count from Lamb's spectrum",
                float(count), 0.0, ("spheres/modes.nc",), _mode_count(omega_max))  # fmt: skip
        else:
            yield key
    if modes and float(modes.get("radius_ratio", 0)) == 2.0:
        yield Claim(
            "spheres_t_slow", "sec. 5.3.2, Fig. 5.17",
            "the lowest mode of the larger sphere of R₂ = 2R₁ has the period T_slow = "
            "3.556… (truncated by the thesis: tolerance 0.001); ours: from Lamb's spectrum "
            "in the units (5.4)–(5.6)",
            3.556, 0.001, ("spheres/modes.nc",), _t_slow)  # fmt: skip
    else:
        yield "spheres_t_slow"

    if not spheres.get("sweeps"):
        yield from ([f"spheres_{name}" for name in THESIS]
                    + ["spheres_duration_hertz", "spheres_loss_with_modes"])  # fmt: skip
    else:
        points = _sphere_points(config)
        summary = ("spheres/summary.nc",)
        for name, (value, quantity, where, coords, _variable) in THESIS.items():
            key = f"spheres_{name}"
            found = _matching(points, coords)
            if name == "duration_exponent":
                found = [p for p in found if p.v >= 0.04]
                enough = len({p.v for p in found}) >= 2
            else:
                enough = bool(found)
            if not enough:
                yield key
                continue
            tolerance, note = _SPHERE_TOLERANCES[name](coords)
            yield Claim(
                key, where,
                f"{quantity}: {value:g}; ours: the mean over the seeds "
                f"(uncertainty: their spread, 0 for one seed; {note})",
                float(value), tolerance, summary, _summary_claim(name))  # fmt: skip
        yield Claim(
            "spheres_duration_hertz", "Table 5.1, App. C, eq. C.5",
            "Hertz' contact duration of two identical spheres at v = 0.02 is 8.23 (tolerance "
            "half the last printed digit); ours: (C.5) with D = 3/(4E*)",
            8.23, 0.005, summary, _hertz_duration)  # fmt: skip
        loss_points = _matching(points, {"model": "axisymmetric", "v": 0.02})
        if len({p.omega_max for p in loss_points}) >= 2:
            yield Claim(
                "spheres_loss_with_modes", "sec. 5.3.2, 5.4 (ours)",
                "the loss 1 − ε² to vibrations is 'likely to increase if … the number of "
                "modes is increased'; ours: 1 if the axisymmetric model's 1 − ε² at v = 0.02, "
                "head-on, is larger at the largest configured ω_max than at the smallest",
                1.0, 0.0, summary, _loss_with_modes(0.02))  # fmt: skip
        else:
            yield "spheres_loss_with_modes"

    static = spheres.get("quasi_static") or {}
    if static and len(static.get("omega_max", [])) >= 2 and static.get("v"):
        v = min((float(x) for x in static["v"]), key=lambda x: abs(x - 0.02))
        yield Claim(
            "spheres_hertz_limit", "sec. 5.3.2, 5.4 (ours)",
            "more modes bring the δ-collision durations to Hertz' (C.5): the shortfall is "
            "'due to computational limitations on the number of vibrational modes', a "
            "relative deficit 1 − τ/τ_Hertz → 0; ours: that deficit of the quasi-static "
            f"contact of the same modes at v = {v:g}, extrapolated to ω_max → ∞ (uncertainty: "
            "its difference to the extrapolation with exponent 1)",
            0.0, 0.0, ("spheres/quasi_static.nc",), _hertz_limit(v))  # fmt: skip
    else:
        yield "spheres_hertz_limit"


def _step_tolerance(coords):
    step = 2 * math.pi / (10 * coords["omega_max"])
    return step, (f"tolerance {step:.3g}, the thesis' time step of 1/10 of the fastest "
                  "period (sec. 5.2), to which it locates the two instants; Table 5.1 says "
                  "'approx.'")  # fmt: skip


def _digit_tolerance(coords):
    return 5e-5, "tolerance half the last printed digit"


#: Tolerance and its reason for each claim of restitution.spheres.comparison.THESIS.
_SPHERE_TOLERANCES = {
    "duration_omega15": _step_tolerance,
    "duration_omega20": _step_tolerance,
    "epsilon_omega20": _digit_tolerance,
    "epsilon_omega15_fast": _digit_tolerance,
    "epsilon_unequal": _digit_tolerance,
    "period_unequal": lambda coords: (0.02, "tolerance 0.02: read off Fig. 5.17, where the "
                                      "thesis says 3.54 'agrees very well' with 3.556"),
    "beta_grazing": lambda coords: (0.0, "tolerance 0"),
    "duration_exponent": lambda coords: (0.0, "tolerance 0: Hertz' exponent is exact"),
}  # fmt: skip


# --------------------------------------------------------------------------- the table


def registry(config: Mapping[str, Any]):
    """The claims a configuration checks, and the keys of those it does not.

    Parameters
    ----------
    config : Mapping
        The workflow configuration (``config/config.yaml`` and overlays).

    Returns
    -------
    claims : list of Claim
        One per row, in the thesis' order (ch. 2, 3, 3.5, sound peaks, 4, 5); each
        names result files the configuration produces.
    not_in_run : list of str
        Keys (or key families) of claims whose result files the configuration does not
        produce, e.g. ``pbeta_gamma_one`` without γ = 1 in ``pbeta.gammas``.

    Raises
    ------
    ValueError
        If two claims share a key.
    """
    claims, absent = [], []
    for factory in (_pbeta_claims, _gas_claims, _dsf_claims, _sound_peak_claims,
                    _rod_modes_claims, _sphere_claims):  # fmt: skip
        for item in factory(config):
            (absent if isinstance(item, str) else claims).append(item)
    keys = [c.key for c in claims]
    duplicates = sorted({k for k in keys if keys.count(k) > 1})
    if duplicates:
        raise ValueError(f"scorecard claims share keys {duplicates}; make them unique")
    return claims, absent


def scorecard(results_dir, config: Mapping[str, Any], *, missing="raise"):
    """Evaluate every claim of :func:`registry` on a run's result files.

    Parameters
    ----------
    results_dir : str or path-like
        ``results/<run>/`` of the run.
    config : Mapping
        The configuration the run was made with.
    missing : {"raise", "skip"}
        What to do when a claim's result file does not exist: raise
        :class:`FileNotFoundError` (inside the workflow every file exists), or leave
        the claim out and list it in ``attrs["missing"]`` (for a run in progress).

    Returns
    -------
    pandas.DataFrame
        One row per evaluated claim, columns :data:`COLUMNS`, no empty cell. ``attrs``:
        ``run_name``; ``not_in_run`` (keys the configuration does not produce);
        ``not_measured`` (``{key: reason}`` of claims whose files hold no value, e.g. a
        β grid too coarse for the detailed-balance check); ``missing`` (``{key: file}``
        with ``missing="skip"``).
    """
    if missing not in ("raise", "skip"):
        raise ValueError(f"missing must be 'raise' or 'skip' (got {missing!r})")
    results_dir = Path(results_dir)
    claims, not_in_run = registry(config)
    rows, not_measured, absent = [], {}, {}
    cache: dict[Path, xr.Dataset] = {}
    for claim in claims:
        paths = [results_dir / source for source in claim.sources]
        lacking = [str(p) for p in paths if not p.exists()]
        if lacking:
            if missing == "raise":
                raise FileNotFoundError(f"claim {claim.key!r} reads {lacking[0]}, which does "
                                        "not exist; run the workflow first")  # fmt: skip
            absent[claim.key] = " ".join(lacking)
            continue
        for path in paths:
            if path not in cache:
                cache[path] = read_dataset(path)
        try:
            rows.append(claim.evaluate([cache[p] for p in paths]))
        except NotMeasured as reason:
            not_measured[claim.key] = str(reason)
    table = pd.DataFrame(rows, columns=list(COLUMNS))
    table.attrs.update(run_name=str(config.get("run_name", "")), not_in_run=list(not_in_run),
                       not_measured=not_measured, missing=absent)  # fmt: skip
    return table


def write_csv(table, path):
    """Write the scorecard as CSV, atomically.

    Parameters
    ----------
    table : pandas.DataFrame
        A :func:`scorecard` table.
    path : str or path-like
        Target, e.g. ``results/<run>/scorecard.csv``.

    Returns
    -------
    pathlib.Path
        ``path``, holding the columns :data:`COLUMNS` and one line per row, numbers at
        full precision (:func:`restitution.io.write_text`: temporary sibling, then
        ``os.replace``).
    """
    return write_text(table.to_csv(index=False, lineterminator="\n"), path)


def _cell(value, column):
    if isinstance(value, str):
        return value.replace("|", "\\|").replace("\n", " ")
    if column == "uncertainty":
        return f"{value:.2g}"
    if column == "tolerance":
        return f"{value:.3g}"
    if float(value).is_integer() and abs(value) < 1e15:
        return str(int(value))
    return f"{value:.6g}"


def markdown(table):
    """The scorecard as a Markdown page.

    Parameters
    ----------
    table : pandas.DataFrame
        A :func:`scorecard` table (its ``attrs`` give the run and the left-out claims).

    Returns
    -------
    str
        The verdict rule, the table (numbers to 6 significant digits, uncertainties to
        2, ``|`` in text escaped), the tally of verdicts, and the keys "not in this
        run", "not measurable in this run" (with the reason) and "result file missing".
    """
    run = table.attrs.get("run_name", "")
    lines = [
        f"# Scorecard of the run `{run}`" if run else "# Scorecard",
        "",
        "Each row holds a claim of T. Aspelmeier's thesis (Göttingen 2000), or a finding of "
        "ours marked in its section, against the number this run measures. The verdict is "
        "computed by `restitution.scorecard`: **agree** if |ours − thesis| ≤ tolerance + "
        "2·uncertainty, **erratum** if that fails for the printed value but holds for the "
        "corrected one named in the claim, **disagree** otherwise. Qualitative claims are 1 "
        "(holds) or 0 (does not), tolerance 0. The source is the result file under "
        f"`results/{run or '<run>'}/`; docs/scorecard.md describes every row.",
        "",
        "| " + " | ".join(COLUMNS) + " |",
        "|" + "---|" * len(COLUMNS),
    ]
    for row in table.itertuples(index=False):
        lines.append("| " + " | ".join(_cell(getattr(row, c), c) for c in COLUMNS) + " |")
    tally = table["verdict"].value_counts() if len(table) else pd.Series(dtype=int)
    counts = ", ".join(f"{v} {int(tally.get(v, 0))}" for v in ("agree", "erratum", "disagree"))
    lines += ["", f"Verdicts: {counts}."]
    not_in_run = table.attrs.get("not_in_run") or []
    lines += ["", "Not in this run: " + (", ".join(f"`{k}`" for k in not_in_run) or "none") + "."]
    measured = table.attrs.get("not_measured") or {}
    if measured:
        lines += ["", "Not measurable in this run: "
                  + "; ".join(f"`{k}` ({why})" for k, why in measured.items()) + "."]  # fmt: skip
    absent = table.attrs.get("missing") or {}
    if absent:
        lines += ["", "Result file missing: "
                  + "; ".join(f"`{k}` ({path})" for k, path in absent.items()) + "."]  # fmt: skip
    return "\n".join(lines) + "\n"


def write_markdown(table, path):
    """Write :func:`markdown` of ``table`` to ``path``, atomically; returns ``path``."""
    return write_text(markdown(table), path)


def html(table):
    """The scorecard as a standalone HTML page (the Snakemake report shows it as it is).

    Parameters
    ----------
    table : pandas.DataFrame
        A :func:`scorecard` table.

    Returns
    -------
    str
        A page with the table (class ``scorecard``, one ``<tr>`` per claim, the verdict
        also as the row's class) and the claims left out, as in :func:`markdown`.
    """
    import html as html_lib

    def cell(value, column):
        text = value if isinstance(value, str) else _cell(value, column)  # no Markdown escapes
        return f"<td>{html_lib.escape(text)}</td>"

    head = "".join(f"<th>{column}</th>" for column in COLUMNS)
    rows = [f'<tr class="{row.verdict}">' + "".join(cell(getattr(row, c), c) for c in COLUMNS)
            + "</tr>" for row in table.itertuples(index=False)]  # fmt: skip
    notes = []
    left_out = (("Not in this run", table.attrs.get("not_in_run", [])),
                ("Not measurable in this run", table.attrs.get("not_measured", {})))  # fmt: skip
    for label, keys in left_out:
        if keys:
            items = "".join(f"<li>{html_lib.escape(str(key))}</li>" for key in keys)
            notes.append(f"<p>{label}:</p><ul>{items}</ul>")
    run = html_lib.escape(str(table.attrs.get("run_name", "")))
    style = ("table.scorecard{border-collapse:collapse;font:13px sans-serif}"
             ".scorecard td,.scorecard th{border:1px solid #ccc;padding:2px 6px;"
             "vertical-align:top}tr.disagree td{background:#fde2e2}"
             "tr.erratum td{background:#fff3cd}tr.agree td{background:#e6f4ea}")  # fmt: skip
    return (f"<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>Scorecard {run}"
            f"</title><style>{style}</style></head><body><h1>Scorecard of the run {run}</h1>"
            f'<table class="scorecard"><thead><tr>{head}</tr></thead><tbody>'
            + "".join(rows) + "</tbody></table>" + "".join(notes) + "</body></html>\n")  # fmt: skip


def write_html(table, path):
    """Write :func:`html` of ``table`` to ``path``, atomically; returns ``path``."""
    return write_text(html(table), path)


def sources(config: Mapping[str, Any]):
    """The result files the claims of a configuration read.

    Returns
    -------
    list of str
        Paths relative to ``results/<run>/``, sorted and without repetition: the inputs
        of the workflow's ``scorecard`` rule.
    """
    claims, _ = registry(config)
    return sorted({source for claim in claims for source in claim.sources})


def fingerprint(config: Mapping[str, Any]):
    """What the table depends on besides the result files.

    Returns
    -------
    list
        Per claim its key, thesis and corrected value, tolerance and text, then the
        keys not in this run: the ``params`` of the workflow's ``scorecard`` rule, so
        that a change of the registry reruns it.
    """
    claims, absent = registry(config)
    return [[c.key, c.thesis, c.corrected, c.tolerance, c.claim] for c in claims] + [absent]
