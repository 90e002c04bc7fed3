"""Fit the analytic p_β(ε) to the Monte-Carlo data (thesis sec. 2.4.2, done properly).

The thesis tuned a and b of eq. (2.68) by eye. Here they are the maximum-
likelihood estimate over all β jointly. The data of one β are its sample
quantiles Q_k at probability levels u_k (stored by the Monte-Carlo stage): the
bin between consecutive quantiles holds n (u_{k+1} − u_k) samples, so the
binned log-likelihood is

    log L(θ) = Σ_β Σ_k n (u_{k+1} − u_k) log[D_β(Q_{k+1}; θ) − D_β(Q_k; θ)],

D_β the analytic distribution function (eq. 3.10). Standard errors come from
the inverse Hessian of −log L at the optimum; they measure the statistical
precision *given the form*, not how well the form fits, which the per-β KS
distance and χ² report.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy import optimize

from .analytic import FORMS, analytic_cdf, keywords, parameter_dict

__all__ = [
    "FitResult",
    "chi_square",
    "fit_analytic",
    "fit_coverage",
    "fitted_parameters",
    "ks_distance",
    "pbeta_spec",
]

#: Probability floor for a bin the model gives (numerically) no weight.
_FLOOR = 1e-300


@dataclass
class FitResult:
    """Maximum-likelihood parameters of one analytic form."""

    form: str
    names: tuple
    values: np.ndarray
    covariance: np.ndarray
    log_likelihood: float
    converged: bool
    message: str
    evaluations: int
    extras: dict = field(default_factory=dict)

    @property
    def stderr(self):
        return np.sqrt(np.diag(self.covariance))

    def as_dict(self):
        return dict(zip(self.names, self.values, strict=True))


def _counts(levels, n_samples):
    return np.outer(np.asarray(n_samples, dtype=float), np.diff(levels))


def _cdf(eps, betas, gamma, params, form):
    a, b, extra = keywords(form, params)
    return analytic_cdf(eps, betas, gamma, a, b, form=form, **extra)


def log_likelihood(params, gamma, betas, quantiles, counts, form="thesis"):
    """The binned log-likelihood above for the form's parameters (in ``FORMS`` order)."""
    try:
        d = _cdf(quantiles, np.asarray(betas)[:, None], gamma, params, form)
    except ValueError:  # parameters outside the form's domain
        return -np.inf
    prob = np.diff(d, axis=1)
    return float(np.sum(counts * np.log(np.maximum(prob, _FLOOR))))


def ks_distance(gamma, betas, quantiles, levels, params, form="thesis"):
    """max_k |u_k − D_β(Q_k)| per β: the KS distance, resolved to the level spacing."""
    d = _cdf(quantiles, np.asarray(betas)[:, None], gamma, params, form)
    # Compare with the empirical CDF just below and at each quantile.
    upper = np.abs(d - levels[None, :])
    lower = np.abs(d - np.concatenate([[0.0], levels[:-1]])[None, :])
    return np.maximum(upper, lower).max(axis=1)


def chi_square(gamma, betas, counts, edges, params, form="thesis", min_expected=5.0):
    """Pearson χ² of histogram counts against the form, per β, and its degrees of freedom.

    Bins with fewer than ``min_expected`` expected counts are merged into
    their neighbour so that the χ² law applies.
    """
    chi2, dof = [], []
    for row, beta in zip(counts, betas, strict=True):
        d = _cdf(edges, beta, gamma, params, form)
        expected = row.sum() * np.diff(d)
        obs_m, exp_m = [], []
        acc_o = acc_e = 0.0
        for o, e in zip(row, expected, strict=True):
            acc_o += o
            acc_e += e
            if acc_e >= min_expected:
                obs_m.append(acc_o)
                exp_m.append(acc_e)
                acc_o = acc_e = 0.0
        if obs_m:
            obs_m[-1] += acc_o
            exp_m[-1] += acc_e
        obs_m, exp_m = np.array(obs_m), np.array(exp_m)
        chi2.append(float(np.sum((obs_m - exp_m) ** 2 / np.maximum(exp_m, _FLOOR))))
        dof.append(max(1, obs_m.size - 1))
    return np.array(chi2), np.array(dof)


def _hessian(f, x, rel_step=1e-3):
    n = x.size
    h = rel_step * np.maximum(np.abs(x), 1e-2)
    hess = np.empty((n, n))
    for i in range(n):
        for j in range(i, n):
            ei, ej = np.eye(n)[i] * h[i], np.eye(n)[j] * h[j]
            value = (f(x + ei + ej) - f(x + ei - ej) - f(x - ei + ej) + f(x - ei - ej)) / (
                4 * h[i] * h[j]
            )
            hess[i, j] = hess[j, i] = value
    return hess


#: Where the generalised form's fit starts (the γ = 4/5 optimum, rounded): a, b, k, α, ν, δ.
GENERALISED_START = (2.0, 45.0, 1.0, 0.5, 6.0, 0.0)
#: Parameters fitted on a linear scale (the rest are positive and fitted in their log).
_LINEAR = frozenset({"delta"})
#: Parameters that may sit at their bound 0, and the value below which they do.
_BOUNDED = frozenset({"k", "alpha", "nu"})
_AT_BOUND = 1e-6


def fit_analytic(gamma, betas, quantiles, n_samples, levels, *, form="thesis",
                 grid=None, start=None):  # fmt: skip
    """Maximum-likelihood parameters of an analytic form from Monte-Carlo quantiles.

    Parameters
    ----------
    gamma : str, Fraction or (int, int)
    betas : array_like, shape (m,)
    quantiles : array_like, shape (m, K + 1)
        Sample quantiles of ε per β at ``levels``.
    n_samples : array_like, shape (m,)
    levels : array_like, shape (K + 1,)
        Probability levels, from 0 to 1.
    form : {"thesis", "generalised"}
    grid : array_like, optional
        Thesis form: starting grid for a and b (default 13 values log-spaced on
        [0.05, 200]); the best point seeds Nelder–Mead in (log a, log b).
    start : sequence of float, optional
        Starting parameters in ``FORMS[form]`` order (default: the grid's best
        point for the thesis form, ``GENERALISED_START`` for the generalised one).

    Returns
    -------
    FitResult
    """
    if form not in FORMS:
        raise ValueError(f"form must be one of {tuple(FORMS)} (got {form!r})")
    names = FORMS[form]
    betas = np.asarray(betas, dtype=float)
    quantiles = np.asarray(quantiles, dtype=float)
    levels = np.asarray(levels, dtype=float)
    counts = _counts(levels, n_samples)
    linear = np.array([name in _LINEAR for name in names])

    def to_params(theta):
        return np.where(linear, theta, np.exp(np.where(linear, 0.0, theta)))

    def to_theta(params):
        params = np.asarray(params, dtype=float)
        return np.where(linear, params, np.log(np.where(linear, 1.0, params)))

    def negll(params):
        return -log_likelihood(params, gamma, betas, quantiles, counts, form)

    if start is None and form == "thesis":
        grid = np.geomspace(0.05, 200, 13) if grid is None else np.asarray(grid, dtype=float)
        start = min(((a, b) for a in grid for b in grid), key=negll)
    elif start is None:
        start = GENERALISED_START
    if len(start) != len(names):
        raise ValueError(f"start must have {len(names)} values {names} (got {len(start)})")
    for name, value in zip(names, start, strict=True):
        if name not in _LINEAR and not value > 0:
            raise ValueError(f"start: {name} must be > 0, it is fitted in its log (got {value})")
    res = optimize.minimize(lambda th: negll(to_params(th)), to_theta(start),
                            method="Nelder-Mead",
                            options={"xatol": 1e-7, "fatol": 1e-7, "maxiter": 4000 * len(names),
                                     "adaptive": len(names) > 2})  # fmt: skip
    best = to_params(res.x)
    # A non-negative parameter the optimum drives to its bound (e.g. ν → 0) is fixed
    # there: its standard error is undefined (reported as 0, flagged in ``extras``),
    # and the others' come from the Hessian over the free parameters alone.
    at_bound = np.array([n in _BOUNDED and v < _AT_BOUND for n, v in zip(names, best, strict=True)])
    best = np.where(at_bound, 0.0, best)
    free = np.flatnonzero(~at_bound)

    def negll_free(x):
        full = best.copy()
        full[free] = x
        return negll(full)

    covariance = np.zeros((len(names), len(names)))
    try:
        covariance[np.ix_(free, free)] = np.linalg.inv(_hessian(negll_free, best[free]))
    except np.linalg.LinAlgError:
        covariance[np.ix_(free, free)] = np.nan
    return FitResult(
        form=form, names=names, values=best, covariance=covariance,
        log_likelihood=-float(negll(best)), converged=bool(res.success),
        message=str(res.message), evaluations=int(res.nfev),
        extras={"start": tuple(start),
                "at_bound": tuple(names[i] for i in np.flatnonzero(at_bound))},
    )  # fmt: skip


def fitted_parameters(fit, form):
    """A form's fitted parameters from a ``pbeta_fit`` output, in ``FORMS[form]`` order."""
    if form not in fit.form.values:
        raise ValueError(f"the fit has the forms {list(fit.form.values)}, not {form!r}")
    row = fit.value.sel(form=form)
    return np.array([float(row.sel(parameter=name)) for name in FORMS[form]])


def pbeta_spec(fit, form):
    """The gas' ``pbeta`` argument, ``{"form": form, "a": …, "b": …, …}``, from a fit file."""
    return {"form": form} | parameter_dict(form, fitted_parameters(fit, form))


def fit_coverage(beta_histogram, log10_beta, fit, form, ks_threshold):
    """How many of a gas run's collisions fall where ``form`` fits the Monte-Carlo poorly.

    Parameters
    ----------
    beta_histogram, log10_beta : array_like
        Collisions per bin of log10 β and the bin centres (the gas output).
    fit : xarray.Dataset
        A ``pbeta_fit`` output (its β grid and per-β KS distance).
    form : str
    ks_threshold : float
        KS distance above which the form counts as fitting poorly.

    Returns
    -------
    dict
        Fractions of the finite-β collisions below, above and inside the fitted
        β range; inside it, the fraction at β where the KS distance
        (interpolated in log β) exceeds ``ks_threshold``, and the
        collision-weighted mean KS distance.
    """
    counts = np.asarray(beta_histogram, dtype=float)
    lb = np.asarray(log10_beta, dtype=float)
    betas = np.log10(fit.beta.values)
    ks = np.interp(lb, betas, fit.ks_distance.sel(form=form).values)
    inside = (lb >= betas[0]) & (lb <= betas[-1])
    with np.errstate(invalid="ignore", divide="ignore"):  # no finite-β collision: NaN
        share = counts / counts.sum()
        mean_ks = np.sum(counts[inside] * ks[inside]) / counts[inside].sum()
    return {
        "fraction_below_fit_range": float(share[lb < betas[0]].sum()),
        "fraction_above_fit_range": float(share[lb > betas[-1]].sum()),
        "fraction_in_fit_range": float(share[inside].sum()),
        "fraction_poorly_fit": float(share[inside & (ks > ks_threshold)].sum()),
        "mean_ks_in_fit_range": float(mean_ks),
        "ks_threshold": float(ks_threshold),
        "form": form,
    }


def analytic_moments(gamma, betas, params, *, form="thesis", n_grid=20001):
    """⟨ε⟩ and Var ε of the analytic form per β (trapezoid on a fine ε grid on [ξ, 1/ξ]).

    ``params``: the form's parameters in ``FORMS[form]`` order.
    """
    from .analytic import analytic_pdf
    from .ratios import parse_gamma

    ratio = parse_gamma(gamma)
    a, b, extra = keywords(form, params)
    eps = np.linspace(ratio.xi, 1 / ratio.xi, n_grid)
    p = analytic_pdf(eps[None, :], np.asarray(betas, dtype=float)[:, None], gamma, a, b,
                     form=form, **extra)  # fmt: skip
    norm = np.trapezoid(p, eps, axis=1)
    mean = np.trapezoid(p * eps, eps, axis=1) / norm
    var = np.trapezoid(p * (eps[None, :] - mean[:, None]) ** 2, eps, axis=1) / norm
    return mean, var


def cross_derivative(z, y, gamma, a, b, *, form="thesis", **params):
    """∂²f/∂x∂y = −(z/y) ∂²f̃/∂z² + ∂²f̃/∂z∂y at z = x/y (App. A.1's sufficient condition: ≤ 0)."""
    from .analytic import f_tilde, prepare

    code, theta, xi, c, _ = prepare(gamma, a, b, form, params)
    z, y = np.broadcast_arrays(np.asarray(z, dtype=float), np.asarray(y, dtype=float))
    out = np.empty(z.shape)
    for idx in np.ndindex(z.shape):
        _, _, fzz, fzy = f_tilde(z[idx], y[idx], code, theta, xi, c)
        out[idx] = -(z[idx] / y[idx]) * fzz + fzy
    return out


def fit_dataset(mc, *, forms=("thesis",)):
    """Fit every form to one Monte-Carlo file (``pbeta_mc`` output); per-β quality included.

    Returns an :class:`xarray.Dataset` with the parameters (NaN where a form
    lacks one), their covariance, the log-likelihood, and per β the KS
    distance, χ² with its degrees of freedom, and ⟨ε⟩, Var ε of the fitted
    form beside the Monte-Carlo ones.
    """
    import xarray as xr

    gamma = mc.attrs["gamma"]
    betas = mc.beta.values
    quantiles = mc["epsilon_quantile"].values
    levels = mc.probability.values
    rows = []
    for form in forms:
        res = fit_analytic(gamma, betas, quantiles, mc.n_samples.values, levels, form=form)
        ks = ks_distance(gamma, betas, quantiles, levels, res.values, form)
        chi2, dof = chi_square(gamma, betas, mc.counts.values, mc.epsilon_edges.values,
                               res.values, form)  # fmt: skip
        mean, var = analytic_moments(gamma, betas, res.values, form=form)
        rows.append((res, ks, chi2, dof, mean, var))
    names = []
    for form in forms:
        names += [n for n in FORMS[form] if n not in names]

    def padded(res, what):
        index = [names.index(n) for n in res.names]
        if what == "covariance":
            out = np.full((len(names), len(names)), np.nan)
            out[np.ix_(index, index)] = res.covariance
        else:
            out = np.full(len(names), np.nan)
            out[index] = res.values if what == "values" else res.stderr
        return out

    def stack(i):
        return np.array([r[i] for r in rows])

    one = {"units": "1"}
    return xr.Dataset(
        {
            "value": (("form", "parameter"), np.array([padded(r[0], "values") for r in rows]),
                      one | {"long_name": "maximum-likelihood parameter of h(z, y) "
                                          "(NaN: not a parameter of the form)"}),
            "stderr": (("form", "parameter"), np.array([padded(r[0], "stderr") for r in rows]),
                       one | {"long_name": "standard error (inverse Hessian of -log L)"}),
            "covariance": (("form", "parameter", "parameter_2"),
                           np.array([padded(r[0], "covariance") for r in rows]),
                           one | {"long_name": "covariance of the parameters"}),
            "log_likelihood": (("form",), np.array([r[0].log_likelihood for r in rows]),
                               one | {"long_name": "binned log-likelihood at the optimum"}),
            "n_parameters": (("form",), np.array([len(r[0].names) for r in rows]),
                             one | {"long_name": "number of fitted parameters"}),
            "at_bound": (("form", "parameter"), np.array(
                [[int(n in r[0].extras.get("at_bound", ())) for n in names] for r in rows],
                dtype=np.int8), one | {"long_name": "parameter fixed at its bound 0 by the fit "
                                                    "(1; its stderr is then 0)"}),
            "converged": (("form",), np.array([r[0].converged for r in rows], dtype=np.int8),
                          one | {"long_name": "optimizer converged (1) or not (0)"}),
            "ks_distance": (("form", "beta"), stack(1), one | {
                "long_name": "KS distance between the fitted form and the Monte-Carlo sample"}),
            "chi_square": (("form", "beta"), stack(2), one | {
                "long_name": "Pearson chi^2 of the Monte-Carlo histogram against the form"}),
            "chi_square_dof": (("form", "beta"), stack(3).astype(np.int64), one | {
                "long_name": "degrees of freedom of chi_square"}),
            "mean_epsilon": (("form", "beta"), stack(4), one | {
                "long_name": "<epsilon> of the fitted form"}),
            "var_epsilon": (("form", "beta"), stack(5), one | {
                "long_name": "Var epsilon of the fitted form"}),
            "mc_mean_epsilon": (("beta",), mc.mean_epsilon.values, one | {
                "long_name": "<epsilon> of the Monte-Carlo sample"}),
            "mc_var_epsilon": (("beta",), mc.var_epsilon.values, one | {
                "long_name": "Var epsilon of the Monte-Carlo sample"}),
            "mc_stderr_mean_epsilon": (("beta",), mc.stderr_mean_epsilon.values, one | {
                "long_name": "standard error of the Monte-Carlo <epsilon>"}),
        },
        coords={
            "form": ("form", list(forms), {"units": "1", "long_name": "form of h(z, y)"}),
            "parameter": ("parameter", names, {"units": "1", "long_name": "parameter name"}),
            "parameter_2": ("parameter_2", names, {"units": "1", "long_name": "parameter name"}),
            "beta": ("beta", betas, {"units": "1", "long_name": "beta = E_tr / T_B"}),
        },
        attrs={"gamma": gamma, "title": f"fit of the analytic p_beta(epsilon), gamma = {gamma}",
               "method": "binned maximum likelihood on sample-quantile bins, all beta jointly"},
    )  # fmt: skip


def stability_dataset(gamma, a_fit, b_fit, *, a_grid, b_grid, eps_grid, beta_grid, z_grid,
                      y_grid, generalised=None, generalised_grid=20):  # fmt: skip
    """Where positivity (2.40) and App. A.1's condition ∂²f/∂x∂y ≤ 0 hold.

    Per (a, b) of the thesis form: the minimum of p_β(ε) over the (ε, β) grid
    and the maximum of ∂²f/∂x∂y over the (z, y) grid; at the fitted (a, b) also
    the full map of ∂²f/∂x∂y over (z, y). With ``generalised`` (its fitted
    parameters in ``FORMS`` order): for that form, the most negative p_β/max p_β
    per β at the fit, a ``generalised_grid`` × ``generalised_grid`` map of it over
    (k, ν) around the fit, and ∂²f/∂x∂y over (z, y) at the fit.
    """
    import xarray as xr

    from .analytic import analytic_pdf

    min_pdf = np.empty((a_grid.size, b_grid.size))
    max_cross = np.empty_like(min_pdf)
    for i, a in enumerate(a_grid):
        for j, b in enumerate(b_grid):
            min_pdf[i, j] = analytic_pdf(eps_grid[:, None], beta_grid[None, :], gamma, a, b).min()
            max_cross[i, j] = cross_derivative(z_grid[:, None], y_grid[None, :], gamma, a, b).max()
    cross_fit = cross_derivative(z_grid[:, None], y_grid[None, :], gamma, a_fit, b_fit)
    extra = {}
    if generalised is not None:
        # The generalised form at its fit: positivity over the (ε, β) grid and the
        # App. A.1 condition over (z, y).
        ga, gb, gextra = keywords("generalised", generalised)
        pdf = analytic_pdf(eps_grid[:, None], beta_grid[None, :], gamma, ga, gb,
                           form="generalised", **gextra)  # fmt: skip
        peak = pdf.max(axis=0)
        # Positivity around the fit, over the two parameters that shape the distribution's
        # flanks: the crossover k and the lower-tail exponent ν (the others at the fit).
        names = FORMS["generalised"]
        k_grid = generalised[names.index("k")] * np.geomspace(0.1, 10, generalised_grid)
        nu_grid = np.linspace(0.0, 3 * generalised[names.index("nu")], generalised_grid)
        min_rel = np.empty((nu_grid.size, k_grid.size))
        for i, nu in enumerate(nu_grid):
            for j, k in enumerate(k_grid):
                q = analytic_pdf(eps_grid[::4, None], beta_grid[None, ::2], gamma, ga, gb,
                                 form="generalised", **(gextra | {"k": k, "nu": nu}))  # fmt: skip
                min_rel[i, j] = (q.min(axis=0) / q.max(axis=0)).min()
        extra = {
            "generalised_min_relative_pdf_map": (
                ("nu", "k"),
                min_rel,
                {
                    "units": "1",
                    "long_name": "min over (epsilon, beta) of p_beta / max p_beta, "
                    "generalised form, other parameters at the fit",
                },
            ),
            "generalised_min_relative_pdf": (
                ("beta",),
                (pdf / peak).min(axis=0),
                {
                    "units": "1",
                    "long_name": "min over epsilon of p_beta / max p_beta, "
                    "generalised form at its fit (< 0 only by rounding)",
                },
            ),
            "generalised_cross_derivative_at_fit": (
                ("z", "y"),
                cross_derivative(
                    z_grid[:, None], y_grid[None, :], gamma, ga, gb, form="generalised", **gextra
                ),
                {"units": "1", "long_name": "d2f/dxdy, generalised form at its fit"},
            ),
        }
    one = {"units": "1"}
    ds = xr.Dataset(
        {
            "min_pdf": (("a", "b"), min_pdf, one | {
                "long_name": "minimum of p_beta(epsilon) over the (epsilon, beta) grid"}),
            "max_cross_derivative": (("a", "b"), max_cross, one | {
                "long_name": "maximum of d2f/dxdy over the (z, y) grid (App. A.1: <= 0 suffices)"}),
            "cross_derivative_at_fit": (("z", "y"), cross_fit, one | {
                "long_name": "d2f/dxdy at the fitted (a, b)"}),
        } | extra,
        coords={
            "a": ("a", a_grid, one | {"long_name": "parameter a of eq. (2.68)"}),
            "b": ("b", b_grid, one | {"long_name": "parameter b of eq. (2.68)"}),
            "z": ("z", z_grid, one | {"long_name": "z = x / y = epsilon^2"}),
            "y": ("y", y_grid, one | {"long_name": "y = beta / 2"}),
            "beta": ("beta", beta_grid, one | {"long_name": "beta = E_tr / T_B"}),
        } | ({} if generalised is None else {
            "nu": ("nu", nu_grid, one | {"long_name": "lower-tail exponent nu (generalised)"}),
            "k": ("k", k_grid, one | {"long_name": "crossover rate k (generalised)"}),
        }),
        attrs={"gamma": gamma, "a_fit": float(a_fit), "b_fit": float(b_fit),
               "eps_grid": f"{eps_grid.size} points on [{eps_grid[0]}, {eps_grid[-1]}]",
               "beta_grid": f"{beta_grid.size} log-spaced on [{beta_grid[0]}, {beta_grid[-1]}]"},
    )  # fmt: skip
    if generalised is not None:
        ds.attrs["generalised_fit"] = repr(parameter_dict("generalised", generalised))
    return ds
