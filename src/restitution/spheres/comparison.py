"""The numbers ch. 5.3 of the thesis reports, against a sweep's summary.

:func:`compare` takes a :func:`~restitution.spheres.sweep.combine` output and returns,
for every number of :data:`THESIS` whose points the sweeps ran, our value as the mean
over the seeds, its spread (standard deviation over the seeds) and the deviation from
the thesis in units of that spread.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000), ch. 5.3.
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from . import hertz
from .sweep import where

__all__ = ["THESIS", "compare"]

#: name: (thesis' value, quantity, where the thesis gives it, the points: coordinates of
#: the summary to select, the variable, and a reduction if not the mean over the seeds)
THESIS = {
    "duration_omega15": (6.77, "contact duration, head-on, v = 0.02, Ω₁₅", "Table 5.1",
                         dict(model="full", omega_max=15.0, v=0.02), "contact_duration"),
    "duration_omega20": (7.08, "contact duration, head-on, v = 0.02, Ω₂₀", "Table 5.1",
                         dict(model="full", omega_max=20.0, v=0.02), "contact_duration"),
    "epsilon_omega20": (0.9925, "ε, head-on, v = 0.02, Ω₂₀", "ch. 5.3.2, Fig. 5.14",
                        dict(model="full", omega_max=20.0, v=0.02), "epsilon"),
    "epsilon_omega15_fast": (0.9848, "ε, head-on, v = 0.1, Ω₁₅", "ch. 5.3.2, Fig. 5.14",
                             dict(model="full", omega_max=15.0, v=0.1), "epsilon"),
    "epsilon_unequal": (0.9645, "ε, head-on, R₂ = 2R₁, Ω₂₀, v = 0.1", "ch. 5.3.2",
                        dict(model="full", omega_max=20.0, v=0.1, radius_ratio=2.0),
                        "epsilon"),
    "period_unequal": (3.54, "period of the larger sphere's vibration after, R₂ = 2R₁, "
                       "Ω₂₀, v = 0.1 (lowest mode: 3.556)", "ch. 5.3.2, Fig. 5.17",
                       dict(model="full", omega_max=20.0, v=0.1, radius_ratio=2.0),
                       "dominant_period"),
    "beta_grazing": (-1.0, "tangential restitution β, Ω₁₅, v = 0.1, every b > 0",
                     "ch. 5.3.2, Fig. 5.15",
                     dict(model="full", omega_max=15.0, v=0.1, b=lambda b: b > 0), "beta"),
    "duration_exponent": (-0.2, "exponent of the contact duration against v, head-on, "
                          "Ω₁₅, v ≥ 0.04 (Hertz: −1/5)", "Fig. 5.13",
                          dict(model="full", omega_max=15.0), "contact_duration"),
}  # fmt: skip


def _duration_exponent(points):
    """Exponent of τ ∝ v^a fitted over v ≥ 0.04 for each seed; mean and spread."""
    points = points.isel(point=np.flatnonzero(points.v.values >= 0.04))
    slopes = []
    for seed in np.unique(points.seed.values):
        one = points.isel(point=np.flatnonzero(points.seed.values == seed))
        if one.sizes["point"] >= 2:
            slopes.append(np.polyfit(np.log(one.v.values),
                                     np.log(one.contact_duration.values), 1)[0])  # fmt: skip
    return np.array(slopes)


def compare(summary):
    """Our values of :data:`THESIS` from a sweep summary.

    Returns
    -------
    xarray.Dataset
        Over ``claim`` (the names of :data:`THESIS` whose points are in ``summary``):
        ``thesis``, ``ours`` (mean over the seeds; for β over the seeds and impact
        parameters b > 0), ``spread`` (their standard deviation, NaN for one value),
        ``n_values``, ``deviation`` ((ours − thesis)/spread), ``quantity`` and
        ``source``. Also ``hertz_duration``, the Hertz value (C.5) of Table 5.1 at
        v = 0.02 (thesis: 8.23).
    """
    rows = []
    for name, (value, quantity, source, coords, variable) in THESIS.items():
        if name == "duration_exponent":
            values = _duration_exponent(where(summary, **coords))
        else:
            points = where(summary, **coords)
            values = points[variable].values
            if variable == "dominant_period":
                values = points[variable].sel(sphere=2).values
        values = np.asarray(values, dtype=float)
        if not values.size:
            continue
        mean = float(values.mean())
        spread = float(values.std(ddof=1)) if values.size > 1 else math.nan
        deviation = (mean - value) / spread if spread > 0 else math.nan
        rows.append((name, value, mean, spread, values.size, deviation, quantity, source))
    names = [r[0] for r in rows]

    def column(k, long_name, units="1"):
        return ("claim", [r[k] for r in rows], {"long_name": long_name, "units": units})

    return xr.Dataset(
        {
            "thesis": column(1, "the thesis' value"),
            "ours": column(2, "our value: mean over the seeds"),
            "spread": column(3, "standard deviation over the seeds"),
            "n_values": column(4, "values averaged"),
            "deviation": column(5, "(ours - thesis) / spread"),
            "quantity": column(6, "what is compared"),
            "source": column(7, "where the thesis gives it"),
            "hertz_duration": ((), float(hertz.contact_duration(0.02)),
                               {"long_name": "Hertz contact duration (C.5) at v = 0.02 "
                                "(thesis, Table 5.1: 8.23)", "units": "time"}),
        },
        coords={"claim": ("claim", names, {"long_name": "number of the thesis", "units": "1"})},
    )  # fmt: skip
