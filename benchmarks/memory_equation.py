"""Benchmark the memory-equation solver: collisions/s per core against the bias of ⟨ε⟩.

Usage (from the repository root)::

    python benchmarks/memory_equation.py [--config config/config.yaml] [--out benchmarks/out]

Reads ``pbeta.benchmark`` from the config, writes ``<out>/memory_equation.nc``
and prints a table. The workflow target ``results/<run>/benchmarks/exact.nc``
runs the same function (rule ``pbeta_bench_exact``).
"""

import argparse
import sys
from pathlib import Path

import numba
import yaml

from restitution.config import check_config
from restitution.io import write_dataset
from restitution.rods.benchmark import benchmark_exact
from restitution.seeds import job_seed_sequence


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--out", default="benchmarks/out")
    args = parser.parse_args(argv)
    config = yaml.safe_load(Path(args.config).read_text())
    check_config(config)
    numba.set_num_threads(1)
    bench = config["pbeta"]["benchmark"]
    seeds = [job_seed_sequence(config["base_seed"], "pbeta_bench_exact", repr(float(b)))
             for b in bench["betas"]]  # fmt: skip
    ds = benchmark_exact(bench["gamma"], bench["betas"], bench["resolutions"],
                         samples=bench["samples"],
                         reference_resolution=bench["reference_resolution"], seeds=seeds,
                         log=lambda m: print(m, file=sys.stderr))  # fmt: skip
    path = write_dataset(ds, Path(args.out) / "memory_equation.nc", config=bench, seed=seeds)
    table = ds[["bias_mean_epsilon", "stderr_bias_mean_epsilon", "samples_per_second"]]
    print(table.to_dataframe().to_string(float_format=lambda x: f"{x:.3g}"))
    print(f"written {path}")


if __name__ == "__main__":
    main()
