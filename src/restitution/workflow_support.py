"""What every ``workflow/scripts/*.py`` needs: threads, a log, and the config.

Kept in the package (Snakemake copies scripts, not modules) so that scripts
stay thin: read inputs and config, call the package, write outputs.
"""

from __future__ import annotations

import logging
import sys

__all__ = ["setup_script"]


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
