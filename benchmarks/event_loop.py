"""Benchmark the gas' event loop: tournament tree against the thesis' O(N) scan.

Usage (from the repository root)::

    python benchmarks/event_loop.py [--sizes 100 1000 10000 100000] [--out benchmarks/out]

Also times, side by side in one process, the throughput a user gets from
``restitution.gas.simulate`` (N = 10^4, equilibrium start, t = 2000) against the event
loop alone; writes <out>/simulate_throughput.nc.

Uses the approximate rule with a, b from results/thesis/pbeta/fit_4-5.nc if it
exists (else restitution.gas.benchmark.DEFAULT_PBETA); writes <out>/event_loop.nc.
"""

import argparse
import sys
from pathlib import Path

from restitution.gas.benchmark import benchmark_event_loop, benchmark_simulate, fitted_pbeta
from restitution.io import write_dataset


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[100, 1000, 10000, 100000])
    parser.add_argument("--out", default="benchmarks/out")
    parser.add_argument("--fit", default="results/thesis/pbeta/fit_4-5.nc")
    args = parser.parse_args(argv)
    pbeta = fitted_pbeta(args.fit)
    ds = benchmark_event_loop(args.sizes, pbeta=pbeta, log=lambda m: print(m, file=sys.stderr))
    path = write_dataset(ds, Path(args.out) / "event_loop.nc", config=vars(args), seed=0)
    print(ds.collisions_per_second.to_pandas().to_string(float_format=lambda x: f"{x:.3g}"))
    print(f"written {path}")
    ds = benchmark_simulate(pbeta=pbeta, log=lambda m: print(m, file=sys.stderr))
    path = write_dataset(ds, Path(args.out) / "simulate_throughput.nc", config=vars(args), seed=0)
    table = ds[["collisions_per_second", "ratio_to_benchmark"]].to_dataframe()
    print(table.to_string(float_format=lambda x: f"{x:.3g}"))
    print(f"written {path}")


if __name__ == "__main__":
    main()
