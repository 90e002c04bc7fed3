"""A sphere on an elastic half-space: the radiation of a point force and Hunter's limit."""

import math

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from restitution.spheres import first_order, half_space, hertz
from restitution.spheres.lamb_modes import speed_ratio
from restitution.spheres.sweep import one_material


def test_the_rayleigh_wave_carries_two_thirds_at_sigma_one_quarter():
    """Miller and Pursey (1954): for σ = 1/4 the surface wave carries 67 % of the power
    of a normal point force (67.4 %, the bulk waves 25.8 % + 6.9 %)."""
    assert half_space.rayleigh_share(0.25) == pytest.approx(0.674, abs=1e-3)


@pytest.mark.parametrize("sigma", [0.25, 1 / 3])
def test_the_radiation_constant_is_the_damped_limit_of_lamb_integral(sigma):
    """ξ from the branch integrals and the Rayleigh residue equals −Im ∫ s α/R ds with
    a slightly damped wave (k_t = 1 + iη, principal square roots: no branch or pole
    bookkeeping), which tends to it like η (6e-6 at η = 1e-4, 6e-7 at 1e-5)."""
    kappa2 = speed_ratio(sigma) ** 2
    eta = 1e-5
    kt2 = (1 + 1j * eta) ** 2

    def integrand(k):
        alpha, beta = np.sqrt(k * k - kappa2 * kt2 + 0j), np.sqrt(k * k - kt2 + 0j)
        big_r = (2 * k * k - kt2) ** 2 - 4 * k * k * alpha * beta
        return (k * kt2 * alpha / big_r).imag

    def rayleigh(s):
        return (2 * s * s - 1) ** 2 - 4 * s * s * math.sqrt(s * s - kappa2) * math.sqrt(s * s - 1)

    pole = brentq(rayleigh, 1.0, 2.0)  # where the damped integrand peaks, width ~η
    edges = [0, math.sqrt(kappa2), 1, pole - 100 * eta, pole, pole + 100 * eta, 2, 20]
    damped = -sum(quad(integrand, a, b, limit=500, epsabs=1e-12, epsrel=1e-10)[0]
                  for a, b in zip(edges[:-1], edges[1:], strict=True))  # fmt: skip
    assert damped == pytest.approx(half_space.radiation_constant(sigma), rel=2e-6)


def test_the_closed_form_is_the_radiated_energy_of_the_hertz_pulse():
    """λ(v) of a sphere (radius 0.7, density 2) on a half-space of its material equals
    W/(mv²/2) with W from the sampled Hertz pulse, at two speeds; λ ∝ v^{3/5}, and
    independent of the sphere's size and density."""
    radius, density, sigma = 0.7, 2.0, 0.3
    mass = 4 * math.pi / 3 * density * radius**3
    big = 1e6  # the half-space: a sphere a million times larger, of the same material
    keys = dict(radii=(radius, big * radius), masses=(mass, mass * big**3),
                sigma=(sigma, sigma))  # fmt: skip
    for v in (0.01, 0.1):
        t, _, force = first_order.hertz_pulse(v, points=20001, **keys)
        mu = mass * mass * big**3 / (mass + mass * big**3)
        fraction = half_space.radiated_energy(t, force, density=density, sigma=sigma) / (
            0.5 * mu * v * v
        )
        assert fraction == pytest.approx(float(half_space.radiated_fraction(v, sigma=sigma)),
                                         rel=1e-4)  # fmt: skip
    ratio = half_space.radiated_fraction(0.1) / half_space.radiated_fraction(0.01)
    assert ratio == pytest.approx(10**0.6, rel=1e-12)


def test_a_large_sphere_absorbs_what_the_half_space_radiates():
    """The first-order model's larger sphere, driven at its pole by the Hertz pulse of
    R₂ = 10 R₁ (v = 0.1), keeps within 2 % of what a half-space of its material radiates
    under the same pulse; at R₂ = 5 R₁ it keeps 10 % less (the modes are sparser)."""
    v = 0.1
    gap = []
    for ratio in (5.0, 10.0):
        radii, masses = one_material(ratio)
        kept = first_order.vibrational_energy(v, 10.0, radii=radii, masses=masses,
                                              point_force=True)[1]  # fmt: skip
        t, _, force = first_order.hertz_pulse(v, radii=radii, masses=masses)
        density = 3 * masses[1] / (4 * math.pi * radii[1] ** 3)
        mu = masses[0] * masses[1] / (masses[0] + masses[1])
        radiated = half_space.radiated_energy(t, force, density=density) / (0.5 * mu * v * v)
        gap.append(abs(kept / radiated - 1))
    assert gap[1] < 0.02 < 0.08 < gap[0]


def test_bad_input_is_refused():
    with pytest.raises(ValueError, match="sigma"):
        half_space.radiation_constant(0.5)
    with pytest.raises(ValueError, match="v must"):
        half_space.radiated_fraction(-0.1)
    with pytest.raises(ValueError, match="increase"):
        half_space.radiated_energy([0.0, 0.0], [0.0, 1.0], density=1.0)
    with pytest.raises(ValueError, match="density"):
        half_space.radiated_energy([0.0, 1.0], [0.0, 1.0], density=0.0)


def test_hertz_is_the_pulse_used():
    """The closed form uses (C.2)–(C.4): D of a sphere on a half-space is 3(1 − σ)/(4ρ)."""
    rho = 3 / (4 * math.pi)
    d = hertz.constant_d(radii=(1.0, 1e9), masses=(1.0, 1e27), sigma=(1 / 3, 1 / 3))
    assert d == pytest.approx(3 * (1 - 1 / 3) / (4 * rho), rel=1e-9)
