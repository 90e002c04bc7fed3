"""Two-rod collisions (thesis ch. 2): the memory equation and p_β(ε)."""

from .memory_equation import (
    collision_trajectory,
    default_resolution,
    grid_spec,
    sample_exact,
    solve_from_noise,
)
from .ratios import LengthRatio, parse_gamma

__all__ = [
    "LengthRatio",
    "collision_trajectory",
    "default_resolution",
    "grid_spec",
    "parse_gamma",
    "sample_exact",
    "solve_from_noise",
]
