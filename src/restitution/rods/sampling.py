"""Drawing ε from the analytic p_β(ε): inverse-transform sampling (thesis sec. 3.2.3).

ε = D_β⁻¹(u) for uniform u (eq. 3.11). Two ways:

* ``method="invert"``: solve D_β(ε) = u per draw by a safeguarded Newton
  iteration on [ξ, 1/ξ] (the density is the derivative), to |D − u| ≤ 1e-15
  or a bracket of a few ulp; exact, but several evaluations of f̃ per draw.
* ``method="table"``: a :class:`QuantileTable` of ε on a grid in (log β, u),
  bilinear in (log β, u); monotone in u, so a value never leaves [ξ, 1/ξ].
  Its largest error in the distribution function, max |D_β(ε̂(u)) − u|, is
  measured when it is built and stored with it (default grid: 561 × 1193
  nodes; its error: docs/analytic-pbeta.md). Draws at β outside the table's range fall back to
  inversion, never to a clipped β.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import math
import numbers
from typing import NamedTuple

import numba
import numpy as np

from .analytic import N_THETA, FormKernel, cdf_and_pdf, check_density, prepare

__all__ = ["QuantileTable", "TableKernel", "build_table", "idle_table_kernel", "invert_cdf",
           "sample_analytic", "table_draw"]  # fmt: skip


@numba.njit(cache=True, nogil=True)
def invert_cdf(u, beta, form, theta, xi, c, gamma):
    """ε with D_β(ε) = u (eq. 3.11), 0 ≤ u < 1; γ for β = ∞."""
    if math.isinf(beta):
        return gamma
    lo, hi = xi, 1.0 / xi
    x = 0.5 * (lo + hi)
    for _ in range(200):
        d, p = cdf_and_pdf(x, beta, form, theta, xi, c)
        f = d - u
        if f > 0.0:
            hi = x
        else:
            lo = x
        if abs(f) <= 1e-15 or hi - lo <= 4e-16 * hi:
            break
        step = f / p if p > 0.0 else 0.0
        candidate = x - step
        # Newton inside the bracket, otherwise bisect (guarantees convergence).
        if p > 0.0 and lo < candidate < hi and abs(step) < 0.5 * (hi - lo):
            x = candidate
            if abs(step) < 1e-14 * x:
                break
        else:
            x = 0.5 * (lo + hi)
    return x


@numba.njit(cache=True, nogil=True)
def _invert_many(u, beta, form, theta, xi, c, gamma, out):
    for i in range(u.shape[0]):
        out[i] = invert_cdf(u[i], beta[i], form, theta, xi, c, gamma)


@numba.njit(cache=True, nogil=True)
def _fill_table(log_beta, u_nodes, form, theta, xi, c, gamma, values):
    """Quantiles ε(u; β) at every node (u = 1 is the upper bound 1/ξ)."""
    for i in range(log_beta.shape[0]):
        beta = math.exp(log_beta[i])
        for j in range(u_nodes.shape[0]):
            values[i, j] = invert_cdf(min(u_nodes[j], 1.0 - 1e-16), beta, form, theta, xi, c, gamma)


class TableKernel(NamedTuple):
    """What :func:`table_draw` needs of a :class:`QuantileTable`; built by its ``kernel``.

    A named tuple, so that numba compiles one kernel for every table and the
    gas' event loop can carry it as one argument.
    """

    #: First node in log β, and 1/spacing of the (uniform) log β grid.
    log_beta0: float
    inv_dlog_beta: float
    n_beta: int
    #: The u grid, uniform within segments: their ends, 1/spacing, cells, first node.
    seg_end: np.ndarray
    seg_inv_du: np.ndarray
    seg_cells: np.ndarray
    seg_first: np.ndarray
    #: ε at the nodes, shape (n_beta, n_u).
    values: np.ndarray
    #: The analytic form, for inversion outside the table's β range.
    form: FormKernel


@numba.njit(cache=True, nogil=True, inline="always")
def table_draw(u, beta, table):
    """One ε = D_β⁻¹(u) from a :class:`TableKernel`; inversion outside its β range.

    Returns (ε, used_table).
    """
    form = table.form
    if math.isinf(beta):
        return form.gamma, True
    if not beta > 0.0:
        return invert_cdf(u, beta, form.code, form.theta, form.xi, form.c, form.gamma), False
    s = (math.log(beta) - table.log_beta0) * table.inv_dlog_beta
    if s < 0.0 or s > table.n_beta - 1:
        return invert_cdf(u, beta, form.code, form.theta, form.xi, form.c, form.gamma), False
    i = min(int(s), table.n_beta - 2)
    w = s - i
    # The u grid is uniform within segments, finer towards u = 0 and 1.
    seg_end = table.seg_end
    k = 0
    while k < seg_end.shape[0] - 1 and u >= seg_end[k]:
        k += 1
    start = seg_end[k - 1] if k > 0 else 0.0
    r = (u - start) * table.seg_inv_du[k]
    jj = min(int(r), table.seg_cells[k] - 1)
    t = r - jj
    j = table.seg_first[k] + jj
    values = table.values
    e0 = values[i, j] + t * (values[i, j + 1] - values[i, j])
    e1 = values[i + 1, j] + t * (values[i + 1, j + 1] - values[i + 1, j])
    return e0 + w * (e1 - e0), True


def idle_table_kernel() -> TableKernel:
    """A :class:`TableKernel` of the right types that nothing draws from.

    For kernels compiled once for every collision rule (the gas' event loop),
    where a rule that does not sample still needs a value of this type.
    """
    no_cells = np.zeros(1, dtype=np.int64)
    form = FormKernel(0, (1.0,) * N_THETA, 0.5, 0.5, 0.5)
    return TableKernel(0.0, 1.0, 2, np.ones(1), np.ones(1), no_cells, no_cells, np.zeros((2, 2)),
                       form)  # fmt: skip


@numba.njit(cache=True, nogil=True)
def _table_many(u, beta, table, out):
    fallbacks = 0
    for k in range(u.shape[0]):
        out[k], used = table_draw(u[k], beta[k], table)
        fallbacks += not used
    return fallbacks


class QuantileTable:
    """Tabulated inverse distribution function ε(u; β) of one analytic form.

    Bilinear in (log β, u). Linear in u suffices: the u grid is fine where the
    quantile function bends (near u = 0, 1), and cubic Hermite in u measured no
    better, because the error comes from the β direction (∝ Δlog β²).

    Attributes
    ----------
    log_beta : numpy.ndarray
        Nodes in log β (uniform).
    segments : tuple of numpy.ndarray
        The u grid: segment ends, 1/spacing, cells and first node per segment.
    values : numpy.ndarray, shape (n_beta, n_u)
        ε at the nodes.
    max_cdf_error : float
        max |D_β(ε̂(u)) − u| over the check points used when built.
    """

    def __init__(self, gamma, a, b, form, log_beta, segments, values, max_cdf_error=np.nan,
                 params=None):  # fmt: skip
        self.gamma, self.a, self.b, self.form = gamma, float(a), float(b), form
        self.params = {k: float(v) for k, v in (params or {}).items()}
        self.form_kernel = prepare(gamma, a, b, form, self.params)
        self.log_beta = np.asarray(log_beta, dtype=float)
        self.segments = tuple(np.asarray(x) for x in segments)
        self.values = np.ascontiguousarray(values, dtype=float)
        self.max_cdf_error = float(max_cdf_error)
        lb = self.log_beta
        ends, inv_du, cells, first = self.segments
        self.kernel = TableKernel(float(lb[0]), float(1.0 / (lb[1] - lb[0])), int(lb.size),
                                  ends.astype(float), inv_du.astype(float),
                                  cells.astype(np.int64), first.astype(np.int64), self.values,
                                  self.form_kernel)  # fmt: skip

    @property
    def beta_range(self):
        return math.exp(self.log_beta[0]), math.exp(self.log_beta[-1])

    def draw(self, u, beta):
        """ε for uniforms ``u`` at ``beta`` (arrays of equal shape); returns (ε, fallbacks)."""
        u = np.ascontiguousarray(u, dtype=float).ravel()
        beta = np.ascontiguousarray(np.broadcast_to(beta, u.shape), dtype=float)
        out = np.empty(u.size)
        fallbacks = _table_many(u, beta, self.kernel, out)
        return out, int(fallbacks)

    def cdf_error(self, n_check, *, seed=0):
        """max |D_β(ε̂(u)) − u| at ``n_check`` random (log β, u) inside the table."""
        from .analytic import analytic_cdf

        rng = np.random.default_rng(seed)
        beta = np.exp(rng.uniform(self.log_beta[0], self.log_beta[-1], n_check))
        u = rng.random(n_check)
        eps, _ = self.draw(u, beta)
        return float(np.max(np.abs(analytic_cdf(eps, beta, self.gamma, self.a, self.b,
                                                form=self.form, **self.params) - u)))  # fmt: skip

    def matches(self, gamma, a, b, form, params):
        """Whether the table was built for these (γ, form, parameters)."""
        return (self.gamma, self.a, self.b, self.form, self.params) == (
            gamma,
            float(a),
            float(b),
            form,
            {k: float(v) for k, v in params.items()},
        )


#: Segments of the u grid: (end, spacing). Spacing ≤ 2.5e-5 at both ends, where
#: the quantile function runs up to the bounds ξ, 1/ξ through almost no mass: a
#: monotone interpolant errs there by at most one spacing in D.
U_SEGMENTS = ((1e-3, 2.5e-5), (2e-2, 2.5e-4), (0.98, 1e-3), (0.999, 2.5e-4), (1.0, 2.5e-5))


def _u_grid(segments):
    ends = np.array([e for e, _ in segments])
    dus = np.array([d for _, d in segments])
    nodes = [np.array([0.0])]
    first = []
    count = 0
    start = 0.0
    for end, du in segments:
        cells = int(round((end - start) / du))
        first.append(count)
        nodes.append(start + du * np.arange(1, cells + 1))
        count += cells
        start = end
    u = np.concatenate(nodes)
    u[-1] = 1.0
    cells = np.round((ends - np.concatenate([[0.0], ends[:-1]])) / dus).astype(np.int64)
    return u, (ends, 1.0 / dus, cells, np.array(first, dtype=np.int64))


def build_table(gamma, a, b, *, form="thesis", beta_min=1e-3, beta_max=1e4, n_beta=561,
                u_segments=U_SEGMENTS, n_check=100_000, **params):  # fmt: skip
    """Tabulate ε(u; β) (see :class:`QuantileTable`) and measure its CDF error.

    ``form`` and ``**params`` as in :func:`restitution.rods.analytic_pdf`.

    Raises
    ------
    ValueError
        For parameters where the form is not a density (:func:`.analytic.check_density`).
    """
    form_kernel = prepare(gamma, a, b, form, params)
    check_density(form_kernel, form)
    code, theta, xi, c, g = form_kernel
    if not 0 < beta_min < beta_max:
        raise ValueError(f"need 0 < beta_min < beta_max (got {beta_min}, {beta_max})")
    log_beta = np.linspace(math.log(beta_min), math.log(beta_max), int(n_beta))
    u_nodes, segments = _u_grid(u_segments)
    values = np.empty((log_beta.size, u_nodes.size))
    _fill_table(log_beta, u_nodes, code, theta, xi, c, g, values)
    table = QuantileTable(gamma, a, b, form, log_beta, segments, values, params=params)
    table.max_cdf_error = table.cdf_error(n_check) if n_check else np.nan
    return table


def sample_analytic(gamma, beta, n, a, b, *, seed, form="thesis", method="invert", table=None,
                    **params):  # fmt: skip
    """Draw ε from the analytic p_β(ε) by inverse-transform sampling (eq. 3.11).

    Parameters
    ----------
    gamma : str, Fraction or (int, int)
        Length ratio p/s < 1.
    beta : float or array_like
        β per draw (broadcast to ``n``); ``inf`` gives ε = γ, 0 the uniform law.
    n : int
        Number of draws.
    a, b : float
        Parameters of the form.
    seed : int or numpy.random.SeedSequence
    form : {"thesis", "generalised"}
        The form of h(z, y); ``**params`` are its further parameters, as in
        :func:`restitution.rods.analytic_pdf`.
    method : {"invert", "table"}
        Numerical inversion per draw, or a :class:`QuantileTable` (``table``,
        built with :func:`build_table` if not given).

    Returns
    -------
    numpy.ndarray, shape (n,)

    Raises
    ------
    ValueError
        For parameters where the form is not a probability density (positivity
        (2.40) fails somewhere for 1e-3 ≤ β ≤ 1e4, :func:`.analytic.check_density`),
        n < 1, β < 0 or NaN, or an unknown method.
    """
    form_kernel = prepare(gamma, a, b, form, params)
    check_density(form_kernel, form)
    code, theta, xi, c, g = form_kernel
    if not isinstance(n, numbers.Integral) or isinstance(n, bool) or n < 1:
        raise ValueError(f"n must be an integer >= 1 (got {n!r})")
    beta = np.asarray(beta, dtype=float)
    if np.any(np.isnan(beta)) or np.any(beta < 0):
        raise ValueError("beta must be >= 0 (inf for cold baths); got NaN or a negative value")
    beta = np.ascontiguousarray(np.broadcast_to(beta, (n,)), dtype=float)
    u = np.random.default_rng(seed).random(n)
    if method == "invert":
        out = np.empty(n)
        _invert_many(u, beta, code, theta, xi, c, g, out)
        return out
    if method == "table":
        if table is None:
            table = build_table(gamma, a, b, form=form, **params)
        elif not table.matches(gamma, a, b, form, params):
            raise ValueError("the table was built for another gamma, form or parameters")
        return table.draw(u, beta)[0]
    raise ValueError(f"method must be 'invert' or 'table' (got {method!r})")
