"""Cost against accuracy of the sphere collisions (:mod:`.collision`).

:func:`fixed_step_sweep` pairs the thesis' fixed-step contact search (ch. 5.2 step 2:
steps of a fixed fraction of the fastest period, a contact only where the step lands in
an overlap) with the bounded search on the same initial states, and measures against
its step what it misses: δ-collisions, overlaps its own trajectory passes through (the
dense audit of :func:`~restitution.spheres.least_gap`), the error in ε and in the final
translational energy, and its cost.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .collision import collide, least_gap

__all__ = ["fixed_step_sweep"]


def fixed_step_sweep(omega_max, v, steps, *, seeds=(1, 2, 3), b=0.0, n_max=None,
                     initial_excitation=1e-6, audit_dt=1e-3, log=None):  # fmt: skip
    """The fixed-step search against its step, paired with the bounded search.

    Parameters
    ----------
    omega_max, v, b, n_max, initial_excitation
        The collision (:func:`~restitution.spheres.collide`).
    steps : sequence of float
        Fixed steps in units of the fastest mode's period (the thesis: 0.1).
    seeds : sequence of int
        One collision per seed, each run with both searches.
    audit_dt : float
        Spacing of the times at which each fixed-step trajectory is checked for overlaps
        it stepped over.

    Returns
    -------
    xarray.Dataset
        Over (step, seed): δ-collisions of each search, the deepest overlap of the
        fixed-step trajectory (0: none below the tolerance), |Δε| and the difference of
        the final translational energy ratio (fixed minus bounded), and the wall times.
    """
    # both with the record (the audit needs it), so that their wall times compare
    common = dict(b=b, n_max=n_max, initial_excitation=initial_excitation, record=True)
    shape = (len(steps), len(seeds))
    fixed_contacts = np.zeros(shape, dtype=np.int64)
    overlap = np.zeros(shape)
    d_eps, d_energy, fixed_time = np.zeros(shape), np.zeros(shape), np.zeros(shape)
    bounded_contacts = np.zeros(len(seeds), dtype=np.int64)
    bounded_time = np.zeros(len(seeds))
    for j, seed in enumerate(seeds):
        ref = collide(omega_max, v, seed=seed, **common)
        bounded_contacts[j], bounded_time[j] = ref.attrs["n_contacts"], ref.attrs["wall_time_s"]
        for i, step in enumerate(steps):
            run = collide(omega_max, v, seed=seed, search="fixed", fixed_step=float(step),
                          **common)  # fmt: skip
            fixed_contacts[i, j] = run.attrs["n_contacts"]
            if run.sizes["contact"]:
                times = np.arange(0.0, run.contact_time.values[-1] + 0.5, audit_dt)
                least = float(least_gap(run, times).gap.min())
                overlap[i, j] = -least if least < -run.attrs["tolerance"] else 0.0
            d_eps[i, j] = abs(run.attrs["restitution_coefficient"]
                              - ref.attrs["restitution_coefficient"])  # fmt: skip
            d_energy[i, j] = run.attrs["energy_ratio"] - ref.attrs["energy_ratio"]
            fixed_time[i, j] = run.attrs["wall_time_s"]
            if log is not None:
                found = f"{fixed_contacts[i, j]} of {bounded_contacts[j]} delta-collisions"
                log(f"seed {seed}, step {step:g}: {found}, deepest overlap stepped over "
                    f"{overlap[i, j]:.2e}, |d eps| = {d_eps[i, j]:.2e}")  # fmt: skip
    one = {"units": "1"}
    return xr.Dataset(
        {
            "fixed_contacts": (("step", "seed"), fixed_contacts, one | {"long_name":
                               "delta-collisions found by the fixed-step search"}),
            "fixed_overlap": (("step", "seed"), overlap, {"units": "R", "long_name":
                              "deepest overlap the fixed-step trajectory passes through"}),
            "bounded_contacts": ("seed", bounded_contacts, one | {"long_name":
                                 "delta-collisions found by the bounded search"}),
            "epsilon_error": (("step", "seed"), d_eps, one | {"long_name":
                              "|epsilon_fixed - epsilon_bounded|"}),
            "energy_error": (("step", "seed"), d_energy, one | {"long_name":
                             "final translational energy ratio, fixed minus bounded"}),
            "fixed_wall_time": (("step", "seed"), fixed_time, {"units": "s", "long_name":
                                "wall time of the fixed-step search"}),
            "bounded_wall_time": ("seed", bounded_time, {"units": "s", "long_name":
                                  "wall time of the bounded search"}),
        },
        coords={"step": ("step", np.asarray(steps, float), {"units": "1", "long_name":
                         "fixed step / period of the fastest mode"}),
                "seed": ("seed", np.asarray(seeds), {"units": "1", "long_name":
                         "seed of the initial excitation"})},
        attrs={"omega_max": float(omega_max), "v": float(v), "b": float(b),
               "n_max": -1 if n_max is None else int(n_max),
               "initial_excitation": float(initial_excitation), "audit_dt": float(audit_dt)},
    )  # fmt: skip
