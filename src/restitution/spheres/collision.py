"""Two elastic spheres colliding as a sequence of δ-collisions (thesis ch. 4.4–4.5, 5.2).

Between δ-collisions the motion is exact, not integrated: each centre of mass moves on
a straight line, each sphere rotates rigidly at its constant angular velocity (the
zeroth order (4.32) in the angular momentum that the thesis simulated, ch. 5.2: the
tensor of inertia is the undeformed sphere's, 2MR²/5, and the modes do not feel the
rotation), and each vibrational mode is a free harmonic oscillator,
q(t) = q₀ cos ωt + p₀/(Mω) sin ωt, with the normalisation of :mod:`.lamb_modes` (u
dimensionless, q a length, ∫ρ u·u dV = M).

A δ-collision at the contact point P with the common normal n (from sphere 1 to 2)
changes the relative velocity Ṙ = V₂ − V₁ by C n (4.20), the spin of sphere i by
(−1)^i X_i × μ C n (4.21), X_i = P − C_i, and each mode's momentum by
(−1)^i μ C n·T_i u_iν(X'_i) (4.33), with

    C = −2 n·u / (1 + μ Σ_i (X_i × n)·I_i⁻¹(X_i × n) + μ D),
    D = Σ_i Σ_ν (n·T_i u_iν(X'_i))²/M_i                                  (4.37),

u the relative velocity of the two material points at P before the contact (centres,
rotation and vibration, the numerator of (4.38)). This reverses n·u and conserves the
energy exactly, linear and angular momentum too.

Contact search: :mod:`.contact` gives the signed gap G(t) (G < 0: overlap) with its
minimiser; the search steps in time by bounds on how fast G can fall (see
:func:`collide`), and declares a contact when 0 ≤ G ≤ ``tolerance`` while the surfaces
approach. The collision is over when the centres recede and their distance exceeds
R₁ + R₂ plus the largest displacement the modes can reach (their amplitudes do not
change between δ-collisions), so that no point can touch again.

Units: any consistent set. The thesis' units (5.4)–(5.6) are L = 2R₁R₂/(R₁ + R₂),
c = 2c_t1 c_t2/(c_t1 + c_t2) and M = 2μ; :func:`thesis_units` converts. Two identical
spheres with radii, masses and c_t of 1 are already in them.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import functools
import math
import time

import numba
import numpy as np
import xarray as xr

from . import axisymmetric as axisymmetric_contact
from . import contact
from .surface import mode_set
from .timeline import _rotation, _state, contact_duration, timeline

__all__ = ["collide", "least_gap", "thesis_units"]

SEARCHES = ("bounded", "fixed")
#: Models of the spheres: every mode of the set, or its m = 0 modes about the line of
#: centres (head-on only; :mod:`.axisymmetric`).
MODELS = ("full", "axisymmetric")


def thesis_units(radii, masses, c_t):
    """Radii, masses and c_t in the units (5.4)–(5.6) of the thesis.

    Returns three tuples: R_i/L, M_i/M, c_ti/c with L = 2R₁R₂/(R₁ + R₂),
    M = 2M₁M₂/(M₁ + M₂), c = 2c_t1 c_t2/(c_t1 + c_t2). For R₂ = 2R₁ of one material:
    radii (0.75, 1.5), masses (0.5625, 4.5).
    """
    (r1, r2), (m1, m2), (c1, c2) = radii, masses, c_t
    length, mass, speed = 2 * r1 * r2 / (r1 + r2), 2 * m1 * m2 / (m1 + m2), 2 * c1 * c2 / (c1 + c2)
    return (r1 / length, r2 / length), (m1 / mass, m2 / mass), (c1 / speed, c2 / speed)


@numba.njit(cache=True, nogil=True)
def _contract_free(dt, q, p, mass, omega, harmonic, radial, tangential, s_coef, t_coef,
                   s_rate, t_rate):  # fmt: skip
    """S, T and their rates at time dt after the state (q, p), each mode a free oscillator
    q(t) = q cos ωt + p/(Mω) sin ωt, contracted over the overtones l (no arrays per mode)."""
    s_coef[:] = 0.0
    t_coef[:] = 0.0
    s_rate[:] = 0.0
    t_rate[:] = 0.0
    for i in range(q.shape[0]):
        w = omega[i]
        c, s = math.cos(w * dt), math.sin(w * dt)
        v = p[i] / mass
        qt = q[i] * c + v / w * s
        qdot = v * c - q[i] * w * s
        h = harmonic[i]
        s_coef[h] += qt * radial[i]
        t_coef[h] += qt * tangential[i]
        s_rate[h] += qdot * radial[i]
        t_rate[h] += qdot * tangential[i]


class _Sphere:
    """One sphere's free motion, its modes and the bounds on how fast its surface moves."""

    def __init__(self, modes, mass, c_t, side, axisymmetric=False):
        self.modes, self.mass, self.radius = modes, float(mass), float(modes.radius)
        self.inertia = 0.4 * self.mass * self.radius**2
        self.omega = modes.omega * c_t
        # the surface sums run over the harmonics (n, m), or over n for m = 0 only
        self.harmonic = (modes.n if axisymmetric else modes.harmonic).astype(np.int64)
        self.radial = modes.surface_radial * 1.0
        self.tangential = modes.surface_tangential * 1.0
        # Largest |Σ_m q_m u_m| over the surface per unit |q|₂ of a degenerate (n, l) group:
        # Σ_m |u_m|² = (2n+1)/(4π) (U² + n(n+1) V²) by the addition theorem.
        n = modes.n.astype(float)
        squares = self.radial**2 + n * (n + 1) * self.tangential**2
        self.group_bound = np.sqrt((2 * n + 1) / (4 * np.pi) * squares)
        keys = np.stack([modes.n, modes.l], axis=1)
        _, self.group = np.unique(keys, axis=0, return_inverse=True)
        self.group = self.group.ravel()
        self.n_groups = int(self.group.max()) + 1 if len(modes) else 0
        if axisymmetric:
            self.surface = axisymmetric_contact.axis_surface(max(modes.n_max, 1), self.radius,
                                                             side)  # fmt: skip
        else:
            self.surface = contact.surface_bundle(max(modes.n_max, 1), self.radius, side)
        self.t_ref = 0.0
        self.q = np.zeros(len(modes))
        self.p = np.zeros(len(modes))
        self.centre = np.zeros(3)
        self.velocity = np.zeros(3)
        self.frame = np.eye(3)
        self.spin = np.zeros(3)  # angular velocity
        self._bounds = None

    # -- free motion -----------------------------------------------------------------
    def modes_at(self, t):
        dt = t - self.t_ref
        c, s = np.cos(self.omega * dt), np.sin(self.omega * dt)
        w = np.where(self.omega > 0, self.omega, 1.0)
        q = self.q * c + self.p / (self.mass * w) * s
        qdot = -self.q * w * s + self.p / self.mass * c
        return q, qdot

    def centre_at(self, t):
        return self.centre + self.velocity * (t - self.t_ref)

    def frame_at(self, t):
        if not self.spin.any():  # head-on: no rotation to compose
            return self.frame
        return _rotation(self.spin, t - self.t_ref) @ self.frame

    def advance(self, t):
        """Move the reference time to ``t`` (no change of the motion)."""
        q, qdot = self.modes_at(t)
        self.centre = self.centre_at(t)
        self.frame = self.frame_at(t)
        self.q, self.p = q, qdot * self.mass
        self.t_ref = t

    # -- bounds ------------------------------------------------------------------------
    def amplitudes(self):
        """|c|₂ of each degenerate (n, l) group, c = q + i p/(Mω): the bound on |q(t)|₂."""
        w = np.where(self.omega > 0, self.omega, 1.0)
        c2 = self.q**2 + (self.p / (self.mass * w)) ** 2
        return np.sqrt(np.bincount(self.group, weights=c2, minlength=self.n_groups))

    def kick(self, velocity, spin, p):
        """Set the velocities and mode momenta a δ-collision leaves (at ``t_ref``)."""
        self.velocity, self.spin, self.p = velocity, spin, p
        self._bounds = None

    def bounds(self):
        """Largest displacement, its speed and acceleration anywhere on the surface.

        Sums over the groups of |c|₂ ω^k times the group bound: every mode at its largest
        value in phase, so they hold at all times until the next δ-collision (and are
        computed once per δ-collision: the free motion keeps every |c|).
        """
        if self._bounds is None:
            self._bounds = self._compute_bounds()
        return self._bounds

    def _compute_bounds(self):
        if not len(self.modes):
            return 0.0, 0.0, 0.0
        c = self.amplitudes()
        g = np.bincount(self.group, weights=self.group_bound, minlength=self.n_groups)
        count = np.bincount(self.group, minlength=self.n_groups)
        g = g / np.maximum(count, 1)
        w = np.bincount(self.group, weights=self.omega, minlength=self.n_groups) / np.maximum(
            count, 1
        )
        return float(np.sum(c * g)), float(np.sum(c * g * w)), float(np.sum(c * g * w * w))

    # -- energies ----------------------------------------------------------------------
    def energies(self):
        """Translational, rotational, vibrational kinetic and potential energy."""
        q, qdot = self.q, self.p / self.mass
        return (0.5 * self.mass * float(self.velocity @ self.velocity),
                0.5 * self.inertia * float(self.spin @ self.spin),
                0.5 * self.mass * float(qdot @ qdot),
                0.5 * self.mass * float(np.sum((self.omega * q) ** 2)))  # fmt: skip

    def couplings(self, theta, phi, normal):
        """n·T u_ν(X') of every mode at body angles (θ, φ) for a world normal n (4.33)."""
        if not len(self.modes):
            return np.zeros(0)
        return self.modes.displacement_along(theta, phi, self.frame.T @ normal)


class _Pair:
    """The two spheres and the gap kernels' view of them at a time (the full model)."""

    def __init__(self, first, second):
        self.spheres = (first, second)
        self.inverse_curvature = first.radius * second.radius / (first.radius + second.radius)
        # half the shortest wavelength on either surface, 2πR/(n_max + 1/2): about the
        # width of the narrowest basin of the gap, so the grid finds nearly all of them
        # (a basin it misses is caught at the next overshoot and rolled back)
        self.spacing = min(
            (math.pi * s.radius / (s.modes.n_max + 0.5) for s in (first, second)
             if len(s.modes)), default=0.0)  # fmt: skip
        # basins found missed (rows ξ): every search also descends from them until a
        # δ-collision lands there, so that the replay after a rollback tracks them
        self.watch = np.empty((0, 2))
        self.evaluations = 0

    def set_time(self, t):
        """Update both surface bundles to time ``t``; returns the contact frame (ê, e₁, e₂)."""
        c1, c2 = (s.centre_at(t) for s in self.spheres)
        e = c2 - c1
        e /= np.linalg.norm(e)
        # transverse axes: e₂ along the world z (the rotation axis of the oblique scenes)
        helper = np.array([0.0, 0.0, 1.0]) if abs(e[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        e1 = _cross(helper, e)
        e1 /= np.linalg.norm(e1)
        e2 = _cross(e, e1)
        world = np.stack([e, e1, e2])
        for sphere, centre in zip(self.spheres, (c1, c2), strict=True):
            surf = sphere.surface
            self._place(sphere, surf, centre - c1, world, t)
            if len(sphere.modes):
                _contract_free(t - sphere.t_ref, sphere.q, sphere.p, sphere.mass, sphere.omega,
                               sphere.harmonic, sphere.radial, sphere.tangential, surf.s_coef,
                               surf.t_coef, surf.s_rate, surf.t_rate)  # fmt: skip
        return world, c1, c2

    def _place(self, sphere, surf, offset, world, t):
        """The surface bundle's frame, centre and rigid motion in the contact frame."""
        surf.axes[:] = world @ sphere.frame_at(t)  # rows: ê, e₁, e₂ in body coordinates
        surf.offset[:] = world @ offset
        surf.motion[:3] = world @ sphere.velocity
        surf.motion[3:] = world @ sphere.spin

    def search(self, t, starts):
        """Local minima of g at time ``t``, lowest first: rows (G, ξ₁, ξ₂, dG/dt), the
        contact frame and both centres. Descends from ``starts`` (the previous minima),
        from the watched basins and from a grid over the contact cap."""
        starts = np.concatenate([starts, self.watch])
        world, c1, c2 = self.set_time(t)
        s1, s2 = (s.surface for s in self.spheres)
        undeformed = float(np.linalg.norm(c2 - c1)) - s1.radius - s2.radius
        amp = sum(s.bounds()[0] for s in self.spheres)
        minima, n_eval = self._find(s1, s2, starts, undeformed, amp)
        self.evaluations += n_eval
        if not len(minima):
            raise RuntimeError(f"gap evaluation failed at t = {t:.6g}")
        return minima, world, c1, c2

    def _find(self, s1, s2, starts, undeformed, amp):
        return contact.find_minima(s1, s2, np.ascontiguousarray(starts), _CAP_RINGS,
                                   self.spacing, self.inverse_curvature, undeformed, amp,
                                   _GRID_STARTS, _KEEP_MINIMA)  # fmt: skip

    def delta_collision(self, t, xi, world, mu):
        """Apply a δ-collision at the minimiser ξ; returns its record row."""
        return _delta_collision(self.spheres, self, t, xi, world, mu)

    def watch_basin(self, xi):
        """Descend from ξ in every search from now on (a basin found missed)."""
        self.watch = np.concatenate([np.reshape(xi, (1, 2)), self.watch])[:_WATCHED]

    def touched(self, xi):
        """A δ-collision landed at ξ: stop watching the basins near it."""
        if len(self.watch):
            self.watch = self.watch[np.hypot(*(self.watch - xi).T) > _WATCH_RADIUS]


class _AxisPair(_Pair):
    """The axisymmetric model: surfaces of revolution about the line of centres, minima
    on ρ = |ξ| alone, δ-collisions on whole rings (:mod:`.axisymmetric`)."""

    def _place(self, sphere, surf, offset, world, t):
        surf.centre[0] = world[0] @ offset
        surf.centre[1] = world[0] @ sphere.velocity

    def _find(self, s1, s2, starts, undeformed, amp):
        known = min(axisymmetric_contact.gap(s1, s2, abs(float(r)))[0] for r in starts[:, 0])
        cap = contact.contact_cap(known, undeformed, amp, (s1.radius, s2.radius))
        return axisymmetric_contact.find_minima(s1, s2, cap, _AXIS_POINTS, _KEEP_MINIMA)

    def delta_collision(self, t, xi, world, mu):
        return _ring_collision(self.spheres, self, t, xi, world, mu)


def _pair(spheres, model):
    """The pair of the model (:data:`MODELS`)."""
    return (_AxisPair if model == "axisymmetric" else _Pair)(*spheres)


def _cross(a, b):
    """a × b of two 3-vectors (numpy's cross costs 20 times more on these)."""
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                     a[0] * b[1] - a[1] * b[0]])  # fmt: skip


@functools.lru_cache(maxsize=8)
def _mode_set(omega_max, n_max, sigma, radius):
    """:func:`.mode_set`, built once per set of parameters (the roots and radial functions
    cost about a second at Ω₂₅; the simulator only reads the mode set)."""
    return mode_set(omega_max, n_max=n_max, sigma=sigma, radius=radius)


def _spheres(omega_max, n_max, sigma, radii, masses, c_t, model="full"):
    """The two quiet spheres at the origin, at rest; for the axisymmetric model with their
    polar axes along ±x, the line of centres of a head-on collision."""
    axisymmetric = model == "axisymmetric"
    spheres = []
    for i in range(2):
        modes = _mode_set(omega_max / c_t[i] if omega_max > 0 else 1e-9,  # 1e-9: no modes
                          n_max, sigma[i], radii[i])  # fmt: skip
        if axisymmetric:
            modes = modes.axisymmetric()
        sphere = _Sphere(modes, masses[i], c_t[i], 1.0 - 2.0 * i, axisymmetric)
        if axisymmetric:  # columns: body x, y, z in the world
            sphere.frame = _POLAR_FRAMES[i].copy()
        spheres.append(sphere)
    return spheres


#: Frames of the axisymmetric model: body z along +x (sphere 1) and −x (sphere 2).
_POLAR_FRAMES = (np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]),
                 np.array([[0.0, 0.0, -1.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]]))  # fmt: skip


def least_gap(record, times):
    """The least gap G(t) between the two deformed surfaces, rebuilt from a record.

    Between δ-collisions the motion is free, so the state at any time follows from the
    record of :func:`collide` (``record=True``); G is found by the simulator's search
    (:func:`.contact.find_minima`), each time descending from the minima of the time
    before and from the point the last δ-collision touched. G < 0 is an overlap:
    sampled densely, this audits a collision for contacts its time steps stepped over.

    Returns
    -------
    xarray.Dataset
        ``gap`` G and ``gap_rate`` dG/dt (at the least gap) over ``time``.
    """
    attrs = record.attrs
    times = np.asarray(times, dtype=float)
    n_max = None if attrs["n_max"] < 0 else int(attrs["n_max"])
    spheres = _spheres(float(attrs["omega_max"]), n_max, tuple(attrs["sigma"]),
                       tuple(attrs["radii"]), tuple(attrs["masses"]), tuple(attrs["c_t"]),
                       attrs["model"])  # fmt: skip
    names = ("centre", "centre_velocity", "spin", "frame", "q", "p")
    states = [_state(record, i + 1, times, names) for i in range(2)]
    pair = _pair(spheres, attrs["model"])
    gap, rate = np.empty(times.size), np.empty(times.size)
    starts = np.zeros((1, 2))
    last = np.searchsorted(record.contact_time.values, times, side="right") - 1
    points = record.point.values
    for k, t in enumerate(times):
        for sphere, (st, t_ref) in zip(spheres, states, strict=True):
            sphere.centre, sphere.frame = st["centre"][k], st["frame"][k]
            sphere.q, sphere.t_ref = st["q"][k], float(t_ref[k])
            sphere.kick(st["centre_velocity"][k], st["spin"][k], st["p"][k])
        if last[k] >= 0:  # also from where the last δ-collision touched (G ≈ 0 there)
            world, c1, _ = pair.set_time(float(t))
            xi = (world @ (points[last[k]] - c1))[1:]
            starts = np.concatenate([starts, xi[None, :]])
        minima, _, _, _ = pair.search(float(t), starts)
        gap[k], rate[k] = minima[0, 0], minima[0, 3]
        starts = minima[:, 1:3]
    coords = {"time": ("time", times, {"long_name": "time", "units": "R/c_t"})}
    return xr.Dataset(
        {"gap": ("time", gap, {"long_name": "least gap between the deformed surfaces "
                               "(negative: overlap)", "units": "R"}),
         "gap_rate": ("time", rate, {"long_name": "dG/dt at the least gap",
                                     "units": "c_t"})},
        coords=coords,
    )  # fmt: skip


def _check_pair(name, value):
    pair = tuple(float(x) for x in value)
    if len(pair) != 2 or not all(math.isfinite(x) and x > 0 for x in pair):
        raise ValueError(f"{name} must be two finite positive numbers (got {value!r})")
    return pair


def collide(omega_max, v, *, b=0.0, radii=(1.0, 1.0), n_max=None, sigma=1 / 3,
            initial_excitation=1e-6, seed=0, model="full", record=True, masses=None,
            c_t=(1.0, 1.0), search="bounded", fixed_step=0.1, tolerance=1e-11,
            start_gap=1e-3, max_steps=10**6, progress=None):  # fmt: skip
    """Simulate one collision of two elastic spheres as δ-collisions (thesis ch. 5.2).

    Parameters
    ----------
    omega_max : float
        The mode set Ω_ωmax (Ω_ωmax,nmax with ``n_max``) of each sphere (5.3), ω in the
        units of c_t over those of the radii; ``omega_max=0`` gives rigid spheres.
    v : float
        Approach speed |V₂ − V₁| (> 0), units (5.5).
    b : float
        Impact parameter, 0 ≤ b < R₁ + R₂ (Fig. 5.2).
    radii : pair of float
        The radii in the units (5.4).
    n_max : int or None
        Largest degree n of the mode set.
    sigma : float or pair of float
        Poisson number (of each sphere).
    initial_excitation : float
        RMS of every mode's initial coordinate (a length; the momentum's RMS is Mω
        times it): the tiny random excitation that breaks the symmetry (ch. 5.2 step 1).
    seed : int or numpy.random.SeedSequence
        Seed of that excitation.
    model : {"full", "axisymmetric"}
        The model of the spheres: every mode of the set, or (head-on only, b = 0) the
        modes symmetric about the line of centres, m = 0 about it, with δ-collisions on
        whole rings (:mod:`.axisymmetric`): exact while the collision stays symmetric,
        with a fraction of the modes (37 of 393 at Ω₁₅).
    record : bool
        Also store the time series (:func:`~restitution.spheres.timeline`) and the full
        state after every δ-collision; ``False`` keeps the per-contact scalars only.
    masses : pair of float, optional
        Masses in the units (5.6); default one material, M_i ∝ R_i³.
    c_t : pair of float
        Transversal sound speeds in the units (5.5).
    search : {"bounded", "fixed"}
        "bounded" steps as far as the bounds on the motion allow (below); "fixed" steps by
        ``fixed_step`` times the fastest mode's period and bisects on an overlap, as the
        thesis did (1/10 of the period, ch. 5.2), and can miss contacts.
    tolerance : float
        A contact is declared when 0 ≤ G ≤ ``tolerance`` (a length).
    start_gap : float
        Gap between the undeformed surfaces at t = 0.
    max_steps : int
        Steps of the contact search before the collision is given up (RuntimeError).
    progress : callable, optional
        Called as ``progress(steps, t, n_contacts, gap)`` every 500 steps (for logs).

    Returns
    -------
    xarray.Dataset
        Over ``time`` (with ``record``): centre distance, overlap δ, relative velocity and
        the energies of :func:`~restitution.spheres.timeline`. Over ``contact``, one row
        per δ-collision: ``contact_time``, ``contact_distance``, ``contact_velocity``
        (relative centre velocity along the initial line of centres, after it), C, D,
        the contact point and normal, ``contact_energy`` and (with ``record``) the full
        state after it. Attributes: ``restitution_coefficient`` ε and
        ``tangential_restitution`` β (5.2) about the line of centres at closest approach
        (NaN for b = 0), ``contact_duration`` (between
        the two instants the centre distance equals R₁ + R₂; 0 if it never falls below),
        ``delta_collision_span`` (first to last δ-collision), ``energy_ratio``
        (translational), ``n_contacts``, ``n_steps``, ``n_gap_evaluations``,
        ``energy_error`` (relative), ``overshoots`` (steps that landed in an overlap,
        then went back to the first zero), ``rollbacks`` (δ-collisions undone because
        the overlap found at an overshoot was there before them: the search had not
        tracked its basin), ``wall_time_s``.

    Notes
    -----
    The bounded search. Let Λ bound the relative speed of any two surface points
    (centres, rotation, and the modes' speeds summed at their amplitudes: the amplitudes
    |c| of the free oscillators are constant between δ-collisions, so these bounds hold
    until the next one) and A their relative acceleration. The gap can then fall no
    faster than G(t + s) ≥ G(t) − Λ s, and near the minimiser G(t + s) ≥ G + Ġ s − A s²/2,
    Ġ the exact rate at the minimiser. The step is the larger of the two, so that near a
    contact the gap converges quadratically to zero from above. The second bound assumes
    the minimiser moves smoothly; a step that nevertheless lands in an overlap is
    bisected back to the first zero and counted in ``overshoots``.
    """
    t_start = time.perf_counter()
    v = float(v)
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"v must be a finite positive speed (got {v!r})")
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS} (got {model!r})")
    radii = _check_pair("radii", radii)
    if masses is None:  # one material: M ∝ R³, in the units (5.6)
        cubes = (radii[0] ** 3, radii[1] ** 3)
        unit = 2 * cubes[0] * cubes[1] / (cubes[0] + cubes[1])
        masses = (cubes[0] / unit, cubes[1] / unit)
    masses = _check_pair("masses", masses)
    if np.ndim(sigma) == 0:
        sigma = (sigma, sigma)
    noise = float(initial_excitation)
    if not (math.isfinite(noise) and noise >= 0):
        raise ValueError(f"initial_excitation must be >= 0 (got {initial_excitation!r})")
    c_t = _check_pair("c_t", c_t)
    sigma = tuple(float(x) for x in sigma)
    if not 0 <= b < radii[0] + radii[1]:
        raise ValueError(f"b must be in [0, R1 + R2) = [0, {radii[0] + radii[1]:g}) (got {b!r})")
    if model == "axisymmetric" and b != 0:
        raise ValueError(f"the axisymmetric model is for head-on collisions, b = 0 (got {b!r})")
    if search not in SEARCHES:
        raise ValueError(f"search must be one of {SEARCHES} (got {search!r})")
    if not tolerance > 0:
        raise ValueError(f"tolerance must be > 0 (got {tolerance!r})")
    rng = np.random.default_rng(seed)
    spheres = _spheres(omega_max, n_max, sigma, radii, masses, c_t, model)
    for sphere in spheres:
        # body z axis along the world z: the contact stays on the equator, away from
        # the poles where the harmonics' derivatives are singular
        sphere.q = noise * rng.standard_normal(len(sphere.modes))
        sphere.p = noise * sphere.mass * sphere.omega * rng.standard_normal(len(sphere.modes))
    first, second = spheres
    total_mass = masses[0] + masses[1]
    mu = masses[0] * masses[1] / total_mass
    reach = radii[0] + radii[1] + start_gap
    second.centre = np.array([math.sqrt(reach**2 - b**2), b, 0.0])
    first.velocity = np.array([masses[1] / total_mass * v, 0.0, 0.0])
    second.velocity = np.array([-masses[0] / total_mass * v, 0.0, 0.0])
    pair = _pair(spheres, model)
    omega_top = max((float(s.omega.max()) for s in spheres if len(s.modes)), default=0.0)
    fixed_dt = fixed_step * 2 * math.pi / omega_top if omega_top > 0 else 0.05 * start_gap / v

    def total_energy():
        return sum(sum(s.energies()) for s in spheres)

    e0 = total_energy()
    initial = _snapshot(spheres)
    rdot0 = second.velocity - first.velocity
    rows = []
    t, steps, overshoots, stalls, rollbacks, stuck, front = 0.0, 0, 0, 0, 0, 0, -math.inf
    history = [0.0]  # the times the search stepped to since the last δ-collision
    minima = np.zeros((1, 4))
    while steps < max_steps:
        steps += 1
        if progress is not None and steps % 500 == 0:
            progress(steps, t, len(rows), float(minima[0, 0]))
        minima, world, c1, c2 = pair.search(t, minima[:, 1:3])
        if minima[0, 0] < -tolerance:  # landed in an overlap: back to the first zero
            overshoots += 1
            t_over, g_over = t, float(minima[0, 0])
            t, minima, world, missed = _back_to_contact(pair, history, t, minima, tolerance)
            if missed:  # it overlapped at the last δ-collision already: undo that one
                rollbacks += 1
                # undoing and redoing without getting past the latest miss is a cycle
                stuck = stuck + 1 if t_over <= front else 0
                front = max(front, t_over)
                if stuck > _MAX_ROLLBACKS:
                    raise RuntimeError(f"{stuck} contacts in a row found missed without "
                                       f"getting past t = {front:.12g}")  # fmt: skip
                rows.pop()
                pair.watch_basin(minima[0, 1:3])
                t = _restore(spheres, rows[-1] if rows else None, initial)
                history, stalls = [t], 0
                continue  # on from there, with the missed basin among the starts
            touching = minima[0, 0] <= tolerance and minima[0, 3] < 0
            stalls = stalls + 1 if t <= history[-1] and not touching else 0
            if stalls > _MAX_STALLS:
                raise RuntimeError(
                    f"the contact search stalls at t = {t:.12g}: G stays >= 0 up to this "
                    f"time and jumps to {g_over:.3g} < 0 by t = {t_over:.12g} "
                    "without touching in between (an overlap the search did not track)"
                )
        g, xi, rate = minima[0, 0], minima[0, 1:3], minima[0, 3]
        if g <= tolerance and rate < 0:
            rows.append(pair.delta_collision(t, xi, world, mu))
            history, stalls = [t], 0
            pair.touched(xi)
            continue
        # the end: receding, and farther apart than the modes can reach
        sep = c2 - c1
        amp = sum(s.bounds()[0] for s in spheres)
        if (second.velocity - first.velocity) @ sep > 0 and (
            np.linalg.norm(sep) - radii[0] - radii[1] > amp
        ):
            break
        history.append(t)
        if search == "fixed":
            t = t + fixed_dt
            continue
        t = t + _bounded_step(spheres, minima[:, 0], minima[:, 3])
    else:
        raise RuntimeError(f"no end of the collision within max_steps = {max_steps}")

    rdot = second.velocity - first.velocity
    n_apse = _apse_normal(rows, rdot0)
    epsilon, beta = _restitution(initial, spheres, n_apse, radii, b == 0)
    e1 = total_energy()
    ds = _dataset(rows, initial, spheres, dict(
        restitution_coefficient=epsilon, tangential_restitution=beta,
        energy_ratio=float(rdot @ rdot) / float(rdot0 @ rdot0),
        delta_collision_span=(rows[-1]["time"] - rows[0]["time"]) if rows else 0.0,
        n_contacts=len(rows), n_steps=steps, n_gap_evaluations=pair.evaluations,
        energy_error=(e1 - e0) / e0, overshoots=overshoots, rollbacks=rollbacks,
        n_modes=[len(s.modes) for s in spheres], v=v, b=float(b), radii=list(radii),
        masses=list(masses), c_t=list(c_t), sigma=list(sigma), omega_max=float(omega_max),
        n_max=-1 if n_max is None else int(n_max), initial_excitation=noise, seed=str(seed),
        model=model, search=search, fixed_step=float(fixed_step), tolerance=float(tolerance),
    ))  # fmt: skip
    ds.attrs["contact_duration"] = contact_duration(ds)
    if record:
        ds = ds.merge(timeline(ds))
    else:
        ds = ds.drop_vars([n for n in ds.data_vars if ds[n].dims[-1].startswith("mode")
                           or n in ("centre", "centre_velocity", "spin", "frame")])  # fmt: skip
    ds.attrs["wall_time_s"] = time.perf_counter() - t_start
    return ds


#: The grid over the contact cap: up to this many rings (:func:`contact.hex_rings`).
_CAP_RINGS = contact.hex_rings(24)
_GRID_STARTS = 4
#: Intervals of the grid over the contact cap on which the axisymmetric model looks for
#: the sign changes of g'(ρ).
_AXIS_POINTS = 200
_KEEP_MINIMA = 6
#: δ-collisions undone in a row, each found before the latest miss, before the collision
#: is given up (a cycle: the replay misses the basin again).
_MAX_ROLLBACKS = 50
#: Missed basins every search also descends from, and how near (in ξ) a δ-collision
#: must land to one for it to be dropped.
_WATCHED = 8
_WATCH_RADIUS = 0.02
#: Overshoots in a row whose recovery finds no touching and returns to the start of the
#: step before the collision is given up.
_MAX_STALLS = 5


def _surface_point(sphere, t, theta, phi):
    """World position, and the two tangents, of the material point at (θ, φ)."""
    out = np.empty((3, 3))
    contact.body_point(sphere.surface, theta, phi, out)
    frame = sphere.frame_at(t)
    return sphere.centre_at(t) + frame @ out[0], frame @ out[1], frame @ out[2]


def _bounded_step(spheres, gaps, rates):
    """The step the bounds allow (see :func:`collide`): the larger of the first-order
    step of the least gap and the least second-order step over the local minima."""
    speed = accel = 0.0
    for s in spheres:
        amp, vib, acc = s.bounds()
        w = float(np.linalg.norm(s.spin))
        reach = s.radius + amp
        speed += w * reach + vib
        accel += w * w * reach + 2 * w * vib + acc
    rdot = spheres[1].velocity - spheres[0].velocity
    speed += float(np.linalg.norm(rdot))
    first = max(float(gaps[0]), 0.0) / speed if speed > 0 else math.inf
    second = math.inf
    for g, rate in zip(gaps, rates, strict=True):
        g = max(float(g), 0.0)
        if accel > 0:
            s2 = (rate + math.sqrt(rate * rate + 2 * accel * g)) / accel
        else:
            s2 = g / -rate if rate < 0 else math.inf
        second = min(second, s2)
    step = max(first, second)
    if not math.isfinite(step):
        step = 1.0  # rigid spheres receding: on to the end
    return max(step, 1e-15)


def _back_to_contact(pair, history, t_hi, minima, tolerance):
    """First time in (t_lo, t_hi] at which the surfaces touch while approaching,
    0 ≤ G ≤ ``tolerance`` and dG/dt < 0, given G(t_hi) < 0; t_lo is the latest of the
    times ``history`` (those stepped to since the last δ-collision, that one first) at
    which G ≥ −``tolerance`` with the minima known now.

    A basin the search did not track at the time may already overlap at the last step:
    the minima found at t_hi, tried there, show it, and the bracket moves back. If it
    overlapped at the last δ-collision itself, the contact was missed: it is returned
    there (G < 0) with ``missed`` true, and :func:`collide` undoes that δ-collision.
    Otherwise regula falsi with the Illinois modification (superlinear where plain
    bisection would halve the bracket 30 times), and bisection while the low end still
    touches: just after a δ-collision G(t_lo) ≈ 0 and the surfaces recede there, so a
    secant would only find that same receding contact again. A touching but receding
    point moves the low end up. Every evaluation descends from the minima found at both
    ends (and the pair's watched basins), so that G is the same function of time
    throughout.

    Returns the time, the minima and contact frame there, and ``missed``.
    """
    starts = minima[:, 1:3]
    g_hi = float(minima[0, 0])
    for t_lo in reversed(history):
        found, world, _, _ = pair.search(t_lo, starts)
        starts = np.concatenate([found[:, 1:3], starts])[: 2 * _KEEP_MINIMA]
        if found[0, 0] >= -tolerance:
            break
        t_hi, g_hi = t_lo, float(found[0, 0])
    else:
        return t_lo, found, world, True
    g_lo = float(found[0, 0])
    known = starts
    side = 0
    for _ in range(200):
        if g_lo > tolerance and t_hi - t_lo > 1e-12 * max(1.0, t_hi):
            t_mid = t_hi - g_hi * (t_hi - t_lo) / (g_hi - g_lo)
            if not t_lo < t_mid < t_hi:
                t_mid = 0.5 * (t_lo + t_hi)
        else:
            t_mid = 0.5 * (t_lo + t_hi)
        found, world, _, _ = pair.search(t_mid, starts)
        starts = np.concatenate([found[:, 1:3], known])[: 2 * _KEEP_MINIMA]
        g, rate = float(found[0, 0]), float(found[0, 3])
        if g < 0:
            t_hi, g_hi = t_mid, g
            if side == -1:
                g_lo *= 0.5  # Illinois: the stale end's weight halved
            side = -1
        else:
            if g <= tolerance and rate < 0:
                return t_mid, found, world, False
            t_lo, g_lo = t_mid, g
            if side == 1:
                g_hi *= 0.5
            side = 1
    found, world, _, _ = pair.search(t_lo, starts)
    return t_lo, found, world, False


def _delta_collision(spheres, pair, t, xi, world, mu):
    """Apply one δ-collision at time ``t`` at the minimiser ξ (4.20), (4.21), (4.33), (4.38)."""
    pair.set_time(t)
    work = np.empty((3, 3))
    points, normals, dirs = [], [], []
    for sphere in spheres:
        contact.height(sphere.surface, xi[0], xi[1], work)
        sphere.advance(t)
        theta, phi = sphere.surface.angles
        point, d_theta, d_phi = _surface_point(sphere, t, theta, phi)
        nrm = _cross(d_theta, d_phi)
        nrm /= np.linalg.norm(nrm)
        if nrm @ world[0] < 0:
            nrm = -nrm
        points.append(point)
        normals.append(nrm)
        dirs.append((theta, phi))
    p_contact = 0.5 * (points[0] + points[1])
    n = normals[0] + normals[1]  # equal at the minimiser; average the rounding
    n /= np.linalg.norm(n)
    u = np.zeros(3)
    rot = 1.0
    d_term = 0.0
    coupling = []
    for i, sphere in enumerate(spheres):
        sign = -1.0 if i == 0 else 1.0
        theta, phi = dirs[i]
        arm = p_contact - sphere.centre
        vel = sphere.velocity + _cross(sphere.spin, arm)
        w = sphere.couplings(theta, phi, n)  # n·T u_ν(X')
        vel = vel + n * float(w @ sphere.p) / sphere.mass  # only n·u enters C
        u += sign * vel
        axn = _cross(arm, n)
        rot += mu * float(axn @ axn) / sphere.inertia
        d_term += float(w @ w) / sphere.mass
        coupling.append((w, arm))
    c = -2.0 * float(n @ u) / (rot + mu * d_term)  # (4.38)
    impulse = mu * c  # momentum given to sphere 2 along n
    for i, sphere in enumerate(spheres):
        sign = -1.0 if i == 0 else 1.0
        w, arm = coupling[i]
        sphere.kick(
            sphere.velocity + sign * impulse * n / sphere.mass,
            sphere.spin + sign * _cross(arm, impulse * n) / sphere.inertia,  # (4.21)
            sphere.p + sign * impulse * w,
        )  # (4.33)
    u_after = np.zeros(3)
    for i, sphere in enumerate(spheres):
        sign = -1.0 if i == 0 else 1.0
        w, arm = coupling[i]
        vel = sphere.velocity + _cross(sphere.spin, arm) + n * float(w @ sphere.p) / sphere.mass
        u_after += sign * vel
    return dict(
        time=t, distance=float(np.linalg.norm(spheres[1].centre - spheres[0].centre)),
        velocity=float((spheres[1].velocity - spheres[0].velocity) @ world[0]),
        c=c, d=d_term, point=p_contact, normal=n, separation=float((points[1] - points[0]) @ n),
        normal_velocity=(float(n @ u), float(n @ u_after)),
        energies=np.array([s.energies() for s in spheres]), state=_snapshot(spheres),
    )  # fmt: skip


def _ring_collision(spheres, pair, t, xi, world, mu):
    """One δ-collision of the axisymmetric model at time ``t`` on the ring (or the axis
    point) ρ = ξ₁: the impulse J spread around it (:mod:`.axisymmetric`)."""
    ax = axisymmetric_contact
    for sphere in spheres:
        sphere.advance(t)
    pair.set_time(t)
    rho = abs(float(xi[0]))
    slopes, thetas = [], []
    for sphere in spheres:
        slopes.append(ax.height(sphere.surface, rho)[1])
        thetas.append(float(sphere.surface.angle[0]))
    slope = 0.5 * (slopes[0] + slopes[1])  # equal at the minimiser; average the rounding
    n_axis, n_rho = 1.0 / math.hypot(1.0, slope), -slope / math.hypot(1.0, slope)
    couplings, phi_dot, d_term = [], 0.0, 0.0
    for i, sphere in enumerate(spheres):
        sign = -1.0 if i == 0 else 1.0
        v_rho, v_axis = ax.material_velocity(sphere.surface, thetas[i])
        phi_dot += sign * (n_rho * v_rho + n_axis * v_axis)
        w = np.zeros(len(sphere.modes))
        ax.couplings(sphere.surface, thetas[i], n_rho, n_axis, sphere.harmonic, sphere.radial,
                     sphere.tangential, w)  # fmt: skip
        d_term += float(w @ w) / sphere.mass
        couplings.append(w)
    impulse = -2.0 * phi_dot / (n_axis * n_axis / mu + d_term)
    e = world[0]
    for i, sphere in enumerate(spheres):
        sign = -1.0 if i == 0 else 1.0
        sphere.kick(sphere.velocity + sign * impulse * n_axis / sphere.mass * e, sphere.spin,
                    sphere.p + sign * impulse * couplings[i])  # fmt: skip
    pair.set_time(t)
    phi_after = 0.0
    heights = []
    for i, sphere in enumerate(spheres):
        sign = -1.0 if i == 0 else 1.0
        heights.append(ax.height(sphere.surface, rho)[0])
        v_rho, v_axis = ax.material_velocity(sphere.surface, thetas[i])
        phi_after += sign * (n_rho * v_rho + n_axis * v_axis)
    c1 = spheres[0].centre
    point = c1 + e * 0.5 * (heights[0] + heights[1]) + world[1] * rho
    return dict(
        time=t, distance=float(np.linalg.norm(spheres[1].centre - spheres[0].centre)),
        velocity=float((spheres[1].velocity - spheres[0].velocity) @ e),
        c=impulse * n_axis / mu, d=d_term, point=point, normal=n_axis * e + n_rho * world[1],
        separation=float(heights[1] - heights[0]), normal_velocity=(phi_dot, phi_after),
        energies=np.array([s.energies() for s in spheres]), state=_snapshot(spheres),
    )  # fmt: skip


def _apse_normal(rows, approach):
    """The line of centres at closest approach (unit, from sphere 1 to sphere 2).

    For a grazing collision the line of centres turns while the spheres touch; the
    restitution is measured along it at closest approach, the apse of the relative orbit,
    about which an elastic collision of frictionless bodies reflects the relative
    velocity (so ε = 1 and β = −1 for it). Without a contact: the approach direction.
    """
    if not rows:
        return approach / np.linalg.norm(approach)
    k = int(np.argmin([r["distance"] for r in rows]))
    centres = rows[k]["state"]
    axis = centres[1][2] - centres[0][2]
    return axis / np.linalg.norm(axis)


def _restitution(initial, spheres, n, radii, head_on):
    """Normal and tangential restitution (5.2) about the unit normal ``n``.

    V is the relative velocity of the two points that would touch on rigid spheres,
    V = (V₂ − ω₂ × R₂n) − (V₁ + ω₁ × R₁n), before (t = 0) and after the collision;
    ε = −V′·n / V·n and β = −V′·t / V·t with t the direction of V's tangential part
    before (NaN for a head-on collision: its tangential part is the noise's).
    """

    def contact_velocity(v1, w1, v2, w2):
        return v2 - v1 - _cross(w2, radii[1] * n) - _cross(w1, radii[0] * n)

    before = contact_velocity(initial[0][3], initial[0][4], initial[1][3], initial[1][4])
    after = contact_velocity(spheres[0].velocity, spheres[0].spin, spheres[1].velocity,
                             spheres[1].spin)  # fmt: skip
    epsilon = -float(after @ n) / float(before @ n)
    if head_on:
        return epsilon, math.nan
    tangential = before - float(before @ n) * n
    t = tangential / np.linalg.norm(tangential)
    return epsilon, -float(after @ t) / float(before @ t)


def _restore(spheres, row, initial):
    """Put the spheres back into the state after the δ-collision ``row`` (None: the
    initial state ``initial`` at t = 0); returns that time."""
    t = row["time"] if row is not None else 0.0
    for sphere, (q, p, centre, velocity, spin, frame) in zip(
        spheres, row["state"] if row is not None else initial, strict=True
    ):
        sphere.q, sphere.p, sphere.centre = q.copy(), p.copy(), centre.copy()
        sphere.velocity, sphere.spin, sphere.frame = velocity.copy(), spin.copy(), frame.copy()
        sphere.t_ref = t
        sphere._bounds = None
    return t


def _snapshot(spheres):
    return [(s.q.copy(), s.p.copy(), s.centre.copy(), s.velocity.copy(), s.spin.copy(),
             s.frame.copy()) for s in spheres]  # fmt: skip


def _dataset(rows, initial, spheres, attrs):
    k = len(rows)

    def col(key):
        return np.array([r[key] for r in rows], dtype=float)

    def var(dims, values, long_name, units):
        return dims, values, {"long_name": long_name, "units": units}

    length, speed = "length of the radii", "length over time"
    states = [r["state"] for r in rows]
    data = {
        "contact_time": var("contact", col("time"), "time of the δ-collision", "time"),
        "contact_distance": var(
            "contact", col("distance"), "centre distance |R| at the δ-collision", length
        ),
        "contact_velocity": var(
            "contact",
            col("velocity"),
            "relative centre velocity along the line of centres, after",
            speed,
        ),
        "c": var("contact", col("c"), "C of (4.38): the change of the relative velocity", speed),
        "d": var("contact", col("d"), "D of (4.37)", "1 / mass"),
        "separation": var(
            "contact",
            col("separation"),
            "normal distance of the two surface points at the contact",
            length,
        ),
        "normal_velocity": var(
            ("contact", "side"),
            col("normal_velocity").reshape(k, 2),
            "normal relative velocity of the contact points",
            speed,
        ),
        "point": var(("contact", "xyz"), col("point").reshape(k, 3), "contact point", length),
        "normal": var(
            ("contact", "xyz"),
            col("normal").reshape(k, 3),
            "contact normal, from sphere 1 to sphere 2",
            "1",
        ),
        "contact_energy": var(
            ("contact", "sphere", "part"),
            col("energies").reshape(k, 2, 4),
            "energies after the δ-collision",
            "mass length² / time²",
        ),
    }
    names = ("centre", "centre_velocity", "spin", "frame")
    units = (length, speed, "1 / time", "1")
    shapes = ((3,), (3,), (3,), (3, 3))
    dims = (("xyz",), ("xyz",), ("xyz",), ("xyz", "body"))
    for j, (name, unit, shape, dim) in enumerate(zip(names, units, shapes, dims, strict=True)):
        after = np.array([[st[i][2 + j] for i in range(2)] for st in states]).reshape(k, 2, *shape)
        data[name] = var(("contact", "sphere", *dim), after, f"{name} after the δ-collision", unit)
        start = np.array([initial[i][2 + j] for i in range(2)])
        data[f"initial_{name}"] = var(("sphere", *dim), start, f"{name} at t = 0", unit)
    for i, sphere in enumerate(spheres, start=1):
        mode = f"mode_{i}"
        for j, name in enumerate(("q", "p")):
            unit = length if name == "q" else "mass length / time"
            values = np.array([st[i - 1][j] for st in states]).reshape(k, len(sphere.modes))
            data[f"{name}{i}"] = var(("contact", mode), values,
                                     f"mode {'coordinates' if j == 0 else 'momenta'} of sphere {i} "
                                     "after the δ-collision", unit)  # fmt: skip
            data[f"initial_{name}{i}"] = var(mode, initial[i - 1][j],
                                             f"{name} of sphere {i} at t = 0", unit)  # fmt: skip
        data[f"omega_{i}"] = var(
            mode, sphere.omega, f"angular frequencies of sphere {i}", "1 / time"
        )
        for index in ("n", "m", "l"):
            data[f"{index}_{i}"] = (
                mode,
                getattr(sphere.modes, index),
                {"long_name": f"mode index {index}", "units": "1"},
            )
    parts = ["translation", "rotation", "vibration_kinetic", "vibration_potential"]
    label = {"units": "1"}
    coords = {
        "sphere": ("sphere", [1, 2], label | {"long_name": "sphere (1: the one at the origin)"}),
        "side": ("side", ["before", "after"], label | {"long_name": "before or after the "
                 "δ-collision"}),
        "xyz": ("xyz", ["x", "y", "z"], label | {"long_name": "world axis"}),
        "body": ("body", ["x", "y", "z"], label | {"long_name": "body axis"}),
        "part": ("part", parts, label | {"long_name": "part of the energy"}),
    }  # fmt: skip
    return xr.Dataset(data, coords=coords, attrs=attrs)
