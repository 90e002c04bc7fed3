"""Elastic spheres: Lamb's vibrational modes and two-sphere collisions (thesis ch. 4.4–5).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from . import first_order, half_space, hertz, quasi_static
from .collision import collide, least_gap, thesis_units
from .lamb_modes import lamb_spectrum, radial_functions
from .surface import ModeSet, mode_set
from .timeline import closest_approach, surface_at, symmetric_energy, timeline

__all__ = [
    "ModeSet",
    "closest_approach",
    "collide",
    "first_order",
    "half_space",
    "hertz",
    "lamb_spectrum",
    "least_gap",
    "mode_set",
    "quasi_static",
    "radial_functions",
    "surface_at",
    "symmetric_energy",
    "thesis_units",
    "timeline",
]
