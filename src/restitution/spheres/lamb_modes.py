"""Vibrational modes of a free, homogeneous, isotropic elastic sphere (thesis ch. 5.1).

After Lamb (1882). Units: the sphere's radius R = 1 and transversal sound speed
c_t = 1, so a mode's frequency is ω = k c_t/R with k its dimensionless wavenumber;
h = k c_t/c_l with (c_t/c_l)² = (1 − 2σ)/(2(1 − σ)) for Poisson number σ.

Spheroidal modes (n = 0, 1, 2, …; m = −n … n; l = 1, 2, …) come from the potentials
φ = A j_n(h r) Y_nm and ψ = B j_n(k r) Y_nm, u = ∇φ + ∇×∇×(r ψ), so that on every
sphere of radius r

    u = U(r) Y_nm r̂ + V(r) ∇₁Y_nm,
    U = A h j_n'(hr) + B n(n+1) j_n(kr)/r,    V = A j_n(hr)/r + B (j_n(kr)/r + k j_n'(kr)),

∇₁ the angular gradient (∂_θ, ∂_φ/sin θ). The traction σ·r̂ vanishes at r = 1 for
(A, B) ≠ 0 where the 2 × 2 determinant of

    σ_rr/μ:   A (2L − k²) j_n(h) − 4A h j_n'(h)          + 2B L (k j_n'(k) − j_n(k)),
    σ_r⊥/μ:   2A (h j_n'(h) − j_n(h))                      + B ((2L − 2 − k²) j_n(k) − 2k j_n'(k))

vanishes (L = n(n + 1)); for n = 0 only the A row of σ_rr remains. Toroidal modes,
u = j_n(kr) r̂ × ∇₁Y_nm (n ≥ 1), obey k j_n'(k) − j_n(k) = 0. The rigid translation
(spheroidal n = 1) and rotation (toroidal n = 1) have k = 0 and are not modes here.

The roots k_nl are found on a scan of the determinant, with each pair (j_n, x j_n') of
h and of k divided by its norm so that it neither underflows nor gains poles, at two
resolutions: a root pair
closer than the scan step would leave no sign change at one resolution and reappear at
the other, so the step is halved until both resolutions find the same roots. Each root
is then refined by Brent's method to 1e-13 (well inside the 1e-10 asked of it).

Mode sets (5.3): Ω_ωmax = {(n, m, l) | ω_nml ≤ ω_max}, counted with the (2n + 1)-fold
degeneracy in m, spheroidal modes only by default (n = 0 included, the k = 0 translation
excluded); Ω_ωmax,nmax also requires n ≤ n_max. For σ = 1/3 this counting gives
|Ω₁₅| = 393, |Ω₂₀| = 860, |Ω₂₅| = 1555, the thesis' numbers (tests).

Normalisation: ∫ ρ u_ν · u_μ dV = M δ_νμ, M the sphere's mass, so that the vibrational
Hamiltonian is Σ (p²/2M + M ω² q²/2) (4.25) with q the amplitude (a length) and u
dimensionless: on the unit ball ∫ (U² + L V²) r² dr = 4π/3 for real, orthonormal
spherical harmonics (∫ Y² dΩ = 1, ∫ |∇₁Y|² dΩ = L).

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
.. [2] H. Lamb, On the vibrations of an elastic sphere, Proc. London Math. Soc. 13, 189
   (1882).
"""

from __future__ import annotations

import math

import numpy as np
import xarray as xr
from scipy.optimize import brentq
from scipy.special import roots_legendre, spherical_jn

__all__ = [
    "KINDS",
    "frequency_determinant",
    "lamb_spectrum",
    "radial_functions",
    "speed_ratio",
]

KINDS = ("spheroidal", "toroidal")
#: First scan step in k, halved until two resolutions agree.
_SCAN_STEP = 0.02
_MAX_HALVINGS = 8
#: Degrees n are scanned until this many in a row have no root up to k_max.
_EMPTY_DEGREES = 3


def _check_sigma(sigma):
    sigma = float(sigma)
    if not -1.0 < sigma < 0.5:
        raise ValueError(f"the Poisson number sigma must lie in (-1, 1/2) (got {sigma!r})")
    return sigma


def speed_ratio(sigma):
    """c_t/c_l = √((1 − 2σ)/(2(1 − σ)))."""
    sigma = _check_sigma(sigma)
    return math.sqrt((1.0 - 2.0 * sigma) / (2.0 * (1.0 - sigma)))


def _bessel(n, x):
    """j_n(x) and x j_n'(x), both divided by their norm √(j_n² + (x j_n')²) > 0.

    The two never vanish together, so the norm adds no zeros or poles, and it keeps the
    determinant of order one at every n and x (h^n k^n, the scale it replaces,
    underflows the determinant near k ≈ 115 at n = 82). Where the norm itself
    underflows (x far below any root, j_n ∝ x^n) the pair takes the direction of its
    small-x form, (1, n − x²/(2n + 3)).
    """
    x = np.asarray(x, dtype=float)
    j = spherical_jn(n, x)
    dj = x * spherical_jn(n, x, derivative=True)
    norm = np.hypot(j, dj)
    lost = norm < 1e-250
    with np.errstate(invalid="ignore", divide="ignore"):
        j, dj = j / norm, dj / norm
    if np.any(lost):
        ratio = n - x * x / (2 * n + 3)
        size = np.hypot(1.0, ratio)
        j, dj = np.where(lost, 1.0 / size, j), np.where(lost, ratio / size, dj)
    return j, dj


def frequency_determinant(n, k, sigma, kind="spheroidal"):
    """The traction-free condition of degree n at wavenumbers k, divided by a positive
    norm of the Bessel functions of h and of k (see ``_bessel``).

    Its zeros in k > 0 are the k_nl of the module docstring; the sign carries no meaning.
    """
    k = np.asarray(k, dtype=float)
    if kind == "toroidal":
        jk, djk = _bessel(n, k)
        return djk - jk  # (k j' − j)/k^n
    if kind != "spheroidal":
        raise ValueError(f"kind must be one of {KINDS} (got {kind!r})")
    h = k * speed_ratio(sigma)
    big_l = n * (n + 1)
    jh, djh = _bessel(n, h)  # j_n(h), h j_n'(h), over their norm
    jk, djk = _bessel(n, k)
    # every A term is linear in (j_n(h), h j_n'(h)), every B term in (j_n(k), k j_n'(k)):
    # the two norms divide the determinant by a positive factor
    srr_a = (2 * big_l - k * k) * jh - 4 * djh
    if n == 0:
        return srr_a
    srt_a = 2 * (djh - jh)
    srr_b = 2 * big_l * (djk - jk)
    srt_b = (2 * big_l - 2 - k * k) * jk - 2 * djk
    return srr_a * srt_b - srr_b * srt_a


def _degree_roots(n, k_max, sigma, kind, step):
    ks = np.arange(step, k_max + step, step)
    values = frequency_determinant(n, ks, sigma, kind)
    change = np.flatnonzero(np.sign(values[:-1]) * np.sign(values[1:]) < 0)
    roots = [brentq(lambda x: float(frequency_determinant(n, x, sigma, kind)), ks[i], ks[i + 1],
                    xtol=1e-14, rtol=1e-15, maxiter=200) for i in change]  # fmt: skip
    return np.array([r for r in roots if r <= k_max])


def _roots_checked(n, k_max, sigma, kind):
    """Roots of degree n up to k_max, the same at two scan resolutions (module docstring)."""
    step = _SCAN_STEP
    coarse = _degree_roots(n, k_max, sigma, kind, step)
    for _ in range(_MAX_HALVINGS):
        step /= 2
        fine = _degree_roots(n, k_max, sigma, kind, step)
        if fine.size == coarse.size and np.allclose(fine, coarse, rtol=0, atol=1e-10):
            return fine
        coarse = fine
    raise RuntimeError(f"the roots of degree {n} did not settle at a scan step of {step}")


def lamb_spectrum(sigma, k_max, kind="spheroidal"):
    """Every root k_nl ≤ k_max of the frequency equation, k = ωR/c_t (module docstring).

    Parameters
    ----------
    sigma : float
        Poisson number, −1 < σ < 1/2.
    k_max : float
        Largest dimensionless wavenumber (ω_max in units of c_t/R).
    kind : {"spheroidal", "toroidal"}

    Returns
    -------
    xarray.Dataset
        Over ``root`` (sorted by k): ``n``, ``l`` (1, 2, … within each n), ``k`` and
        ``degeneracy`` = 2n + 1.
    """
    sigma = _check_sigma(sigma)
    if not k_max > 0:
        raise ValueError(f"k_max must be > 0 (got {k_max!r})")
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS} (got {kind!r})")
    rows = []
    n = 0 if kind == "spheroidal" else 1
    empty = 0
    while empty < _EMPTY_DEGREES:
        roots = _roots_checked(n, float(k_max), sigma, kind)
        if kind == "toroidal" and n == 1:
            roots = roots[roots > 1e-6]  # the rigid rotation
        rows += [(n, overtone + 1, float(k)) for overtone, k in enumerate(roots)]
        empty = empty + 1 if roots.size == 0 else 0
        n += 1
    rows.sort(key=lambda row: row[2])
    n_, l_, k_ = (np.array(c) for c in zip(*rows, strict=True)) if rows else (
        np.zeros(0, int), np.zeros(0, int), np.zeros(0))  # fmt: skip
    one = {"units": "1"}
    return xr.Dataset(
        {
            "n": ("root", n_.astype(np.int64), one | {"long_name": "degree n (angular order)"}),
            "l": ("root", l_.astype(np.int64), one | {"long_name": "overtone l within degree n"}),
            "k": ("root", k_, one | {"long_name": "k = omega R / c_t"}),
            "degeneracy": ("root", (2 * n_ + 1).astype(np.int64), one | {"long_name":
                           "2n + 1 modes m = -n ... n"}),
        },
        attrs={"sigma": sigma, "k_max": float(k_max), "kind": kind},
    )  # fmt: skip


def _null_vector(n, k, sigma):
    """(A, B) with the traction-free boundary condition at r = 1 (spheroidal, n ≥ 1)."""
    h = k * speed_ratio(sigma)
    big_l = n * (n + 1)
    jh, djh = spherical_jn(n, h), spherical_jn(n, h, derivative=True)
    jk, djk = spherical_jn(n, k), spherical_jn(n, k, derivative=True)
    srr_a = (2 * big_l - k * k) * jh - 4 * h * djh
    srr_b = 2 * big_l * (k * djk - jk)
    srt_a = 2 * (h * djh - jh)
    srt_b = (2 * big_l - 2 - k * k) * jk - 2 * k * djk
    # Either row gives the null vector; the larger one is the better conditioned.
    if math.hypot(srr_a, srr_b) >= math.hypot(srt_a, srt_b):
        return srr_b, -srr_a
    return srt_b, -srt_a


def _unnormalised(n, k, sigma, r, kind):
    r = np.asarray(r, dtype=float)
    if kind == "toroidal":
        return np.zeros_like(r), spherical_jn(n, k * r)  # (0, W): u = W r̂ × ∇₁Y
    h = k * speed_ratio(sigma)
    if n == 0:
        return h * spherical_jn(0, h * r, derivative=True), np.zeros_like(r)
    a, b = _null_vector(n, k, sigma)
    with np.errstate(invalid="ignore", divide="ignore"):
        jk_over_r = np.where(r > 0, spherical_jn(n, k * r) / np.where(r > 0, r, 1.0),
                             k / 3.0 if n == 1 else 0.0)  # fmt: skip
        jh_over_r = np.where(r > 0, spherical_jn(n, h * r) / np.where(r > 0, r, 1.0),
                             h / 3.0 if n == 1 else 0.0)  # fmt: skip
    big_l = n * (n + 1)
    u = a * h * spherical_jn(n, h * r, derivative=True) + b * big_l * jk_over_r
    v = a * jh_over_r + b * (jk_over_r + k * spherical_jn(n, k * r, derivative=True))
    return u, v


def radial_functions(n, k, sigma, r, kind="spheroidal"):
    """U(r), V(r) of the mode (n, k), normalised: ∫₀¹ (U² + n(n+1) V²) r² dr = 4π/3.

    For toroidal modes U = 0 and V is W of u = W r̂ × ∇₁Y. The overall sign is fixed by
    U(1) > 0 (V(1) > 0 where U(1) = 0).
    """
    sigma = _check_sigma(sigma)
    nodes, weights = roots_legendre(max(64, 4 * int(k) + 32))
    x = 0.5 * (nodes + 1.0)
    u, v = _unnormalised(n, k, sigma, x, kind)
    big_l = n * (n + 1)
    norm = 0.5 * np.sum(weights * (u * u + big_l * v * v) * x * x)
    scale = math.sqrt((4.0 * math.pi / 3.0) / norm)
    u1, v1 = _unnormalised(n, k, sigma, np.array([1.0]), kind)
    if (u1[0] if abs(u1[0]) > 1e-12 * max(abs(v1[0]), 1.0) else v1[0]) < 0:
        scale = -scale
    u, v = _unnormalised(n, k, sigma, r, kind)
    return scale * u, scale * v


def spectrum_dataset(sigma, omega_max, radius_ratio):
    """The spectrum up to max(omega_max), the size of each Ω_ωmax, and the lowest period
    of the larger sphere of a pair R₂ = radius_ratio · R₁ in the units of (5.4)–(5.6).

    In those units (L = 2R₁R₂/(R₁ + R₂), c = c_t for one material) sphere 2 has radius
    (1 + radius_ratio)/2, so its lowest mode has period 2π (1 + radius_ratio)/(2 k_min).
    """
    omega_max = np.sort(np.asarray(omega_max, dtype=float))
    spec = lamb_spectrum(sigma, float(omega_max[-1]))
    counts = np.array([int(spec.degeneracy.values[spec.k.values <= w].sum()) for w in omega_max])
    roots = np.array([int((spec.k.values <= w).sum()) for w in omega_max])
    k_min = float(spec.k.values.min())
    one = {"units": "1"}
    spec["mode_count"] = ("omega_max", counts, one | {"long_name":
                          "modes in Omega_omega_max, with their 2n + 1 degeneracy"})  # fmt: skip
    spec["root_count"] = ("omega_max", roots, one | {"long_name": "distinct (n, l) in it"})
    spec = spec.assign_coords(omega_max=("omega_max", omega_max, {"units": "c_t/R",
                                         "long_name": "omega_max of the mode set"}))  # fmt: skip
    spec.attrs.update(lowest_k=k_min, radius_ratio=float(radius_ratio),
                      lowest_period_larger_sphere=2 * math.pi * (1 + radius_ratio)
                      / (2 * k_min))  # fmt: skip
    return spec
