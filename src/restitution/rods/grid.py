"""The time grid on which the memory equation (2.18) is solved, and its resolutions.

The grid spacing is Δτ = 1/(p s K) for an integer K, so that Γ₁ = p(p+s)K Δτ,
Γ₂ = s(p+s)K Δτ and the collision window p + s = ps(p+s)K Δτ are whole numbers of
steps: every memory shift νΓ_i of (2.18) lands on a grid point. The *resolution*
r = p s K is the number of grid points per unit τ; it must be a multiple of p s.

Resolutions, in one place
-------------------------
Every resolution in the project is one of these; all are grid points per unit τ.

* :func:`default_resolution` (γ, β): what :func:`~restitution.rods.sample_exact`
  uses when ``resolution=None``. ``BASE_RESOLUTION`` for β ≥ ``STEPS_PER_BETA`` /
  ``BASE_RESOLUTION`` (= 4/3), and Δτ = β/``STEPS_PER_BETA`` below, where the noise is
  large and a coarser grid leaves an atom at ε = 1/ξ.
* ``BASE_RESOLUTION`` is also the default of :func:`restitution.gas.simulate`'s
  ``exact_resolution``: the gas solves every collision on one fixed grid, whatever
  its β. The workflow sets it from the config key ``gas.exact_resolution``.
* The config key ``pbeta.resolution`` is a floor for the Monte-Carlo histograms: each
  β uses max(``pbeta.resolution``, :func:`default_resolution`).
* ``COARSE_RESOLUTION`` is the coarse grid of the refined scheme (:func:`coarse_grid`),
  which returns the solution on the fine grid; it does not set the accuracy.

The bias each of these grids leaves in ⟨ε⟩, and its cost, are measured by the
benchmark rules and documented in ``docs/memory-equation.md``.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import math
import numbers

from .ratios import LengthRatio, parse_gamma

__all__ = [
    "BASE_RESOLUTION",
    "COARSE_RESOLUTION",
    "STEPS_PER_BETA",
    "GridSpec",
    "check_beta",
    "coarse_grid",
    "default_resolution",
    "grid_spec",
]

#: Default resolution (grid points per unit τ) where β ≥ STEPS_PER_BETA / BASE_RESOLUTION.
BASE_RESOLUTION = 1200
#: Below that β the default spacing follows β: Δτ = β / STEPS_PER_BETA.
STEPS_PER_BETA = 1600.0
#: Target resolution of the refined scheme's coarse grid.
COARSE_RESOLUTION = 20


class GridSpec:
    """The time grid of one collision.

    Attributes
    ----------
    ratio : LengthRatio
    steps_per_slab : int
        K; Δτ = 1/(p s K).
    step : float
        Δτ.
    n_short, n_long : int
        Grid steps in Γ₁ and Γ₂.
    n_window : int
        Grid steps in the collision window p + s.
    """

    __slots__ = ("ratio", "steps_per_slab", "step", "n_short", "n_long", "n_window")

    def __init__(self, ratio: LengthRatio, steps_per_slab: int):
        p, s = ratio
        self.ratio = ratio
        self.steps_per_slab = int(steps_per_slab)
        self.step = 1.0 / (p * s * self.steps_per_slab)
        self.n_short = p * (p + s) * self.steps_per_slab
        self.n_long = s * (p + s) * self.steps_per_slab
        self.n_window = p * s * (p + s) * self.steps_per_slab

    @property
    def resolution(self) -> int:
        """Grid points per unit τ, p s K."""
        return self.ratio.p * self.ratio.s * self.steps_per_slab

    def __repr__(self) -> str:
        return f"GridSpec(gamma={self.ratio}, resolution={self.resolution})"


def check_beta(beta) -> float:
    """β as a float > 0 (``inf`` allowed: cold baths); ValueError otherwise."""
    try:
        value = float(beta)
    except (TypeError, ValueError):
        raise ValueError(f"beta must be a positive number (got {beta!r})") from None
    if not value > 0:  # also catches NaN
        raise ValueError(f"beta must be > 0 (got {beta!r}); use inf for cold baths")
    return value


def default_resolution(gamma, beta) -> int:
    """Grid resolution (points per unit τ) that ``sample_exact`` uses by default.

    ``BASE_RESOLUTION`` points per unit τ for β ≥ 4/3, and Δτ = β/``STEPS_PER_BETA``
    below, rounded up to a multiple of p s (so that every memory shift is on the
    grid). Cold baths (β = ∞) need no grid beyond p s.
    """
    ratio = parse_gamma(gamma)
    beta = check_beta(beta)
    if math.isinf(beta):
        target = ratio.p * ratio.s
    else:
        target = max(BASE_RESOLUTION, math.ceil(STEPS_PER_BETA / beta))
    unit = ratio.p * ratio.s
    return int(unit * math.ceil(target / unit))


def grid_spec(gamma, resolution) -> GridSpec:
    """Validate ``resolution`` for ``gamma`` and return the grid."""
    ratio = parse_gamma(gamma)
    unit = ratio.p * ratio.s
    if (
        not isinstance(resolution, numbers.Integral)
        or isinstance(resolution, bool)
        or resolution < 1
    ):
        raise ValueError(f"resolution must be a positive integer (got {resolution!r})")
    if resolution % unit:
        lower = max(unit, unit * (resolution // unit))
        raise ValueError(
            f"resolution must be a multiple of p*s = {unit} for gamma = {ratio}, so that "
            f"every memory shift ν Γ_i lands on the grid (got {resolution}; "
            f"nearest allowed: {lower} or {lower + unit})"
        )
    return GridSpec(ratio, resolution // unit)


def coarse_grid(grid: GridSpec) -> GridSpec:
    """The coarse grid of the refined scheme: spacing near 1/``COARSE_RESOLUTION``.

    Its steps per slab K_c divide the fine grid's K, so every coarse cell holds
    a whole number of fine steps and the memory shifts stay on both grids.
    """
    unit = grid.ratio.p * grid.ratio.s
    k_fine = grid.steps_per_slab
    k_coarse = max(1, COARSE_RESOLUTION // unit)
    while k_fine % k_coarse:
        k_coarse -= 1
    return GridSpec(grid.ratio, k_coarse)
