"""Elastic spheres: Lamb's vibrational modes (thesis ch. 5.1).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from .lamb_modes import lamb_spectrum, radial_functions
from .surface import ModeSet, mode_set

__all__ = ["ModeSet", "lamb_spectrum", "mode_set", "radial_functions"]
