"""Independent realisations of the vibrating-rod DSF run: the scatter of c_s and of Γ ∝ k^α.

The per-run errors of ``restitution.gas.brillouin.sound_speed`` come from the scatter
over modes of one run; this repeats the default run (thesis ch. 3.5.1) with other
seeds, so that the error of the width exponent can be taken from the scatter between
runs. Run from the repository root, after the workflow has made the fit:

    python tools/dsf_realisations.py --seeds 11 12 13 14

Each seed takes about 5 min on one core at the default N = 10⁴, t = 10⁵.
"""

import argparse
from pathlib import Path

import numba
import numpy as np
import xarray as xr

from restitution.gas import intermediate_scattering_function, simulate
from restitution.gas.benchmark import DEFAULT_PBETA
from restitution.gas.brillouin import adiabatic_sound_speed, fit_sound_modes, sound_speed
from restitution.io import read_dataset
from restitution.rods.fit import pbeta_spec
from restitution.rods.ratios import parse_gamma


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fit", default="results/thesis/pbeta/fit_4-5.nc")
    parser.add_argument("--form", default="thesis")
    parser.add_argument("--seeds", type=int, nargs="+", default=[11, 12, 13, 14])
    parser.add_argument("--n-particles", type=int, default=10_000)
    parser.add_argument("--t-max", type=float, default=1e5)
    parser.add_argument("--n-modes", type=int, default=10)
    parser.add_argument("--k-max", type=float, default=0.016)
    parser.add_argument(
        "--save-fkt",
        metavar="PATH",
        help="write F(k, t)/S(k) of the lowest modes and S(k) of all of every seed here (.nc)",
    )
    parser.add_argument(
        "--save-modes", type=int, default=8, help="how many of the lowest modes --save-fkt keeps"
    )
    args = parser.parse_args(argv)
    numba.set_num_threads(1)
    if Path(args.fit).exists():
        fit = read_dataset(args.fit)
        gamma, pbeta = fit.attrs["gamma"], pbeta_spec(fit, args.form)
    else:  # the default run's thesis-form fit (γ = 4/5)
        print(f"{args.fit} not found: using restitution.gas.benchmark.DEFAULT_PBETA")
        gamma, pbeta = "4/5", dict(DEFAULT_PBETA)
    speeds, exponents, saved = [], [], []
    for seed in args.seeds:
        ds = simulate(args.n_particles, rule="approximate", gamma=gamma, pbeta=pbeta,
                      t_max=args.t_max, seed=seed, initial="equilibrium", density_modes=64,
                      sample_interval=1.0, n_modes=args.n_modes, n_log_times=50,
                      n_linear_times=200)  # fmt: skip
        temperature = 2 * float(ds.kinetic_energy.mean()) / args.n_particles
        c_ad, _ = adiabatic_sound_speed(temperature, args.n_modes, parse_gamma(gamma).gamma)
        fkt = intermediate_scattering_function(ds)
        if args.save_fkt:
            low = fkt.isel(k=slice(0, args.save_modes))
            one = (low / low.isel(lag=0)).to_dataset(name="normalised_fkt")
            one["static_structure_factor"] = fkt.isel(lag=0, drop=True).rename(k="k_all")
            saved.append(one.expand_dims(seed=[seed]))
        fits = fit_sound_modes(fkt, speed_guess=c_ad)
        r = sound_speed(fits, k_max=args.k_max, min_periods=10.0)
        speeds.append(r["speed"])
        exponents.append(r["width_exponent"])
        print(f"seed {seed}: c_s = {r['speed']:.4f} ± {r['speed_err']:.4f} "
              f"({r['n_modes_used']} modes; adiabatic {c_ad:.4f}), "
              f"width exponent {r['width_exponent']:.3f} ± {r['width_exponent_err']:.3f}",
              flush=True)  # fmt: skip
    if args.save_fkt:
        out = xr.concat(saved, "seed")
        out["normalised_fkt"].attrs = {"units": "1", "long_name": "F(k, t) / S(k)"}
        out["static_structure_factor"].attrs = {"units": "1", "long_name": "S(k) = F(k, 0)"}
        out.attrs = {"n_particles": args.n_particles, "t_max": args.t_max,
                     "n_modes": args.n_modes, "gamma": str(gamma)}  # fmt: skip
        out.to_netcdf(args.save_fkt)
    if len(args.seeds) > 1:
        for name, values in (("c_s", speeds), ("width exponent", exponents)):
            v = np.array(values)
            print(
                f"{name}: mean {v.mean():.4f}, scatter {v.std(ddof=1):.4f}, "
                f"error of the mean {v.std(ddof=1) / np.sqrt(v.size):.4f}"
            )


if __name__ == "__main__":
    main()
