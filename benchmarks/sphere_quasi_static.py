"""What the δ-collision models converge to: the quasi-static contact of finite spheres.

Two identical quiet spheres (σ = 1/3) head-on: the contact duration from the
quasi-static contact law of the m = 0 modes of Ω_ωmax
(:mod:`restitution.spheres.quasi_static`), against ω_max and v, with the deficit against
Hertz (C.5) and the wall time; then, for each v, the deficit extrapolated to ω_max → ∞
by fitting c + A ω_max^(−p) to the three largest mode sets, and the Hertz contact
radius a for the comparison of c with a/R. Writes
``benchmarks/out/sphere_quasi_static.nc``.

Usage (from the repository root)::

    python benchmarks/sphere_quasi_static.py [--omega-max 40 60 100 150 200]
        [--v 0.005 0.01 0.02 0.05 0.1 0.2]
"""

import argparse
import pathlib
import time

import numpy as np
import xarray as xr
from scipy.optimize import curve_fit

from restitution.io import write_dataset
from restitution.spheres import hertz, quasi_static

OUT = pathlib.Path(__file__).parent / "out" / "sphere_quasi_static.nc"


def extrapolate(omega, deficit):
    """c, A, p of c + A ω^(−p) through the three largest ω (exact for three points)."""
    w, d = np.asarray(omega[-3:], dtype=float), np.asarray(deficit[-3:], dtype=float)

    def model(x, c, a, p):
        return c + a * x ** (-p)

    start = (d[-1], (d[0] - d[-1]) * w[0], 1.0)
    (c, a, p), _ = curve_fit(model, w, d, p0=start, maxfev=20000)
    return c, a, p


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-max", type=float, nargs="+",
                        default=[40.0, 60.0, 100.0, 150.0, 200.0])  # fmt: skip
    parser.add_argument("--v", type=float, nargs="+", default=[0.005, 0.01, 0.02, 0.05, 0.1, 0.2])
    args = parser.parse_args(argv)
    omega, speeds = np.array(args.omega_max), np.array(args.v)
    tau = np.empty((omega.size, speeds.size))
    wall = np.empty_like(tau)
    for i, w in enumerate(omega):
        for j, v in enumerate(speeds):
            start = time.perf_counter()
            tau[i, j] = quasi_static.contact_duration(float(v), float(w))
            wall[i, j] = time.perf_counter() - start
        deficit = 1 - tau[i] / hertz.contact_duration(speeds)
        print(f"Omega_{w:g}: 1 - tau/tau_Hertz = {np.round(deficit, 4)} "
              f"({wall[i].sum():.0f} s)", flush=True)  # fmt: skip
    deficit = 1 - tau / hertz.contact_duration(speeds)[None, :]
    fits = np.array([extrapolate(omega, deficit[:, j]) for j in range(speeds.size)])
    radius = hertz.contact_radius(hertz.max_overlap(speeds))
    for v, (c, _, p), a in zip(speeds, fits, radius, strict=True):
        print(f"v = {v:g}: deficit -> {c:.4f} (p = {p:.2f}); a/R = {a:.3f}, "
              f"deficit / (a/R) = {c / a:.3f}")  # fmt: skip
    one = {"units": "1"}
    out = xr.Dataset(
        {
            "contact_duration": (("omega_max", "v"), tau, {"long_name": "quasi-static "
                                 "contact duration", "units": "R/c_t"}),
            "deficit": (("omega_max", "v"), deficit, one | {"long_name":
                        "1 - tau / tau_Hertz"}),
            "wall_time": (("omega_max", "v"), wall, {"long_name": "wall time of one "
                          "duration (the first of a mode set builds it)", "units": "s"}),
            "deficit_limit": ("v", fits[:, 0], one | {"long_name": "c of c + A omega^-p "
                              "through the three largest omega_max"}),
            "deficit_exponent": ("v", fits[:, 2], one | {"long_name": "p of that fit"}),
            "hertz_contact_radius": ("v", radius, {"long_name": "Hertz contact radius at "
                                     "the largest overlap", "units": "R"}),
            "hertz_contact_duration": ("v", hertz.contact_duration(speeds),
                                       {"long_name": "(C.5)", "units": "R/c_t"}),
        },
        coords={"omega_max": ("omega_max", omega, {"long_name": "largest mode frequency",
                                                   "units": "c_t / R"}),
                "v": ("v", speeds, {"long_name": "approach speed", "units": "c_t"})},
    )  # fmt: skip
    write_dataset(out, OUT, config=vars(args), seed=0)


if __name__ == "__main__":
    main()
