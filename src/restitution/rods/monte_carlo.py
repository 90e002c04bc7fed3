"""Monte-Carlo histograms of p_β(ε) from the memory equation (thesis sec. 2.4.1, Fig. 2.2a).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import numpy as np
import xarray as xr

from .memory_equation import default_resolution, sample_exact
from .ratios import parse_gamma

__all__ = ["QUANTILE_LEVELS", "pbeta_histograms", "summarize_samples"]

#: Probability levels at which the empirical quantile function is stored. The
#: fit of the analytic form uses them (bins between consecutive sample quantiles
#: hold equal counts), and so does the KS distance, to 1/1000.
QUANTILE_LEVELS = np.linspace(0.0, 1.0, 1001)


def summarize_samples(eps, edges):
    """Histogram and moments of one β's samples.

    Returns a dict of the normalised histogram (density on ``edges``), the
    counts, and mean/variance of ε and ε² with the standard errors of the means.
    """
    eps = np.asarray(eps, dtype=float)
    counts, _ = np.histogram(eps, bins=edges)
    outside = eps.size - counts.sum()
    if outside:
        # Every sample must lie in [ξ, 1/ξ] (eqs. 2.32–2.34); never clip silently.
        raise ValueError(
            f"{outside} samples fall outside the histogram range [{edges[0]}, {edges[-1]}]"
        )
    widths = np.diff(edges)
    n = eps.size
    eps2 = eps**2
    return {
        "counts": counts,
        "pdf": counts / (n * widths),
        "n_samples": n,
        "mean_epsilon": eps.mean(),
        "var_epsilon": eps.var(ddof=1) if n > 1 else 0.0,
        "mean_epsilon_sq": eps2.mean(),
        "var_epsilon_sq": eps2.var(ddof=1) if n > 1 else 0.0,
        "min_epsilon": eps.min(),
        "max_epsilon": eps.max(),
        "quantiles": np.quantile(eps, QUANTILE_LEVELS, method="inverted_cdf"),
    }


def pbeta_histograms(gamma, betas, n, *, seeds, bins, resolution=None, threads=None, log=None):
    """Monte-Carlo estimate of p_β(ε) for one length ratio over a grid of β.

    Parameters
    ----------
    gamma : str, Fraction or (int, int)
        Length ratio p/s.
    betas : sequence of float
        β = E_tr / T_B values (> 0).
    n : int
        Collisions per β.
    seeds : sequence of int or numpy.random.SeedSequence
        One independent seed per β.
    bins : int
        Histogram bins on [ξ, 1/ξ] (eq. 2.43), uniform in ε.
    resolution : int, optional
        Grid points per unit τ, at least: it is rounded up to a multiple of p s
        (every memory shift of (2.18) on the grid; 3200 becomes 3201 at γ = 1/3),
        and where :func:`default_resolution` asks for a finer grid (at small β,
        where Δτ = β/1600 keeps the grid atom at ε = 1/ξ below 1 %) that is used.
        The grid used at each β is returned. Default: :func:`default_resolution`.
    threads : int, optional
        Worker threads for :func:`sample_exact`.
    log : callable, optional
        Called with a progress message after each β.

    Returns
    -------
    xarray.Dataset
        ``pdf(beta, epsilon)``, ``counts``, the moments per β, and the grid
        resolution used per β, all with units and long names.
    """
    ratio = parse_gamma(gamma)
    betas = np.asarray(betas, dtype=float)
    if len(seeds) != betas.size:
        raise ValueError(f"need one seed per beta (got {len(seeds)} seeds, {betas.size} betas)")
    if ratio.p == ratio.s:
        # γ = 1: p_β = δ(ε − 1) (eq. 2.38); a histogram on [1, 1] has no width.
        lo, hi = 0.5, 1.5
    else:
        lo, hi = ratio.xi, 1.0 / ratio.xi
    edges = np.linspace(lo, hi, int(bins) + 1)
    rows = []
    used = []
    for i, (beta, seed) in enumerate(zip(betas, seeds, strict=True)):
        res = default_resolution(ratio, beta)
        if resolution is not None:
            unit = ratio.p * ratio.s
            res = max(unit * -(-int(resolution) // unit), res)
        eps = sample_exact(ratio, beta, n, seed=seed, resolution=res, threads=threads)
        rows.append(summarize_samples(eps, edges))
        used.append(res)
        if log is not None:
            log(f"gamma={ratio} beta={beta:.4g} ({i + 1}/{betas.size}): "
                f"<eps>={rows[-1]['mean_epsilon']:.5f}, resolution={res}")  # fmt: skip

    def stack(key):
        return np.array([r[key] for r in rows])

    centres = 0.5 * (edges[1:] + edges[:-1])
    n_samples = stack("n_samples")
    ds = xr.Dataset(
        {
            "pdf": (("beta", "epsilon"), stack("pdf"), {
                "units": "1", "long_name": "normalised histogram of the coefficient of "
                "restitution, p_beta(epsilon) (thesis Fig. 2.2a)"}),
            "counts": (("beta", "epsilon"), stack("counts").astype(np.int64), {
                "units": "1", "long_name": "samples per histogram bin"}),
            "epsilon_edges": (("edge",), edges, {
                "units": "1", "long_name": "histogram bin edges in epsilon"}),
            "n_samples": (("beta",), n_samples.astype(np.int64), {
                "units": "1", "long_name": "number of simulated collisions"}),
            "mean_epsilon": (("beta",), stack("mean_epsilon"), {
                "units": "1", "long_name": "mean coefficient of restitution <epsilon>"}),
            "var_epsilon": (("beta",), stack("var_epsilon"), {
                "units": "1", "long_name": "variance of epsilon"}),
            "mean_epsilon_sq": (("beta",), stack("mean_epsilon_sq"), {
                "units": "1", "long_name": "mean of epsilon^2 (energy restitution)"}),
            "var_epsilon_sq": (("beta",), stack("var_epsilon_sq"), {
                "units": "1", "long_name": "variance of epsilon^2"}),
            "stderr_mean_epsilon": (("beta",), np.sqrt(stack("var_epsilon") / n_samples), {
                "units": "1", "long_name": "standard error of <epsilon>"}),
            "stderr_mean_epsilon_sq": (("beta",), np.sqrt(stack("var_epsilon_sq") / n_samples), {
                "units": "1", "long_name": "standard error of <epsilon^2>"}),
            "min_epsilon": (("beta",), stack("min_epsilon"), {
                "units": "1", "long_name": "smallest epsilon observed"}),
            "max_epsilon": (("beta",), stack("max_epsilon"), {
                "units": "1", "long_name": "largest epsilon observed"}),
            "epsilon_quantile": (("beta", "probability"), stack("quantiles"), {
                "units": "1", "long_name": "empirical quantile function of epsilon"}),
            "resolution": (("beta",), np.array(used, dtype=np.int64), {
                "units": "1/tau", "long_name": "grid points per unit dimensionless time"}),
        },
        coords={
            "beta": ("beta", betas, {"units": "1", "long_name": "beta = E_tr / T_B"}),
            "epsilon": ("epsilon", centres, {
                "units": "1", "long_name": "coefficient of restitution (bin centre)"}),
            "probability": ("probability", QUANTILE_LEVELS, {
                "units": "1", "long_name": "probability level of the quantile"}),
        },
        attrs={
            "title": f"Monte-Carlo p_beta(epsilon) for gamma = {ratio} from eq. (2.18)",
            "gamma": str(ratio),
            "gamma_value": ratio.gamma,
            "xi": ratio.xi,
        },
    )  # fmt: skip
    return ds
