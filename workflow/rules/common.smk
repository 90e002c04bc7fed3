# Helpers shared by every stage. Included first by workflow/Snakefile.

import os
import re
from dataclasses import asdict
from pathlib import Path

import yaml

from restitution import workflow_support
from restitution.rods.ratios import parse_gamma, parse_gamma_tag
from restitution.spheres.sweep import grid as sphere_grid

RUN = config["run_name"]
RESULTS = f"results/{RUN}"


#: Each rule's memory (MB) and runtime (minutes), derived from the benchmark files of a
#: measured run by tools/measure_resources.py (the file records the measurement).
# (workflow/resources.yaml, found from this file, so that a Snakefile elsewhere may
# include it)
_MEASURED_RESOURCES = yaml.safe_load(
    Path(workflow.source_path("../resources.yaml")).read_text()
)


def measured_resources(name):
    """``resources`` (mem_mb, runtime) of the rule ``name`` from workflow/resources.yaml."""
    try:
        entry = _MEASURED_RESOURCES[name]
    except KeyError:
        raise ValueError(
            f"no measured resources for {name!r} in workflow/resources.yaml; run the "
            "workflow once, then python tools/measure_resources.py results/<run>"
        ) from None
    return {"mem_mb": entry["mem_mb"], "runtime": entry["runtime"]}


wildcard_constraints:
    p=r"\d+",
    s=r"\d+",


_REGISTERED_TARGETS = []


def register_targets(targets):
    """Add a stage's final targets to `rule all`.

    Parameters
    ----------
    targets : str, path-like, iterable of those, or callable
        Paths relative to the working directory (usually under RESULTS), or a
        function ``f(wildcards) -> paths`` evaluated when the DAG is built
        (needed for targets that depend on checkpoints).
    """
    if callable(targets) or isinstance(targets, (str, os.PathLike)):
        _REGISTERED_TARGETS.append(targets)
    else:
        try:
            _REGISTERED_TARGETS.append(list(targets))
        except TypeError:
            raise TypeError(
                "register_targets() takes a path, an iterable of paths or a function "
                f"of wildcards (got {type(targets).__name__})"
            ) from None


def _flatten(entry, wildcards):
    if callable(entry):
        entry = entry(wildcards)
    if isinstance(entry, (str, os.PathLike)):
        yield os.fspath(entry)
    else:
        for item in entry:
            yield from _flatten(item, wildcards)


def all_targets(wildcards=None):
    """Return every registered target as a flat list of paths, in registration order."""
    targets = []
    for entry in _REGISTERED_TARGETS:
        for path in _flatten(entry, wildcards):
            if path not in targets:
                targets.append(path)
    return targets


def gamma_tag(gamma):
    """File-name tag "p-s" of a length ratio given as "p/s" or "p" (reduced: "8/10" -> "4-5")."""
    return parse_gamma(gamma).tag


def gamma_from_tag(p, s=None):
    """Inverse of gamma_tag: "4-5" (or p="4", s="5" from wildcards) -> "4/5"."""
    return str(parse_gamma_tag(f"{p}-{s}" if s is not None else p))


def figure_pair(stem):
    """The PNG and PDF of one figure."""
    return [f"{RESULTS}/figures/{stem}.png", f"{RESULTS}/figures/{stem}.pdf"]


def scene_file(scene):
    """The record of one sphere collision of ``spheres.collisions`` (rule spheres_collision)."""
    return f"{RESULTS}/spheres/collision_{scene}.nc"


# --------------------------------------------------------------------------------------
# Ch. 3: the gas runs and the roles they play in the figures (rules in gas.smk)
# --------------------------------------------------------------------------------------

GAS = config["gas"]
GAS_TAG = gamma_tag(GAS["gamma"])
GAS_FIT = f"{RESULTS}/pbeta/fit_{GAS_TAG}.nc"
GAS_SWEEP = [f"nmod_{n}" for n in GAS["n_modes_sweep"]["values"]]
GAS_ENSEMBLE = [
    f"{RESULTS}/gas/ensemble/{rule}_{seed}.nc"
    for rule in GAS["ensemble"]["rules"]
    for seed in range(GAS["ensemble"]["seeds"])
]


def gas_run_spec(name):
    """The settings of a named run or of a point of the N_mod sweep ("nmod_<N_mod>")."""
    if name in GAS["runs"]:
        return {"n_modes": GAS["n_modes"], **GAS["runs"][name], "seed_key": name}
    sweep = GAS["n_modes_sweep"]
    return {"rule": sweep["rule"], "n_particles": sweep["n_particles"], "t_max": sweep["t_max"],
            "initial": "cold", "n_modes": int(name[len("nmod_"):]),
            "seed_key": "nmod"}  # the same seed for every N_mod: only N_mod differs


def gas_ensemble_spec(rule_name, seed):
    ens = GAS["ensemble"]
    # Member k of every rule starts from the same state (seed key), so the rules are
    # compared on identical initial conditions.
    return {"rule": rule_name, "n_particles": ens["n_particles"], "t_max": ens["t_max"],
            "initial": "cold", "n_modes": GAS["n_modes"], "seed_key": f"ensemble_{seed}"}


def gas_inputs(spec):
    return [GAS_FIT] if spec["rule"] == "approximate" else []


def gas_run_by_role(role):
    """The configured run (by name) that plays ``role`` in the ch. 3 figures, or None
    (restitution.workflow_support.gas_run_by_role)."""
    return workflow_support.gas_run_by_role(GAS, role)


# Runs at another N_mod than gas.n_modes, with snapshots: the cluster scenes (Fig. 3.7,
# gas_clusters).
GAS_CLUSTER_RUNS = [name for name, run in GAS["runs"].items()
                    if run.get("n_modes", GAS["n_modes"]) != GAS["n_modes"]
                    and run.get("snapshot_times")]  # fmt: skip
# Fig. 3.4 shows the snapshots of the exact run, or of the approximate run if it has none.
GAS_SNAPSHOT_ROLE = next((role for role in ("exact", "approximate") if gas_run_by_role(role)
                          and GAS["runs"][gas_run_by_role(role)].get("snapshot_times")), None)  # fmt: skip

#: The roles each figure draws.
GAS_FIGURE_ROLES = {
    "fig_3_1": ["exact", "constant", "exact_small"],
    "fig_3_2": ["exact", "exact_small", "constant"],
    "fig_3_3": ["exact"],
    "fig_3_4": [GAS_SNAPSHOT_ROLE],
    "fig_3_5": ["exact"],
    "fig_3_6": ["exact"],
    "fig_3_7": ["exact"],
    "fig_3_8": ["exact", "approximate"],
    "fig_3_9": ["approximate"],
    "fig_3_13": ["damped"],
    "fig_3_14": ["damped"],
    "gas_n_modes": [],
    "gas_ensemble": [],
}
if GAS_CLUSTER_RUNS:
    GAS_FIGURE_ROLES["gas_clusters"] = []
GAS_FIGURES = list(GAS_FIGURE_ROLES)


def gas_figure_inputs(wildcards):
    """{role: run file} of one figure, plus the N_mod sweep, ensemble or cluster runs it draws."""
    figure = wildcards.figure
    inputs = {role: f"{RESULTS}/gas/{gas_run_by_role(role)}.nc"
              for role in GAS_FIGURE_ROLES[figure] if role and gas_run_by_role(role)}  # fmt: skip
    if figure in ("fig_3_7", "gas_clusters"):
        inputs["clusters"] = [f"{RESULTS}/gas/{name}.nc" for name in GAS_CLUSTER_RUNS]
    if figure == "gas_n_modes":
        inputs["sweep"] = [f"{RESULTS}/gas/{name}.nc" for name in GAS_SWEEP]
    if figure == "gas_ensemble":
        inputs["ensemble"] = f"{RESULTS}/gas/ensemble_summary.nc"
    return inputs




# --------------------------------------------------------------------------------------
# Ch. 4: finite-mode rods (rules in rod_modes.smk)
# --------------------------------------------------------------------------------------

ROD_MODES = config["rod_modes"]


def beta_tag(beta):
    """File-name tag of a beta value: "10" for 10.0, "0.5" for 0.5."""
    return f"{float(beta):g}"


def rod_modes_samples(n_modes):
    """Collisions of the conjecture job at this N_mod (config lists are parallel)."""
    conjecture = ROD_MODES["conjecture"]
    return conjecture["samples"][conjecture["n_modes"].index(int(n_modes))]


ROD_MODES_SAMPLES = [
    f"{RESULTS}/rod_modes/samples/{gamma_tag(g)}_beta{beta_tag(b)}_n{n}.nc"
    for g in ROD_MODES["conjecture"]["gammas"]
    for b in ROD_MODES["conjecture"]["betas"]
    for n in ROD_MODES["conjecture"]["n_modes"]
]
ROD_MODES_EXACT = [
    f"{RESULTS}/rod_modes/exact_{gamma_tag(g)}_beta{beta_tag(b)}.nc"
    for g in ROD_MODES["conjecture"]["gammas"]
    for b in ROD_MODES["conjecture"]["betas"]
]


# --------------------------------------------------------------------------------------
# Ch. 5: spheres (rules in spheres.smk)
# --------------------------------------------------------------------------------------

SPHERES = config["spheres"]


# --------------------------------------------------------------------------------------
# Ch. 5.3: the sweeps of sphere collisions (rules in spheres.smk)
# --------------------------------------------------------------------------------------

SPHERE_SWEEPS = {name: sphere_grid(**spec) for name, spec in config["spheres"]["sweeps"].items()}
SPHERE_POINTS = {p.name: p for points in SPHERE_SWEEPS.values() for p in points}


def sphere_point_files(sweep=None):
    """The point files of one sweep (all sweeps: None), in the sweep's order."""
    points = SPHERE_POINTS.values() if sweep is None else SPHERE_SWEEPS[sweep]
    return [f"{RESULTS}/spheres/points/{p.name}.nc" for p in points]


def sphere_point_minutes(point):
    """A generous runtime (minutes) for the scheduler: the cost grows like omega_max^4
    for the full model (modes ~ omega^3, delta-collisions ~ omega) and like omega^3
    axisymmetric; R2/R1 multiplies the larger sphere's modes by its cube."""
    w = max(point.omega_max, 1.0) / 25.0
    full = 2.0 * w**4 * point.radius_ratio**3
    return int(5 + 5 * (full if point.model == "full" else 0.1 * w**3))


def _first_seed(points):
    seed = min(p.seed for p in points)
    return [p for p in points if p.seed == seed]


def _nearest_b(points, b):
    """The first seed's point of the impact sweep with b closest to ``b``."""
    return [min(_first_seed(points), key=lambda p: abs(p.b - b))]


# figure: (its sweep, the points whose time series it draws)
SWEEP_FIGURES = {
    "fig_5_7": ("table_5_1", _first_seed),
    "fig_5_8": ("table_5_1", _first_seed),
    "fig_5_9": ("table_5_1", _first_seed),
    "fig_5_11": ("velocity", _first_seed),
    "fig_5_12": ("velocity", _first_seed),
    "fig_5_13": ("velocity", _first_seed),
    "fig_5_14": ("velocity", _first_seed),
    "fig_5_15": ("impact", lambda points: _nearest_b(points, 1.5)),
    "fig_5_16": ("impact", _first_seed),
    "fig_5_17": ("size_ratio", lambda points: _first_seed(points)[:1]),
    "fig_5_18": ("size_ratio", lambda points: _first_seed(points)[:1]),
    "bench_spheres_models": ("models", lambda points: []),
    "spheres_convergence": ("convergence", lambda points: []),
    "spheres_regime": ("regime", lambda points: []),
    "spheres_size_ratio": ("size_ratio_axisymmetric", lambda points: []),
}


def sweep_figure_points(figure):
    sweep, choose = SWEEP_FIGURES[figure]
    return [f"{RESULTS}/spheres/points/{p.name}.nc" for p in choose(SPHERE_SWEEPS[sweep])]


def sound_peak_realisations(system):
    """The runs of one system of the sound-peak stage (rule sound_peaks_run)."""
    return [f"{RESULTS}/sound_peaks/{system}/r{k}.nc"
            for k in range(config["sound_peaks"]["realisations"])]  # fmt: skip


def config_values(section, *keys):
    """The values a job reads from ``config`` (``section`` dotted, e.g. "pbeta.benchmark";
    no keys: all of it), with the base seed, for its ``params``: Snakemake's params trigger
    then reruns the job when one of them changes, and only then."""
    values = config
    for part in section.split("."):
        values = values[part]
    chosen = {key: values[key] for key in keys} if keys else dict(values)
    return {"base_seed": config["base_seed"], section: chosen}


def sound_peak_settings(wildcards):
    """Every config value one sound-peak run reads, as its params: a change to any of them
    (and to no other) reruns it."""
    peaks = config["sound_peaks"]
    spec = peaks["systems"][wildcards.system]
    sizes = {key: peaks[key] for key in ("n_particles", "t_max", "spacing", "lags", "bin_width")}
    settings = {"system": spec, "base_seed": config["base_seed"]} | sizes
    if spec["rule"] != "constant":
        settings["n_modes"] = spec.get("n_modes", config["gas"]["n_modes"])
    if spec["rule"] == "approximate":
        settings["pbeta_form"] = config["gas"]["pbeta_form"]
    return settings


def sound_peak_fit(wildcards):
    """The p_beta fit an approximate-rule system of the sound-peak stage reads (none for
    the others)."""
    spec = config["sound_peaks"]["systems"][wildcards.system]
    if spec["rule"] != "approximate":
        return []
    return [f"{RESULTS}/pbeta/fit_{gamma_tag(spec['gamma'])}.nc"]
