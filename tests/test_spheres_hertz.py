"""Hertz' contact theory (thesis App. C)."""

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from restitution.spheres import hertz, thesis_units

#: R₂ = 2R₁ of one material in the units (5.4)–(5.6), and a pair of two materials.
UNEQUAL = dict(radii=(0.75, 1.5), masses=(0.5625, 4.5))
MIXED = dict(radii=(0.8, 1.3), masses=(0.7, 2.1), c_t=(1.2, 0.85), sigma=(0.25, 0.4))


def test_table_5_1_hertz_duration():
    """Identical unit spheres, σ = 1/3, v = 0.02: 8.23 (Table 5.1)."""
    assert round(float(hertz.contact_duration(0.02)), 2) == 8.23
    assert hertz.constant_d() == pytest.approx(math.pi * (1 - 1 / 3), rel=1e-15)


@pytest.mark.parametrize("keys", [{}, UNEQUAL, MIXED])
def test_duration_scales_as_v_to_the_minus_one_fifth(keys):
    v = np.array([0.01, 0.32])
    tau = hertz.contact_duration(v, **keys)
    assert tau[1] / tau[0] == pytest.approx(32**-0.2, rel=1e-13)


@pytest.mark.parametrize("keys", [{}, UNEQUAL, MIXED])
def test_energy_balance_gives_the_largest_overlap_and_force_is_its_gradient(keys):
    m1, m2 = keys.get("masses", (1.0, 1.0))
    mu = m1 * m2 / (m1 + m2)
    delta = hertz.max_overlap(0.05, **keys)
    assert hertz.potential_energy(delta, **keys) == pytest.approx(0.5 * mu * 0.05**2, rel=1e-13)
    h = 1e-6 * delta
    slope = (hertz.potential_energy(delta + h, **keys)
             - hertz.potential_energy(delta - h, **keys)) / (2 * h)  # fmt: skip
    assert hertz.force(delta, **keys) == pytest.approx(slope, rel=1e-8)
    assert hertz.force(-0.1, **keys) == 0 and hertz.potential_energy(-0.1, **keys) == 0


@pytest.mark.parametrize("keys", [{}, UNEQUAL, MIXED])
def test_duration_by_integrating_the_equation_of_motion(keys):
    """μ δ̈ = −F(δ) from δ = 0, δ̇ = v until δ = 0 again (scipy's DOP853)."""
    m1, m2 = keys.get("masses", (1.0, 1.0))
    mu = m1 * m2 / (m1 + m2)
    v = 0.02

    def rhs(t, y):
        return [y[1], -float(hertz.force(y[0], **keys)) / mu]

    def back(t, y):
        return y[0]

    def turn(t, y):
        return y[1]

    back.terminal, back.direction = True, -1
    sol = solve_ivp(rhs, (0, 100), [0.0, v], method="DOP853", events=(back, turn),
                    rtol=1e-12, atol=1e-16, first_step=1e-6)  # fmt: skip
    assert sol.t_events[0][0] == pytest.approx(hertz.contact_duration(v, **keys), rel=1e-8)
    assert sol.y_events[1][0][0] == pytest.approx(hertz.max_overlap(v, **keys), rel=1e-9)


def test_thesis_form_of_c5_and_the_c_t_squared_in_c3():
    """(C.5) as printed (with M = 2μ, L, c) equals ours; D with c_t² equals 3/(4E*) from
    the Young's moduli; for one material (c_t = 1 in the units (5.4)–(5.6)) the printed
    c_t and c_t² agree. (C.5) has M = 2μ, which drops out against D's masses in those
    units.)"""
    radii, masses, c_t = (0.8, 1.3), (0.7, 2.1), (1.2, 0.85)
    sigma = (0.25, 0.4)
    keys = dict(radii=radii, masses=masses, c_t=c_t, sigma=sigma)
    inv_e = 0.0
    for r, m, c, s in zip(radii, masses, c_t, sigma, strict=True):
        rho = m / (4 / 3 * math.pi * r**3)
        young = 2 * rho * c * c * (1 + s)
        inv_e += (1 - s * s) / young
    assert hertz.constant_d(**keys) == pytest.approx(0.75 * inv_e, rel=1e-13)
    # (C.5) in units L = c = M = 1 (thesis_units), the velocity scaled by c
    (r_u, m_u, c_u) = thesis_units(radii, masses, c_t)
    length = 2 * radii[0] * radii[1] / sum(radii)
    speed = 2 * c_t[0] * c_t[1] / sum(c_t)
    d_units = hertz.constant_d(radii=r_u, masses=m_u, c_t=c_u, sigma=sigma)
    v = 0.05
    tau_units = hertz.DURATION_FACTOR * (25 / 32 * d_units**2) ** 0.2 * (v / speed) ** -0.2
    assert hertz.contact_duration(v, **keys) == pytest.approx(tau_units * length / speed,
                                                              rel=1e-12)  # fmt: skip
    # one material, R₂ = 2R₁ in the units (5.4)–(5.6): c_t = 1, so c_t and c_t² agree
    r_one, m_one = UNEQUAL["radii"], UNEQUAL["masses"]
    printed = 0.5 * math.pi * sum((1 - 1 / 3) * r**3 / (m * 1.0)
                                  for r, m in zip(r_one, m_one, strict=True))  # fmt: skip
    assert hertz.constant_d(**UNEQUAL) == pytest.approx(printed, rel=1e-15)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda: hertz.contact_duration(0.0), "v must be"),
        (lambda: hertz.contact_duration(0.02, radii=(1.0, -1.0)), "radii"),
        (lambda: hertz.potential_energy(0.01, sigma=(0.5, 0.3)), "sigma"),
        (lambda: hertz.force(np.nan), "NaN"),
    ],
)
def test_bad_input_is_refused(call, match):
    with pytest.raises(ValueError, match=match):
        call()
