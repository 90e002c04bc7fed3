"""The one-dimensional granular gas of vibrating rods (thesis ch. 3)."""

from .simulation import DEFAULT_N_MODES, simulate

__all__ = ["DEFAULT_N_MODES", "simulate"]
