"""What the δ-collision models converge to: the quasi-static contact of finite spheres.

Two identical quiet spheres (σ = 1/3) head-on: the contact duration from the
quasi-static contact law of the m = 0 modes of Ω_ωmax
(:mod:`restitution.spheres.quasi_static`), against ω_max and v, with the deficit against
Hertz (C.5) and the wall time; then, for each v, the deficit extrapolated to ω_max → ∞
by fitting c + A ω_max^(−p) to the three largest mode sets (and with p = 1 to the two
largest), and the Hertz contact radius a for the comparison of c with a/R. Writes
``benchmarks/out/sphere_quasi_static.nc``.

Usage (from the repository root)::

    python benchmarks/sphere_quasi_static.py [--omega-max 40 60 100 150 200]
        [--v 0.005 0.01 0.02 0.05 0.1 0.2]
"""

import argparse
import pathlib

from restitution.io import write_dataset
from restitution.spheres import quasi_static

OUT = pathlib.Path(__file__).parent / "out" / "sphere_quasi_static.nc"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-max", type=float, nargs="+",
                        default=[40.0, 60.0, 100.0, 150.0, 200.0])  # fmt: skip
    parser.add_argument("--v", type=float, nargs="+", default=[0.005, 0.01, 0.02, 0.05, 0.1, 0.2])
    args = parser.parse_args(argv)
    out = quasi_static.convergence(args.v, args.omega_max, log=lambda m: print(m, flush=True))
    for v in out.v.values:
        r = out.sel(v=v)
        print(f"v = {v:g}: deficit -> {float(r.deficit_limit):.4f} (p = "
              f"{float(r.deficit_exponent):.2f}; p = 1: {float(r.deficit_limit_p1):.4f}); "
              f"a/R = {float(r.hertz_contact_radius):.3f}, limit / (a/R) = "
              f"{float(r.deficit_limit / r.hertz_contact_radius):.3f}")  # fmt: skip
    write_dataset(out, OUT, config=vars(args), seed=0)


if __name__ == "__main__":
    main()
