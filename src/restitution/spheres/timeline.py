"""The motion between δ-collisions, rebuilt from a collision's record (thesis ch. 5.2).

:func:`~restitution.spheres.collide` stores the full state after every δ-collision.
Between δ-collisions the motion is free (the zeroth order (4.32)): centres move on
straight lines, frames rotate rigidly and every mode is a harmonic oscillator. So the
state at any time follows from the last δ-collision before it, exactly, without
re-running the collision. :func:`timeline` does this on a time grid; :func:`surface_at`
gives one sphere's deformed surface at a time.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr

from .surface import harmonics, mode_set

__all__ = ["closest_approach", "contact_duration", "surface_at", "symmetric_energy", "timeline"]


def _rotation(w, dt):
    """exp(dt w·J): the rotation by the angle |w| dt about w (4.40), the free rigid rotation
    at constant angular velocity w (the zeroth order (4.32)), by Rodrigues' formula."""
    wx, wy, wz = (float(x) for x in w)
    norm = math.sqrt(wx * wx + wy * wy + wz * wz)
    angle = norm * dt
    if angle == 0.0:
        return np.eye(3)
    x, y, z = wx / norm, wy / norm, wz / norm
    c, s = math.cos(angle), math.sin(angle)
    v = 1.0 - c
    return np.array([[c + x * x * v, x * y * v - z * s, x * z * v + y * s],
                     [y * x * v + z * s, c + y * y * v, y * z * v - x * s],
                     [z * x * v - y * s, z * y * v + x * s, c + z * z * v]])  # fmt: skip


def _segments(record, times):
    """Index of the last δ-collision at or before each time (−1: before the first)."""
    return np.searchsorted(record.contact_time.values, times, side="right") - 1


def _state(record, sphere, times, names):
    """The state variables ``names`` of ``sphere`` (from "centre", "centre_velocity",
    "spin", "frame", "q", "p") after the last δ-collision before each time, as a dict of
    arrays (times, …), and that δ-collision's time (0 before the first)."""
    i = sphere - 1
    seg = _segments(record, np.asarray(times, dtype=float))
    after = seg >= 0
    k = np.where(after, seg, 0)
    t_ref = np.where(after, record.contact_time.values[k], 0.0)

    def pick(name):
        if name in ("q", "p"):
            start = record[f"initial_{name}{sphere}"].values
            later = record[f"{name}{sphere}"].values[k] if record.sizes["contact"] else start
        else:
            start = record[f"initial_{name}"].sel(sphere=sphere).values
            later = record[name].values[k, i] if record.sizes["contact"] else start
        return np.where(after.reshape(-1, *([1] * start.ndim)), later, start[None])

    return {name: pick(name) for name in names}, t_ref


def _free_modes(q, p, mass, omega, dt):
    """Free oscillators: q(t), q̇(t) from q, p = M q̇ at dt earlier (per row)."""
    w = np.where(omega > 0, omega, 1.0)
    c, s = np.cos(omega * dt[:, None]), np.sin(omega * dt[:, None])
    return q * c + p / (mass * w) * s, -q * w * s + p / mass * c


#: Times per chunk of :func:`timeline` (memory: chunk × modes per array).
_CHUNK = 1024


def _series(record, sphere, times):
    """Centre, velocity and energies (translation, rotation, vibrational kinetic and
    potential) of ``sphere`` at ``times``."""
    st, t_ref = _state(record, sphere, times, ("centre", "centre_velocity", "spin", "q", "p"))
    dt = times - t_ref
    mass = float(record.attrs["masses"][sphere - 1])
    inertia = 0.4 * mass * float(record.attrs["radii"][sphere - 1]) ** 2
    omega = record[f"omega_{sphere}"].values
    q_t, qdot_t = _free_modes(st["q"], st["p"], mass, omega, dt)
    vel = st["centre_velocity"]
    energy = np.stack([
        0.5 * mass * np.sum(vel**2, axis=1),
        0.5 * inertia * np.sum(st["spin"] ** 2, axis=1),
        0.5 * mass * np.sum(qdot_t**2, axis=1),
        0.5 * mass * np.sum((omega * q_t) ** 2, axis=1),
    ], axis=1)  # fmt: skip
    return st["centre"] + vel * dt[:, None], vel, energy


def timeline(record, times=None, *, points_per_contact=8):
    """The state of both spheres on a time grid, from a record of :func:`collide`.

    Parameters
    ----------
    record : xarray.Dataset
        The output of :func:`~restitution.spheres.collide`.
    times : array_like, optional
        Times (units of the record). Default: from 0 to twice the last δ-collision's
        time, ``points_per_contact`` points per δ-collision and every δ-collision's
        time itself (so the steps of the velocity are resolved).

    Returns
    -------
    xarray.Dataset
        Over ``time``: ``distance`` |R|, ``overlap`` δ = R₁ + R₂ − |R| (negative apart),
        ``velocity`` (relative centre velocity along the initial line of centres) and
        ``energy`` (sphere, part: translation, rotation, vibration_kinetic,
        vibration_potential), with ``potential`` = E_tot − E_kin, the energy missing from
        the centres' kinetic energy (the thesis' "potential" energy, Fig. 5.4).
    """
    contact_times = record.contact_time.values
    if times is None:
        end = 2.0 * contact_times[-1] if contact_times.size else 1.0
        grid = np.linspace(0.0, end, max(2, points_per_contact * max(contact_times.size, 64)))
        times = np.union1d(grid, contact_times)
    times = np.asarray(times, dtype=float)
    radii = np.asarray(record.attrs["radii"], dtype=float)
    centres, velocities, energies = [], [], []
    for sphere in (1, 2):
        # in chunks of times: the modes' arrays are (times, modes)
        parts = [_series(record, sphere, chunk) for chunk in np.array_split(
            times, max(1, -(-times.size // _CHUNK)))]  # fmt: skip
        centres.append(np.concatenate([c for c, _, _ in parts]))
        velocities.append(np.concatenate([v for _, v, _ in parts]))
        energies.append(np.concatenate([e for _, _, e in parts]))
    axis = record.initial_centre.sel(sphere=2).values - record.initial_centre.sel(sphere=1).values
    axis = axis / np.linalg.norm(axis)
    distance = np.linalg.norm(centres[1] - centres[0], axis=1)
    velocity = (velocities[1] - velocities[0]) @ axis
    energy = np.stack(energies, axis=1)
    kinetic = energy[:, :, :2].sum(axis=(1, 2))
    potential = energy.sum(axis=(1, 2)) - kinetic
    length, speed, work = "length of the radii", "length over time", "mass length² / time²"
    return xr.Dataset(
        {
            "distance": ("time", distance, {"long_name": "centre distance |R|", "units": length}),
            "overlap": ("time", radii.sum() - distance, {"long_name":
                        "overlap delta = R1 + R2 - |R| (negative: apart)", "units": length}),
            "velocity": ("time", velocity, {"long_name": "relative centre velocity along the "
                         "initial line of centres", "units": speed}),
            "energy": (("time", "sphere", "part"), energy, {"long_name": "energies",
                       "units": work}),
            "potential": ("time", potential, {"long_name": "E_tot - E_kin: energy missing "
                          "from translation and rotation", "units": work}),
        },
        coords={"time": ("time", times, {"long_name": "time", "units": "time"}),
                "sphere": record.sphere, "part": record.part},
        attrs=dict(record.attrs),
    )  # fmt: skip


def closest_approach(record):
    """Time of the least centre distance: the δ-collision after which |R| grows."""
    if not record.sizes["contact"]:
        raise ValueError("the record has no δ-collision")
    return float(record.contact_time.values[int(np.argmin(record.contact_distance.values))])


def _distance(record, times):
    """Centre distance |R| at ``times``: the centres alone, no modes."""
    times = np.asarray(times, dtype=float)
    ends = []
    for sphere in (1, 2):
        st, t_ref = _state(record, sphere, times, ("centre", "centre_velocity"))
        ends.append(st["centre"] + st["centre_velocity"] * (times - t_ref)[:, None])
    return np.linalg.norm(ends[1] - ends[0], axis=1)


def contact_duration(record):
    """Time between the two instants the centre distance equals R₁ + R₂ (0 if it never
    falls below), from the exact motion between δ-collisions."""
    from scipy.optimize import brentq

    reach = float(np.sum(record.attrs["radii"]))
    times = record.contact_time.values
    if not times.size:
        return 0.0

    def excess(t):
        return float(_distance(record, [t])[0]) - reach

    # after the last δ-collision the centres move on straight lines: |R₀ + V s| = R₁ + R₂
    # at the larger root s of a quadratic, the last crossing (grazing collisions leave
    # slowly: V is mostly tangential there)
    centre = record.centre.values[-1]
    velocity = record.centre_velocity.values[-1]
    r0, rel = centre[1] - centre[0], velocity[1] - velocity[0]
    a, b, c = float(rel @ rel), float(r0 @ rel), float(r0 @ r0) - reach * reach
    root = (-b + math.sqrt(b * b - a * c)) / a if a > 0 and b * b - a * c >= 0 else 0.0
    end = times[-1] + max(root, 0.0) * (1 + 1e-9) + 1e-9
    grid = np.union1d(np.linspace(0.0, end, 64 * max(times.size, 8)), times)
    values = _distance(record, grid) - reach
    change = np.flatnonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)
    if not change.size:
        return 0.0
    t_in = brentq(excess, grid[change[0]], grid[change[0] + 1], xtol=1e-14)
    t_out = brentq(excess, grid[change[-1]], grid[change[-1] + 1], xtol=1e-14)
    return float(t_out - t_in)


def surface_at(record, sphere, time, theta, phi):
    """Sphere ``sphere``'s deformed surface at ``time``, in the world frame.

    Returns points (…, 3) relative to its centre and their radial displacement |p| − R
    (units of the radii); θ, φ are body angles, broadcast together.
    """
    attrs = record.attrs
    i = sphere - 1
    radius = float(attrs["radii"][i])
    n_max = None if attrs["n_max"] < 0 else int(attrs["n_max"])
    modes = mode_set(float(attrs["omega_max"]) / float(attrs["c_t"][i]), n_max=n_max,
                     sigma=float(attrs["sigma"][i]), radius=radius)  # fmt: skip
    if attrs.get("model") == "axisymmetric":
        modes = modes.axisymmetric()
    t = np.array([float(time)])
    st, t_ref = _state(record, sphere, t, ("spin", "frame", "q", "p"))
    spin, frame, q, p = (st[n] for n in ("spin", "frame", "q", "p"))
    q_t, _ = _free_modes(q, p, float(attrs["masses"][i]), record[f"omega_{sphere}"].values,
                         t - t_ref)  # fmt: skip
    theta, phi = np.broadcast_arrays(np.asarray(theta, float), np.asarray(phi, float))
    points, _, _ = modes.surface(q_t[0] / radius, theta.ravel(), phi.ravel())
    world = _rotation(spin[0], float(t[0] - t_ref[0])) @ frame[0]
    points = radius * points @ world.T
    shape = theta.shape
    return points.reshape(*shape, 3), (np.linalg.norm(points, axis=1) - radius).reshape(shape)


def symmetric_energy(record, axis=None):
    """Each sphere's vibrational energy after the collision, in total and in the modes
    symmetric about an axis (default: the initial line of centres).

    Within a degenerate group (n, l) the mode symmetric about the unit vector d (body
    frame) is Σ_m Y_nm(d) u_nm · √(4π/(2n+1)) (the addition theorem), so its coordinate
    is the projection c = √(4π/(2n+1)) Σ_m Y_nm(d) q_nm and its energy M(ċ² + ω²c²)/2.
    A head-on collision whose contact pressure is symmetric about the line of centres
    can excite nothing else.

    Returns
    -------
    numpy.ndarray
        Shape (2, 2): per sphere, (total, symmetric) vibrational energy after the last
        δ-collision.
    """
    centres = record.initial_centre.values
    axis = centres[1] - centres[0] if axis is None else np.asarray(axis, dtype=float)
    axis = axis / np.linalg.norm(axis)
    out = np.zeros((2, 2))
    last = record.sizes["contact"] - 1
    for i in range(2):
        q = record[f"q{i + 1}"].values[last]
        qdot = record[f"p{i + 1}"].values[last] / float(record.attrs["masses"][i])
        omega = record[f"omega_{i + 1}"].values
        n, m, overtone = (record[f"{k}_{i + 1}"].values for k in ("n", "m", "l"))
        mass = float(record.attrs["masses"][i])
        out[i, 0] = 0.5 * mass * float(np.sum(qdot**2 + (omega * q) ** 2))
        if record.attrs["model"] == "axisymmetric":  # its modes are the symmetric ones
            out[i, 1] = out[i, 0]
            continue
        d = record.frame.values[last, i].T @ axis
        theta, phi = math.acos(max(-1.0, min(1.0, d[2]))), math.atan2(d[1], d[0])
        y = harmonics(int(n.max()), theta, phi)[0, :, 0]  # Y_nm(d)
        weight = y[n * n + n + m] * np.sqrt(4 * np.pi / (2 * n + 1))
        for key in set(zip(n.tolist(), overtone.tolist(), strict=True)):
            group = (n == key[0]) & (overtone == key[1])
            c, cdot = float(weight[group] @ q[group]), float(weight[group] @ qdot[group])
            out[i, 1] += 0.5 * mass * (cdot**2 + (omega[group][0] * c) ** 2)
    return out
