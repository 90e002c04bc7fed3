"""The first-order model's ε against the approach speed (thesis ch. 5.3.2, Fig. 5.14).

Two identical quiet spheres (σ = 1/3) head-on: the Hertz pulse drives the modes
symmetric about the line of centres (:mod:`restitution.spheres.first_order`), at two
mode sets to show that the mode sum has converged; the energy each degree n keeps at
v = 0.02 and v = 0.1; the wall time of one evaluation. Writes
``benchmarks/out/sphere_first_order.nc``.

Usage (from the repository root)::

    python benchmarks/sphere_first_order.py [--omega-max 40 60]
"""

import argparse
import pathlib
import time

import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.spheres import first_order

OUT = pathlib.Path(__file__).parent / "out" / "sphere_first_order.nc"
SPEEDS = np.round(np.geomspace(0.005, 0.2, 25), 6)
DEGREES = 12


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-max", type=float, nargs=2, default=[40.0, 60.0])
    args = parser.parse_args(argv)
    first_order.restitution_coefficient(0.02, args.omega_max[0])  # build the mode sets
    loss = np.empty((2, SPEEDS.size))
    cost = np.empty(2)
    for i, omega_max in enumerate(args.omega_max):
        start = time.perf_counter()
        for j, v in enumerate(SPEEDS):
            loss[i, j] = 1 - first_order.restitution_coefficient(float(v), omega_max) ** 2
        cost[i] = (time.perf_counter() - start) / SPEEDS.size
        print(f"Omega_{omega_max:g}: {cost[i]:.2f} s per speed", flush=True)
    by_degree = np.zeros((2, DEGREES))
    for k, v in enumerate((0.02, 0.1)):
        eps, (_, n, energy) = first_order.restitution_coefficient(v, args.omega_max[-1],
                                                                  by_mode=True)  # fmt: skip
        total = energy.sum()
        for degree in range(DEGREES):
            by_degree[k, degree] = energy[n == degree].sum() / total
        print(f"v = {v}: 1 - eps^2 = {1 - eps * eps:.5f}; share of n = 0..5: "
              f"{np.round(by_degree[k, :6], 3)}", flush=True)  # fmt: skip
    for v, a, b in zip(SPEEDS, *loss, strict=True):
        print(
            f"v = {v:.4f}: 1 - eps^2 = {a:.6f} (Omega_{args.omega_max[0]:g}), "
            f"{b:.6f} (Omega_{args.omega_max[1]:g})"
        )
    one = {"units": "1"}
    out = xr.Dataset(
        {
            "loss": (("omega_max", "v"), loss, one | {"long_name": "1 - epsilon^2"}),
            "cost": ("omega_max", cost, {"long_name": "wall time of one evaluation",
                                         "units": "s"}),
            "degree_share": (("v_detail", "n"), by_degree, one | {"long_name":
                             "share of the vibrational energy kept by the degree n"}),
        },
        coords={
            "omega_max": ("omega_max", args.omega_max, {"long_name": "largest mode "
                          "frequency", "units": "c_t / R"}),
            "v": ("v", SPEEDS, {"long_name": "approach speed", "units": "c_t"}),
            "v_detail": ("v_detail", [0.02, 0.1], {"long_name": "approach speed",
                         "units": "c_t"}),
            "n": ("n", np.arange(DEGREES), one | {"long_name": "degree n"}),
        },
        attrs={"sigma": 1 / 3},
    )  # fmt: skip
    write_dataset(out, OUT, config=vars(args), seed=0)


if __name__ == "__main__":
    main()
