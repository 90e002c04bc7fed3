"""The quasi-static contact of two finite spheres from their modes."""

import numpy as np
import pytest

from restitution.spheres import collide, hertz, quasi_static


def test_the_contact_conditions_hold_and_the_force_grows_with_the_overlap():
    """At Ω₂₀: no ring pulls, the surfaces do not overlap, they touch where a ring
    pushes, and F(δ) increases with δ."""
    delta = np.linspace(0.005, 0.08, 8)
    top = 2.0 * float(hertz.contact_radius(delta.max()))
    rho = quasi_static._rings(20.0, top, 1 / 3, 1.0)
    hessian = 2.0 * quasi_static.compliance(20.0, rho)
    profile = 2.0 * (1.0 - np.sqrt(1.0 - rho * rho))
    for d in delta:
        p = quasi_static._solve(hessian, profile - d)
        gap = hessian @ p + profile - d
        assert p.min() >= 0 and gap.min() > -1e-9
        assert np.all(np.abs(gap[p > 1e-6 * p.max()]) < 1e-7 * d)
    force = quasi_static.contact_force(delta, 20.0)
    assert np.all(np.diff(force) > 0)


def test_the_compliance_is_the_static_response_of_the_modes():
    """C is symmetric positive semi-definite, and C₀₀ is Σ φ_ν(0)²/(Mω²) over the
    m = 0 modes (their axial surface displacement at the pole)."""
    from restitution.spheres.collision import _mode_set

    c = quasi_static.compliance(15.0, np.array([0.0, 0.05, 0.1]))
    np.testing.assert_allclose(c, c.T, rtol=1e-13)
    assert np.linalg.eigvalsh(c).min() > -1e-12 * c.max()
    modes = _mode_set(15.0, None, 1 / 3, 1.0).axisymmetric()
    pole = modes.surface_radial * np.sqrt((2 * modes.n + 1) / (4 * np.pi))
    assert c[0, 0] == pytest.approx(np.sum(pole**2 / modes.omega**2), rel=1e-12)


def test_more_modes_make_a_softer_contact():
    """Each added mode adds a positive term to C: at the same overlap Ω₄₀ pushes back
    less than Ω₂₀, and both more than Hertz' half-space at these a/R."""
    delta = np.array([0.02, 0.05])
    f20, f40 = (quasi_static.contact_force(delta, w) for w in (20.0, 40.0))
    assert np.all(f40 < f20)
    assert np.all(f40 > hertz.force(delta))


@pytest.mark.parametrize(("v", "slack"), [(0.02, 0.01), (0.1, 0.02)])
def test_the_quasi_static_contact_explains_the_delta_collision_duration(v, slack):
    """At Ω₂₀ the axisymmetric δ-collision model and the quasi-static contact of the same
    modes last alike (the δ-collision one 0.3 % and 1.3 % longer at v = 0.02 and 0.1, the
    modes' inertia), while both fall 12–16 % short of Hertz: the shortfall is the
    truncated static compliance, not the dynamics."""
    record = collide(20.0, v, initial_excitation=0.0, model="axisymmetric")
    dynamic = record.attrs["contact_duration"]
    static = quasi_static.contact_duration(v, 20.0)
    deficit = 1 - dynamic / float(hertz.contact_duration(v))
    assert abs(dynamic / static - 1) < slack < 0.2 * deficit


def test_the_quasi_static_pulse_leaves_more_than_hertz_pulse():
    """At Ω₄₀ the finite spheres' pulse (10 % shorter than Hertz') leaves 2.5–4 times the
    first-order energy of Hertz' pulse at v = 0.02 and 0.1 (measured 2.6 and 3.5), and
    the overlap table is fine enough: 96 against 192 overlaps agree to 5 %."""
    from restitution.spheres import first_order

    for v in (0.02, 0.1):
        fine = quasi_static.vibrational_energy(v, 40.0)
        coarse = quasi_static.vibrational_energy(v, 40.0, points=96)
        assert coarse == pytest.approx(fine, rel=0.05)
        hertz_pulse = float(first_order.vibrational_energy(v, 40.0).sum())
        assert 2.5 < fine / hertz_pulse < 4.0


def test_the_extrapolation_recovers_a_power_law_approach():
    """c + Aω^(−p) through three points is recovered exactly; values that do not approach
    a limit (not monotone, or flattening like no power ≥ 1/4) give NaN."""
    w = np.array([40.0, 60.0, 100.0, 150.0])
    c, a, p = quasi_static.extrapolate(w, 0.06 + 3.0 * w**-1.3)
    assert (c, a, p) == pytest.approx((0.06, 3.0, 1.3), rel=1e-9)
    assert np.isnan(quasi_static.extrapolate(w, np.array([0.1, 0.08, 0.09, 0.07]))[0])
    assert np.isnan(quasi_static.extrapolate(w, 1.0 - 0.001 * w)[0])
    assert np.isnan(quasi_static.extrapolate(w, 0.05 + 0.5 * w**-0.1)[0])


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="delta"):
        quasi_static.contact_force([0.0], 20.0)
    with pytest.raises(ValueError, match="rho"):
        quasi_static.compliance(20.0, np.array([1.2]))
    with pytest.raises(ValueError, match="v must"):
        quasi_static.contact_duration(-0.1, 20.0)
    with pytest.raises(ValueError, match="v must"):
        quasi_static.vibrational_energy(float("nan"), 20.0)
