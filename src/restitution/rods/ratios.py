"""Length ratios γ = l₁/l₂ = p/s of two colliding rods (thesis ch. 2.1, 2.2.3).

For rational γ = p/s with coprime p ≤ s the bath noise q(τ) is periodic with
period p + s, which bounds the collision time (sec. 2.2.3) and the coefficient
of restitution, ξ ≤ ε ≤ 1/ξ with ξ = 1/(p + s − 1) (eqs. 2.32–2.35).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import math
import numbers
from fractions import Fraction
from typing import NamedTuple

__all__ = ["LengthRatio", "parse_gamma", "parse_gamma_tag"]


class LengthRatio(NamedTuple):
    """A length ratio γ = p/s in lowest terms, 0 < p ≤ s.

    The dimensionless rod periods are Γ₁ = 1 + γ and Γ₂ = 1 + 1/γ (after
    eq. 2.17); they are also the rod masses in units of the reduced mass μ
    (ch. 3.1). ``s Γ₁ = p Γ₂ = p + s`` is the period of q(τ).
    """

    p: int
    s: int

    @property
    def gamma(self) -> float:
        """γ = p/s."""
        return self.p / self.s

    @property
    def period_short(self) -> float:
        """Γ₁ = 1 + γ, the round-trip time of sound in the shorter rod."""
        return 1.0 + self.p / self.s

    @property
    def period_long(self) -> float:
        """Γ₂ = 1 + 1/γ, the round-trip time of sound in the longer rod."""
        return 1.0 + self.s / self.p

    @property
    def period(self) -> int:
        """p + s: the period of q(τ) and the maximum collision time (sec. 2.2.3)."""
        return self.p + self.s

    @property
    def xi(self) -> float:
        """ξ = 1/(p + s − 1) (eq. 2.35), the lower bound of ε; 1/ξ is the upper bound."""
        return 1.0 / (self.p + self.s - 1)

    @property
    def tag(self) -> str:
        """File-name tag ``"p-s"``."""
        return f"{self.p}-{self.s}"

    def __str__(self) -> str:
        return f"{self.p}/{self.s}"


def parse_gamma(gamma) -> LengthRatio:
    """Parse a length ratio γ = p/s.

    Parameters
    ----------
    gamma : str, fractions.Fraction, int, (int, int) or LengthRatio
        ``"4/5"``, ``"1"``, ``Fraction(4, 5)``, ``(4, 5)``. Floats are refused:
        ε depends discontinuously on γ (its bounds depend on p + s), so the
        ratio must be given exactly.

    Returns
    -------
    LengthRatio
        (p, s) in lowest terms.

    Raises
    ------
    ValueError
        If γ is not a ratio p/s of positive integers with p ≤ s.
    """
    if isinstance(gamma, LengthRatio):
        return gamma
    try:
        if isinstance(gamma, str):
            text = gamma.strip()
            if not text or any(c not in "0123456789/ " for c in text):
                raise ValueError
            value = Fraction(text)
        elif isinstance(gamma, Fraction):
            value = gamma
        elif isinstance(gamma, tuple) and len(gamma) == 2:
            p, s = gamma
            if not all(isinstance(v, numbers.Integral) and not isinstance(v, bool) for v in (p, s)):
                raise ValueError
            if s == 0:
                raise ValueError
            value = Fraction(int(p), int(s))
            if int(p) <= 0 or int(s) <= 0:
                raise ValueError
        elif isinstance(gamma, numbers.Integral) and not isinstance(gamma, bool):
            value = Fraction(int(gamma))
        else:
            raise ValueError
    except (ValueError, ZeroDivisionError):
        raise ValueError(
            f"gamma must be a ratio p/s of positive integers with p <= s, given exactly as "
            f"'4/5', Fraction(4, 5) or (4, 5) (got {gamma!r})"
        ) from None
    if not 0 < value <= 1:
        raise ValueError(
            f"gamma must satisfy 0 < p/s <= 1 (got {gamma!r} = {value}); "
            f"label the rods so that the shorter one comes first"
        )
    p, s = value.numerator, value.denominator
    assert math.gcd(p, s) == 1
    return LengthRatio(p, s)


def parse_gamma_tag(tag) -> LengthRatio:
    """Parse the file-name tag ``"p-s"`` of :attr:`LengthRatio.tag` (e.g. ``"4-5"``).

    The tag's p and s need not be in lowest terms; the ratio is reduced and must
    satisfy 0 < p/s ≤ 1, as in :func:`parse_gamma`.
    """
    parts = str(tag).split("-")
    if len(parts) != 2 or not all(part.isdigit() for part in parts):
        raise ValueError(f"gamma tag {tag!r} is not of the form 'p-s' (e.g. '4-5')")
    return parse_gamma((int(parts[0]), int(parts[1])))
