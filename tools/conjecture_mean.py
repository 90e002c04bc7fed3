"""The mean of epsilon of finite-mode rods against eq. (2.18) at high statistics.

A check of the conjecture table of docs/rod-modes.md: γ = 4/5, β = 10, N_mod = 256 and
1024, with many more collisions than the workflow's default and seeds of their own,
against 4·10⁵ samples of eq. (2.18) at 3200 points per unit τ. Prints each batch's mean
difference with its standard error, and the pooled one. About 15 minutes on one core.

Usage (from the repository root)::

    python tools/conjecture_mean.py
"""

import time

import numpy as np

from restitution.rods import collide_modes, sample_exact

GAMMA, BETA = "4/5", 10.0
BATCHES = [(256, 20000, (901, 902, 903, 904)), (1024, 4000, (905, 906))]


def main():
    t0 = time.perf_counter()
    ref = np.concatenate([sample_exact(GAMMA, BETA, 200000, seed=s, resolution=3200)
                          for s in (501, 502)])  # fmt: skip
    print(f"eq. (2.18): <eps> = {ref.mean():.5f} +- {ref.std() / np.sqrt(ref.size):.5f} "
          f"({time.perf_counter() - t0:.0f} s)")  # fmt: skip
    for n_modes, n, seeds in BATCHES:
        eps = []
        for seed in seeds:
            e = collide_modes(GAMMA, n_modes, BETA, n, seed=seed)
            eps.append(e)
            err = np.sqrt(e.var() / n + ref.var() / ref.size)
            print(f"N_mod = {n_modes}, seed {seed}: <eps> - <eps>_2.18 = "
                  f"{e.mean() - ref.mean():+.5f} +- {err:.5f}")  # fmt: skip
        e = np.concatenate(eps)
        err = np.sqrt(e.var() / e.size + ref.var() / ref.size)
        print(f"N_mod = {n_modes}, pooled ({e.size}): {e.mean() - ref.mean():+.5f} +- {err:.5f}")


if __name__ == "__main__":
    main()
