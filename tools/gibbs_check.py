"""Is the stationary state of the vibrating-rod gas Gibbs? (thesis ch. 3.3, 3.5.1)

Runs the equilibrium gas of the structure-factor stage (N = 10⁴, approximate rule with
``restitution.gas.benchmark.DEFAULT_PBETA``, N_mod = 10, started at equipartition) and
compares snapshots from ``--t-first`` to ``--t-max`` with what a Gibbs state of hard
points with N_mod-mode baths would give:

* gaps between neighbours: exponential (var/mean² = 1), uncorrelated;
* √m v of each rod type: Gaussian (excess kurtosis 0);
* each rod's bath: N_mod T_B the energy of N_mod oscillators, Gamma(N_mod) distributed
  (var/mean² = 1/N_mod), and uncorrelated with the rod's kinetic energy m v²;
* the correlations of gaps j apart, and S(k → 0) = var/mean² (1 + 2 Σ_{j ≤ 50} ρ_j) from
  them (1 for independent exponential gaps).

Prints each statistic as mean ± standard error over the snapshots. About 4 min on one
core.

Usage (from the repository root)::

    python tools/gibbs_check.py [--seed 41] [--t-max 5e4]
"""

import argparse

import numpy as np
from scipy import stats

from restitution.gas import simulate
from restitution.gas.benchmark import DEFAULT_PBETA
from restitution.gas.simulation import rod_masses


def _mean_err(values):
    a = np.asarray(values)
    return f"{a.mean():.4f} ± {a.std(ddof=1) / np.sqrt(a.size):.4f}"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-particles", type=int, default=10_000)
    parser.add_argument("--n-modes", type=int, default=10)
    parser.add_argument("--seed", type=int, default=41)
    parser.add_argument("--t-first", type=float, default=1e4)
    parser.add_argument("--t-max", type=float, default=5e4)
    parser.add_argument("--snapshots", type=int, default=17)
    args = parser.parse_args(argv)
    n = args.n_particles
    times = np.linspace(args.t_first, args.t_max, args.snapshots)
    ds = simulate(n, rule="approximate", pbeta=DEFAULT_PBETA, t_max=args.t_max,
                  seed=args.seed, initial="equilibrium", n_modes=args.n_modes,
                  snapshot_times=list(times))  # fmt: skip
    print(f"{ds.attrs['status']}: {ds.attrs['n_collisions']} collisions")
    x, v, bath = ds.position.values, ds.velocity.values, ds.bath_temperature.values
    mass = rod_masses(n, ds.attrs["gamma"])  # Γ₁ (even rods) and Γ₂ (odd)
    rows = {"gap var/mean^2 (Gibbs 1)": [], "neighbour-gap correlation (Gibbs 0)": [],
            "excess kurtosis of sqrt(m) v, shorter rods (Gibbs 0)": [],
            "excess kurtosis of sqrt(m) v, longer rods (Gibbs 0)": [],
            f"bath var/mean^2 (Gibbs 1/N_mod = {1 / args.n_modes:g})": [],
            "corr(m v^2, T_B) (Gibbs 0)": [], "mean T_B / mean m v^2 (Gibbs 1)": [],
            "gap correlation at lag 2 (Gibbs 0)": [], "gap correlation at lag 3 (Gibbs 0)": [],
            "sum of gap correlations, lags 1-50 (Gibbs 0)": [],
            "S(k -> 0) from the gaps, var/mean^2 (1 + 2 sum) (Gibbs 1)": []}  # fmt: skip
    values = list(rows.values())
    for xs, vs, bs in zip(x, v, bath, strict=True):
        ordered = np.sort(xs)  # positions mod L: the ring order, as rods cannot pass
        g = np.diff(np.r_[ordered, ordered[0] + ds.attrs["n_particles"]])
        values[0].append(g.var() / g.mean() ** 2)
        values[1].append(np.corrcoef(g[:-1], g[1:])[0, 1])
        for species in (0, 1):
            sel = np.arange(n) % 2 == species
            values[2 + species].append(stats.kurtosis(vs[sel] * np.sqrt(mass[sel])))
        values[4].append(bs.var() / bs.mean() ** 2)
        values[5].append(np.corrcoef(mass * vs**2, bs)[0, 1])
        values[6].append(bs.mean() / np.mean(mass * vs**2))
        # S(k → 0) of points on a line is the gaps' var/mean² times (1 + 2 Σ_j ρ_j), ρ_j
        # the correlation of gaps j apart: anticorrelated gaps make S < 1 with Poisson-like
        # single gaps
        d = g - g.mean()
        rho = np.array([np.mean(d * np.roll(d, -j)) for j in range(1, 51)]) / d.var()
        values[7].append(rho[1])
        values[8].append(rho[2])
        values[9].append(rho.sum())
        values[10].append(g.var() / g.mean() ** 2 * (1 + 2 * rho.sum()))
    for name, vals in rows.items():
        print(f"{name}: {_mean_err(vals)}")


if __name__ == "__main__":
    main()
