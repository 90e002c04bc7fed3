"""ε and the contact duration against the approach speed, three models side by side
(thesis ch. 5.3.2, Figs. 5.13–5.14).

Two identical spheres head-on (σ = 1/3): the full model at Ω₁₅ (the thesis' set for its
velocity runs) over three seeds of the initial excitation 1e-7, the axisymmetric model
at Ω₁₅ and at a larger set (no excitation), and the first-order model (converged in
ω_max), with Hertz' duration. Writes ``benchmarks/out/sphere_speed_sweep.nc``.

Usage (from the repository root)::

    python benchmarks/sphere_speed_sweep.py [--v 0.01 0.02 0.04 0.08 0.1 0.16]
"""

import argparse
import pathlib

import numba
import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.spheres import collide, first_order, hertz

OUT = pathlib.Path(__file__).parent / "out" / "sphere_speed_sweep.nc"
SEEDS = (1, 2, 3)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--v", type=float, nargs="+", default=[0.01, 0.02, 0.04, 0.08, 0.1,
                                                                 0.16])  # fmt: skip
    parser.add_argument("--omega-max", type=float, default=40.0,
                        help="the larger set of the axisymmetric model")  # fmt: skip
    args = parser.parse_args(argv)
    numba.set_num_threads(1)
    speeds = np.asarray(args.v, dtype=float)
    models = ("full_15", "axisymmetric_15", f"axisymmetric_{args.omega_max:g}")
    eps = np.full((len(models), speeds.size, len(SEEDS)), np.nan)
    duration = np.full_like(eps, np.nan)
    wall = np.full_like(eps, np.nan)
    first = np.empty(speeds.size)
    for j, v in enumerate(speeds):
        runs = [(0, 15.0, "full", seed, 1e-7, k) for k, seed in enumerate(SEEDS)]
        runs += [(1, 15.0, "axisymmetric", 0, 0.0, 0),
                 (2, args.omega_max, "axisymmetric", 0, 0.0, 0)]  # fmt: skip
        for i, omega_max, model, seed, excitation, k in runs:
            a = collide(omega_max, float(v), initial_excitation=excitation, seed=seed,
                        model=model, record=False).attrs  # fmt: skip
            eps[i, j, k] = a["restitution_coefficient"]
            duration[i, j, k] = a["contact_duration"]
            wall[i, j, k] = a["wall_time_s"]
        first[j] = first_order.restitution_coefficient(float(v), 60.0)
        print(f"v = {v:g}: full Omega_15 eps = {np.nanmean(eps[0, j]):.5f} "
              f"+- {np.nanstd(eps[0, j], ddof=1):.5f}, axisymmetric Omega_15 "
              f"{eps[1, j, 0]:.5f}, Omega_{args.omega_max:g} {eps[2, j, 0]:.5f}, "
              f"first order {first[j]:.5f}; durations {np.nanmean(duration[0, j]):.4f}, "
              f"{duration[1, j, 0]:.4f}, {duration[2, j, 0]:.4f}, Hertz "
              f"{float(hertz.contact_duration(v)):.4f}", flush=True)  # fmt: skip
    one = {"units": "1"}
    dims = ("model", "v", "seed")
    out = xr.Dataset(
        {
            "restitution_coefficient": (dims, eps, one | {"long_name": "epsilon"}),
            "contact_duration": (dims, duration, {"long_name": "time between the instants "
                                 "|R| = R1 + R2", "units": "R/c_t"}),
            "wall_time": (dims, wall, {"long_name": "wall time, one core", "units": "s"}),
            "first_order_restitution": ("v", first, one | {"long_name":
                                        "epsilon of the first-order model (Omega_60)"}),
            "hertz_contact_duration": ("v", hertz.contact_duration(speeds),
                                       {"long_name": "Hertz (C.5)", "units": "R/c_t"}),
        },
        coords={
            "model": ("model", list(models), one | {"long_name": "model and omega_max"}),
            "v": ("v", speeds, {"long_name": "approach speed", "units": "c_t"}),
            "seed": ("seed", list(SEEDS), one | {"long_name": "seed of the full model's "
                     "excitation (the axisymmetric runs have none: first entry only)"}),
        },
    )  # fmt: skip
    write_dataset(out, OUT, config=vars(args), seed=list(SEEDS))


if __name__ == "__main__":
    main()
