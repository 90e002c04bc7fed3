"""Benchmark the in-run accumulation of the density modes rho_k(t) (ch. 3.5.1).

Usage (from the repository root)::

    python benchmarks/density_modes.py [--modes 0 8 64] [--out benchmarks/out]

Equilibrium gas of N = 10 000 rods, approximate rule, t = 2000 sampled every 1;
writes <out>/density_modes.nc.
"""

import argparse
import sys
from pathlib import Path

from restitution.gas.benchmark import benchmark_density_modes, fitted_pbeta
from restitution.io import write_dataset


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--modes", type=int, nargs="+", default=[0, 8, 64])
    parser.add_argument("--out", default="benchmarks/out")
    parser.add_argument("--fit", default="results/thesis/pbeta/fit_4-5.nc")
    args = parser.parse_args(argv)
    pbeta = fitted_pbeta(args.fit)
    ds = benchmark_density_modes(args.modes, pbeta=pbeta, log=lambda m: print(m, file=sys.stderr))
    path = write_dataset(ds, Path(args.out) / "density_modes.nc", config=vars(args), seed=0)
    print(ds.to_dataframe().to_string(float_format=lambda x: f"{x:.3g}"))
    print(f"written {path}")


if __name__ == "__main__":
    main()
