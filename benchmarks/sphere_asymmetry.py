"""How much of the full model's vibrational energy a symmetric contact could not excite,
against ω_max (thesis ch. 5.3.2).

Head-on collisions of identical spheres at v = 0.02 (seed 1, excitation 1e-7) with the
full model at growing mode sets; after each, :func:`restitution.spheres.symmetric_energy`
splits the vibrational energy into the modes symmetric about the line of centres and
the rest; ε beside the axisymmetric model's at the same set. Writes
``benchmarks/out/sphere_asymmetry.nc``.

Usage (from the repository root)::

    python benchmarks/sphere_asymmetry.py [--omega-max 15 20 25]
"""

import argparse
import pathlib

import numba
import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.spheres import collide, symmetric_energy

OUT = pathlib.Path(__file__).parent / "out" / "sphere_asymmetry.nc"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-max", type=float, nargs="+", default=[15.0, 20.0, 25.0])
    parser.add_argument("--v", type=float, default=0.02)
    args = parser.parse_args(argv)
    numba.set_num_threads(1)
    rows = []
    for omega_max in args.omega_max:
        full = collide(omega_max, args.v, initial_excitation=1e-7, seed=1)
        energy = symmetric_energy(full).sum(axis=0)
        axis = collide(omega_max, args.v, initial_excitation=0.0, model="axisymmetric",
                       record=False)  # fmt: skip
        rows.append((1.0 - energy[1] / energy[0], energy[0],
                     full.attrs["restitution_coefficient"],
                     axis.attrs["restitution_coefficient"]))  # fmt: skip
        print(f"Omega_{omega_max:g}: asymmetric fraction {rows[-1][0]:.3f}, vibrational "
              f"energy {energy[0]:.3e}, eps full {rows[-1][2]:.5f}, axisymmetric "
              f"{rows[-1][3]:.5f}", flush=True)  # fmt: skip
    meta = (("asymmetric_fraction", "fraction of the final vibrational energy in modes "
             "not symmetric about the line of centres", "1"),
            ("vibrational_energy", "final vibrational energy of both spheres", "M c_t^2"),
            ("full_restitution", "epsilon of the full model", "1"),
            ("axisymmetric_restitution", "epsilon of the axisymmetric model", "1"))  # fmt: skip
    out = xr.Dataset(
        {name: ("omega_max", np.array(col), {"long_name": long, "units": units})
         for (name, long, units), col in zip(meta, zip(*rows, strict=True), strict=True)},
        coords={"omega_max": ("omega_max", args.omega_max,
                              {"long_name": "largest mode frequency", "units": "c_t / R"})},
        attrs={"v": args.v, "initial_excitation": 1e-7},
    )  # fmt: skip
    write_dataset(out, OUT, config=vars(args), seed=1)


if __name__ == "__main__":
    main()
