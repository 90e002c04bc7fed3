"""End-to-end tests of the Snakemake workflow on the smoke configuration.

The smoke run itself is the session fixture ``smoke_run`` of ``tests/conftest.py``, shared
with the report, rerun and cluster tests. Each run happens in a temporary working
directory (``--directory``), so the repository's own ``results/`` and ``.snakemake/`` are
never touched.
"""

import csv
import json
import re
import subprocess
import sys
import textwrap

import pytest
import xarray as xr

from restitution.io import blank_axes, read_dataset

from conftest import REPO, SMOKE_CONFIG, output_of, smoke_workdir, snakemake

pytestmark = pytest.mark.workflow

PROVENANCE = ("restitution_version", "git_revision", "config", "seed")


def test_smoke_run_succeeds(smoke_run):
    _, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)


def test_second_dry_run_has_nothing_to_do(smoke_run):
    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    again = snakemake("--cores", "2", "-n", workdir=workdir)
    assert again.returncode == 0, output_of(again)
    assert "Nothing to be done" in again.stdout + again.stderr, output_of(again)


def test_every_result_has_provenance(smoke_run):
    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    files = sorted((workdir / "results").rglob("*.nc"))
    assert files, "the smoke run wrote no netCDF file under results/"
    for path in files:
        ds = read_dataset(path)
        for key in PROVENANCE:
            assert ds.attrs.get(key), f"{path.relative_to(workdir)} lacks attribute {key!r}"
        json.loads(ds.attrs["config"])
        json.loads(ds.attrs["seed"])


def test_fit_has_every_form_and_the_gas_records_its_coverage(smoke_run):
    """fit_<p>-<s>.nc holds each form's parameters and per-beta KS; approximate gas runs
    record how their collisions fall against it (fractions that add up to 1)."""
    from restitution.rods.analytic import FORMS

    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    fit = read_dataset(workdir / "results" / "smoke" / "pbeta" / "fit_4-5.nc")
    assert list(fit.form.values) == list(FORMS)
    for form, names in FORMS.items():
        values = fit.value.sel(form=form)
        assert all(bool(values.sel(parameter=n).notnull()) for n in names), form
        assert bool(fit.ks_distance.sel(form=form).notnull().all()), form
    ds = read_dataset(workdir / "results" / "smoke" / "gas" / "approximate_small.nc")
    parts = [ds.attrs[f"pbeta_fraction_{k}"] for k in
             ("below_fit_range", "in_fit_range", "above_fit_range")]  # fmt: skip
    assert sum(parts) == pytest.approx(1.0)
    assert 0 <= ds.attrs["pbeta_fraction_poorly_fit"] <= ds.attrs["pbeta_fraction_in_fit_range"]
    assert ds.attrs["pbeta_form"] == "thesis"


def test_figures_come_as_png_and_pdf(smoke_run):
    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    results = workdir / "results"
    pngs = {p.with_suffix("") for p in results.rglob("*.png")}
    pdfs = {p.with_suffix("") for p in results.rglob("*.pdf")}
    assert pngs == pdfs, f"figures lacking a twin: {sorted(map(str, pngs ^ pdfs))}"


def test_no_figure_has_an_empty_panel(smoke_run):
    """Every panel of every smoke figure shows something (restitution.io.blank_axes: the
    grey levels inside its frame vary), so a figure whose data came out all NaN, or
    outside its limits, fails here rather than in a reader's eyes."""
    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    pngs = sorted((workdir / "results").rglob("figures/*.png"))
    assert len(pngs) >= 20, [p.name for p in pngs]
    blank = {p.name: found for p in pngs if (found := blank_axes(p))}
    assert blank == {}


def test_no_temporary_files_left(smoke_run):
    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    leftovers = sorted(str(p) for p in (workdir / "results").rglob(".*.tmp"))
    assert leftovers == []


@pytest.mark.parametrize(
    ("extra_args", "overlay", "key"),
    [
        (["--config", "base_seed=-1"], None, "base_seed"),
        (["--config", "base_sed=1"], None, "base_sed"),
        ([], "pbeta:\n  samples_per_bet: 10\n", "samples_per_bet"),
        ([], "pbeta:\n  bins: 1\n", "bins"),
    ],
    ids=["negative-seed", "misspelled-top-level-key", "misspelled-nested-key", "too-few-bins"],
)
def test_bad_config_stops_before_any_job(tmp_path, extra_args, overlay, key):
    smoke_workdir(tmp_path)
    configfiles = []
    if overlay is not None:
        (tmp_path / "overlay.yaml").write_text(overlay)
        configfiles = ["--configfile", str(tmp_path / "overlay.yaml")]
    completed = snakemake(*configfiles, *extra_args, "--cores", "1", workdir=tmp_path)
    assert completed.returncode != 0, output_of(completed)
    assert key in completed.stdout + completed.stderr, output_of(completed)
    assert not (tmp_path / "results").exists(), "a job ran despite the bad config"


def test_common_helpers(tmp_path):
    """register_targets/all_targets and the gamma tags, in a throwaway Snakefile."""
    snakefile = tmp_path / "Snakefile"
    snakefile.write_text(
        textwrap.dedent(
            f"""
            configfile: {str(SMOKE_CONFIG)!r}
            config["run_name"] = "probe"

            include: {str(REPO / "workflow" / "rules" / "common.smk")!r}

            assert RUN == "probe" and RESULTS == "results/probe"
            assert gamma_tag("4/5") == "4-5"
            assert gamma_tag("8/10") == "4-5"
            assert gamma_tag("1") == "1-1"
            assert gamma_from_tag("4-5") == "4/5"
            assert gamma_from_tag("4", "5") == "4/5"
            assert gamma_from_tag("8-10") == "4/5"
            assert gamma_from_tag("1-1") == "1/1"
            for bad in ["0.8", "4/0", "a/b", "", "5/4"]:
                try:
                    gamma_tag(bad)
                except ValueError:
                    pass
                else:
                    raise AssertionError(f"gamma_tag accepted {{bad!r}}")

            register_targets(f"{{RESULTS}}/a.txt")
            register_targets([f"{{RESULTS}}/g_{{gamma_tag('8/10')}}.txt", [f"{{RESULTS}}/a.txt"]])
            register_targets(lambda wildcards: [f"{{RESULTS}}/late.txt"])
            assert all_targets() == [
                "results/probe/a.txt", "results/probe/g_4-5.txt", "results/probe/late.txt"
            ], all_targets()

            rule all:
                input: all_targets

            rule gamma_file:
                output: f"{{RESULTS}}/g_{{{{p}}}}-{{{{s}}}}.txt"
                params: gamma=lambda wildcards: gamma_from_tag(wildcards.p, wildcards.s)
                shell: "echo {{params.gamma}} > {{output}}"

            rule plain_file:
                output: f"{{RESULTS}}/{{{{name}}}}.txt"
                wildcard_constraints: name="[a-z]+"
                shell: "touch {{output}}"
            """
        )
    )
    completed = snakemake("--cores", "1", snakefile=snakefile, workdir=tmp_path)
    assert completed.returncode == 0, output_of(completed)
    results = tmp_path / "results" / "probe"
    assert sorted(p.name for p in results.iterdir()) == ["a.txt", "g_4-5.txt", "late.txt"]
    assert (results / "g_4-5.txt").read_text().strip() == "4/5"


def test_lint_finds_nothing_but_the_environment_suggestion():
    """``snakemake --lint`` reports only its per-rule conda/container suggestion (the
    environment is environment.txt, by design)."""
    completed = snakemake("--lint", workdir=REPO)
    text = completed.stdout + completed.stderr
    lints = {line.strip() for line in text.splitlines() if line.strip().startswith("* ")}
    assert lints, output_of(completed)  # the linter ran and printed its usual suggestion
    assert lints == {"* Specify a conda environment or container for each rule.:"}, text


def test_default_profile_is_applied_without_a_flag(tmp_path):
    """Started from the repository root with no -s and no profile flag, Snakemake finds
    workflow/Snakefile and applies workflow/profiles/default next to it."""
    workdir = smoke_workdir(tmp_path)
    argv = [sys.executable, "-m", "snakemake", "-n", "--quiet", "rules", "-d", str(workdir)]
    completed = subprocess.run(argv, cwd=REPO, capture_output=True, text=True, timeout=600,
                               check=False)  # fmt: skip
    assert completed.returncode == 0, output_of(completed)
    assert "workflow/profiles/default" in completed.stdout + completed.stderr, output_of(completed)


def test_scorecard_is_produced_and_follows_its_inputs(smoke_run):
    """results/smoke/scorecard.csv has a row per claim with every cell filled. Changing
    one input value (the largest ε of the γ = 1 Monte-Carlo, exactly 1 by eq. 2.38) and
    rerunning only the scorecard flips the verdict of the row that reads it, and of no
    other; restoring the value flips it back."""
    from restitution.scorecard import COLUMNS

    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    results = workdir / "results" / "smoke"

    def verdicts():
        with open(results / "scorecard.csv", newline="", encoding="utf-8") as handle:
            rows = list(csv.DictReader(handle))
        assert rows and tuple(rows[0]) == COLUMNS
        empty = [(row["key"], column) for row in rows for column, value in row.items()
                 if not (value or "").strip()]  # fmt: skip
        assert empty == []
        return {row["key"]: row["verdict"] for row in rows}

    before = verdicts()
    assert before["pbeta_gamma_one"] == "agree"
    assert "Not in this run:" in (results / "scorecard.md").read_text(encoding="utf-8")

    def rerun_scorecard():
        rerun = snakemake("--cores", "1", "--forcerun", "scorecard",
                          "results/smoke/scorecard.csv", workdir=workdir)  # fmt: skip
        assert rerun.returncode == 0, output_of(rerun)

    source = results / "pbeta" / "mc_1-1.nc"
    original = xr.load_dataset(source)
    changed = original.copy(deep=True)
    changed["max_epsilon"][0] = 1.01
    try:
        changed.to_netcdf(source)
        rerun_scorecard()
        assert verdicts() == {**before, "pbeta_gamma_one": "disagree"}
    finally:
        original.to_netcdf(source)
    rerun_scorecard()
    assert verdicts() == before


def test_every_rule_requests_measured_resources_and_keeps_a_benchmark(smoke_run):
    """Every rule asks for the memory and runtime measured for it (workflow/resources.yaml,
    written by tools/measure_resources.py, with its headroom over the measurement), and
    every rule wrote its benchmark file in the smoke run into a directory of its own name,
    the layout the tool reads."""
    import yaml

    workdir, completed = smoke_run
    assert completed.returncode == 0, output_of(completed)
    measured = yaml.safe_load((REPO / "workflow" / "resources.yaml").read_text())
    declared = {}
    for path in (REPO / "workflow" / "rules").glob("*.smk"):
        blocks = re.split(r"^(?=(?:rule|checkpoint) \w+:)", path.read_text(), flags=re.M)
        for block in blocks:
            if m := re.match(r"(?:rule|checkpoint) (\w+):", block):
                declared[m.group(1)] = block
    for name, block in declared.items():
        assert f'**measured_resources("{name}")' in block, name
        assert name in measured, name
    for name, entry in measured.items():
        assert entry["mem_mb"] >= 1.5 * entry["measured"]["max_rss_mb"], name
        assert entry["runtime"] * 60 >= 3 * entry["measured"]["max_s"], name
    jobs = workdir / "results" / "smoke" / "benchmarks" / "jobs"
    written = {p.name for p in jobs.iterdir() if any(p.glob("*.tsv"))}
    assert set(declared) <= written, sorted(set(declared) - written)
