"""Reproduction of T. Aspelmeier's thesis on energy dissipation in particle collisions [1]_.

The package computes the distribution p_β(ε) of the coefficient of restitution of
two colliding elastic rods in contact with a heat bath (memory equation 2.18 of
the thesis and its analytic approximation, :mod:`restitution.rods`), and the
consequences for a 1D granular gas and its dynamic structure factor S(k, ω)
(:mod:`restitution.gas`). The Snakemake workflow in ``workflow/`` drives it;
:mod:`restitution.io` writes every result as netCDF with units and provenance, and
:mod:`restitution.seeds` derives per-job random streams.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

__version__ = "0.1.0"

__all__ = ["__version__"]
