"""The two-sphere δ-collision simulator (thesis ch. 4.4–4.6, 5.2)."""

import numpy as np
import pytest
from scipy.optimize import brentq

from restitution.spheres import mode_set
from restitution.spheres.collision import _back_to_contact, collide, thesis_units

FEW = dict(seed=3)  # with omega_max = 8: 64 modes per sphere, n ≤ 5


@pytest.fixture(scope="module")
def oblique():
    """An oblique collision with a visible initial excitation (so that it rotates)."""
    return collide(8.0, 0.05, b=0.6, initial_excitation=1e-4, **FEW)


def test_rigid_spheres_reflect_specularly():
    """No modes: one δ-collision, ε = 1, the normal component reversed (ch. 4.4)."""
    head_on = collide(0, 0.1)
    assert head_on.attrs["n_contacts"] == 1
    assert head_on.attrs["restitution_coefficient"] == pytest.approx(1.0, abs=1e-14)
    b = 1.2
    ds = collide(0, 0.1, b=b)
    assert ds.attrs["n_contacts"] == 1
    n = ds.normal.values[0]
    assert n[1] == pytest.approx(b / 2, abs=1e-6)  # the line of centres at contact
    v0 = ds.initial_centre_velocity.values[1] - ds.initial_centre_velocity.values[0]
    v1 = ds.centre_velocity.values[0, 1] - ds.centre_velocity.values[0, 0]
    np.testing.assert_allclose(v1, v0 - 2 * (v0 @ n) * n, atol=1e-15)
    np.testing.assert_allclose(ds.spin.values, 0.0, atol=1e-15)  # X ∥ n for spheres
    # frictionless and elastic: ε = 1 and the tangential velocity kept, β = −1 (5.2)
    assert ds.attrs["restitution_coefficient"] == pytest.approx(1.0, abs=1e-12)
    assert ds.attrs["tangential_restitution"] == pytest.approx(-1.0, abs=1e-12)
    assert np.isnan(head_on.attrs["tangential_restitution"])  # no tangential part


def _totals(ds, masses=(1.0, 1.0), radii=(1.0, 1.0)):
    """Energy, momentum and angular momentum after every δ-collision, and initially."""
    m = np.array(masses)[:, None]
    inertia = 0.4 * np.array(masses) * np.array(radii) ** 2
    energy = ds.contact_energy.sum(("sphere", "part")).values
    momentum = (m * ds.centre_velocity).sum("sphere").values
    orbital = np.cross(ds.centre.values, m * ds.centre_velocity.values).sum(axis=1)
    angular = orbital + (inertia[:, None] * ds.spin.values).sum(axis=1)
    p0 = (m * ds.initial_centre_velocity.values).sum(axis=0)
    l0 = np.cross(ds.initial_centre.values, m * ds.initial_centre_velocity.values).sum(axis=0)
    return energy, momentum, angular, p0, l0


def test_energy_and_momenta_are_conserved(oblique):
    """Every δ-collision conserves the total energy (translation, rotation, vibration) to
    rounding, and linear and angular momentum of the pair."""
    energy, momentum, angular, p0, l0 = _totals(oblique)
    e0 = 0.5 * float(np.sum(oblique.initial_centre_velocity.values**2))  # unit masses
    for i in (1, 2):
        q, p, w = (oblique[f"{k}{i}"].values for k in ("initial_q", "initial_p", "omega_"))
        e0 += 0.5 * float(np.sum(p**2 + (w * q) ** 2))
    assert oblique.attrs["n_contacts"] > 10
    assert np.max(np.abs(energy / e0 - 1)) < 1e-13
    assert abs(oblique.attrs["energy_error"]) < 1e-13
    np.testing.assert_allclose(momentum, np.broadcast_to(p0, momentum.shape), atol=1e-15)
    np.testing.assert_allclose(angular, np.broadcast_to(l0, angular.shape), atol=1e-14)
    # the collision rotates the spheres a little (frictionless: through the deformation)
    assert np.max(np.abs(oblique.spin.values)) > 0


def test_each_delta_collision_reverses_the_normal_velocity(oblique):
    """(4.38) makes the contact points' normal relative velocity change sign (the 3D form
    of (4.8)), approaching before."""
    before = oblique.normal_velocity.sel(side="before").values
    after = oblique.normal_velocity.sel(side="after").values
    assert np.all(before < 0)
    np.testing.assert_allclose(after, -before, rtol=1e-10, atol=1e-16)


def _state(ds, t, i):
    """Sphere i's mode coordinates, centre and frame at time t, evolved here from the
    dataset's last δ-collision before t (an independent free evolution)."""
    times = ds.contact_time.values
    k = np.searchsorted(times, t, side="right") - 1
    tag = f"{i + 1}"
    if k < 0:
        q, p = ds[f"initial_q{tag}"].values, ds[f"initial_p{tag}"].values
        centre, vel = ds.initial_centre.values[i], ds.initial_centre_velocity.values[i]
        spin, frame, t0 = ds.initial_spin.values[i], ds.initial_frame.values[i], 0.0
    else:
        q, p = ds[f"q{tag}"].values[k], ds[f"p{tag}"].values[k]
        centre, vel = ds.centre.values[k, i], ds.centre_velocity.values[k, i]
        spin, frame, t0 = ds.spin.values[k, i], ds.frame.values[k, i], times[k]
    dt = t - t0
    w = ds[f"omega_{tag}"].values
    mass = ds.attrs["masses"][i]
    q_t = q * np.cos(w * dt) + p / (mass * w) * np.sin(w * dt)
    angle = np.linalg.norm(spin) * dt
    if angle > 0:
        from scipy.spatial.transform import Rotation

        frame = Rotation.from_rotvec(spin * dt).as_matrix() @ frame
    return q_t, centre + vel * dt, frame


def _penetration(ds, t, modes, n=41, half_width=0.35, towards=None):
    """Least radial clearance of sphere 1's surface points from sphere 2's surface.

    Sphere 1 sampled densely (a grid of body angles around the contact); for each point
    x, sphere 2's surface point in the direction of x is found by a fixed-point iteration
    on its body angles with :meth:`ModeSet.surface` — no part of the simulator's gap.
    """
    (q1, c1, f1), (q2, c2, f2) = (_state(ds, t, i) for i in range(2))
    (r1, r2) = ds.attrs["radii"]
    axis = (c2 - c1) if towards is None else (towards - c1)
    d1 = f1.T @ (axis / np.linalg.norm(axis))  # the centre of the grid, body frame
    th0, ph0 = np.arccos(d1[2]), np.arctan2(d1[1], d1[0])
    th, ph = np.meshgrid(th0 + np.linspace(-half_width, half_width, n),
                         ph0 + np.linspace(-half_width, half_width, n))  # fmt: skip
    p1, _, _ = modes[0].surface(q1 / r1, th.ravel(), ph.ravel())
    x = c1 + (r1 * p1) @ f1.T
    rel = (x - c2) @ f2  # body frame of sphere 2
    dist = np.linalg.norm(rel, axis=1)
    target = rel / dist[:, None]
    th2, ph2 = np.arccos(target[:, 2]), np.arctan2(target[:, 1], target[:, 0])
    for _ in range(30):  # aim sphere 2's surface point at x: correct the angles
        p2, _, _ = modes[1].surface(q2 / r2, th2, ph2)
        got = p2 / np.linalg.norm(p2, axis=1)[:, None]
        th2 += np.arccos(np.clip(target[:, 2], -1, 1)) - np.arccos(np.clip(got[:, 2], -1, 1))
        ph2 += np.arctan2(target[:, 1], target[:, 0]) - np.arctan2(got[:, 1], got[:, 0])
    p2, _, _ = modes[1].surface(q2 / r2, th2, ph2)
    return float(np.min(dist - r2 * np.linalg.norm(p2, axis=1)))


def test_no_interpenetration_by_dense_independent_sampling():
    """At every δ-collision the surfaces touch to the tolerance and do not overlap, and
    between δ-collisions they are apart (41 × 41 points of sphere 1 near the contact)."""
    ds = collide(8.0, 0.05, initial_excitation=1e-4, **FEW)
    modes = [mode_set(8.0, radius=1.0)] * 2
    times, points = ds.contact_time.values, ds.point.values
    at_contacts = [_penetration(ds, t, modes, half_width=0.01, towards=x)
                   for t, x in zip(times[::3], points[::3], strict=True)]  # fmt: skip
    wide = [_penetration(ds, t, modes) for t in times[::3]]
    between = [_penetration(ds, t, modes) for t in 0.5 * (times[1::3] + times[:-1:3])]
    assert min(at_contacts + wide + between) > -1e-9
    # touching, within the fine grid's resolution (spacing 5e-4: gap ≲ 1e-7 at a node)
    assert max(np.abs(at_contacts)) < 2e-7


def test_the_dense_audit_of_the_least_gap(oblique):
    """Rebuilt from the record, G is zero to the tolerance at every δ-collision, never
    below −tolerance between them (sampled every 1e-3, rotation included), and equals
    a direct evaluation of the surfaces' clearance where they are apart."""
    from restitution.spheres import least_gap

    tol = oblique.attrs["tolerance"]
    at = least_gap(oblique, oblique.contact_time.values)
    assert np.abs(at.gap.values).max() <= tol
    assert np.all(at.gap_rate.values > 0)  # the record is the state after: receding
    times = np.arange(0.0, oblique.contact_time.values[-1] + 0.2, 1e-3)
    dense = least_gap(oblique, times)
    assert dense.gap.values.min() > -tol
    assert dense.gap.values.max() > 1e-3  # it does see them apart
    # where the spheres are apart, the radial clearance of the independent sampler is
    # an upper bound of the least vertical gap, and close to it near the line of centres
    modes = [mode_set(8.0, radius=1.0)] * 2
    t_apart = 0.5 * (oblique.contact_time.values[-1] + times[-1])
    g = float(least_gap(oblique, [t_apart]).gap.values[0])
    clearance = _penetration(oblique, t_apart, modes)
    assert g <= clearance + 1e-9 and clearance < g * 1.05
    # and the audit sees the contacts a search steps over (fixed steps of 3 periods)
    coarse = collide(8.0, 0.05, search="fixed", fixed_step=3.0, **FEW)
    times = np.arange(0.0, coarse.contact_time.values[-1] + 0.2, 1e-3)
    assert least_gap(coarse, times).gap.values.min() < -1e-3


def test_the_fixed_step_misses_contacts():
    """The thesis' search (fixed steps, here a whole period of the fastest mode) steps over
    contacts that the bounded search finds; the bounded one never lands in an overlap."""
    bounded = collide(8.0, 0.05, **FEW)
    coarse = collide(8.0, 0.05, search="fixed", fixed_step=1.0, **FEW)
    assert bounded.attrs["overshoots"] == 0
    assert coarse.attrs["n_contacts"] < bounded.attrs["n_contacts"]
    eps = "restitution_coefficient"
    assert abs(coarse.attrs[eps] - bounded.attrs[eps]) > 1e-4


def test_slow_collisions_last_as_long_at_every_velocity():
    """Few modes, low velocity (ch. 4.6, Fig. 5.5): with the excitation scaled with v, the
    contact times scale out: v = 0.001 and 0.01 give the same duration and ε."""
    runs = [collide(8.0, v, initial_excitation=1e-6 * v, seed=3) for v in (0.001, 0.01)]
    slow, fast = runs
    assert slow.attrs["n_contacts"] == fast.attrs["n_contacts"]
    eps, tau = "restitution_coefficient", "contact_duration"
    assert slow.attrs[tau] == pytest.approx(fast.attrs[tau], rel=1e-3)
    assert slow.attrs[eps] == pytest.approx(fast.attrs[eps], abs=1e-4)


def _breathing_reference(v, omega_max):
    """Two spheres with only their n = 0 (breathing) modes, head-on, as a 1D problem:
    the gap on the axis is |R| − 2 + Σ q u, u = U(1) Y₀₀, solved on a dense time grid with
    brentq, δ-collisions by (4.38) with X × n = 0 (the rods' scheme of ch. 4.1)."""
    modes = mode_set(omega_max, n_max=0)
    u = modes.surface_radial / np.sqrt(4 * np.pi)
    w = modes.omega
    q = [np.zeros(len(u)), np.zeros(len(u))]
    p = [np.zeros(len(u)), np.zeros(len(u))]
    mu, distance, rdot, t0 = 0.5, 2.0 + 1e-3, -v, 0.0
    times = []

    def gap(t, state):
        (qa, pa), (qb, pb), r0, t_ref = state
        dt = t - t_ref
        disp = sum(float(np.sum((qq * np.cos(w * dt) + pp / w * np.sin(w * dt)) * u))
                   for qq, pp in ((qa, pa), (qb, pb)))  # fmt: skip
        return r0 + rdot * dt - 2.0 - disp  # both surfaces bulge towards the other

    for _ in range(10_000):
        state = ((q[0], p[0]), (q[1], p[1]), distance, t0)
        grid = t0 + np.arange(1, 20_000) * (2 * np.pi / w.max()) / 400
        values = np.array([gap(t, state) for t in grid[:4000]])
        crossing = np.flatnonzero(values < 0)
        if rdot > 0 and crossing.size == 0:
            break
        j = crossing[0]
        tc = brentq(gap, grid[j - 1] if j else t0 + 1e-12, grid[j], args=(state,), xtol=1e-15)
        dt = tc - t0
        for i in range(2):
            q[i], p[i] = (q[i] * np.cos(w * dt) + p[i] / w * np.sin(w * dt),
                          p[i] * np.cos(w * dt) - w * q[i] * np.sin(w * dt))  # fmt: skip
        distance += rdot * dt
        # normal relative velocity of the contact points (n = +x from 1 to 2)
        un = rdot - float(np.sum(p[0] * u)) - float(np.sum(p[1] * u))
        d = 2 * float(np.sum(u * u))
        c = -2 * un / (1 + mu * d)
        rdot += c
        for i in range(2):
            p[i] = p[i] - mu * c * u  # both modes are compressed by the push
        t0 = tc
        times.append(tc)
    return np.array(times), rdot / v


def test_breathing_modes_reduce_to_the_one_dimensional_scheme():
    """The one-dimensional limit: with the n = 0 modes only, the spheres stay spherical and
    touch on the axis, and the simulator reproduces the 1D δ-collision scheme (ch. 4.1)
    contact by contact."""
    ds = collide(20.0, 0.05, n_max=0, initial_excitation=0.0)
    times, epsilon = _breathing_reference(0.05, 20.0)
    assert ds.attrs["n_contacts"] == len(times) > 1
    np.testing.assert_allclose(ds.contact_time.values, times, atol=1e-9)
    assert ds.attrs["restitution_coefficient"] == pytest.approx(epsilon, abs=1e-9)


def test_thesis_units_of_unequal_spheres():
    """R₂ = 2R₁ of one material in the units (5.4)–(5.6): radii 3/4 and 3/2."""
    radii, masses, speeds = thesis_units((1.0, 2.0), (1.0, 8.0), (1.0, 1.0))
    assert radii == pytest.approx((0.75, 1.5))
    assert masses == pytest.approx((0.5625, 4.5))
    assert speeds == pytest.approx((1.0, 1.0))


class _GapInTime:
    """A stand-in pair whose least gap is G(t) = t₀ − t, approaching, with a second
    basin the search only finds from the start (1, 1): G = t₁ − t, deeper and earlier."""

    def __init__(self, t0, t1):
        self.t0, self.t1 = t0, t1

    def search(self, t, starts):
        rows = [[self.t0 - t, 0.0, 0.0, -1.0]]
        if any(np.allclose(s, 1.0) for s in starts):
            rows.append([self.t1 - t, 1.0, 1.0, -1.0])
        rows.sort()
        return np.array(rows), np.eye(3), None, None


def test_the_contact_search_goes_back_to_a_basin_it_did_not_track():
    """The overshoot at t = 1 reveals a basin that crossed zero at t₁ = 0.5, before the
    last two steps (0.6, 0.8) whose searches missed it: the recovery returns to t₁, not
    to a zero after 0.8. If it already overlapped at the last δ-collision (t = 0), the
    contact is reported as missed there."""
    pair = _GapInTime(t0=0.9, t1=0.5)
    minima = np.array([[-0.5, 1.0, 1.0, -1.0], [0.1, 0.0, 0.0, -1.0]])
    t, found, _, missed = _back_to_contact(pair, [0.0, 0.6, 0.8], 1.0, minima, 1e-11)
    assert not missed
    assert t == pytest.approx(0.5, abs=1e-11)
    assert found[0, 1] == 1.0
    pair = _GapInTime(t0=0.9, t1=-0.1)
    minima[0, 0] = -1.1
    t, found, _, missed = _back_to_contact(pair, [0.0, 0.6, 0.8], 1.0, minima, 1e-11)
    assert missed and t == 0.0 and found[0, 0] == pytest.approx(-0.1)


def test_unequal_spheres_lose_more_than_equal_ones():
    """R₂ = 2R₁ at v = 0.1 (ch. 5.3.2): the energy is kept, and ε is lower than for two
    equal spheres with the same mode set (thesis: 0.9645 against 0.9848 with Ω₂₀, Ω₁₅)."""
    radii, masses, _ = thesis_units((1.0, 2.0), (1.0, 8.0), (1.0, 1.0))
    unequal = collide(8.0, 0.1, radii=radii, seed=1, record=False)
    equal = collide(8.0, 0.1, seed=1, record=False)
    assert abs(unequal.attrs["energy_error"]) < 1e-12
    assert unequal.attrs["n_modes"][1] > unequal.attrs["n_modes"][0]  # the larger is softer
    assert unequal.attrs["restitution_coefficient"] < equal.attrs["restitution_coefficient"] - 0.01


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(v=0.0), "v must be"),
        (dict(v=0.1, b=2.5), "b must be in"),
        (dict(v=0.1, radii=(1.0, -1.0)), "radii must be"),
        (dict(v=0.1, search="adaptive"), "search must be"),
        (dict(v=0.1, model="hertz"), "model must be"),
        (dict(v=0.1, initial_excitation=-1.0), "initial_excitation must be"),
    ],
)
def test_bad_input_is_refused(kwargs, match):
    with pytest.raises(ValueError, match=match):
        collide(8.0, **kwargs)


def test_the_record_of_the_public_api(oblique):
    """collide(omega_max, v, ...) returns the time series and the attributes its contract
    names; the contact duration is the time between the instants |R| = R₁ + R₂, which
    the time series confirms; one material by default (M ∝ R³ in the units 5.6)."""
    for name in ("distance", "overlap", "velocity", "energy"):
        assert oblique[name].dims[0] == "time"
    for name in ("restitution_coefficient", "contact_duration", "n_contacts",
                 "energy_error", "wall_time_s"):  # fmt: skip
        assert name in oblique.attrs
    inside = oblique.time.values[oblique.overlap.values > 0]
    assert inside[-1] - inside[0] == pytest.approx(oblique.attrs["contact_duration"],
                                                   abs=3 * np.diff(oblique.time).max())  # fmt: skip
    slim = collide(0, 0.1, radii=(0.75, 1.5), record=False)
    assert slim.attrs["masses"] == pytest.approx([0.5625, 4.5])
    assert "time" not in slim.dims and "q1" not in slim


def test_timeline_rebuilds_the_motion_between_delta_collisions(oblique):
    """`timeline` agrees with the independent free evolution `_state` at times between
    δ-collisions, keeps the total energy to 1e-12 and equals the record at its δ-collisions."""
    from restitution.spheres import timeline

    times = np.sort(np.random.default_rng(5).uniform(0, 1.5 * oblique.contact_time.values[-1], 40))
    tl = timeline(oblique, times)
    for j, t in enumerate(times):
        centres = [_state(oblique, t, i)[1] for i in range(2)]
        assert tl.distance.values[j] == pytest.approx(np.linalg.norm(centres[1] - centres[0]),
                                                      rel=1e-13)  # fmt: skip
        q_t, _, _ = _state(oblique, t, 0)
        potential = 0.5 * np.sum((oblique.omega_1.values * q_t) ** 2)
        assert tl.energy.sel(sphere=1, part="vibration_potential").values[j] == pytest.approx(
            potential, rel=1e-10, abs=1e-20
        )
    full = timeline(oblique)
    total = full.energy.sum(("sphere", "part")).values
    assert np.ptp(total) <= 1e-12 * total.mean()
    at = np.searchsorted(full.time.values, oblique.contact_time.values)
    np.testing.assert_allclose(full.energy.values[at], oblique.contact_energy.values, rtol=1e-12,
                               atol=1e-22)  # fmt: skip


def test_few_modes_at_low_velocity_are_harmonic():
    """Ch. 4.6, Fig. 5.4 (the thesis' set Ω₂₅,₁₀, v = 0.01): the contact stays at one
    point on the line of centres, and E_tot − E_kin (taken halfway between δ-collisions,
    where it is constant) follows a δ^a law with a within 0.15 of the harmonic 2, far
    from Hertz' 5/2: a fit by δ² leaves less than half the rms residual of one by
    δ^{5/2}."""
    from scipy.optimize import minimize_scalar

    from restitution.spheres import timeline

    record = collide(25.0, 0.01, n_max=10, initial_excitation=1e-7, seed=1)  # scene "harmonic"
    lateral = np.hypot(record.point.values[:, 1], record.point.values[:, 2])
    assert lateral.max() < 1e-3
    times = record.contact_time.values
    tl = timeline(record, 0.5 * (times[1:] + times[:-1]))
    inside = tl.overlap.values > 0
    delta, potential = tl.overlap.values[inside], tl.potential.values[inside]

    def residual(a):
        x = delta**a
        return np.sqrt(np.mean((potential - (x @ potential) / (x @ x) * x) ** 2))

    best = minimize_scalar(residual, bounds=(1.0, 3.0), method="bounded").x
    assert best == pytest.approx(2.0, abs=0.15)
    assert residual(2.0) < 0.5 * residual(2.5)
