"""Sweeps of two-sphere collisions: their points, one run per point, and its summary.

A sweep is a grid over the model, the mode set, the approach speed v, the impact
parameter b, the size ratio R₂/R₁ and the seed of the symmetry-breaking noise (thesis
ch. 5.3). Every point of it is one collision (:func:`run`), summarised by the scalars
the thesis reports and the figures need (:func:`summarise`); :func:`combine` stacks the
summaries of many points along ``point``, and :func:`select` picks one sweep's points
out of that stack again. A point's name (:attr:`Point.name`) is its file name in the
workflow: two sweeps that share a point share its run.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000), ch. 5.3.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import asdict, dataclass

import numpy as np
import xarray as xr

from .collision import MODELS, collide, thesis_units
from .timeline import timeline

__all__ = ["Point", "combine", "grid", "one_material", "run", "select", "summarise", "where"]


@dataclass(frozen=True)
class Point:
    """One collision of a sweep.

    Attributes
    ----------
    model : {"full", "axisymmetric"}
        The model of :func:`~restitution.spheres.collide`.
    omega_max : float
        The mode set Ω_ωmax of both spheres (5.3), units (5.5)/(5.4).
    v : float
        Approach speed, units (5.5).
    b : float
        Impact parameter, units (5.4).
    radius_ratio : float
        R₂/R₁ ≥ 1 of one material (radii and masses in the units (5.4), (5.6)).
    n_max : int or None
        Largest degree of the mode set.
    seed : int
        Seed of the initial noise.
    noise : float
        RMS of the initial mode coordinates (``initial_excitation`` of
        :func:`~restitution.spheres.collide`), a length.
    """

    model: str
    omega_max: float
    v: float
    b: float = 0.0
    radius_ratio: float = 1.0
    n_max: int | None = None
    seed: int = 1
    noise: float = 1e-6

    def __post_init__(self):
        if self.model not in MODELS:
            raise ValueError(f"model must be one of {MODELS} (got {self.model!r})")
        if not self.radius_ratio >= 1:
            raise ValueError(f"radius_ratio must be >= 1 (got {self.radius_ratio!r})")

    @property
    def name(self):
        """A file name that identifies the point, e.g.
        ``full_w15_nall_v0.02_b0_r1_e1e-06_s1``."""
        n_max = "all" if self.n_max is None else str(self.n_max)
        return (f"{self.model}_w{self.omega_max:g}_n{n_max}_v{self.v:g}_b{self.b:g}"
                f"_r{self.radius_ratio:g}_e{self.noise:g}_s{self.seed}")  # fmt: skip

    def geometry(self):
        """Radii and masses of the pair in the units (5.4), (5.6)."""
        return one_material(self.radius_ratio)


def one_material(radius_ratio):
    """Radii and masses of two spheres of one material with R₂/R₁ = ``radius_ratio``
    in the units (5.4), (5.6) (R₂ = 2R₁: radii 3/4, 3/2, masses 9/16, 9/2)."""
    ratio = float(radius_ratio)
    radii, masses, _ = thesis_units((1.0, ratio), (1.0, ratio**3), (1.0, 1.0))
    return radii, masses


def _values(value):
    return list(value) if isinstance(value, (list, tuple)) else [value]


def grid(*, model, omega_max, v, b=0.0, radius_ratio=1.0, n_max=None, seeds=(1,),
         initial_excitation=1e-6):  # fmt: skip
    """Every point of the product of the given values (scalars or lists), as
    :class:`Point` objects, in the order of the arguments."""
    axes = [_values(x) for x in (model, omega_max, v, b, radius_ratio, n_max, seeds)]
    return [
        Point(
            m,
            float(w),
            float(speed),
            float(bb),
            float(r),
            None if n is None else int(n),
            int(s),
            float(initial_excitation),
        )  # fmt: skip
        for m, w, speed, bb, r, n, s in itertools.product(*axes)
    ]


def run(point, *, sigma=1 / 3, progress=None):
    """The collision at ``point``, recorded in full (:func:`~restitution.spheres.collide`)."""
    radii, masses = point.geometry()
    return collide(point.omega_max, point.v, b=point.b, radii=radii, masses=masses,
                   n_max=point.n_max, sigma=sigma, initial_excitation=point.noise,
                   seed=point.seed, model=point.model, record=True,
                   progress=progress)  # fmt: skip


def _vibration(q, p, mass, omega):
    """Energy of the modes, per mode: (p²/M + Mω²q²)/2."""
    return 0.5 * (p * p / mass + mass * (omega * q) ** 2)


def _power_law(x, y):
    """Exponent of y ∝ x^a fitted on log scales (NaN with fewer than 3 points)."""
    keep = (x > 0) & (y > 0)
    if keep.sum() < 3:
        return math.nan
    return float(np.polyfit(np.log(x[keep]), np.log(y[keep]), 1)[0])


def summarise(record, *, times=None):
    """The scalars of one collision (a record of :func:`~restitution.spheres.collide`
    with ``record=True``) and its time series.

    Energies are in units of the initial kinetic energy of the approach, μv²/2.

    Returns
    -------
    xarray.Dataset
        The :func:`~restitution.spheres.timeline` over ``time`` (and the δ-collisions'
        times and distances over ``contact``) with the 0-d variables ``epsilon``,
        ``beta``, ``energy_ratio``, ``dissipation`` (1 − ε²), ``contact_duration``,
        ``max_overlap``, ``peak_potential`` (of E_tot − E_kin), ``potential_exponent``
        (of E_tot − E_kin ∝ δ^a, fitted at the δ-collisions of the approach, halfway
        up each step, from 30 to 90 % of the largest overlap: 2 harmonic, 5/2 Hertz),
        ``vibration_kept`` (per sphere, the modes' energy after less before),
        ``rotation_peak`` and
        ``rotation_kept`` (both spheres' rotational energy, largest and after),
        ``dominant_period`` (per sphere, 2π/ω of the mode that gained most),
        ``n_contacts``, ``overshoots``, ``rollbacks``, ``energy_error``,
        ``wall_time_s``, ``n_modes`` (per sphere).
    """
    a = record.attrs
    masses = np.asarray(a["masses"], dtype=float)
    mu = masses.prod() / masses.sum()
    e0 = 0.5 * mu * a["v"] ** 2
    tl = timeline(record, times)
    overlap = tl.overlap.values
    potential = tl.potential.values / e0
    top = float(overlap.max())
    # E_tot - E_kin changes only at the δ-collisions: fit it there, on the approach
    reach = float(np.sum(a["radii"]))
    at_contact = reach - record.contact_distance.values
    # each mode's energy at t = 0 (the noise) and after the last δ-collision
    has_modes = [f"q{i}" in record and record.sizes[f"mode_{i}"] > 0 and record.sizes["contact"] > 0
                 for i in (1, 2)]  # fmt: skip
    before = [_vibration(record[f"initial_q{i}"].values, record[f"initial_p{i}"].values, m,
                         record[f"omega_{i}"].values) if has else np.zeros(0)
              for i, m, has in zip((1, 2), masses, has_modes, strict=True)]  # fmt: skip
    vib = record.contact_energy.sel(part=["vibration_kinetic", "vibration_potential"])
    gained = (vib.sum(("sphere", "part")).values - sum(float(e.sum()) for e in before)) / e0
    # a staircase: E jumps at each δ-collision; halfway up each step follows the curve
    at_potential = 0.5 * (gained + np.concatenate([[0.0], gained[:-1]]))
    approach = np.arange(at_contact.size) <= (int(np.argmax(at_contact)) if at_contact.size else -1)
    window = approach & (at_contact > 0.3 * top) & (at_contact < 0.9 * top)
    kept, period = [], []
    for i, mass, has, start in zip((1, 2), masses, has_modes, before, strict=True):
        if not has:
            kept.append(0.0)
            period.append(math.nan)
            continue
        omega = record[f"omega_{i}"].values
        gain = _vibration(record[f"q{i}"].values[-1], record[f"p{i}"].values[-1], mass,
                          omega) - start  # fmt: skip
        kept.append(float(gain.sum()) / e0)
        period.append(2 * math.pi / float(omega[int(np.argmax(gain))]))
    rotation = tl.energy.sel(part="rotation").sum("sphere").values / e0

    def scalar(value, long_name, units="1"):
        return (), value, {"long_name": long_name, "units": units}

    def pair(values, long_name, units="1"):
        return ("sphere",), np.asarray(values, dtype=float), {"long_name": long_name,
                                                                "units": units}  # fmt: skip

    eps = float(a["restitution_coefficient"])
    out = xr.Dataset(
        {
            "epsilon": scalar(eps, "coefficient of normal restitution ε (5.2)"),
            "beta": scalar(float(a["tangential_restitution"]),
                           "coefficient of tangential restitution β (5.2); NaN head-on"),
            "energy_ratio": scalar(float(a["energy_ratio"]),
                                   "translational kinetic energy after over before"),
            "dissipation": scalar(1.0 - eps * eps, "1 - ε²"),
            "contact_duration": scalar(float(a["contact_duration"]),
                                       "time between |R| = R1 + R2 and back", "time"),
            "max_overlap": scalar(top, "largest overlap δ = R1 + R2 - |R|",
                                  "length of the radii"),
            "peak_potential": scalar(float(potential.max()),
                                     "largest E_tot - E_kin over μv²/2"),
            "potential_exponent": scalar(_power_law(at_contact[window], at_potential[window]),
                                         "exponent a of E_tot - E_kin ∝ δ^a on the approach"),
            "vibration_kept": pair(kept, "vibrational energy gained, over μv²/2"),
            "rotation_peak": scalar(float(rotation.max()),
                                    "largest rotational energy, over μv²/2"),
            "rotation_kept": scalar(float(rotation[-1]), "rotational energy after, over μv²/2"),
            "dominant_period": pair(period, "period 2π/ω of the mode that gained most",
                                    "time"),
            "n_contacts": scalar(int(a["n_contacts"]), "δ-collisions"),
            "overshoots": scalar(int(a["overshoots"]), "steps that landed in an overlap"),
            "rollbacks": scalar(int(a["rollbacks"]),
                                "δ-collisions undone: a contact before them was missed"),
            "energy_error": scalar(float(a["energy_error"]), "relative energy error"),
            "wall_time_s": scalar(float(a["wall_time_s"]), "wall time of the collision", "s"),
            "n_modes": ("sphere", np.asarray(a["n_modes"], dtype=int),
                        {"long_name": "modes of the set", "units": "1"}),
        },
        coords={"sphere": tl.sphere},
    )  # fmt: skip
    contacts = record[["contact_time", "contact_distance", "contact_velocity"]]
    # "override" keeps each variable's attributes (units, long names)
    merged = xr.merge([tl, contacts, out], combine_attrs="override")
    merged.attrs = {k: v for k, v in a.items() if isinstance(v, (int, float, str, list))}
    return merged


_POINT_COORDS = {
    "model": ("model of the spheres", "1"),
    "omega_max": ("omega_max of the mode set (5.3)", "1 / time"),
    "n_max": ("n_max of the mode set (-1: none)", "1"),
    "v": ("approach speed", "length over time"),
    "b": ("impact parameter", "length"),
    "radius_ratio": ("R2 / R1", "1"),
    "seed": ("seed of the initial noise", "1"),
    "noise": ("RMS initial mode coordinate", "length"),
}


def combine(summaries, points):
    """Stack the 0-d and per-sphere variables of the :func:`summarise` outputs along
    ``point`` (named by :attr:`Point.name`), with the points' fields as coordinates."""
    rows = []
    for summary in summaries:
        keep = [n for n, var in summary.data_vars.items() if set(var.dims) <= {"sphere"}]
        rows.append(summary[keep].reset_coords(drop=True))
    stacked = xr.concat(rows, dim="point", combine_attrs="override")
    stacked.attrs = {}
    coords = {"point": ("point", [p.name for p in points],
                        {"long_name": "sweep point (Point.name)", "units": "1"})}  # fmt: skip
    for field, (long_name, units) in _POINT_COORDS.items():
        values = [asdict(p)[field] for p in points]
        if field == "n_max":
            values = [-1 if x is None else x for x in values]
        coords[field] = ("point", values, {"long_name": long_name, "units": units})
    return stacked.assign_coords(coords)


def select(summary, points):
    """The rows of a :func:`combine` output at ``points`` (a sweep's :func:`grid`), in
    that order; a point missing from ``summary`` raises KeyError naming it."""
    names = list(summary.point.values)
    missing = [p.name for p in points if p.name not in names]
    if missing:
        raise KeyError(f"points not in the summary: {', '.join(missing)}")
    return summary.sel(point=[p.name for p in points])


def where(table, **coords):
    """The rows of a :func:`combine` output at ``coords``: values, predicates of the
    coordinate's values, or None for any. Head-on (b = 0), equal spheres and no n_max
    unless ``coords`` says otherwise."""
    mask = np.ones(table.sizes["point"], dtype=bool)
    for key, want in {"b": 0.0, "radius_ratio": 1.0, "n_max": -1, **coords}.items():
        if want is None:
            continue
        values = table[key].values
        mask &= want(values) if callable(want) else values == want
    return table.isel(point=np.flatnonzero(mask))
