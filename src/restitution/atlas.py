"""The speed-against-accuracy atlas: what each method costs and how far off it is.

Every pair of methods the project has for one task is read from the result files that
measure it, into one table of entries (:data:`COLUMNS`): the method, the setting it ran
at, its cost per unit of work and its error against the reference of that task. The pairs
(:data:`PAIRS`):

``memory_equation``
    Eq. (2.18) solved on a grid of r points per unit τ, the refined scheme against the
    plain grid (same ε, different cost): |bias of ⟨ε⟩| against the continuum, from the
    fit a r^−1/2 + b r^−1 of ``benchmarks/exact.nc`` (docs/memory-equation.md), against
    seconds per collision, per β.
``samplers``
    ε per collision from the exact memory equation against the analytic p_β drawn by
    inversion or from the quantile table, thesis and generalised form: the largest KS
    distance over β to the Monte-Carlo sample against seconds per draw
    (``benchmarks/samplers_<γ>.nc``). The exact solver's KS is its sampling floor.
``gas_rules``
    The gas with the exact rule against the approximate rule (ch. 3.4): the median over
    time of |⟨E_kin⟩_approx − ⟨E_kin⟩_exact| / ⟨E_kin⟩_exact against the wall time of a
    run; the exact rule's entry is its own statistical resolution, the median of its
    standard error over its mean (``gas/ensemble_summary.nc``).
``sphere_models``
    The full and the axisymmetric δ-collision spheres over their mode sets, and the
    quasi-static contact of the same modes (ch. 5): |1 − τ/τ_Hertz| of the head-on
    contact duration against the wall time of a collision (``spheres/summary.nc``,
    ``spheres/quasi_static.nc``). It measures how far a finite mode set is from Hertz'
    contact, which is physics as much as error (docs/hertz.md).
``contact_search_rods``, ``contact_search_spheres``
    The thesis' fixed-step contact search against the bounded search, which cannot miss
    a contact (ch. 4.1, 5.2): |ε_fixed − ε_bounded| against seconds per collision
    (``benchmarks/rod_modes_fixed_step.nc`` with ``benchmarks/rod_modes.nc``;
    ``benchmarks/spheres_fixed_step.nc``). The bounded search is the reference: its
    error is 0 and it is drawn as a line at its cost.

:func:`atlas` builds the table from a mapping of those files' datasets; a pair whose files
are missing is left out. The stability map (where each method fails) reads the same files
and ``gas/collapse_map.nc`` (:func:`restitution.gas.collapse_map`) directly.

References
----------
.. [1] T. Aspelmeier, Dissertation, Göttingen (2000), ch. 2.2, 3.4, 4.1, 5.2.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from restitution.spheres.hertz import contact_duration as hertz_contact_duration

__all__ = ["COLUMNS", "PAIRS", "atlas", "from_dataset", "to_dataset"]

#: Columns of the atlas table.
COLUMNS = ("pair", "method", "setting", "knob", "cost", "error", "source")

#: pair: (title, cost: what one unit of work is, error: what is measured, sources).
PAIRS = {
    "memory_equation": (
        "Memory equation (2.18): refined scheme vs plain grid",
        "s per collision",
        "|bias of ⟨ε⟩| vs continuum",
        ("benchmarks/exact.nc",),
    ),
    "samplers": (
        "ε per collision: exact solver vs analytic p_β (inverted, tabulated)",
        "s per draw",
        "largest KS distance to the Monte-Carlo",
        ("benchmarks/samplers_<γ>.nc",),
    ),
    "gas_rules": (
        "Gas: exact vs approximate rule (ensemble)",
        "s per run",
        "median |Δ⟨E_kin⟩| / ⟨E_kin⟩",
        ("gas/ensemble_summary.nc",),
    ),
    "sphere_models": (
        "Spheres: full, axisymmetric, quasi-static over ω_max",
        "s per collision",
        "|1 − τ/τ_Hertz|",
        ("spheres/summary.nc", "spheres/quasi_static.nc"),
    ),
    "contact_search_rods": (
        "Rods (ch. 4): fixed-step vs bounded contact search",
        "s per collision",
        "|ε_fixed − ε_bounded|",
        ("benchmarks/rod_modes_fixed_step.nc", "benchmarks/rod_modes.nc"),
    ),
    "contact_search_spheres": (
        "Spheres (ch. 5): fixed-step vs bounded contact search",
        "s per collision",
        "|ε_fixed − ε_bounded|",
        ("benchmarks/spheres_fixed_step.nc",),
    ),
}


def _entry(pair, method, setting, knob, cost, error, source):
    return {"pair": pair, "method": method, "setting": setting, "knob": float(knob),
            "cost": float(cost), "error": float(error), "source": source}  # fmt: skip


def _memory_equation(ds):
    source = "benchmarks/exact.nc"
    for beta in ds.beta.values:
        at = ds.sel(beta=beta)
        bias = np.abs(at.continuum_bias_mean_epsilon.values)
        schemes = (("refined", at.samples_per_second), ("plain grid", at.samples_per_second_grid))
        for scheme, rate in schemes:
            for r, b, s in zip(ds.resolution.values, bias, rate.values, strict=True):
                if np.isfinite(b) and np.isfinite(s) and s > 0:  # bias fitted on r >= 200
                    yield _entry("memory_equation", f"{scheme}, β = {beta:g}",
                                 f"r = {r:g}", r, 1.0 / s, b, source)  # fmt: skip


def _samplers(by_tag):
    for tag, ds in by_tag.items():
        source = f"benchmarks/samplers_{tag}.nc"
        for k, name in enumerate(ds.sampler.values):
            rate = float(ds.draws_per_second.values[k])
            ks = float(np.nanmax(ds.ks_distance.values[k]))
            yield _entry("samplers", f"{name}, γ = {tag.replace('-', '/')}", "", np.nan,
                         1.0 / rate, ks, source)  # fmt: skip


def _gas_rules(ds):
    source = "gas/ensemble_summary.nc"
    rules = list(ds.rule.values)
    if "exact" not in rules or "approximate" not in rules:
        return
    exact = ds.sel(rule="exact")
    approx = ds.sel(rule="approximate")
    floor = np.nanmedian(exact.stderr_kinetic_energy.values / exact.mean_kinetic_energy.values)
    gap = np.abs(approx.mean_kinetic_energy.values - exact.mean_kinetic_energy.values)
    miss = np.nanmedian(gap / exact.mean_kinetic_energy.values)
    for rule, error in (("exact", floor), ("approximate", miss)):
        yield _entry("gas_rules", f"{rule} rule", f"{int(ds.members.sel(rule=rule))} runs",
                     np.nan, float(ds.wall_time_s.sel(rule=rule)), error, source)  # fmt: skip


def _sphere_models(summary, quasi_static):
    if summary is not None:
        head_on = (summary.b.values == 0) & (summary.radius_ratio.values == 1)
        for model in np.unique(summary.model.values[head_on]):
            for v in np.unique(summary.v.values[head_on]):
                chosen = head_on & (summary.model.values == model) & (summary.v.values == v)
                tau_hertz = hertz_contact_duration(float(v))
                for w in np.unique(summary.omega_max.values[chosen]):
                    at = chosen & (summary.omega_max.values == w)
                    error = abs(1 - np.mean(summary.contact_duration.values[at]) / tau_hertz)
                    cost = np.mean(summary.wall_time_s.values[at])
                    yield _entry("sphere_models", f"{model}, v = {v:g}", f"ω_max = {w:g}", w,
                                 cost, error, "spheres/summary.nc")  # fmt: skip
    if quasi_static is not None:
        for v in quasi_static.v.values:
            at = quasi_static.sel(v=v)
            for w, deficit, wall in zip(at.omega_max.values, at.deficit.values,
                                        at.wall_time.values, strict=True):  # fmt: skip
                yield _entry("sphere_models", f"quasi-static, v = {v:g}", f"ω_max = {w:g}", w,
                             wall, abs(deficit), "spheres/quasi_static.nc")  # fmt: skip


def _contact_search_rods(fixed, bench, n_modes):
    source = "benchmarks/rod_modes_fixed_step.nc"
    for step, rate, error in zip(fixed.step.values, fixed.collisions_per_second.values,
                                 fixed.mean_epsilon_error.values, strict=True):  # fmt: skip
        yield _entry("contact_search_rods", "fixed step", f"step = {step:g}", step, 1.0 / rate,
                     error, source)  # fmt: skip
    if bench is not None and n_modes in bench.n_modes.values:
        rate = float(bench.collisions_per_second_median.sel(n_modes=n_modes))
        yield _entry("contact_search_rods", "bounded", f"N_mod = {n_modes}", np.nan, 1.0 / rate,
                     0.0, "benchmarks/rod_modes.nc")  # fmt: skip


def _contact_search_spheres(ds):
    source = "benchmarks/spheres_fixed_step.nc"
    for k, step in enumerate(ds.step.values):
        yield _entry("contact_search_spheres", "fixed step", f"step = {step:g}", step,
                     float(np.mean(ds.fixed_wall_time.values[k])),
                     float(np.mean(ds.epsilon_error.values[k])), source)  # fmt: skip
    yield _entry("contact_search_spheres", "bounded", "", np.nan,
                 float(np.mean(ds.bounded_wall_time.values)), 0.0, source)  # fmt: skip


def atlas(sources: Mapping, *, rod_fixed_step_n_modes=None) -> pd.DataFrame:
    """The atlas table from the result files of one run.

    Parameters
    ----------
    sources : mapping
        Datasets by role, each optional: ``exact`` (``benchmarks/exact.nc``),
        ``samplers`` (a mapping γ tag → ``benchmarks/samplers_<tag>.nc``),
        ``ensemble`` (``gas/ensemble_summary.nc``), ``spheres_summary``,
        ``quasi_static``, ``rods_fixed_step``, ``rods_bench``,
        ``spheres_fixed_step`` (the files named in the module docstring).
    rod_fixed_step_n_modes : int, optional
        N_mod of the rods' fixed-step benchmark, to take the bounded search's cost at the
        same N_mod from ``rods_bench`` (``rod_modes.fixed_step.n_modes``).

    Returns
    -------
    pandas.DataFrame
        One row per (method, setting) with the columns :data:`COLUMNS`: ``cost`` in the
        unit of its pair (:data:`PAIRS`), ``error`` ≥ 0 (0: the reference of its pair),
        ``knob`` the setting as a number (NaN where there is none).
    """
    rows = []
    if sources.get("exact") is not None:
        rows += _memory_equation(sources["exact"])
    if sources.get("samplers"):
        rows += _samplers(sources["samplers"])
    if sources.get("ensemble") is not None:
        rows += _gas_rules(sources["ensemble"])
    if sources.get("spheres_summary") is not None or sources.get("quasi_static") is not None:
        rows += _sphere_models(sources.get("spheres_summary"), sources.get("quasi_static"))
    if sources.get("rods_fixed_step") is not None:
        rows += _contact_search_rods(sources["rods_fixed_step"], sources.get("rods_bench"),
                                     rod_fixed_step_n_modes)  # fmt: skip
    if sources.get("spheres_fixed_step") is not None:
        rows += _contact_search_spheres(sources["spheres_fixed_step"])
    table = pd.DataFrame(rows, columns=list(COLUMNS))
    bad = table[~(table.cost > 0) | ~(table.error >= 0)]
    if len(bad):
        raise ValueError(f"atlas entries without a positive cost or a finite error:\n{bad}")
    return table


def to_dataset(table: pd.DataFrame):
    """The atlas table as an :class:`xarray.Dataset` on the dimension ``entry``, with the
    units and long names :func:`restitution.io.write_dataset` needs and, per entry, the
    unit of its cost and the measure of its error (:data:`PAIRS`)."""
    import xarray as xr

    one = {"units": "1"}
    dims = ("entry",)
    text = {"pair": "pair of methods (restitution.atlas.PAIRS)", "method": "method",
            "setting": "setting the method ran at",
            "source": "result file it is read from"}  # fmt: skip
    variables = {name: (dims, table[name].astype(str).to_numpy(), one | {"long_name": label})
                 for name, label in text.items()}  # fmt: skip
    variables["knob"] = (dims, table.knob.to_numpy(float), one | {
        "long_name": "the setting as a number (NaN: none)"})  # fmt: skip
    variables["cost"] = (dims, table.cost.to_numpy(float), {"units": "s", "long_name":
        "wall time per unit of work (cost_unit), one core"})  # fmt: skip
    variables["cost_unit"] = (dims, np.array([PAIRS[p][1] for p in table.pair]), one | {
        "long_name": "what the cost is counted per"})  # fmt: skip
    variables["error"] = (dims, table.error.to_numpy(float), one | {
        "long_name": "error against the reference of the pair (0: the reference)"})  # fmt: skip
    variables["error_measure"] = (dims, np.array([PAIRS[p][2] for p in table.pair]), one | {
        "long_name": "what the error measures"})  # fmt: skip
    return xr.Dataset(variables, coords={"entry": ("entry", np.arange(len(table)), one | {
        "long_name": "entry of the atlas"})})  # fmt: skip


def from_dataset(ds) -> pd.DataFrame:
    """The table back from :func:`to_dataset`'s dataset."""
    return pd.DataFrame({name: ds[name].values for name in COLUMNS})
