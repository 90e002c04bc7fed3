"""The one-dimensional granular gas of vibrating rods (thesis ch. 3).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from .collapse import collapse_map
from .simulation import DEFAULT_N_MODES, simulate
from .structure_factor import (
    dynamic_structure_factor,
    intermediate_scattering_function,
    static_structure_factor,
)

__all__ = [
    "DEFAULT_N_MODES",
    "collapse_map",
    "dynamic_structure_factor",
    "intermediate_scattering_function",
    "simulate",
    "static_structure_factor",
]
