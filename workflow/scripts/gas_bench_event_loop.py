"""Rule gas_bench_event_loop: tree against the O(N) scan, per N."""

from restitution.gas.benchmark import benchmark_event_loop
from restitution.io import read_dataset, write_dataset
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
a, b = (float(x) for x in read_dataset(snakemake.input[0]).value.sel(form="thesis").values)  # noqa: F821
gas = snakemake.config["gas"]  # noqa: F821
ds = benchmark_event_loop(gas["benchmark_sizes"], pbeta={"form": "thesis", "a": a, "b": b},
                          gamma=gas["gamma"], log=log.info)  # fmt: skip
write_dataset(ds, snakemake.output[0], config=gas, seed=0, workflow_rule="gas_bench_event_loop")  # noqa: F821
