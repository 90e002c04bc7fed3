"""The Rayleigh weight of F(k, t) fitted with windows long enough for the heat mode to decay.

Linear hydrodynamics gives F(k, t)/S(k) = A e^{−Γt/2} [cos ω_s t + B sin ω_s t]
+ (1 − A) e^{−D_T k² t} (``restitution.gas.brillouin.fit_sound_modes``). At the smallest k
the heat mode outlives any feasible window and its weight 1 − A cannot be told from a
constant; at k ≳ 0.02 (wavelengths of 150–300 mean spacings) it decays within 10⁴, so the
fit sees it whole. This tool runs the default DSF gas (N = 10⁴, t = 10⁵, γ = 4/5, N_mod =
10, started at equipartition) for each seed, fits every mode with windows of 6 to 120 sound
periods (at most ``--max-lag``), and prints 1 − A per band of k: mean ± standard error
over modes and seeds, the fraction of fits whose heat mode decayed within the window
(D_T k² × window > 5), and D_T. Hydrodynamics of a Gibbs state puts 1 − A at
1/(N_mod + 3/2) = 0.087; the rods' measured susceptibility at 0.040 ± 0.006
(``tools/landau_placzek.py``). About 2.5 min per seed on one core.

Usage (from the repository root, after the workflow has made the p_β fit)::

    python tools/rayleigh_window.py [--seeds 11 12]
"""

import argparse

import numpy as np

from restitution.gas import intermediate_scattering_function, simulate
from restitution.gas.brillouin import adiabatic_sound_speed, fit_sound_modes
from restitution.io import read_dataset
from restitution.rods.fit import pbeta_spec

BANDS = ((0.005, 0.01), (0.01, 0.02), (0.02, 0.03), (0.03, 0.041))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--fit", default="results/thesis/pbeta/fit_4-5.nc")
    parser.add_argument("--seeds", type=int, nargs="+", default=[11, 12])
    parser.add_argument("--max-lag", type=float, default=2e4)
    parser.add_argument("--periods", type=float, nargs="+", default=[6, 24, 60, 120])
    args = parser.parse_args(argv)
    pbeta = pbeta_spec(read_dataset(args.fit), "thesis")
    correlations = []
    for seed in args.seeds:
        ds = simulate(10_000, rule="approximate", gamma="4/5", pbeta=pbeta, t_max=1e5,
                      seed=seed, initial="equilibrium", density_modes=64, sample_interval=1.0,
                      n_modes=10, n_log_times=20, n_linear_times=20)  # fmt: skip
        fkt = intermediate_scattering_function(ds, max_lag=args.max_lag)
        correlations.append(fkt / fkt.isel(lag=0))
        temperature = 2 * float(ds.kinetic_energy.mean()) / 10_000
    c_s, _ = adiabatic_sound_speed(temperature, 10, 0.8)
    print(f"{len(args.seeds)} runs, c_s = {c_s:.4f}; 1 - A per band of k "
          "(mean ± standard error over modes and runs)")  # fmt: skip
    for periods in args.periods:
        fits = [fit_sound_modes(fkt, speed_guess=c_s, periods=periods) for fkt in correlations]
        k = fits[0].k.values
        for lo, hi in BANDS:
            sel = (k >= lo) & (k < hi)
            weight = np.concatenate([f.rayleigh_fraction.values[sel] for f in fits])
            rate = np.concatenate([f.heat_rate.values[sel] for f in fits])
            omega = np.concatenate([f.sound_frequency.values[sel] for f in fits])
            window = np.minimum(periods * 2 * np.pi / omega, args.max_lag)
            kk = np.tile(k[sel], len(fits))
            print(f"  {periods:5.0f} periods, k = {lo}-{hi}: 1 - A = {np.nanmean(weight):.4f} ± "
                  f"{np.nanstd(weight, ddof=1) / np.sqrt(weight.size):.4f}, heat mode decayed "
                  f"in {np.mean(rate * window > 5):.0%} of fits, D_T = "
                  f"{np.nanmedian(rate / kk**2):.2f}")  # fmt: skip


if __name__ == "__main__":
    main()
