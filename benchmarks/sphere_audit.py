"""Audit of the bounded contact search: the least gap sampled densely after the fact.

Head-on collisions of identical spheres at v = 0.02 (thesis ch. 5.3.2). Each collision
is rebuilt from its record (:func:`restitution.spheres.least_gap`, exact free motion
between δ-collisions) every ``dt`` from t = 0 to past the last δ-collision. A contact the
time steps stepped over shows as G < 0 between δ-collisions; at the δ-collisions G must
be within the tolerance of zero. Writes ``benchmarks/out/sphere_audit.nc``.

Usage (from the repository root)::

    python benchmarks/sphere_audit.py [--omega-max 15 20 25] [--dt 1e-3]
"""

import argparse
import pathlib
import time

import numba
import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.spheres import collide, least_gap

OUT = pathlib.Path(__file__).parent / "out" / "sphere_audit.nc"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-max", type=float, nargs="+", default=[15.0, 20.0, 25.0])
    parser.add_argument("--v", type=float, default=0.02)
    parser.add_argument("--dt", type=float, default=1e-3)
    args = parser.parse_args(argv)
    numba.set_num_threads(1)
    rows = []
    for omega_max in args.omega_max:
        ds = collide(omega_max, args.v, initial_excitation=1e-7, seed=1)
        tolerance = ds.attrs["tolerance"]
        times = np.arange(0.0, ds.contact_time.values[-1] + 0.5, args.dt)
        start = time.perf_counter()
        sampled = least_gap(ds, times).gap.values
        at_contacts = least_gap(ds, ds.contact_time.values).gap.values
        rows.append((ds.attrs["n_contacts"], ds.attrs["n_steps"], times.size,
                     float(sampled.min()), int(np.sum(sampled < -tolerance)),
                     float(np.abs(at_contacts).max()), time.perf_counter() - start))  # fmt: skip
        print(f"Omega_{omega_max:g}: {times.size} samples, least G = {sampled.min():.3e}, "
              f"{rows[-1][4]} below -tolerance, |G| at the delta-collisions <= "
              f"{rows[-1][5]:.2e}", flush=True)  # fmt: skip
    meta = (("n_contacts", "delta-collisions", "1"), ("n_steps", "time steps of the search", "1"),
            ("n_samples", "times sampled", "1"),
            ("least_gap", "least G over the samples", "R"),
            ("n_overlaps", "samples with G below -tolerance", "1"),
            ("gap_at_contacts", "largest |G| at the delta-collisions", "R"),
            ("audit_time", "wall time of the audit", "s"))  # fmt: skip
    columns = list(zip(*rows, strict=True))
    out = xr.Dataset(
        {name: ("omega_max", np.array(col), {"long_name": long, "units": units})
         for (name, long, units), col in zip(meta, columns, strict=True)},  # fmt: skip
        coords={"omega_max": ("omega_max", args.omega_max,
                              {"long_name": "largest mode frequency", "units": "c_t / R"})},
        attrs={"v": args.v, "dt": args.dt, "initial_excitation": 1e-7, "tolerance": 1e-11},
    )  # fmt: skip
    write_dataset(out, OUT, config=vars(args), seed=1)


if __name__ == "__main__":
    main()
