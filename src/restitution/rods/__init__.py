"""Two-rod collisions (thesis ch. 2): the memory equation and p_β(ε).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from .analytic import FORMS, analytic_cdf, analytic_pdf
from .fit import fit_analytic
from .memory_equation import (
    collision_trajectory,
    default_resolution,
    grid_spec,
    sample_exact,
    solve_from_noise,
)
from .modes import collide_modes
from .ratios import LengthRatio, parse_gamma
from .sampling import build_table, sample_analytic

__all__ = [
    "FORMS",
    "LengthRatio",
    "analytic_cdf",
    "analytic_pdf",
    "build_table",
    "collide_modes",
    "collision_trajectory",
    "default_resolution",
    "fit_analytic",
    "grid_spec",
    "parse_gamma",
    "sample_analytic",
    "sample_exact",
    "solve_from_noise",
]
