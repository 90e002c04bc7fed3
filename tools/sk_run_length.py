"""S(k) of the vibrating-rod gas in consecutive parts of one run: is it converged in run
length? (thesis ch. 3.5.1)

Runs the equilibrium gas of the structure-factor stage (N = 10⁴, approximate rule with
``restitution.gas.benchmark.DEFAULT_PBETA``, N_mod = 10, t = 10⁵, ρ_k of 64 modes every
time unit) and prints S(k) = ⟨|ρ_k|²⟩/N over k = 0.02–0.04 and over all 64 modes, for the
whole run and for its halves, quarters and eighths. The run starts at equipartition with
uniform positions (S = 1), so the first part also shows the relaxation. About 5 min on
one core.

Usage (from the repository root)::

    python tools/sk_run_length.py [--seed 51]
"""

import argparse

import numpy as np

from restitution.gas import simulate
from restitution.gas.benchmark import DEFAULT_PBETA


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=51)
    parser.add_argument("--n-particles", type=int, default=10_000)
    parser.add_argument("--t-max", type=float, default=1e5)
    args = parser.parse_args(argv)
    n = args.n_particles
    ds = simulate(n, rule="approximate", pbeta=DEFAULT_PBETA, t_max=args.t_max, seed=args.seed,
                  initial="equilibrium", n_modes=10, density_modes=64,
                  sample_interval=1.0)  # fmt: skip
    rho = ds.density_modes.values
    k = 2 * np.pi * np.arange(1, rho.shape[1] + 1) / n
    band = (k >= 0.02) & (k <= 0.0402)
    samples = rho.shape[0]
    for parts in (1, 2, 4, 8):
        s_band, s_all = [], []
        for p in range(parts):
            s = (np.abs(rho[p * samples // parts : (p + 1) * samples // parts]) ** 2).mean(0) / n
            s_band.append(s[band].mean())
            s_all.append(s.mean())
        print(f"{parts} part(s): S over k = 0.02-0.04: {np.round(s_band, 4)}; "
              f"over all 64 modes: {np.round(s_all, 4)}")  # fmt: skip


if __name__ == "__main__":
    main()
