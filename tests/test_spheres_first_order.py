"""The first-order model: the Hertz pulse drives the free modes (Rayleigh's estimate)."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from restitution.spheres import first_order, hertz, mode_set


@pytest.mark.parametrize("t", [np.array([0.0, 0.3, 0.55, 1.0]), np.linspace(0.0, 1.0, 4)],
                         ids=["unequal steps", "equal steps"])  # fmt: skip
def test_fourier_integral_is_exact_for_piecewise_linear_functions(t):
    """∫₀¹ f(t) e^{iωt} dt of a piecewise linear f on three panels, at ω dt from 1e-5 to
    far beyond 1, against scipy's QAWO quadrature of the cosine and sine parts (equal
    steps take the path with one pair of panel weights per mode)."""
    from scipy.integrate import quad

    f = np.array([0.2, 1.0, -0.4, 0.7])
    omega = np.array([1e-5, 0.05, 0.7, 40.0, 900.0])
    got = first_order._fourier(np.tile(f, (omega.size, 1)), t, omega)

    def line(s):
        return np.interp(s, t, f)

    panels = list(zip(t[:-1], t[1:], strict=True))
    for w, value in zip(omega, got, strict=True):
        re = sum(quad(line, a, b, weight="cos", wvar=w)[0] for a, b in panels)
        im = sum(quad(line, a, b, weight="sin", wvar=w)[0] for a, b in panels)
        assert value == pytest.approx(complex(re, im), rel=1e-12, abs=1e-15)


def test_the_pulse_is_hertz_collision():
    t, delta, force = first_order.hertz_pulse(0.05)
    assert t[-1] == pytest.approx(hertz.contact_duration(0.05), rel=1e-14)
    assert delta.max() == pytest.approx(hertz.max_overlap(0.05), rel=1e-5)
    assert abs(delta[-1]) < 1e-9 * delta.max()
    np.testing.assert_allclose(force, hertz.force(delta), rtol=1e-15)


def test_the_scaled_unit_pulse_is_the_integrated_collision():
    """The pulse scaled from the one dimensionless collision equals μδ̈ = −F(δ) solved
    directly (DOP853) for unequal spheres (R₂ = 2R₁, c_t √1.3 in the contact)."""
    keys = dict(radii=(0.75, 1.5), masses=(0.5625, 4.5), c_t=(1.3**0.5, 1.3**0.5))
    t, delta, _ = first_order.hertz_pulse(0.1, points=801, **keys)
    mu = 0.5625 * 4.5 / (0.5625 + 4.5)
    sol = solve_ivp(lambda _, y: [y[1], -float(hertz.force(y[0], **keys)) / mu],
                    (0.0, t[-1]), [0.0, 0.1], method="DOP853", t_eval=t, rtol=1e-12,
                    atol=1e-16, first_step=1e-6 * t[-1])  # fmt: skip
    np.testing.assert_allclose(delta, np.maximum(sol.y[0], 0.0), rtol=0, atol=1e-10 * delta.max())


def test_the_amplitude_kernel_matches_the_numpy_fourier_integral():
    """The fused numba kernel (coupling interpolation, force, phase recurrence) against
    Q_ν(t) = −F(t) w_ν(a(t)) built in numpy and integrated by :func:`_fourier`."""
    modes = mode_set(20.0).axisymmetric()
    t, delta, force = first_order.hertz_pulse(0.1, points=2001)
    a = hertz.contact_radius(delta)
    _, energy = first_order._sphere_energy(20.0, 1 / 3, 1.0, 1.0, t, force, a)
    q = -force[None, :] * first_order._disc_couplings(modes, a)
    reference = 0.5 * np.abs(first_order._fourier(q, t, modes.omega)) ** 2
    # the kernel interpolates w_ν(a) in a table of 257 radii, the reference does not:
    # that moves the modes that keep little (by cancellation in their integral) most
    np.testing.assert_allclose(energy, reference, rtol=1e-3, atol=1e-6 * reference.max())
    assert energy.sum() == pytest.approx(reference.sum(), rel=1e-5)


def test_disc_couplings_tend_to_the_pole_value_and_fall_for_fine_modes():
    modes = mode_set(30.0).axisymmetric()
    small, large = first_order._disc_couplings(modes, np.array([1e-6, 0.3])).T
    pole = modes.surface_radial * np.sqrt((2 * modes.n + 1) / (4 * math.pi))
    np.testing.assert_allclose(small, pole, rtol=1e-9)
    fine = modes.n >= 15
    assert np.all(np.abs(large[fine]) < 0.3 * np.abs(pole[fine]))


def test_kept_energy_is_that_of_a_driven_oscillator():
    """The lowest mode driven by Q(t) = −F(t) w(a(t)), integrated as M(q̈ + ω²q) = Q
    (scipy's DOP853 from rest): its final energy is the Fourier formula's."""
    v = 0.1
    eps, (omega, n, energy) = first_order.restitution_coefficient(v, 8.0, by_mode=True)
    modes = mode_set(8.0).axisymmetric()
    k = int(np.argmin(omega))
    t, delta, force = first_order.hertz_pulse(v)
    w = first_order._disc_couplings(modes, hertz.contact_radius(delta))[k]

    def rhs(time, y):
        q = -np.interp(time, t, force * w)
        return [y[1], q - omega[k] ** 2 * y[0]]

    sol = solve_ivp(rhs, (0, t[-1]), [0.0, 0.0], method="DOP853", rtol=1e-11, atol=1e-16,
                    max_step=t[-1] / 2000)  # fmt: skip
    q, qdot = sol.y[:, -1]
    assert 0.5 * (qdot**2 + (omega[k] * q) ** 2) == pytest.approx(energy[k], rel=1e-6)
    assert 0 < 1 - eps * eps < 0.05


def test_the_mode_sum_converges_with_omega_max():
    """No ω_max problem: Ω₂₀ and Ω₄₀ agree on 1 − ε² to 1 % at v = 0.02."""
    loss = [1 - first_order.restitution_coefficient(0.02, w) ** 2 for w in (20.0, 40.0)]
    assert loss[1] == pytest.approx(loss[0], rel=1e-2)
    assert 1e-4 < loss[1] < 1e-2


def test_a_stiffer_contact_gives_a_shorter_pulse_and_more_loss():
    """k times Hertz' force: the pulse lasts k^{−2/5} as long (C.5 with D/k), and at
    v = 0.02 a pulse 7 % shorter leaves more energy in the modes (the tail of the
    pulse's spectrum at the lowest mode)."""
    k = 1.2
    times, _, _ = first_order.hertz_pulse(0.02, points=501, c_t=(k**0.5, k**0.5))
    assert times[-1] == pytest.approx(float(hertz.contact_duration(0.02)) * k**-0.4, rel=1e-9)
    soft = first_order.vibrational_energy(0.02, 8.0, points=1001).sum()
    same = first_order.vibrational_energy(0.02, 8.0, points=1001, contact_stiffness=1.0).sum()
    stiff = first_order.vibrational_energy(0.02, 8.0, points=1001, contact_stiffness=k).sum()
    assert same == soft
    assert stiff > 1.3 * soft
    with pytest.raises(ValueError, match="contact_stiffness"):
        first_order.vibrational_energy(0.02, 8.0, contact_stiffness=0.0)
