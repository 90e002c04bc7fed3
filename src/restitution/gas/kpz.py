"""The Prähofer–Spohn scaling function f_KPZ of the sound peaks (:mod:`.hydrodynamics`).

f_KPZ(y) = g''(y)/4, with g the scaling function of stationary one-dimensional KPZ
growth as tabulated by Prähofer and Spohn (``kpz_gy.txt``, shipped with the package,
y = 0 … 8.84 in steps of 1/128, g even). f_KPZ is even, ∫ f_KPZ dy = 1 and
∫ y² f_KPZ dy = 0.510523; its tails fall like exp(−const·|y|³) and are below 1e-10
of its peak (0.5425) at the end of the table, past which it is taken as zero.

References
----------
.. [1] M. Prähofer and H. Spohn, "Exact scaling functions for one-dimensional
   stationary KPZ growth", J. Stat. Phys. 115, 255–279 (2004).
"""

from __future__ import annotations

from functools import cache
from importlib import resources

import numpy as np
from scipy import interpolate

__all__ = ["kpz_scaling_function", "kpz_table"]

#: Sixth-order central stencil of the second derivative, offsets −3 … 3, times h².
_STENCIL = np.array([1 / 90, -3 / 20, 3 / 2, -49 / 18, 3 / 2, -3 / 20, 1 / 90])


@cache
def kpz_table():
    """(y, g(y), f_KPZ(y)) on the table's grid, f = g''/4 by a sixth-order stencil
    (g continued evenly below y = 0 and linearly, as 2|y|, past the end)."""
    with resources.files(__package__).joinpath("kpz_gy.txt").open() as fh:
        y, g = np.loadtxt(fh, unpack=True)
    h = y[1] - y[0]
    tail = g[-1] + 2.0 * h * np.arange(1, 4)  # g = 2|y| to the table's precision there
    padded = np.concatenate([g[3:0:-1], g, tail])
    f = np.convolve(padded, _STENCIL[::-1], mode="valid") / h**2 / 4.0
    return y, g, f


@cache
def _spline():
    y, _, f = kpz_table()
    return interpolate.CubicSpline(y, f, bc_type=((1, 0.0), (1, 0.0)))  # f even, flat tail


def kpz_scaling_function(y):
    """f_KPZ(y) (module docstring), for any real y; zero past the table."""
    y = np.abs(np.asarray(y, dtype=float))
    y_max = kpz_table()[0][-1]
    return np.where(y <= y_max, _spline()(np.minimum(y, y_max)), 0.0)
