"""Reproduction of T. Aspelmeier (2000), *stochastic coefficient of restitution*.

The package computes the distribution p_β(ε) of the coefficient of restitution of
two colliding elastic rods in contact with a heat bath (memory equation 2.18 of
the thesis and its analytic approximation), and the consequences for a 1D
granular gas, its dynamic structure factor S(k, ω) and vibrating spheres. The
Snakemake workflow in ``workflow/`` drives it; :mod:`restitution.io` writes every
result as netCDF with units and provenance, and :mod:`restitution.seeds` derives
per-job random streams.
"""

__version__ = "0.1.0"

__all__ = ["__version__"]
