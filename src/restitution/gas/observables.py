"""Observables of the ring gas (thesis ch. 3.3.2): density, local energy, velocities, g(x).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = [
    "cluster_count",
    "cluster_members",
    "coarse_density",
    "local_kinetic_energy",
    "pair_correlation",
]


def coarse_density(positions, length, bins=100):
    """Particles per bin divided by the mean (ch. 3.3.2): 1 for a homogeneous gas."""
    counts, _ = np.histogram(np.mod(positions, length), bins=bins, range=(0.0, length))
    return counts / (positions.size / bins)


def local_kinetic_energy(positions, velocities, masses, length, bins=100):
    """Kinetic energy per particle in each bin (NaN in empty bins)."""
    idx = np.minimum((np.mod(positions, length) / length * bins).astype(int), bins - 1)
    energy = np.bincount(idx, weights=0.5 * masses * velocities**2, minlength=bins)
    count = np.bincount(idx, minlength=bins)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(count > 0, energy / np.maximum(count, 1), np.nan)


@numba.njit(cache=True)
def _pair_histogram(sorted_x, length, r_max, bins):
    n = sorted_x.shape[0]
    hist = np.zeros(bins, dtype=np.int64)
    width = r_max / bins
    for i in range(n):
        for step in range(1, n):
            j = i + step
            d = sorted_x[j - n] + length - sorted_x[i] if j >= n else sorted_x[j] - sorted_x[i]
            if d >= r_max or step > n // 2:
                break
            hist[int(d / width)] += 2  # the pair counts for i and for j
    return hist


def pair_correlation(positions, length, r_max=20.0, bins=200):
    """g(x) = (1/(N−1)) Σ_{i≠j} δ(x − |x_i − x_j|) / (2 ρ) — 1 for an ideal gas.

    Distances are the shorter way round the ring, up to ``r_max``; the thesis'
    definition (ch. 3.3.2) is divided by 2ρ (ρ = N/L; two neighbours at every
    distance in 1D) so that uncorrelated particles give 1.
    """
    x = np.sort(np.mod(positions, length))
    n = x.size
    hist = _pair_histogram(x, float(length), float(r_max), int(bins))
    width = r_max / bins
    density = n / length
    g = hist / (n * width) / (2 * density) * n / (n - 1)
    centres = (np.arange(bins) + 0.5) * width
    return centres, g


def cluster_count(density, threshold=2.0):
    """Number of clusters: maximal runs of bins round the ring with coarse density
    (:func:`coarse_density`) above ``threshold``."""
    dense = np.asarray(density) > threshold
    if dense.all():
        return 1
    # A cluster starts wherever a dense bin follows a dilute one (the ring wraps).
    return int(np.sum(dense & ~np.roll(dense, 1)))


def cluster_members(positions, length, bins=100, threshold=2.0):
    """Indices of the particles in the densest cluster: the contiguous run of bins
    with coarse density above ``threshold`` that contains the densest bin."""
    rho = coarse_density(positions, length, bins)
    peak = int(np.argmax(rho))
    if rho[peak] <= threshold:
        return np.zeros(0, dtype=np.int64)
    lo = hi = peak
    while rho[(lo - 1) % bins] > threshold and (peak - lo) < bins - 1:
        lo -= 1
    while rho[(hi + 1) % bins] > threshold and (hi - lo) < bins - 1:
        hi += 1
    idx = np.minimum((np.mod(positions, length) / length * bins).astype(int), bins - 1)
    members = np.zeros(positions.size, dtype=bool)
    for b in range(lo, hi + 1):
        members |= idx == b % bins
    return np.flatnonzero(members)
