"""What every ``workflow/scripts/*.py`` needs: threads, a log, and the config.

Kept in the package (Snakemake copies scripts, not modules) so that scripts
stay thin: read inputs and config, call the package, write outputs.
"""

from __future__ import annotations

import logging
import sys

__all__ = ["gas_run_by_role", "setup_script"]


def setup_script(snakemake) -> logging.Logger:
    """Set numba's threads from the rule's ``threads`` and log to the rule's log file.

    Snakemake does not set NUMBA_NUM_THREADS, so without this numba would use
    every core regardless of the scheduler's allocation.
    """
    import numba

    numba.set_num_threads(max(1, min(int(snakemake.threads), numba.config.NUMBA_NUM_THREADS)))
    # Handlers go on the package's root logger, so that progress lines of the
    # package's own modules (e.g. restitution.gas.simulation) reach the log file too.
    root = logging.getLogger("restitution")
    root.setLevel(logging.INFO)
    root.handlers.clear()
    formatter = logging.Formatter("%(asctime)s %(name)s: %(message)s")
    handlers = [logging.StreamHandler(sys.stderr)]
    if len(snakemake.log):
        handlers.append(logging.FileHandler(snakemake.log[0], mode="w"))
    for handler in handlers:
        handler.setFormatter(formatter)
        root.addHandler(handler)
    logger = logging.getLogger(f"restitution.{snakemake.rule}")
    return logger


#: (rule, damped, largest) of each role a gas run plays in the ch. 3 figures.
_GAS_ROLES = {
    "exact": ("exact", False, True),
    "exact_small": ("exact", False, False),
    "constant": ("constant", False, True),
    "approximate": ("approximate", False, True),
    "damped": ("approximate", True, True),
}


def gas_run_by_role(gas, role):
    """The configured gas run (its name under ``gas.runs``) that plays ``role``, or None.

    exact, exact_small: the exact-rule runs at ``gas.n_modes`` with most / fewest rods;
    constant, approximate: likewise for those rules (undamped, most rods); damped: the
    damped approximate run with most rods. The ch. 3 figures and the scorecard ask for
    roles, so each waits only for its runs.

    Parameters
    ----------
    gas : mapping
        The ``gas`` section of the workflow configuration.
    role : {"exact", "exact_small", "constant", "approximate", "damped"}
    """
    rule, damped, largest = _GAS_ROLES[role]
    mine = [(run["n_particles"], name) for name, run in gas["runs"].items()
            if run["rule"] == rule and run.get("n_modes", gas["n_modes"]) == gas["n_modes"]
            and (run.get("damping_time") is not None) == damped]  # fmt: skip
    if not mine:
        return None
    return sorted(mine)[-1 if largest else 0][1]
