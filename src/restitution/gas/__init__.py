"""The one-dimensional granular gas of vibrating rods (thesis ch. 3)."""

from .simulation import DEFAULT_N_MODES, simulate
from .structure_factor import dynamic_structure_factor, static_structure_factor

__all__ = ["DEFAULT_N_MODES", "dynamic_structure_factor", "simulate", "static_structure_factor"]
