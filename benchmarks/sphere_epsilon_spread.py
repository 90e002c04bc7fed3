"""How well one collision determines ε: rounding-level perturbations against new seeds.

Head-on collisions of identical spheres at v = 0.02 (thesis ch. 5.3.2). One set of runs
multiplies the initial excitation of seed 1 by (1 + k·1e-12), k = 0 … count − 1, a
change at the rounding level; the other draws new excitations (seeds 10, 11, …). If the
two spreads of ε agree, the sequence of δ-collisions is chaotic and a single ε says no
more than that spread. Writes ``benchmarks/out/sphere_epsilon_spread.nc``.

Usage (from the repository root)::

    python benchmarks/sphere_epsilon_spread.py [--omega-max 20] [--count 6]
"""

import argparse
import pathlib

import numba
import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.spheres import collide

OUT = pathlib.Path(__file__).parent / "out" / "sphere_epsilon_spread.nc"
EXCITATION = 1e-7


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-max", type=float, default=20.0)
    parser.add_argument("--v", type=float, default=0.02)
    parser.add_argument("--count", type=int, default=6)
    args = parser.parse_args(argv)
    numba.set_num_threads(1)
    runs = {
        "perturbed": [(EXCITATION * (1 + k * 1e-12), 1) for k in range(args.count)],
        "seeds": [(EXCITATION, 10 + k) for k in range(args.count)],
    }
    names = ("restitution_coefficient", "contact_duration", "n_contacts", "wall_time_s")
    values = {name: np.empty((2, args.count)) for name in names}
    for i, (kind, cases) in enumerate(runs.items()):
        for k, (excitation, seed) in enumerate(cases):
            a = collide(args.omega_max, args.v, initial_excitation=excitation, seed=seed,
                        record=False).attrs  # fmt: skip
            for name in names:
                values[name][i, k] = a[name]
            print(f"{kind} {k}: {a['n_contacts']} delta-collisions, "
                  f"eps = {a['restitution_coefficient']:.6f}, "
                  f"duration = {a['contact_duration']:.5f}", flush=True)  # fmt: skip
    meta = {
        "restitution_coefficient": ("ratio of the normal relative velocities", "1"),
        "contact_duration": ("time between the instants |R| = R1 + R2", "R/c_t"),
        "n_contacts": ("delta-collisions", "1"),
        "wall_time_s": ("wall time of the collision, one core", "s"),
    }
    ds = xr.Dataset(
        {
            n: (("ensemble", "run"), values[n], {"long_name": meta[n][0], "units": meta[n][1]})
            for n in names
        },  # fmt: skip
        coords={
            "ensemble": (
                "ensemble",
                list(runs),
                {
                    "long_name": "excitation x (1 + k 1e-12) of seed 1, or seeds 10, 11, ...",
                    "units": "1",
                },
            ),  # fmt: skip
            "run": ("run", np.arange(args.count), {"long_name": "k", "units": "1"}),
        },
        attrs={"omega_max": args.omega_max, "v": args.v, "initial_excitation": EXCITATION},
    )
    write_dataset(ds, OUT, config=vars(args), seed=[1, *range(10, 10 + args.count)])
    for kind in runs:
        eps = ds.restitution_coefficient.sel(ensemble=kind)
        print(f"{kind}: eps = {float(eps.mean()):.5f} +- {float(eps.std(ddof=1)):.5f}")


if __name__ == "__main__":
    main()
