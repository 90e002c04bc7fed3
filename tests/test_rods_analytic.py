"""The analytic p_β(ε) of thesis sec. 2.3: exact properties (2.39)–(2.44) and its sampler."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest
from scipy import integrate, stats

import restitution.rods as rods
from restitution.rods.analytic import FORM_CODES, FORMS, analytic_cdf, analytic_pdf, f_tilde
from restitution.rods.sampling import build_table, sample_analytic

REPO = Path(__file__).resolve().parents[1]
GAMMA, XI, C = "4/5", 1 / 8, (2 * np.log(0.8)) ** 2
PARAMS = [(1.0, 1.0), (0.3, 2.0), (1.0, 3.0)]
#: The generalised form near its γ = 4/5 fit, and two points far from it.
GENERALISED = [
    {"k": 1.0, "alpha": 0.5, "nu": 6.4, "delta": 0.035},
    {"k": 0.2, "alpha": 0.8, "nu": 1.0, "delta": -0.1},
    {"k": 5.0, "alpha": 0.3, "nu": 3.0, "delta": 0.1},
]
#: (a, b, form, further parameters) for the exact-property tests: every form.
CASES = [(a, b, "thesis", {}) for a, b in PARAMS] + [
    (2.0, 45.0, "generalised", GENERALISED[0]),
    (0.5, 5.0, "generalised", GENERALISED[1]),
    (8.0, 100.0, "generalised", GENERALISED[2]),
]
CASE_IDS = [f"{c[2]}-{i}" for i, c in enumerate(CASES)]


def _theta(a, b, form, params):
    return np.array([a, b, *(params[n] for n in FORMS[form][2:])])


def _ft(z, y, a, b, form, params):
    return f_tilde(z, y, FORM_CODES[form], _theta(a, b, form, params), XI, C)


def test_public_names():
    """The public contract names are importable from restitution.rods."""
    for name in ("sample_exact", "analytic_pdf", "analytic_cdf", "sample_analytic",
                 "fit_analytic", "collision_trajectory"):  # fmt: skip
        assert callable(getattr(rods, name)), name


@pytest.fixture(scope="module")
def derive():
    """tools/derive_analytic.py as a module (its sympy derivation takes ~10 s: once)."""
    spec = importlib.util.spec_from_file_location("derive", REPO / "tools/derive_analytic.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_generated_module_is_current(derive):
    """The committed kernels evaluate the expressions tools/derive_analytic.py derives.

    (Compared numerically: sympy's common-subexpression names depend on hash order.)
    """
    import sympy as sp

    from restitution.rods import _analytic_generated as gen

    rng = np.random.default_rng(0)
    zs, ys = rng.uniform(0.05, 20, 30), rng.uniform(0, 30, 30)
    theta = {"thesis": np.array([1.3, 0.7]),
             "generalised": np.array([1.3, 0.7, 0.9, 0.45, 2.5, 0.05])}  # fmt: skip
    assert set(derive.PARAMETERS) == set(FORMS)
    for name, form, expressions in derive.kernels():
        args = (derive.z, derive.y, *derive.PARAMETERS[form], derive.xi, derive.c)
        fresh = [sp.lambdify(args, e) for e in expressions]
        kernel = getattr(gen, name)
        for z, y in zip(zs, ys, strict=True):
            got = kernel(z, y, theta[form], XI, C)
            got = got if isinstance(got, tuple) else (got,)
            want = [f(z, y, *theta[form], XI, C) for f in fresh]
            assert got == pytest.approx(want, rel=1e-9, abs=1e-12), name


@pytest.mark.parametrize(("a", "b", "form", "params"), CASES, ids=CASE_IDS)
def test_derivatives_match_finite_differences(a, b, form, params):
    """∂f̃/∂z, ∂²f̃/∂z², ∂²f̃/∂z∂y against 6th/4th-order central differences."""
    rng = np.random.default_rng(1)
    # Both sides of z = γ² … γ⁻² (inner/outer forms), inside ξ² < z < ξ⁻².
    zs = np.concatenate([np.exp(rng.uniform(np.log(0.64), np.log(1 / 0.64), 20)),
                         np.exp(rng.uniform(np.log(0.02), np.log(0.6), 20)),
                         np.exp(rng.uniform(np.log(1.7), np.log(50), 20))])  # fmt: skip
    ys = np.exp(rng.uniform(np.log(0.05), np.log(50), zs.size))

    def ft(z, y):
        return _ft(z, y, a, b, form, params)

    def f(z, y):
        return ft(z, y)[0]

    for z, y in zip(zs, ys, strict=True):
        _, fz, fzz, fzy = ft(z, y)
        hz, hy = 1e-3 * z, 1e-3 * y
        d1 = (
            f(z + 3 * hz, y) - 9 * f(z + 2 * hz, y) + 45 * f(z + hz, y)
            - 45 * f(z - hz, y) + 9 * f(z - 2 * hz, y) - f(z - 3 * hz, y)
        ) / (60 * hz)  # fmt: skip
        d2 = (-f(z + 2 * hz, y) + 16 * f(z + hz, y) - 30 * f(z, y) + 16 * f(z - hz, y)
              - f(z - 2 * hz, y)) / (12 * hz**2)  # fmt: skip
        dzy = (
            (ft(z, y + hy)[1] - ft(z, y - hy)[1]) * 8
            - (ft(z, y + 2 * hy)[1] - ft(z, y - 2 * hy)[1])
        ) / (12 * hy)
        assert fz == pytest.approx(d1, rel=1e-7, abs=1e-9)
        assert fzz == pytest.approx(d2, rel=1e-5, abs=1e-6)
        assert fzy == pytest.approx(dzy, rel=1e-6, abs=1e-8)


@pytest.mark.parametrize(("a", "b", "form", "params"), CASES, ids=CASE_IDS)
def test_symmetry_of_f(a, b, form, params):
    """f(x, y) = f(y, x) ⇔ f̃(z, y) = z f̃(1/z, zy) (after eq. 2.61)."""
    rng = np.random.default_rng(2)
    for z, y in zip(np.exp(rng.uniform(-4, 4, 50)), np.exp(rng.uniform(-3, 4, 50)), strict=True):
        assert _ft(z, y, a, b, form, params)[0] == pytest.approx(
            z * _ft(1 / z, z * y, a, b, form, params)[0], rel=1e-12
        )


@pytest.mark.parametrize(("a", "b", "form", "params"), CASES, ids=CASE_IDS)
@pytest.mark.parametrize("beta", [0.0, 0.1, 1.0, 10.0, 100.0, 1000.0])
def test_normalised_and_cdf_is_integral(beta, a, b, form, params):
    """∫ p_β dε = 1 (2.39) and D_β(ε) = ∫₀^ε p_β (3.10 vs 2.62)."""
    edges = np.linspace(XI, 1 / XI, 60)
    total = 0.0
    for lo, hi in zip(edges[:-1], edges[1:], strict=True):
        piece, _ = integrate.quad(
            lambda e: analytic_pdf(e, beta, GAMMA, a, b, form=form, **params), lo, hi,
            limit=200, epsabs=1e-13)  # fmt: skip
        total += piece
        assert analytic_cdf(hi, beta, GAMMA, a, b, form=form, **params) == pytest.approx(
            total, abs=1e-8)  # fmt: skip
    assert total == pytest.approx(1.0, abs=1e-8)


@pytest.mark.parametrize(("a", "b", "form", "params"), CASES, ids=CASE_IDS)
def test_support_and_positivity(a, b, form, params):
    """p_β(ε) = 0 outside [ξ, 1/ξ] (2.43), ≥ 0 inside (2.40), on a dense grid.

    The generalised form's far lower tail at β ≳ 100 is a difference of nearly
    equal terms: there the double-precision value scatters around its true
    (positive, ~1e-13 of the peak) value. Positivity is asserted to 1e-12 of
    each β's peak; :func:`test_tail_rounding_is_rounding` checks the true value.
    """
    eps = np.linspace(0.01, 10, 3000)[:, None]
    beta = np.geomspace(1e-3, 1e4, 120)[None, :]
    p = analytic_pdf(eps, beta, GAMMA, a, b, form=form, **params)
    outside = (eps < XI) | (eps > 1 / XI)
    assert np.all(p[np.broadcast_to(outside, p.shape)] == 0)
    if form == "thesis":
        assert p.min() >= 0
    assert np.all(p.min(axis=0) >= -1e-12 * p.max(axis=0))


def test_generalised_positivity_can_fail():
    """Positivity is not automatic: a steep lower tail (large ν) with a strong crossover fails.

    (The stability map of the workflow charts where, around the fit.)
    """
    eps = np.linspace(0.01, 10, 3000)[:, None]
    beta = np.geomspace(1e-3, 1e4, 120)[None, :]
    p = analytic_pdf(eps, beta, GAMMA, 4.0, 20.0, form="generalised",
                     k=3.0, alpha=0.4, nu=10.0, delta=0.1)  # fmt: skip
    assert (p.min(axis=0) / p.max(axis=0)).min() < -0.1


def test_tail_rounding_is_rounding(derive):
    """Where the generalised form's density comes out < 0 in double precision, it is > 0.

    Evaluated at 50 digits (mpmath) from the sympy expressions of tools/derive_analytic.py.
    """
    import mpmath
    import sympy as sp

    a, b, params = 1.95589, 45.38088, {"k": 1.003, "alpha": 0.50541, "nu": 6.36101,
                                       "delta": 0.0348}  # fmt: skip
    eps, beta = 0.35098296875, 1000.0
    assert analytic_pdf(eps, beta, GAMMA, a, b, form="generalised", **params) < 0
    symbols = (derive.z, derive.y, *derive.PARAMETERS["generalised"], derive.xi, derive.c)

    def kernel(name):
        return sp.lambdify(symbols, derive.exprs[f"generalised_{name}"], "mpmath")

    with mpmath.workdps(50):
        theta = [mpmath.mpf(v) for v in (a, b, *params.values())]
        consts = (mpmath.mpf(1) / 8, (2 * mpmath.log(mpmath.mpf(4) / 5)) ** 2)
        e, y = mpmath.mpf(eps), mpmath.mpf(beta) / 2
        z = e**2

        def ev(name, zz, yy):
            return kernel(name)(zz, yy, *theta, *consts)

        # ε = 0.351 < γ: z and 1/z both lie outside γ² … γ⁻² (the "outer" branch).
        fz, fzz, fzy = (ev(f"{q}_outer", z, y) for q in ("ft_z", "ft_zz", "ft_zy"))
        fzr = ev("ft_z_outer", 1 / z, z * y)
        weight = mpmath.exp(y * ((1 - z) - ev("ft_outer", z, y)))
        exact = weight * (e * y * ((1 + fz) * (1 + fzr) - fzy) + e * z * fzz)
    assert 0 < float(exact) < 1e-12
    assert float(exact) == pytest.approx(4.47387628755557749e-14, rel=1e-9)


@pytest.mark.parametrize(("a", "b", "form", "params"), CASES, ids=CASE_IDS)
def test_detailed_balance_to_rounding(a, b, form, params):
    """p_β(ε) e^{−β} = p_{ε²β}(1/ε) e^{−ε²β} (eq. 2.44)."""
    rng = np.random.default_rng(3)
    eps, beta = rng.uniform(XI, 1 / XI, 2000), np.exp(rng.uniform(-5, 5, 2000))
    forward = analytic_pdf(eps, beta, GAMMA, a, b, form=form, **params)
    reverse = analytic_pdf(1 / eps, eps**2 * beta, GAMMA, a, b, form=form, **params)
    lhs, rhs = forward * np.exp(-beta), reverse * np.exp(-(eps**2) * beta)
    keep = lhs > 1e-250
    if form == "generalised":
        # Away from the deep lower tail, whose values are rounding (test_support_and_positivity).
        keep &= (forward > 1e-6) & (reverse > 1e-6)
    np.testing.assert_allclose(lhs[keep], rhs[keep], rtol=1e-9)


@pytest.mark.parametrize(("a", "b", "form", "params"),
                         [CASES[0], (2.0, 45.0, "generalised", GENERALISED[0])])  # fmt: skip
def test_limits(a, b, form, params):
    """Uniform at β = 0 (2.42); δ(ε − γ) at β → ∞ (2.41): ⟨ε⟩ → γ, Var ε → 0."""
    eps = np.linspace(XI + 1e-9, 1 / XI - 1e-9, 101)
    np.testing.assert_allclose(analytic_pdf(eps, 0.0, GAMMA, a, b, form=form, **params),
                               1 / (1 / XI - XI), rtol=1e-12)  # fmt: skip
    means, variances = [], []
    for beta in (1e2, 1e3, 1e4):
        e = np.linspace(XI, 1 / XI, 400001)
        p = analytic_pdf(e, beta, GAMMA, a, b, form=form, **params)
        m = integrate.trapezoid(p * e, e)
        means.append(m)
        variances.append(integrate.trapezoid(p * (e - m) ** 2, e))
    # The thesis form approaches γ like 1/β, the generalised one like β^(−1/2).
    assert abs(means[-1] - 0.8) < abs(means[0] - 0.8) / (10 if form == "thesis" else 5)
    assert variances[-1] < variances[0] / 20
    assert np.all(sample_analytic(GAMMA, np.inf, 5, a, b, seed=0, form=form, **params) == 0.8)


def test_generalised_width_scales_as_inverse_sqrt_beta():
    """The point of the generalised form: at α = ½, δ = 0 the width falls like β^(−1/2).

    The thesis form's falls like 1/β (its step at γ narrows, sec. 2.3): the same
    measurement, the interquartile range between β = 10³ and 10⁴, separates the two.
    """
    e = np.linspace(0.7, 0.95, 2000001)

    def iqr(beta, *args, **kw):
        q = np.interp([0.25, 0.75], analytic_cdf(e, beta, GAMMA, *args, **kw), e)
        return q[1] - q[0]

    params = {"k": 1.0, "alpha": 0.5, "nu": 6.0, "delta": 0.0}
    slope = np.log(iqr(1e4, 2.0, 45.0, form="generalised", **params)
                   / iqr(1e3, 2.0, 45.0, form="generalised", **params)) / np.log(10)  # fmt: skip
    assert slope == pytest.approx(-0.5, abs=0.02)
    thesis = np.log(iqr(1e4, 3.2, 40.0) / iqr(1e3, 3.2, 40.0)) / np.log(10)
    assert thesis == pytest.approx(-1.0, abs=0.05)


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


def test_generalised_samplers():
    """Inversion and table for the generalised form, one β per draw."""
    params = GENERALISED[0]
    betas = np.exp(np.random.default_rng(15).uniform(-3, 6, 20000))
    eps = sample_analytic(GAMMA, betas, 20000, 2.0, 45.0, seed=16, form="generalised", **params)
    u = analytic_cdf(eps, betas, GAMMA, 2.0, 45.0, form="generalised", **params)
    assert stats.kstest(u, "uniform").pvalue > 1e-3
    table = build_table(GAMMA, 2.0, 45.0, form="generalised", n_check=20000, **params)
    assert table.max_cdf_error < 1e-4
    tab = sample_analytic(GAMMA, betas, 20000, 2.0, 45.0, seed=16, form="generalised",
                          method="table", table=table, **params)  # fmt: skip
    assert np.max(np.abs(analytic_cdf(tab, betas, GAMMA, 2.0, 45.0, form="generalised",
                                      **params) - u)) < 1e-4  # fmt: skip
    with pytest.raises(ValueError, match="another"):
        sample_analytic(GAMMA, 1.0, 5, 2.0, 45.0, seed=0, form="generalised", method="table",
                        table=table, **(params | {"nu": 1.0}))  # fmt: skip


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


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [({"form": "other"}, "form must"), ({"form": "generalised"}, "needs the parameters"),
     ({"k": 1.0}, "unknown"), ({"form": "generalised", **GENERALISED[0], "nu": -1.0}, "nu must"),
     ({"form": "generalised", **GENERALISED[0], "delta": float("inf")}, "delta must")],
)  # fmt: skip
def test_bad_form_parameters(kwargs, match):
    with pytest.raises(ValueError, match=match):
        analytic_pdf(1.0, 1.0, GAMMA, 1.0, 1.0, **kwargs)


def test_nan_epsilon_gives_nan():
    p = analytic_pdf([0.5, np.nan], 1.0, GAMMA, 1.0, 1.0)
    assert p[0] > 0 and np.isnan(p[1])
    assert np.isnan(analytic_pdf(np.nan, 1.0, GAMMA, 1.0, 1.0))
    assert np.isnan(analytic_cdf(np.nan, 1.0, GAMMA, 1.0, 1.0))


@pytest.mark.parametrize(("a", "b"), [(-1.0, 40.0), (2.0, 0.7)], ids=["a<0", "a/b large"])
def test_samplers_refuse_parameters_that_give_no_density(a, b):
    """Where positivity (2.40) fails the samplers refuse, with the place named."""
    eps = np.linspace(XI, 1 / XI, 601)
    assert analytic_pdf(eps, 1e4, GAMMA, a, b).min() < 0  # the refusal is not vacuous
    with pytest.raises(ValueError, match="not a probability density.*beta"):
        sample_analytic(GAMMA, 1.0, 10, a, b, seed=0)
    with pytest.raises(ValueError, match="not a probability density"):
        build_table(GAMMA, a, b, n_check=0)
    sample_analytic(GAMMA, 1.0, 10, 1.0, 40.0, seed=0)  # a density: accepted
