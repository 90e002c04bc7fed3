"""Convergence to Hertz with the number of modes (thesis ch. 5.3.2, Table 5.1, Fig. 5.7).

Head-on collisions of identical quiet spheres (σ = 1/3, no initial excitation) in the
axisymmetric model, which keeps the m = 0 modes only (exact as long as the collision
stays symmetric about the line of centres), for growing ω_max: the contact duration
against Hertz' (C.5), the largest overlap against Hertz' (from (C.4) and μv²/2), ε,
the δ-collisions and the wall time. Writes
``benchmarks/out/sphere_convergence_v<v>.nc``; mode sets already in that file and not
run again are kept, so the large ω_max can be added one run at a time.

Usage (from the repository root)::

    python benchmarks/sphere_convergence.py [--omega-max 15 20 30 40 60] [--v 0.02]
"""

import argparse
import pathlib

import numba
import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.spheres import collide, hertz, timeline

OUT = pathlib.Path(__file__).parent / "out"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-max", type=float, nargs="+",
                        default=[15.0, 20.0, 25.0, 30.0, 40.0, 50.0, 60.0])  # fmt: skip
    parser.add_argument("--v", type=float, default=0.02)
    args = parser.parse_args(argv)
    numba.set_num_threads(1)
    names = ("n_modes", "n_contacts", "contact_duration", "restitution_coefficient",
             "peak_overlap", "wall_time")  # fmt: skip
    rows = []
    for omega_max in args.omega_max:
        ds = collide(omega_max, args.v, initial_excitation=0.0, model="axisymmetric")
        a = ds.attrs
        series = timeline(ds)
        rows.append((a["n_modes"][0], a["n_contacts"], a["contact_duration"],
                     a["restitution_coefficient"], float(series.overlap.max()),
                     a["wall_time_s"]))  # fmt: skip
        print(f"Omega_{omega_max:g}: {rows[-1][0]} m = 0 modes, {a['n_contacts']} "
              f"delta-collisions, duration {a['contact_duration']:.4f}, "
              f"eps {a['restitution_coefficient']:.6f}, {a['wall_time_s']:.1f} s",
              flush=True)  # fmt: skip
    meta = {
        "n_modes": ("m = 0 modes per sphere", "1"),
        "n_contacts": ("delta-collisions", "1"),
        "contact_duration": ("time between the instants |R| = R1 + R2", "R/c_t"),
        "restitution_coefficient": ("ratio of the normal relative velocities", "1"),
        "peak_overlap": ("largest overlap 2R - |R|", "R"),
        "wall_time": ("wall time, one core", "s"),
    }
    out = xr.Dataset(
        {name: ("omega_max", np.array(col), {"long_name": meta[name][0], "units": meta[name][1]})
         for name, col in zip(names, zip(*rows, strict=True), strict=True)},  # fmt: skip
        coords={"omega_max": ("omega_max", args.omega_max,
                              {"long_name": "largest mode frequency", "units": "c_t / R"})},
        attrs={"v": args.v, "hertz_contact_duration": float(hertz.contact_duration(args.v)),
               "hertz_peak_overlap": float(hertz.max_overlap(args.v))},
    )  # fmt: skip
    path = OUT / f"sphere_convergence_v{args.v:g}.nc"
    if path.exists():
        with xr.open_dataset(path) as old:
            kept = old.drop_sel(omega_max=[w for w in args.omega_max if w in old.omega_max])
            out = xr.concat([kept.load(), out], dim="omega_max", data_vars="all")
        out = out.sortby("omega_max")
    write_dataset(out, path, config=vars(args), seed=0)


if __name__ == "__main__":
    main()
