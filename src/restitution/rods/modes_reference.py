"""Slow, obviously-correct plain-numpy version of the finite-mode rod collision.

It follows thesis ch. 4.1–4.3 literally, for the tests of :mod:`.modes`: every mode's
q and p as real numbers, the gap r(t) of (2.2) from explicit cosines and sines of
every mode on a dense time grid, the first sign change bracketed and refined by
``scipy.optimize.brentq``, and at each contact the δ-collision (4.14), (4.19). It can
miss a contact shorter than its grid step, which the fast kernel cannot; the tests use
it where the step is far below the fastest period.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import brentq

from .modes import RodModes

__all__ = ["collide_reference"]


def _state_at(q0, p0, mass, omega, dt):
    """Free oscillation of every mode over dt: (q, p)."""
    c, s = np.cos(omega * dt), np.sin(omega * dt)
    return q0 * c + p0 / (mass * omega) * s, p0 * c - mass * omega * q0 * s


def collide_reference(modes: RodModes, a_short, a_long, *, grid_fraction=1 / 400,
                      tolerance=1e-13, max_contacts=100_000):  # fmt: skip
    """One collision from the complex amplitudes a = q − ip/(mω) at t = 0.

    Starts, as :func:`.modes.collide_modes` does, at R − (l₁ + l₂)/2 = Σ|u⁰ a| with
    Ṙ = −1, and ends when Ṙ > 0 and R − (l₁ + l₂)/2 ≥ Σ|u⁰ a|.

    Returns
    -------
    dict
        ``time``, ``impulse`` (C), ``velocity`` (Ṙ after), ``rate_before`` and
        ``rate_after`` (ṙ just before and after each δ-collision), ``energy`` (total,
        after each), ``epsilon``, ``initial_energy``.
    """
    n = modes.n_modes
    m1, m2 = modes.mass_short, modes.mass_long
    om1 = modes.fundamental_short * np.arange(1, n + 1)
    om2 = modes.fundamental_long * np.arange(1, n + 1)
    u1, u2 = modes.endpoint_short, modes.endpoint_long
    a_short, a_long = np.asarray(a_short), np.asarray(a_long)
    q1, p1 = a_short.real.copy(), -m1 * om1 * a_short.imag
    q2, p2 = a_long.real.copy(), -m2 * om2 * a_long.imag

    def amplitude():
        return float(np.sum(np.abs(u1 * (q1 - 1j * p1 / (m1 * om1))))
                     + np.sum(np.abs(u2 * (q2 - 1j * p2 / (m2 * om2)))))  # fmt: skip

    def energy(vel):
        return float(0.5 * vel**2 + np.sum(p1**2 / (2 * m1) + m1 * om1**2 * q1**2 / 2)
                     + np.sum(p2**2 / (2 * m2) + m2 * om2**2 * q2**2 / 2))  # fmt: skip

    def gap(dt, sep, vel):
        """r(t_ref + dt) and ṙ, from the state at t_ref (explicit cos and sin per mode)."""
        qa, pa = _state_at(q1, p1, m1, om1, dt)
        qb, pb = _state_at(q2, p2, m2, om2, dt)
        r = sep + vel * dt + np.dot(u1, qa) + np.dot(u2, qb)
        rate = vel + np.dot(u1, pa) / m1 + np.dot(u2, pb) / m2
        return r, rate

    omega_max = max(om1.max(initial=0.0), om2.max(initial=0.0))
    h = grid_fraction * 2 * np.pi / omega_max if omega_max > 0 else 1e-3
    mu_d = float(np.sum(u1**2) / m1 + np.sum(u2**2) / m2)
    sep = amplitude()  # R − (l₁ + l₂)/2 at the reference time
    vel = -1.0
    t_ref = 0.0
    e0 = energy(vel)
    out = {k: [] for k in ("time", "impulse", "velocity", "rate_before", "rate_after",
                           "energy")}  # fmt: skip
    dt = 0.0
    while len(out["time"]) < max_contacts:
        if vel > 0.0 and sep + vel * dt >= amplitude():
            break
        r0, rate0 = gap(dt, sep, vel)
        if r0 <= tolerance and rate0 < 0.0:
            t_hit = dt
        else:
            # March on the dense grid to the first point with r < 0, then bracket.
            t_hit = None
            while True:
                r1, _ = gap(dt + h, sep, vel)
                if r1 < 0.0:
                    t_hit = brentq(lambda x, s, v: gap(x, s, v)[0], dt, dt + h, args=(sep, vel),
                                   xtol=1e-15, rtol=4 * np.finfo(float).eps)  # fmt: skip
                    break
                dt += h
                if vel > 0.0 and sep + vel * dt >= amplitude():
                    break
            if t_hit is None:
                break
        _, rate = gap(t_hit, sep, vel)
        # Move every mode to the contact, then the δ-collision (4.14), (4.19).
        q1, p1 = _state_at(q1, p1, m1, om1, t_hit)
        q2, p2 = _state_at(q2, p2, m2, om2, t_hit)
        sep, t_ref = sep + vel * t_hit, t_ref + t_hit
        big_c = -2.0 * rate / (1.0 + mu_d)
        vel += big_c
        p1 = p1 + big_c * u1
        p2 = p2 + big_c * u2
        dt = 0.0
        _, rate_after = gap(0.0, sep, vel)
        for key, value in (("time", t_ref), ("impulse", big_c), ("velocity", vel),
                           ("rate_before", rate), ("rate_after", rate_after),
                           ("energy", energy(vel))):  # fmt: skip
            out[key].append(value)
    result = {k: np.array(v) for k, v in out.items()}
    result["epsilon"] = vel
    result["initial_energy"] = e0
    return result
