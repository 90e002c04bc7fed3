"""Rule scorecard: the thesis' claims against this run's result files (CSV, Markdown, HTML)."""

from pathlib import Path

from restitution.scorecard import scorecard, write_csv, write_html, write_markdown
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
# The outputs sit in results/<run>/, the directory every claim's source is relative to.
table = scorecard(Path(snakemake.output.csv).parent, snakemake.config)  # noqa: F821
for row in table.itertuples(index=False):
    log.info("%s: thesis %.6g, ours %.6g +- %.2g (tolerance %.3g): %s", row.key, row.thesis,
             row.ours, row.uncertainty, row.tolerance, row.verdict)  # fmt: skip
for key, reason in table.attrs["not_measured"].items():
    log.info("%s: not measurable in this run (%s)", key, reason)
log.info("not in this run: %s", ", ".join(table.attrs["not_in_run"]) or "none")
write_csv(table, snakemake.output.csv)  # noqa: F821
write_markdown(table, snakemake.output.markdown)  # noqa: F821
write_html(table, snakemake.output.html)  # noqa: F821
