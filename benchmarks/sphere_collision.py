"""Cost of one head-on collision of two identical spheres at v = 0.02 (thesis ch. 5.3.2).

For each mode set Ω_ωmax: wall time on one core, δ-collisions, time steps, evaluations
of the gap function g(ξ) (each two surface points solved for by Newton's method), the
steps that landed in an overlap and were bisected back, ε and the contact duration. And
the cost of one surface point (the fused harmonic sums) against n_max, timed in the same
process. Writes ``benchmarks/out/sphere_collision.nc``.

Usage (from the repository root)::

    python benchmarks/sphere_collision.py [--omega-max 15 20 25] [--v 0.02]
"""

import argparse
import pathlib
import time

import numba
import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.spheres import collide, contact, mode_set

OUT = pathlib.Path(__file__).parent / "out" / "sphere_collision.nc"


@numba.njit(cache=True)
def _points(surface, count, out):
    acc = 0.0
    for i in range(count):
        contact.body_point(surface, 1.5 + 1e-9 * i, 0.1, out)
        acc += out[0, 0]
    return acc


def _point_cost(n_max, count=20_000):
    surface = contact.surface_bundle(n_max, 1.0, 1.0)
    rng = np.random.default_rng(0)
    surface.s_coef[:] = 1e-4 * rng.standard_normal(surface.s_coef.size)
    surface.t_coef[:] = 1e-4 * rng.standard_normal(surface.t_coef.size)
    out = np.empty((3, 3))
    _points(surface, 10, out)
    start = time.perf_counter()
    _points(surface, count, out)
    return (time.perf_counter() - start) / count


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--omega-max", type=float, nargs="+", default=[15.0, 20.0, 25.0])
    parser.add_argument("--v", type=float, default=0.02)
    args = parser.parse_args(argv)
    numba.set_num_threads(1)
    collide(5.0, args.v, seed=1, record=False)  # compile outside the timings
    rows = []
    for omega_max in args.omega_max:
        ds = collide(omega_max, args.v, initial_excitation=1e-7, seed=1, record=False)
        a = ds.attrs
        rows.append((a["n_modes"][0], mode_set(omega_max).n_max, a["wall_time_s"],
                     a["n_contacts"], a["n_steps"], a["n_gap_evaluations"], a["overshoots"],
                     a["rollbacks"], a["restitution_coefficient"], a["contact_duration"],
                     a["delta_collision_span"], a["energy_error"]))  # fmt: skip
        print(f"Omega_{omega_max:g}: {rows[-1][0]} modes, {a['wall_time_s']:.1f} s, "
              f"{a['n_contacts']} delta-collisions, {a['n_gap_evaluations']} gap evaluations, "
              f"{a['overshoots']} overshoots, {a['rollbacks']} rollbacks, "
              f"eps = {a['restitution_coefficient']:.5f}, "
              f"duration = {a['contact_duration']:.3f}", flush=True)  # fmt: skip
    n_max = np.array([5, 10, 15, 20, 25, 30])
    cost = np.array([_point_cost(int(n)) for n in n_max])
    names = ("n_modes", "n_max", "wall_time", "n_contacts", "n_steps", "n_gap_evaluations",
             "overshoots", "rollbacks", "restitution_coefficient", "contact_duration",
             "delta_collision_span", "energy_error")  # fmt: skip
    units = ("1", "1", "s", "1", "1", "1", "1", "1", "1", "time (R/c_t)", "time (R/c_t)", "1")
    columns = list(zip(*rows, strict=True))
    ds = xr.Dataset(
        {
            name: ("omega_max", np.array(col), {"long_name": name.replace("_", " "), "units": u})
            for name, col, u in zip(names, columns, units, strict=True)
        },  # fmt: skip
        coords={
            "omega_max": (
                "omega_max",
                args.omega_max,
                {"long_name": "largest mode frequency", "units": "c_t / R"},
            )
        },
        attrs={"v": args.v, "initial_excitation": 1e-7},
    )
    ds["point_cost"] = ("surface_n_max", cost, {"long_name": "one surface point with its "
                                                "tangents", "units": "s"})  # fmt: skip
    ds = ds.assign_coords(
        surface_n_max=("surface_n_max", n_max, {"long_name": "largest degree n", "units": "1"})
    )
    write_dataset(ds, OUT, config=vars(args), seed=1)
    for n, c in zip(n_max, cost, strict=True):
        print(f"surface point, n_max = {n}: {c * 1e6:.2f} us")


if __name__ == "__main__":
    main()
