"""The axisymmetric model of a head-on collision (m = 0 modes, ring δ-collisions)."""

import numpy as np
import pytest

from restitution.spheres import axisymmetric as ax
from restitution.spheres import collide, least_gap, mode_set, surface_at, symmetric_energy


def test_the_meridian_curve_is_the_surface_of_the_m0_modes():
    """ρ(θ), z(θ) of the 1D kernel against ModeSet.surface (the full model's surface
    code) with the same m = 0 amplitudes, at any azimuth; derivatives by differences."""
    modes = mode_set(15.0).axisymmetric()
    q = np.random.default_rng(4).normal(0, 3e-3, len(modes))
    surf = ax.axis_surface(modes.n_max, 1.0, 1.0)
    np.add.at(surf.s_coef, modes.n, q * modes.surface_radial)
    np.add.at(surf.t_coef, modes.n, q * modes.surface_tangential)
    theta = np.array([0.05, 0.3, 0.9, 1.6])
    point, _, _ = modes.surface(q, theta, np.full(theta.size, 0.7))
    for k, th in enumerate(theta):
        rho, z, drho, dz = ax.meridian(surf, th, surf.s_coef, surf.t_coef)
        assert rho == pytest.approx(np.hypot(point[k, 0], point[k, 1]), abs=1e-14)
        assert z == pytest.approx(point[k, 2], abs=1e-14)
        h = 1e-6
        up = ax.meridian(surf, th + h, surf.s_coef, surf.t_coef)
        down = ax.meridian(surf, th - h, surf.s_coef, surf.t_coef)
        assert drho == pytest.approx((up[0] - down[0]) / (2 * h), abs=1e-8)
        assert dz == pytest.approx((up[1] - down[1]) / (2 * h), abs=1e-8)


def test_reduces_exactly_to_the_full_model_on_the_axis():
    """Quiet spheres with no noise touch only on the line of centres, where a point
    δ-collision couples to the m = 0 modes alone: the full model (393 modes) and the
    axisymmetric one (37) give the same δ-collisions and ε to rounding."""
    full = collide(15.0, 0.02, initial_excitation=0.0)
    axis = collide(15.0, 0.02, initial_excitation=0.0, model="axisymmetric", record=False)
    assert axis.attrs["n_modes"] == [37, 37] and full.attrs["n_modes"] == [393, 393]
    assert axis.attrs["n_contacts"] == full.attrs["n_contacts"] > 100
    np.testing.assert_allclose(axis.contact_time.values, full.contact_time.values, atol=1e-11)
    np.testing.assert_allclose(axis.c.values, full.c.values, rtol=1e-9)
    eps = "restitution_coefficient"
    assert axis.attrs[eps] == pytest.approx(full.attrs[eps], abs=1e-11)
    # and all of the full model's vibrational energy is in modes symmetric about the
    # line of centres (the projection of symmetric_energy), none of it when rotated away
    energy = symmetric_energy(full)
    np.testing.assert_allclose(energy[:, 1], energy[:, 0], rtol=1e-10)
    assert np.all(symmetric_energy(full, axis=[0.0, 1.0, 0.0])[:, 1] < 0.5 * energy[:, 0])


@pytest.fixture(scope="module")
def rings():
    """Ω25 at v = 0.02: the contact flattens and the δ-collisions move onto rings."""
    return collide(25.0, 0.02, initial_excitation=1e-7, seed=2, model="axisymmetric")


def test_ring_collisions_conserve_energy_and_reverse_the_normal_velocity(rings):
    assert abs(rings.attrs["energy_error"]) < 1e-12
    radius = rings.point.values[:, 1]
    assert np.sum(radius > 1e-3) > 20  # rings, not only the axis point
    before = rings.normal_velocity.sel(side="before").values
    after = rings.normal_velocity.sel(side="after").values
    assert np.all(before < 0)
    np.testing.assert_allclose(after, -before, rtol=1e-10, atol=1e-16)
    # head-on and symmetric: the centres stay on the axis and nothing spins
    assert np.abs(rings.centre.values[..., 1:]).max() == 0
    assert np.abs(rings.spin.values).max() == 0


def test_the_dense_audit_and_the_surface_of_an_axisymmetric_record(rings):
    tol = rings.attrs["tolerance"]
    times = np.arange(0.0, rings.contact_time.values[-1] + 0.2, 2e-3)
    assert least_gap(rings, times).gap.values.min() > -tol
    # the surface of the record is one of revolution about the line of centres (body z)
    t = float(rings.contact_time.values[rings.sizes["contact"] // 2])
    theta = np.full(5, 0.4)
    _, radial = surface_at(rings, 1, t, theta, np.linspace(-3, 3, 5))
    assert np.ptp(radial) < 1e-15 and np.abs(radial).max() > 0


def test_the_axisymmetric_model_is_head_on_only():
    with pytest.raises(ValueError, match="head-on"):
        collide(8.0, 0.02, b=0.3, model="axisymmetric")
