"""The Rayleigh (heat) and Brillouin (sound) weights of the density correlation.

Equilibrium hydrodynamics splits the density correlation S_nn into a heat peak at rest
and two sound peaks at ±cτ, with the weights of the modes' density content,
(R⁻¹)_nα² / C_nn (:mod:`restitution.gas.hydrodynamics`). For a Gibbs state these are
the Landau–Placzek ratios 1 − 1/γ_ad and 1/(2γ_ad) each; for a state that is not Gibbs
they follow from its own susceptibility C. This tool prints, for each system of the
sound-peak stage:

* the weights predicted with the Gibbs C and with the C the runs measured (mean over
  the runs, and its spread from C_ee's standard error);
* the weights measured in real space from each run's ``field_correlation``: at lag τ,
  S_nn summed over |x| < cτ/2 (heat) and over |x ∓ cτ| < cτ/2 (sound), over C_nn;
  mean ± standard error over the runs.

Usage (from the repository root, after the stage has run)::

    python tools/landau_placzek.py [--results results/sound_peaks_study] [--system rods_4_5 ...]
"""

import argparse
import glob

import numpy as np
import xarray as xr

from restitution.gas.hydrodynamics import normal_modes


def predicted(first, susceptibility):
    modes = normal_modes(first.attrs["mean_mass"], 1.0, 1.0, first.attrs["heat_capacity"],
                         susceptibility=susceptibility)  # fmt: skip
    return modes.inverse[0] ** 2 / susceptibility[0, 0]


def measured(run):
    x = run.x.values
    dx = x[1] - x[0]
    c_nn = run.susceptibility.values[0, 0]
    length, speed = run.attrs["n_particles"], run.attrs["speed"]
    rows = []
    for lag in run.lag.values[run.lag.values > 0]:
        s = run.field_correlation.sel(field="number", field_="number", lag=lag).values
        s = s + c_nn / length  # the ring's −C/L, added back
        half = speed * lag / 2
        rows.append([s[np.abs(x - centre) < half].sum() * dx / c_nn
                     for centre in (0.0, speed * lag, -speed * lag)])  # fmt: skip
    return np.array(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", default="results/sound_peaks_study")
    parser.add_argument("--system", nargs="+", default=["hard_point", "rods_1_2", "rods_4_5"])
    args = parser.parse_args()
    for system in args.system:
        paths = sorted(glob.glob(f"{args.results}/sound_peaks/{system}/r*.nc"))
        runs = [xr.open_dataset(p) for p in paths]
        runs = [r for r in runs if "field_correlation" in r and "susceptibility" in r]
        if not runs:
            print(f"{system}: no runs with field correlations under {args.results}")
            continue
        cs = np.array([r.susceptibility.values for r in runs])
        mean = cs.mean(axis=0)
        gibbs = predicted(runs[0], runs[0].susceptibility_gibbs.values)
        own = predicted(runs[0], mean)
        err = np.nan
        if len(runs) > 1:
            shifted = mean.copy()
            shifted[2, 2] += cs[:, 2, 2].std(ddof=1) / np.sqrt(len(runs))
            err = abs(predicted(runs[0], shifted)[1] - own[1])
        print(f"{system} ({len(runs)} runs): heat, sound weights predicted with Gibbs C "
              f"{gibbs[1]:.4f}, {gibbs[2]:.4f}; with the measured C {own[1]:.4f} ± {err:.4f}, "
              f"{own[2]:.4f}")  # fmt: skip
        values = np.array([measured(r) for r in runs])
        m = values.mean(axis=0)
        e = values.std(axis=0, ddof=1) / np.sqrt(len(runs)) if len(runs) > 1 else 0 * m
        for k, lag in enumerate(runs[0].lag.values[runs[0].lag.values > 0]):
            print(f"  tau = {lag:g}: heat {m[k, 0]:.4f} ± {e[k, 0]:.4f}, right {m[k, 1]:.4f} ± "
                  f"{e[k, 1]:.4f}, left {m[k, 2]:.4f} ± {e[k, 2]:.4f}")  # fmt: skip


if __name__ == "__main__":
    main()
