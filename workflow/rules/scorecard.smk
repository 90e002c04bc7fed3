# The scorecard: every claim of the thesis this run checks, and our findings beyond or
# against it, each with the thesis' value, ours, its uncertainty, the tolerance and the
# verdict computed from the data (restitution.scorecard; docs/scorecard.md). Included
# last: it reads the result files of every other stage.

from restitution.scorecard import fingerprint as scorecard_fingerprint
from restitution.scorecard import sources as scorecard_sources

#: The result files of the claims this configuration checks (claims whose files it does
#: not produce are left out of the table and listed under it as "not in this run").
SCORECARD_INPUTS = [f"{RESULTS}/{path}" for path in scorecard_sources(config)]


rule scorecard:
    """The thesis' claims against this run's numbers: CSV, Markdown and HTML."""
    input:
        SCORECARD_INPUTS,
    output:
        csv=f"{RESULTS}/scorecard.csv",
        markdown=f"{RESULTS}/scorecard.md",
        # The report shows an HTML page as it is (a CSV only as a download).
        html=report(
            f"{RESULTS}/scorecard.html",
            caption="../report/scorecard.rst",
            category="Scorecard",
        ),
    log:
        f"{RESULTS}/logs/scorecard.log",
    benchmark:
        f"{RESULTS}/benchmarks/jobs/scorecard/scorecard.tsv",
    params:
        # The claims' keys, values and tolerances: a change of the registry reruns the rule.
        claims=scorecard_fingerprint(config),
    threads: 1
    resources:
        **measured_resources("scorecard"),
    script:
        "../scripts/scorecard.py"


register_targets([f"{RESULTS}/scorecard.{ext}" for ext in ("csv", "md", "html")])
