"""Every overlay under config/ is a valid configuration on top of config/config.yaml.

Snakemake merges ``--configfile`` overlays into the default config key by key; the merged
config must pass the same checks the Snakefile runs before any job (the JSON schema, then
``restitution.config.check_config``), so that a documented overlay never stops a run.
"""

import copy
from pathlib import Path

import pytest
import yaml
from snakemake.utils import validate

from restitution.config import check_config

CONFIG = Path(__file__).resolve().parents[1] / "config"
SCHEMA = CONFIG.parent / "workflow" / "schemas" / "config.schema.yaml"
OVERLAYS = sorted(p for p in CONFIG.glob("*.yaml") if p.name != "config.yaml")


def merged(base, overlay):
    """``overlay`` merged into ``base`` the way Snakemake merges config files."""
    out = copy.deepcopy(base)
    for key, value in overlay.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = merged(out[key], value)
        else:
            out[key] = copy.deepcopy(value)
    return out


def test_there_are_overlays():
    assert len(OVERLAYS) >= 3, OVERLAYS


@pytest.mark.parametrize("overlay", OVERLAYS, ids=lambda p: p.name)
def test_overlay_passes_the_checks_of_the_snakefile(overlay):
    base = yaml.safe_load((CONFIG / "config.yaml").read_text())
    config = merged(base, yaml.safe_load(overlay.read_text()))
    assert config["run_name"] != base["run_name"], "an overlay writes to its own results/<run>"
    validate(config, str(SCHEMA))
    check_config(config)


def test_a_bad_overlay_is_refused():
    """The check above can fail: an overlay comparing a system that does not exist."""
    base = yaml.safe_load((CONFIG / "config.yaml").read_text())
    config = merged(base, {"run_name": "x", "sound_peaks": {"compare": ["no_such_system"]}})
    validate(config, str(SCHEMA))
    with pytest.raises(ValueError, match="sound_peaks.compare"):
        check_config(config)
