"""ε of the full model against the size of the symmetry-breaking noise (thesis ch. 5.2).

Head-on collisions of identical spheres at v = 0.02: the full model (every mode, point
δ-collisions) with initial excitations from 0 to 1e-5 (seed 1), beside the axisymmetric
model (m = 0 modes, ring δ-collisions; noise-free), which is exact while the collision
stays symmetric about the line of centres. Writes ``benchmarks/out/sphere_noise.nc``.

Usage (from the repository root)::

    python benchmarks/sphere_noise.py [--omega-max 20] [--v 0.02]
"""

import argparse
import pathlib

import numba
import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.spheres import collide, symmetric_energy

OUT = pathlib.Path(__file__).parent / "out" / "sphere_noise.nc"
EXCITATIONS = (0.0, 1e-13, 1e-10, 1e-7, 1e-5)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-max", type=float, default=20.0)
    parser.add_argument("--v", type=float, default=0.02)
    args = parser.parse_args(argv)
    numba.set_num_threads(1)
    names = ("restitution_coefficient", "contact_duration", "n_contacts", "wall_time_s",
             "asymmetric_fraction")  # fmt: skip
    cases = [("full", x) for x in EXCITATIONS] + [("axisymmetric", 0.0)]
    values = {name: [] for name in names}
    for model, excitation in cases:
        ds = collide(args.omega_max, args.v, initial_excitation=excitation, seed=1,
                     model=model)  # fmt: skip
        a = dict(ds.attrs)
        energy = symmetric_energy(ds).sum(axis=0)
        a["asymmetric_fraction"] = 1.0 - energy[1] / energy[0]
        for name in names:
            values[name].append(a[name])
        print(f"{model}, excitation {excitation:g}: {a['n_contacts']} delta-collisions, "
              f"eps = {a['restitution_coefficient']:.6f}, "
              f"duration = {a['contact_duration']:.5f}, vibrational energy not symmetric "
              f"about the line of centres: {a['asymmetric_fraction']:.3f}",
              flush=True)  # fmt: skip
    meta = {
        "restitution_coefficient": ("ratio of the normal relative velocities", "1"),
        "contact_duration": ("time between the instants |R| = R1 + R2", "R/c_t"),
        "n_contacts": ("delta-collisions", "1"),
        "wall_time_s": ("wall time of the collision, one core", "s"),
        "asymmetric_fraction": (
            "fraction of the final vibrational energy in modes not "
            "symmetric about the line of centres",
            "1",
        ),
    }
    out = xr.Dataset(
        {
            n: ("case", np.array(values[n]), {"long_name": meta[n][0], "units": meta[n][1]})
            for n in names
        },  # fmt: skip
        coords={
            "model": ("case", [m for m, _ in cases], {"long_name": "model", "units": "1"}),
            "initial_excitation": (
                "case",
                [x for _, x in cases],
                {"long_name": "RMS of each mode's initial coordinate", "units": "R"},
            ),  # fmt: skip
        },
        attrs={"omega_max": args.omega_max, "v": args.v},
    )
    write_dataset(out, OUT, config=vars(args), seed=1)


if __name__ == "__main__":
    main()
