"""Benchmark the memory-equation solver: collisions/s per core against the bias of ⟨ε⟩.

Usage (from the repository root)::

    python benchmarks/memory_equation.py [--config config/config.yaml] [--out benchmarks/out]

Reads ``pbeta.benchmark`` from the config, writes ``<out>/memory_equation.nc``
(bias of ⟨ε⟩ against cost) and ``<out>/memory_equation_small_beta.nc`` (the grid
atom at small β against cost) and prints both tables. The workflow targets
``results/<run>/benchmarks/exact.nc`` and ``exact_small_beta.nc`` run the same
functions (rules ``pbeta_bench_exact``, ``pbeta_bench_small_beta``).
"""

import argparse
import sys
from pathlib import Path

import numba
import yaml

from restitution.config import check_config
from restitution.io import write_dataset
from restitution.rods.benchmark import benchmark_exact, benchmark_small_beta
from restitution.seeds import seed_sequences_per_beta


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default="config/config.yaml")
    parser.add_argument("--out", default="benchmarks/out")
    args = parser.parse_args(argv)
    config = yaml.safe_load(Path(args.config).read_text())
    check_config(config)
    numba.set_num_threads(1)
    bench = config["pbeta"]["benchmark"]
    seeds = seed_sequences_per_beta(config["base_seed"], bench["betas"], "pbeta_bench_exact")
    ds = benchmark_exact(bench["gamma"], bench["betas"], bench["resolutions"],
                         samples=bench["samples"],
                         reference_resolution=bench["reference_resolution"], seeds=seeds,
                         target_bias=bench["target_bias"],
                         log=lambda m: print(m, file=sys.stderr))  # fmt: skip
    path = write_dataset(ds, Path(args.out) / "memory_equation.nc", config=bench, seed=seeds)
    table = ds[["bias_mean_epsilon", "stderr_bias_mean_epsilon", "continuum_bias_mean_epsilon",
                "stderr_continuum_bias_mean_epsilon", "samples_per_second"]]  # fmt: skip
    print(table.to_dataframe().to_string(float_format=lambda x: f"{x:.3g}"))
    per_beta = ds[["bias_coefficient_sqrt", "bias_coefficient_linear", "bias_fit_chi2",
                   "bias_fit_dof", "reference_bias_mean_epsilon", "resolution_at_target",
                   "samples_per_second_at_target"]]  # fmt: skip
    print(per_beta.to_dataframe().to_string(float_format=lambda x: f"{x:.3g}"))
    print(f"written {path}")
    small = bench["small_beta"]
    seeds = seed_sequences_per_beta(config["base_seed"], small["betas"], "pbeta_bench_small_beta")
    ds = benchmark_small_beta(small["gamma"], small["betas"], small["steps_per_beta"],
                              samples=small["samples"], seeds=seeds,
                              log=lambda m: print(m, file=sys.stderr))  # fmt: skip
    path = write_dataset(ds, Path(args.out) / "memory_equation_small_beta.nc", config=small,
                         seed=seeds)  # fmt: skip
    table = ds[["resolution", "atom", "ks_uniform", "samples_per_second",
                "samples_per_second_grid"]]  # fmt: skip
    print(table.to_dataframe().to_string(float_format=lambda x: f"{x:.3g}"))
    print(f"written {path}")


if __name__ == "__main__":
    main()
