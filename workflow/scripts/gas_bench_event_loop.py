"""Rule gas_bench_event_loop: tree against the O(N) scan, per N."""

from restitution.gas.benchmark import benchmark_event_loop
from restitution.io import read_dataset, write_dataset
from restitution.rods.fit import pbeta_spec
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
gas = snakemake.config["gas"]  # noqa: F821
pbeta = pbeta_spec(read_dataset(snakemake.input[0]), gas["pbeta_form"])  # noqa: F821
ds = benchmark_event_loop(gas["benchmark_sizes"], pbeta=pbeta, gamma=gas["gamma"], log=log.info)
write_dataset(ds, snakemake.output[0], config=gas, seed=0, workflow_rule="gas_bench_event_loop")  # noqa: F821
