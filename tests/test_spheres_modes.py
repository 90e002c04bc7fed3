"""Lamb's vibrational modes of an elastic sphere and their surface (thesis ch. 5.1)."""

import math

import mpmath
import numpy as np
import pytest
from scipy.special import roots_legendre, sph_harm_y

from restitution.spheres import lamb_spectrum, mode_set, radial_functions
from restitution.spheres.lamb_modes import frequency_determinant, speed_ratio
from restitution.spheres.surface import harmonics

SIGMA = 1 / 3


@pytest.mark.parametrize(("omega_max", "count"), [(15, 393), (20, 860), (25, 1555)])
def test_mode_counts_of_the_thesis(omega_max, count):
    """|Ω₁₅| = 393, |Ω₂₀| = 860, |Ω₂₅| = 1555 for σ = 1/3 (ch. 5.1), counting the
    spheroidal modes with their (2n + 1)-fold degeneracy, n = 0 included."""
    assert len(mode_set(omega_max, sigma=SIGMA)) == count


def test_omega_25_is_a_precision_test():
    """Two roots lie just above 25: a root error of 2e-3 would change |Ω₂₅|."""
    ds = lamb_spectrum(SIGMA, 25.01)
    near = ds.k.values[(ds.k.values > 25) & (ds.k.values < 25.01)]
    assert sorted(ds.n.values[(ds.k.values > 25) & (ds.k.values < 25.01)]) == [2, 14]
    assert np.all(near - 25 < 6e-3)


def test_lowest_mode_of_the_larger_sphere_has_period_3_556():
    """R₂ = 2R₁ in the units of (5.4)–(5.6): L = 4R₁/3, so R₂ = 1.5 L (c = c_t)."""
    big = mode_set(5.0, sigma=SIGMA, radius=1.5)
    period = 2 * np.pi / big.omega.min()
    assert period == pytest.approx(3.556, abs=5e-4)
    assert big.n[np.argmin(big.omega)] == 2


def _determinant_mp(n, k, sigma):
    """The frequency determinant at 40 digits with mpmath's Bessel functions (independent
    of scipy and of the scaling)."""
    mpmath.mp.dps = 40
    k = mpmath.mpf(k)
    h = k * mpmath.sqrt((1 - 2 * mpmath.mpf(sigma)) / (2 * (1 - mpmath.mpf(sigma))))

    def j(x):
        return mpmath.sqrt(mpmath.pi / (2 * x)) * mpmath.besselj(n + 0.5, x)

    def dj(x):
        return mpmath.diff(j, x)

    big_l = n * (n + 1)
    srr_a = (2 * big_l - k * k) * j(h) - 4 * h * dj(h)
    if n == 0:
        return srr_a
    srt_a = 2 * (h * dj(h) - j(h))
    srr_b = 2 * big_l * (k * dj(k) - j(k))
    srt_b = (2 * big_l - 2 - k * k) * j(k) - 2 * k * dj(k)
    return srr_a * srt_b - srr_b * srt_a


@pytest.mark.parametrize("n", [0, 1, 2, 5, 9])
def test_roots_agree_with_a_40_digit_evaluation(n):
    """Each root changes the sign of the 40-digit determinant within ±1e-10."""
    ds = lamb_spectrum(SIGMA, 14.0)
    for k in ds.k.values[ds.n.values == n][:3]:
        lo, hi = _determinant_mp(n, k - 1e-10, SIGMA), _determinant_mp(n, k + 1e-10, SIGMA)
        assert lo * hi < 0, (n, k)
        assert abs(float(frequency_determinant(n, k, SIGMA))) < 1e-9


def test_high_degree_roots_settle_and_agree_with_40_digits():
    """At n = 82 the roots up to k = 120 (mode set Ω₁₂₀) are found to 1e-10 at every scan
    resolution: the determinant is of order one there (scaled by h^n k^n it underflowed
    to 1e-321 near k = 115 and the roots moved by 1e-7 between resolutions)."""
    from restitution.spheres.lamb_modes import _roots_checked

    roots = _roots_checked(82, 120.0, SIGMA, "spheroidal")
    assert roots.size == 7
    assert abs(float(frequency_determinant(82, roots[-1] + 1e-3, SIGMA))) > 1e-6
    k = roots[-1]
    lo, hi = _determinant_mp(82, k - 1e-9, SIGMA), _determinant_mp(82, k + 1e-9, SIGMA)
    assert lo * hi < 0


def test_toroidal_spectrum_does_not_depend_on_sigma():
    a = lamb_spectrum(0.1, 10.0, kind="toroidal")
    b = lamb_spectrum(0.4, 10.0, kind="toroidal")
    np.testing.assert_allclose(a.k.values, b.k.values, rtol=1e-12)
    assert a.n.values[0] == 2 and a.k.values[0] == pytest.approx(2.501133, abs=1e-5)


def test_harmonics_match_scipy_and_finite_differences():
    n_max = 7
    theta, phi = np.array([0.7, 1.3, 2.2]), np.array([0.4, 2.9, -1.1])
    h = harmonics(n_max, theta, phi)
    for n in range(n_max + 1):
        for m in range(-n, n + 1):
            row = n * n + n + m
            z = sph_harm_y(n, abs(m), theta, phi)  # complex, with the Condon–Shortley phase
            ref = z.real if m == 0 else math.sqrt(2) * (z.real if m > 0 else z.imag)
            ref = ref * (-1) ** abs(m)  # our P̄ has no Condon–Shortley phase
            np.testing.assert_allclose(h[:, row, 0], ref, atol=1e-13)
    eps = 1e-5
    for d, (dt, dp) in enumerate([(1, 0), (0, 1)], start=1):
        fd = (harmonics(n_max, theta + dt * eps, phi + dp * eps)[..., 0]
              - harmonics(n_max, theta - dt * eps, phi - dp * eps)[..., 0]) / (2 * eps)  # fmt: skip
        np.testing.assert_allclose(h[..., d], fd, atol=1e-7)
    for d, (i, dt, dp) in zip((3, 4, 5), [(1, 1, 0), (1, 0, 1), (2, 0, 1)], strict=True):
        fd = (harmonics(n_max, theta + dt * eps, phi + dp * eps)[..., i]
              - harmonics(n_max, theta - dt * eps, phi - dp * eps)[..., i]) / (2 * eps)  # fmt: skip
        np.testing.assert_allclose(h[..., d], fd, atol=1e-6)


def _field(n, m, k, kind, x):
    """The displacement of mode (n, m, k) at Cartesian points x (unit ball), away from
    the poles."""
    r = np.linalg.norm(x, axis=-1)
    theta = np.arccos(x[..., 2] / r)
    phi = np.arctan2(x[..., 1], x[..., 0])
    u_r, v_r = radial_functions(n, k, SIGMA, r, kind)
    y = harmonics(n, theta, phi)[..., n * n + n + m, :]
    st, ct, sp, cp = np.sin(theta), np.cos(theta), np.sin(phi), np.cos(phi)
    r_hat = np.stack([st * cp, st * sp, ct], -1)
    t_hat = np.stack([ct * cp, ct * sp, -st], -1)
    p_hat = np.stack([-sp, cp, 0 * sp], -1)
    grad = y[..., 1, None] * t_hat + (y[..., 2] / st)[..., None] * p_hat
    if kind == "toroidal":
        return v_r[..., None] * (y[..., 1, None] * p_hat - (y[..., 2] / st)[..., None] * t_hat)
    return (u_r * y[..., 0])[..., None] * r_hat + v_r[..., None] * grad


def test_modes_are_orthonormal_by_volume_quadrature():
    """∫ u_a · u_b dV = (4π/3) δ_ab on the unit ball (∫ρ u_a·u_b dV = M δ_ab)."""
    ds = lamb_spectrum(SIGMA, 9.0)
    picks = [(int(n), m, float(k)) for n, k in zip(ds.n.values, ds.k.values, strict=True)
             for m in ({0, min(1, int(n))})]  # fmt: skip
    r, wr = roots_legendre(48)
    r, wr = 0.5 * (r + 1), 0.5 * wr
    c, wc = roots_legendre(48)
    ph = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    rr, cc, pp = np.meshgrid(r, c, ph, indexing="ij")
    weight = (wr[:, None, None] * r[:, None, None] ** 2) * wc[None, :, None] * (2 * np.pi / 64)
    st = np.sqrt(1 - cc**2)
    x = np.stack([rr * st * np.cos(pp), rr * st * np.sin(pp), rr * cc], -1)
    fields = [_field(n, m, k, "spheroidal", x) for n, m, k in picks]
    gram = np.array([[np.sum(weight * np.sum(a * b, -1)) for b in fields] for a in fields])
    np.testing.assert_allclose(gram / (4 * np.pi / 3), np.eye(len(picks)), atol=2e-9)


@pytest.mark.parametrize(("n", "overtone", "kind"),
                         [(0, 1, "spheroidal"), (2, 1, "spheroidal"), (3, 2, "spheroidal"),
                          (2, 1, "toroidal")])  # fmt: skip
def test_surface_is_traction_free(n, overtone, kind):
    """σ·r̂ = 0 at r = 1 from a finite-difference strain of the 3D field, with
    σ = λ tr(e) I + 2μ e; against |σ| of the same field inside."""
    ds = lamb_spectrum(SIGMA, 12.0, kind)
    k = float(ds.k.values[(ds.n.values == n) & (ds.l.values == overtone)][0])
    m = min(1, n)
    lam = 2 * SIGMA / (1 - 2 * SIGMA)  # λ/μ
    step = 1e-5

    def stress(x):
        grad = np.empty((3, 3))
        for j in range(3):
            e = np.zeros(3)
            e[j] = step
            grad[:, j] = (_field(n, m, k, kind, (x + e)[None])[0]
                          - _field(n, m, k, kind, (x - e)[None])[0]) / (2 * step)  # fmt: skip
        strain = 0.5 * (grad + grad.T)
        return lam * np.trace(strain) * np.eye(3) + 2 * strain

    for direction in ([0.6, 0.3, 0.74], [-0.2, 0.9, -0.39]):
        x = np.array(direction) / np.linalg.norm(direction)
        traction = stress(x) @ x
        inside = np.linalg.norm(stress(0.6 * x))
        assert np.linalg.norm(traction) < 1e-6 * max(inside, 1.0)


def test_surface_derivatives_and_displacement():
    """ModeSet.surface gives p = r̂ + Σ q u_ν and its derivatives (finite differences)."""
    ms = mode_set(8.0, sigma=SIGMA)
    q = np.random.default_rng(0).normal(0, 1e-2, len(ms))
    theta, phi = np.array([1.1, 1.7]), np.array([0.3, -2.0])
    point, d_theta, d_phi = ms.surface(q, theta, phi)
    u = ms.displacement(theta, phi)
    st = np.sin(theta)
    r_hat = np.stack([st * np.cos(phi), st * np.sin(phi), np.cos(theta)], -1)
    np.testing.assert_allclose(point, r_hat + np.einsum("m,pmc->pc", q, u), atol=1e-13)
    eps = 1e-6
    for dt, dp, ref in ((eps, 0, d_theta), (0, eps, d_phi)):
        fd = ms.surface(q, theta + dt, phi + dp)[0] - ms.surface(q, theta - dt, phi - dp)[0]
        np.testing.assert_allclose(ref, fd / (2 * eps), atol=1e-8)


@pytest.mark.parametrize("kind", ["spheroidal", "toroidal"])
def test_displacement_along_a_direction_is_the_projection(kind):
    """The one-pass coupling n·u_ν of a δ-collision equals the full displacement projected."""
    ms = mode_set(12.0, sigma=SIGMA, kind=kind)
    direction = np.array([0.3, -0.5, 0.8])
    for theta, phi in ((1.1, 0.4), (2.9, -2.5)):
        full = ms.displacement(np.array([theta]), np.array([phi]))[0] @ direction
        np.testing.assert_allclose(ms.displacement_along(theta, phi, direction), full,
                                   rtol=0, atol=1e-13)  # fmt: skip
    with pytest.raises(ValueError, match="poles"):
        ms.displacement_along(0.0, 0.0, direction)


def test_speed_ratio_and_bad_input():
    assert speed_ratio(1 / 3) == pytest.approx(0.5)
    for kwargs, match in (({"sigma": 0.5}, "sigma"), ({"radius": 0.0}, "radius"),
                          ({"n_max": -1}, "n_max"), ({"kind": "other"}, "kind")):  # fmt: skip
        with pytest.raises(ValueError, match=match):
            mode_set(5.0, **kwargs)
    with pytest.raises(ValueError, match="omega_max"):
        mode_set(0.0)
