"""The analytic p_β(ε) of thesis sec. 2.3: exact properties (2.39)–(2.44) and its sampler."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest
from scipy import integrate, stats

from restitution.rods.analytic import analytic_cdf, analytic_pdf, f_tilde
from restitution.rods.sampling import build_table, sample_analytic

REPO = Path(__file__).resolve().parents[1]
GAMMA, XI, C = "4/5", 1 / 8, (2 * np.log(0.8)) ** 2
PARAMS = [(1.0, 1.0), (0.3, 2.0), (1.0, 3.0)]


def test_generated_module_is_current():
    """The committed kernels evaluate the expressions tools/derive_analytic.py derives.

    (Compared numerically: sympy's common-subexpression names depend on hash order.)
    """
    import sympy as sp

    from restitution.rods import _analytic_generated as gen

    spec = importlib.util.spec_from_file_location("derive", REPO / "tools/derive_analytic.py")
    derive = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(derive)
    rng = np.random.default_rng(0)
    args = (rng.uniform(0.05, 20, 30), rng.uniform(0, 30, 30), 1.3, 0.7, XI, C)
    for name, expr in derive.exprs.items():
        fresh = sp.lambdify((derive.z, derive.y, derive.a, derive.b, derive.xi, derive.c), expr)
        kernel = getattr(gen, name)
        for i in range(30):
            point = (args[0][i], args[1][i], *args[2:])
            assert kernel(*point) == pytest.approx(fresh(*point), rel=1e-9, abs=1e-12), name


@pytest.mark.parametrize(("a", "b"), PARAMS)
def test_derivatives_match_finite_differences(a, b):
    """∂f̃/∂z, ∂²f̃/∂z², ∂²f̃/∂z∂y against 6th/4th-order central differences."""
    rng = np.random.default_rng(1)
    # Both sides of z = γ² … γ⁻² (inner/outer forms), inside ξ² < z < ξ⁻².
    zs = np.concatenate([np.exp(rng.uniform(np.log(0.64), np.log(1 / 0.64), 20)),
                         np.exp(rng.uniform(np.log(0.02), np.log(0.6), 20)),
                         np.exp(rng.uniform(np.log(1.7), np.log(50), 20))])  # fmt: skip
    ys = np.exp(rng.uniform(np.log(0.05), np.log(50), zs.size))

    def f(z, y):
        return f_tilde(z, y, a, b, XI, C)[0]

    for z, y in zip(zs, ys, strict=True):
        _, fz, fzz, fzy = f_tilde(z, y, a, b, XI, C)
        hz, hy = 1e-3 * z, 1e-3 * y
        d1 = (
            f(z + 3 * hz, y) - 9 * f(z + 2 * hz, y) + 45 * f(z + hz, y)
            - 45 * f(z - hz, y) + 9 * f(z - 2 * hz, y) - f(z - 3 * hz, y)
        ) / (60 * hz)  # fmt: skip
        d2 = (-f(z + 2 * hz, y) + 16 * f(z + hz, y) - 30 * f(z, y) + 16 * f(z - hz, y)
              - f(z - 2 * hz, y)) / (12 * hz**2)  # fmt: skip
        dzy = (
            (f_tilde(z, y + hy, a, b, XI, C)[1] - f_tilde(z, y - hy, a, b, XI, C)[1]) * 8
            - (f_tilde(z, y + 2 * hy, a, b, XI, C)[1] - f_tilde(z, y - 2 * hy, a, b, XI, C)[1])
        ) / (12 * hy)
        assert fz == pytest.approx(d1, rel=1e-7, abs=1e-9)
        assert fzz == pytest.approx(d2, rel=1e-5, abs=1e-6)
        assert fzy == pytest.approx(dzy, rel=1e-6, abs=1e-8)


def test_symmetry_of_f():
    """f(x, y) = f(y, x) ⇔ f̃(z, y) = z f̃(1/z, zy) (after eq. 2.61)."""
    rng = np.random.default_rng(2)
    for z, y in zip(np.exp(rng.uniform(-4, 4, 50)), np.exp(rng.uniform(-3, 4, 50)), strict=True):
        assert f_tilde(z, y, 1.0, 1.0, XI, C)[0] == pytest.approx(
            z * f_tilde(1 / z, z * y, 1.0, 1.0, XI, C)[0], rel=1e-12
        )


@pytest.mark.parametrize(("a", "b"), PARAMS)
@pytest.mark.parametrize("beta", [0.0, 0.1, 1.0, 10.0, 100.0, 1000.0])
def test_normalised_and_cdf_is_integral(beta, a, b):
    """∫ p_β dε = 1 (2.39) and D_β(ε) = ∫₀^ε p_β (3.10 vs 2.62)."""
    edges = np.linspace(XI, 1 / XI, 60)
    total = 0.0
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        piece, _ = integrate.quad(lambda e: analytic_pdf(e, beta, GAMMA, a, b), lo, hi,
                                  limit=200, epsabs=1e-13)  # fmt: skip
        total += piece
        assert analytic_cdf(hi, beta, GAMMA, a, b) == pytest.approx(total, abs=1e-8)
    assert total == pytest.approx(1.0, abs=1e-8)


@pytest.mark.parametrize(("a", "b"), PARAMS)
def test_support_and_positivity(a, b):
    """p_β(ε) = 0 outside [ξ, 1/ξ] (2.43), ≥ 0 inside (2.40), on a dense grid."""
    eps = np.linspace(0.01, 10, 3000)[:, None]
    beta = np.geomspace(1e-3, 1e4, 120)[None, :]
    p = analytic_pdf(eps, beta, GAMMA, a, b)
    outside = (eps < XI) | (eps > 1 / XI)
    assert np.all(p[np.broadcast_to(outside, p.shape)] == 0)
    assert p.min() >= 0


@pytest.mark.parametrize(("a", "b"), PARAMS)
def test_detailed_balance_to_rounding(a, b):
    """p_β(ε) e^{−β} = p_{ε²β}(1/ε) e^{−ε²β} (eq. 2.44)."""
    rng = np.random.default_rng(3)
    eps, beta = rng.uniform(XI, 1 / XI, 2000), np.exp(rng.uniform(-5, 5, 2000))
    lhs = analytic_pdf(eps, beta, GAMMA, a, b) * np.exp(-beta)
    rhs = analytic_pdf(1 / eps, eps**2 * beta, GAMMA, a, b) * np.exp(-(eps**2) * beta)
    keep = lhs > 1e-250
    np.testing.assert_allclose(lhs[keep], rhs[keep], rtol=1e-9)


def test_limits():
    """Uniform at β = 0 (2.42); δ(ε − γ) at β → ∞ (2.41): ⟨ε⟩ → γ, Var ε → 0."""
    eps = np.linspace(XI + 1e-9, 1 / XI - 1e-9, 101)
    np.testing.assert_allclose(analytic_pdf(eps, 0.0, GAMMA, 1.0, 1.0), 1 / (1 / XI - XI),
                               rtol=1e-12)  # fmt: skip
    means, variances = [], []
    for beta in (1e2, 1e3, 1e4):
        e = np.linspace(XI, 1 / XI, 400001)
        p = analytic_pdf(e, beta, GAMMA, 1.0, 1.0)
        m = integrate.trapezoid(p * e, e)
        means.append(m)
        variances.append(integrate.trapezoid(p * (e - m) ** 2, e))
    assert abs(means[-1] - 0.8) < abs(means[0] - 0.8) / 10
    assert variances[-1] < variances[0] / 20
    assert np.all(sample_analytic(GAMMA, np.inf, 5, 1.0, 1.0, seed=0) == 0.8)


def test_inversion_sampler_ks():
    for beta in (0.3, 30.0):
        eps = sample_analytic(GAMMA, beta, 20000, 1.0, 1.0, seed=4)
        cdf = lambda x, beta=beta: analytic_cdf(x, beta, GAMMA, 1.0, 1.0)  # noqa: E731
        assert stats.kstest(eps, cdf).pvalue > 1e-3
    # One β per draw, as the gas needs.
    betas = np.exp(np.random.default_rng(5).uniform(-3, 5, 20000))
    eps = sample_analytic(GAMMA, betas, 20000, 1.0, 1.0, seed=6)
    u = analytic_cdf(eps, betas, GAMMA, 1.0, 1.0)
    assert stats.kstest(u, "uniform").pvalue > 1e-3  # D_β(ε) is uniform iff ε ~ p_β


def test_table_cdf_error_and_agreement():
    """The tabulated inverse: max |D_β(ε̂(u)) − u| < 1e-4, stated and measured."""
    table = build_table(GAMMA, 1.0, 1.0, n_check=50000)
    assert table.max_cdf_error < 1e-4
    assert table.cdf_error(50000, seed=9) < 1e-4
    betas = np.exp(np.random.default_rng(7).uniform(np.log(1e-4), np.log(1e5), 5000))
    tab = sample_analytic(GAMMA, betas, 5000, 1.0, 1.0, seed=8, method="table", table=table)
    inv = sample_analytic(GAMMA, betas, 5000, 1.0, 1.0, seed=8, method="invert")
    u = np.random.default_rng(8).random(5000)
    err = np.abs(analytic_cdf(tab, betas, GAMMA, 1.0, 1.0) - u)
    assert err.max() < 1e-4  # includes β outside the table (exact fallback there)
    assert np.all((tab >= XI) & (tab <= 1 / XI))
    assert np.max(np.abs(analytic_cdf(inv, betas, GAMMA, 1.0, 1.0) - u)) < 1e-10


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({"gamma": "1"}, "delta"), ({"b": 0.0}, "b must"), ({"a": float("nan")}, "a must"),
     ({"gamma": "5/4"}, "gamma")],
)  # fmt: skip
def test_bad_parameters(kwargs, match):
    args = {"gamma": GAMMA, "a": 1.0, "b": 1.0} | kwargs
    with pytest.raises(ValueError, match=match):
        analytic_pdf(1.0, 1.0, args["gamma"], args["a"], args["b"])
