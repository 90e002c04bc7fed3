"""Rule spheres_first_order: the first-order (Rayleigh) model on a grid (ch. 5.3, App. C)."""

import time

import numpy as np
import xarray as xr

from restitution.io import write_dataset
from restitution.spheres import first_order, half_space, hertz
from restitution.spheres.sweep import one_material
from restitution.workflow_support import setup_script

log = setup_script(snakemake)  # noqa: F821
cfg = dict(snakemake.params.first_order)  # noqa: F821
sigma = snakemake.params.sigma  # noqa: F821
v = np.asarray(cfg["v"], dtype=float)
omega = np.asarray(cfg["omega_max"], dtype=float)
loss = np.empty((omega.size, v.size))
wall = np.empty((omega.size, v.size))
for i, w in enumerate(omega):
    for j, speed in enumerate(v):
        start = time.perf_counter()
        loss[i, j] = first_order.vibrational_energy(speed, w, sigma=sigma,
                                                    points=cfg["points"]).sum()  # fmt: skip
        wall[i, j] = time.perf_counter() - start
    log.info("omega_max %g: 1 - eps^2 = %s", w, np.array2string(loss[i], precision=4))
# the loss of a pulse stiffer (shorter) than Hertz': the delta-collision models'
# contacts are stiffer than Hertz' at finite omega_max
stiffness = np.asarray(cfg["stiffness"], dtype=float)
stiff = np.array([[first_order.vibrational_energy(speed, cfg["stiffness_omega_max"], sigma=sigma,
                                                  points=cfg["points"],
                                                  contact_stiffness=k).sum()
                   for k in stiffness] for speed in v])  # fmt: skip
# against the size ratio, one material: radii and masses in the units (5.4)-(5.6)
ratio_cfg = cfg["size_ratio"]
ratios = np.asarray(ratio_cfg["ratios"], dtype=float)
shares = np.empty((ratios.size, 2))
point = np.empty(ratios.size)  # the larger sphere's share with the pulse at its pole
radiated = np.empty(ratios.size)  # what a half-space of its material radiates instead
speed = ratio_cfg["v"]
for i, r in enumerate(ratios):
    radii, masses = one_material(r)
    keys = dict(sigma=sigma, radii=radii, masses=masses, points=cfg["points"])
    shares[i] = first_order.vibrational_energy(speed, ratio_cfg["omega_max"], **keys)
    point[i] = first_order.vibrational_energy(speed, ratio_cfg["omega_max"], point_force=True,
                                              **keys)[1]  # fmt: skip
    t, _, force = first_order.hertz_pulse(speed, points=cfg["points"], radii=radii,
                                          masses=masses, sigma=(sigma, sigma))  # fmt: skip
    mu = masses[0] * masses[1] / (masses[0] + masses[1])
    density = 3 * masses[1] / (4 * np.pi * radii[1] ** 3)
    radiated[i] = half_space.radiated_energy(t, force, density=density, sigma=sigma) / (
        0.5 * mu * speed**2
    )
    log.info("R2/R1 = %g: 1 - eps^2 = %.4f (larger sphere %.4f; at its pole %.4f, a "
             "half-space %.4f)", r, shares[i].sum(), shares[i, 1], point[i],
             radiated[i])  # fmt: skip
sig = (sigma, sigma)
tau = hertz.contact_duration(v, sigma=sig)
ds = xr.Dataset(
    {
        "dissipation": (("omega_max", "v"), loss, {"long_name": "1 - ε² of the first-order "
                        "model, head-on, identical spheres", "units": "1"}),
        "wall_time_s": (("omega_max", "v"), wall, {"long_name": "wall time of one point "
                        "(the first of a mode set includes building it)", "units": "s"}),
        "ratio_dissipation": (("radius_ratio", "sphere"), shares, {"long_name": "each "
                              "sphere's share of 1 - ε², first-order model, at "
                              "spheres.first_order.size_ratio.v", "units": "1"}),
        "ratio_point_dissipation": ("radius_ratio", point, {"long_name": "the larger "
                                    "sphere's share of 1 - ε² with the pulse at its pole",
                                    "units": "1"}),
        "ratio_half_space_dissipation": ("radius_ratio", radiated, {"long_name": "energy a "
                                         "half-space of the larger sphere's material "
                                         "radiates under the same pulse, over μv²/2",
                                         "units": "1"}),
        "half_space_dissipation": ("v", half_space.radiated_fraction(v, sigma=sigma),
                                   {"long_name": "fraction of mv²/2 a sphere striking a "
                                    "half-space of its material radiates (first order)",
                                    "units": "1"}),
        "half_space_limit": ((), float(half_space.radiated_fraction(speed, sigma=sigma)),
                             {"long_name": "that fraction at spheres.first_order."
                              "size_ratio.v", "units": "1"}),
        "hertz_duration": ("v", tau, {"long_name": "Hertz contact duration (C.5)",
                                      "units": "time"}),
        "stiffened_dissipation": (("v", "stiffness"), stiff, {"long_name": "1 - ε² of the "
                                  "first-order model with k times Hertz' force",
                                  "units": "1"}),
        "stiffened_duration": (("v", "stiffness"), tau[:, None] * stiffness[None, :] ** -0.4,
                               {"long_name": "duration of that pulse", "units": "time"}),
        "hertz_overlap": ("v", hertz.max_overlap(v, sigma=sig), {"long_name":
                          "Hertz maximum overlap", "units": "length"}),
    },
    coords={"omega_max": ("omega_max", omega, {"long_name": "omega_max of the mode set",
                                                "units": "1 / time"}),
            "v": ("v", v, {"long_name": "approach speed", "units": "length over time"}),
            "radius_ratio": ("radius_ratio", ratios, {"long_name": "R2 / R1", "units": "1"}),
            "sphere": ("sphere", [1, 2], {"long_name": "sphere (2: the larger)", "units": "1"}),
            "stiffness": ("stiffness", stiffness, {"long_name": "factor k on Hertz' force",
                                                   "units": "1"})},
)  # fmt: skip
write_dataset(ds, snakemake.output[0], config=cfg | {"sigma": sigma}, seed=[],  # noqa: F821
              workflow_rule="spheres_first_order")  # fmt: skip
