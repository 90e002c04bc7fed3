"""A sphere's mode set and its deformed surface, evaluated fast (thesis ch. 5.1, 5.2).

A :class:`ModeSet` holds the modes (n, m, l) of Ω_ωmax (or Ω_ωmax,nmax) with their
frequencies and surface amplitudes U_nl(1), V_nl(1) of :mod:`.lamb_modes`. On the unit
sphere a spheroidal mode displaces the surface by u = U Y_nm r̂ + V ∇₁Y_nm, so the
surface of a sphere with mode amplitudes q_ν is

    p(θ, φ) = r̂ (1 + S) + ∇₁T,    S = Σ_ν q_ν U_ν Y_ν,   T = Σ_ν q_ν V_ν Y_ν:

two scalar fields, each a sum over (n, m) once the amplitudes are contracted over l.
The real, orthonormal spherical harmonics

    Y_n0 = P̄_n^0(cos θ),  Y_nm = √2 P̄_n^m(cos θ) cos mφ,  Y_n,−m = √2 P̄_n^m(cos θ) sin mφ,

come from the stable recurrences of the fully normalised associated Legendre functions
P̄_n^m (∫ Y² dΩ = 1), cos mφ and sin mφ from the angle-addition recurrence, and the
θ-derivatives from

    ∂_θ P̄_n^m = (n cos θ P̄_n^m − √((2n+1)(n² − m²)/(2n−1)) P̄_{n−1}^m) / sin θ,
    ∂²_θ P̄_n^m = −cot θ ∂_θ P̄_n^m − (n(n+1) − m²/sin²θ) P̄_n^m   (Legendre's equation),

so that one point costs O(n_max²) operations and no library call per mode. Both are
singular at the poles θ = 0, π; the simulator keeps the contact away from them by the
choice of each sphere's polar axis.

References
----------
.. [1] T. Aspelmeier, *Microscopic models of energy dissipation by internal degrees
   of freedom in particle collisions*, Dissertation, Georg-August-Universität
   Göttingen (2000).
"""

from __future__ import annotations

import functools
import math

import numba
import numpy as np

from .lamb_modes import KINDS, lamb_spectrum, radial_functions

__all__ = ["ModeSet", "harmonics", "mode_set"]

#: Harmonic values per (n, m): Y, ∂θY, ∂φY, ∂θθY, ∂θφY, ∂φφY.
N_DERIVATIVES = 6


def _harmonic_index(n, m):
    """Row of Y_nm in the (n_max + 1)² harmonics, ordered n = 0, 1, …; m = −n … n."""
    return n * n + n + m


def legendre_tables(n_max):
    """Coefficients of the recurrences of the normalised P̄_n^m, tabulated once per n_max.

    P̄_n^m = a_nm (x P̄_{n−1}^m − b_nm P̄_{n−2}^m) and
    ∂θP̄_n^m = (n x P̄_n^m − d_nm P̄_{n−1}^m)/sin θ, so that a point costs multiply-adds.
    Returns fresh copies of (a, b, d).
    """
    return tuple(table.copy() for table in _legendre_tables(int(n_max)))


@functools.lru_cache(maxsize=16)
def _legendre_tables(n_max):
    a = np.zeros((n_max + 1, n_max + 1))
    b = np.zeros((n_max + 1, n_max + 1))
    d = np.zeros((n_max + 1, n_max + 1))
    for n in range(n_max + 1):
        for m in range(n + 1):
            if n >= m + 2:
                a[n, m] = math.sqrt((4.0 * n * n - 1.0) / (n * n - m * m))
                b[n, m] = math.sqrt(((n - 1.0) ** 2 - m * m) / (4.0 * (n - 1.0) ** 2 - 1.0))
            if n > 0:
                d[n, m] = math.sqrt((2.0 * n + 1.0) * (n * n - m * m) / (2.0 * n - 1.0))
    return a, b, d


@numba.njit(cache=True, nogil=True)
def legendre_fill(n_max, x, s, p, rec_a, rec_b):
    """P̄_n^m(x), s = sin θ, into p[n, m] by the standard recurrences (no Condon–Shortley
    phase)."""
    p[0, 0] = 1.0 / math.sqrt(4.0 * math.pi)
    for m in range(1, n_max + 1):
        p[m, m] = math.sqrt((2.0 * m + 1.0) / (2.0 * m)) * s * p[m - 1, m - 1]
    for m in range(0, n_max):
        p[m + 1, m] = math.sqrt(2.0 * m + 3.0) * x * p[m, m]
    for m in range(0, n_max + 1):
        for n in range(m + 2, n_max + 1):
            p[n, m] = rec_a[n, m] * (x * p[n - 1, m] - rec_b[n, m] * p[n - 2, m])


@numba.njit(cache=True, nogil=True)
def _harmonics_at(n_max, theta, phi, p, out, rec_a, rec_b, rec_d):
    """Y_nm and its first and second derivatives at one point into out[(n+1)², 6].

    ``p`` is scratch of shape (n_max + 1, n_max + 1) for P̄_n^m; ``rec_*`` the tables of
    :func:`legendre_tables`.
    """
    x = math.cos(theta)
    s = math.sin(theta)
    legendre_fill(n_max, x, s, p, rec_a, rec_b)
    cot = x / s
    for n in range(0, n_max + 1):
        for m in range(0, n + 1):
            pnm = p[n, m]
            below = p[n - 1, m] if n - 1 >= m else 0.0
            dp = (n * x * pnm - rec_d[n, m] * below) / s if n > 0 else 0.0
            ddp = -cot * dp - (n * (n + 1.0) - m * m / (s * s)) * pnm
            if m == 0:
                row = n * n + n
                out[row, 0] = pnm
                out[row, 1] = dp
                out[row, 2] = 0.0
                out[row, 3] = ddp
                out[row, 4] = 0.0
                out[row, 5] = 0.0
            else:
                c = math.sqrt(2.0) * math.cos(m * phi)
                sn = math.sqrt(2.0) * math.sin(m * phi)
                for sign in (1, -1):
                    row = n * n + n + sign * m
                    # Y = P̄ c (m > 0) or P̄ sn (m < 0); ∂φ c = −m sn, ∂φ sn = m c
                    f = c if sign == 1 else sn
                    df = -m * sn if sign == 1 else m * c
                    out[row, 0] = pnm * f
                    out[row, 1] = dp * f
                    out[row, 2] = pnm * df
                    out[row, 3] = ddp * f
                    out[row, 4] = dp * df
                    out[row, 5] = -m * m * pnm * f


@numba.njit(cache=True, nogil=True)
def _harmonics_many(n_max, theta, phi, out, rec_a, rec_b, rec_d):
    p = np.zeros((n_max + 1, n_max + 1))
    for i in range(theta.shape[0]):
        _harmonics_at(n_max, theta[i], phi[i], p, out[i], rec_a, rec_b, rec_d)


def harmonics(n_max, theta, phi):
    """Real orthonormal Y_nm, n ≤ n_max, and their derivatives at points (θ, φ).

    Returns an array of shape (points, (n_max + 1)², 6): [Y, ∂θY, ∂φY, ∂θθY, ∂θφY,
    ∂φφY], rows ordered n = 0, 1, …, m = −n … n. Away from the poles only.
    """
    theta, phi = np.broadcast_arrays(np.atleast_1d(np.asarray(theta, float)),
                                     np.atleast_1d(np.asarray(phi, float)))  # fmt: skip
    s = np.sin(theta)
    if np.any(np.abs(s) < 1e-8):
        raise ValueError("harmonics() is singular at the poles (sin θ = 0)")
    out = np.empty((theta.size, (int(n_max) + 1) ** 2, N_DERIVATIVES))
    _harmonics_many(int(n_max), np.ascontiguousarray(theta.ravel()),
                    np.ascontiguousarray(phi.ravel()), out,
                    *legendre_tables(int(n_max)))  # fmt: skip
    return out.reshape(*theta.shape, (int(n_max) + 1) ** 2, N_DERIVATIVES)


class ModeSet:
    """The modes of Ω_ωmax (or Ω_ωmax,nmax) of one sphere; see :func:`mode_set`.

    Attributes
    ----------
    n, m, l : numpy.ndarray of int
        Indices of each mode (m = −n … n for every (n, l)).
    k : numpy.ndarray
        ωR/c_t.
    omega : numpy.ndarray
        Angular frequencies k c_t / radius (c_t = 1).
    surface_radial, surface_tangential : numpy.ndarray
        U_nl(1) and V_nl(1) of each mode (normalisation of :mod:`.lamb_modes`).
    harmonic : numpy.ndarray of int
        Row of each mode's Y_nm in :func:`harmonics`.
    n_max : int
        Largest degree in the set.
    """

    def __init__(self, spectrum, sigma, radius, kind):
        rows = []
        for n, overtone, k in zip(spectrum.n.values, spectrum.l.values, spectrum.k.values,
                                  strict=True):  # fmt: skip
            u1, v1 = radial_functions(int(n), float(k), sigma, np.array([1.0]), kind)
            for m in range(-int(n), int(n) + 1):
                rows.append((int(n), m, int(overtone), float(k), float(u1[0]), float(v1[0])))
        rows.sort(key=lambda r: (r[3], r[0], r[2], r[1]))
        columns = list(zip(*rows, strict=True)) if rows else [[]] * 6
        self.n = np.array(columns[0], dtype=np.int64)
        self.m = np.array(columns[1], dtype=np.int64)
        self.l = np.array(columns[2], dtype=np.int64)
        self.k = np.array(columns[3], dtype=float)
        self.surface_radial = np.array(columns[4], dtype=float)
        self.surface_tangential = np.array(columns[5], dtype=float)
        self.sigma, self.radius, self.kind = float(sigma), float(radius), kind
        self.omega = self.k / self.radius
        self.n_max = int(self.n.max()) if self.n.size else 0
        self.harmonic = _harmonic_index(self.n, self.m)

    def __len__(self):
        return int(self.n.size)

    def axisymmetric(self):
        """The modes with m = 0 only: those symmetric about the polar axis (one per
        (n, l)), as a new :class:`ModeSet`."""
        subset = ModeSet.__new__(ModeSet)
        keep = self.m == 0
        for name in ("n", "m", "l", "k", "surface_radial", "surface_tangential", "omega",
                     "harmonic"):  # fmt: skip
            setattr(subset, name, getattr(self, name)[keep])
        subset.sigma, subset.radius, subset.kind = self.sigma, self.radius, self.kind
        subset.n_max = int(subset.n.max()) if subset.n.size else 0
        return subset

    def __repr__(self):
        return (f"ModeSet({len(self)} {self.kind} modes, n <= {self.n_max}, "
                f"omega <= {self.omega.max(initial=0.0):.4g}, sigma = {self.sigma:g}, "
                f"radius = {self.radius:g})")  # fmt: skip

    def displacement(self, theta, phi):
        """Every mode's surface displacement at points (θ, φ), shape (points, modes, 3).

        Cartesian components in the sphere's frame, for the unit sphere (u is
        dimensionless, :mod:`.lamb_modes`).
        """
        h = harmonics(self.n_max, theta, phi)
        theta, phi = np.broadcast_arrays(np.atleast_1d(theta), np.atleast_1d(phi))
        r_hat, t_hat, p_hat = _frame(theta.ravel(), phi.ravel())
        y = h.reshape(-1, *h.shape[-2:])[:, self.harmonic]  # (points, modes, 6)
        s = np.sin(theta.ravel())[:, None, None]
        if self.kind == "toroidal":
            # u = W r̂ × ∇₁Y = W (∂θY φ̂ − ∂φY/sinθ θ̂)
            w = self.surface_tangential[None, :, None]
            return w * (y[..., 1:2] * p_hat[:, None] - y[..., 2:3] / s * t_hat[:, None])
        radial = self.surface_radial[None, :, None] * y[..., 0:1] * r_hat[:, None]
        gradient = y[..., 1:2] * t_hat[:, None] + y[..., 2:3] / s * p_hat[:, None]
        return radial + self.surface_tangential[None, :, None] * gradient

    def displacement_along(self, theta, phi, direction):
        """Every mode's surface displacement at one point (θ, φ) projected on a direction
        (body frame), shape (modes,): ``displacement(θ, φ)[0] @ direction`` in one pass,
        the coupling n·u_ν of a δ-collision (4.33)."""
        if abs(math.sin(theta)) < 1e-8:
            raise ValueError("displacement_along() is singular at the poles (sin θ = 0)")
        out = np.empty(len(self))
        tables = legendre_tables(self.n_max)
        _along(self.n_max, float(theta), float(phi), np.asarray(direction, dtype=float),
               self.harmonic, self.surface_radial, self.surface_tangential,
               self.kind == "toroidal", out, *tables)  # fmt: skip
        return out

    def surface(self, q, theta, phi):
        """Deformed unit-sphere surface p(θ, φ) and ∂θp, ∂φp for mode amplitudes q.

        Returns three arrays of shape (points, 3) (in units of the radius).
        """
        q = np.asarray(q, dtype=float)
        if q.shape != (len(self),):
            raise ValueError(f"q must have one amplitude per mode ({len(self)}), got {q.shape}")
        nh = (self.n_max + 1) ** 2
        a = np.bincount(self.harmonic, weights=q * self.surface_radial, minlength=nh)
        b = np.bincount(self.harmonic, weights=q * self.surface_tangential, minlength=nh)
        h = harmonics(self.n_max, theta, phi)
        h = h.reshape(-1, nh, N_DERIVATIVES)
        theta, phi = (np.broadcast_arrays(np.atleast_1d(theta), np.atleast_1d(phi))[i].ravel()
                      for i in range(2))  # fmt: skip
        sv, s_t, s_p = (h[:, :, d] @ a for d in (0, 1, 2))
        t_t, t_p, t_tt, t_tp, t_pp = (h[:, :, d] @ b for d in (1, 2, 3, 4, 5))
        r_hat, t_hat, p_hat = _frame(theta, phi)
        sin, cos = np.sin(theta)[:, None], np.cos(theta)[:, None]
        one = lambda v: v[:, None]  # noqa: E731
        point = r_hat * (1 + one(sv)) + t_hat * one(t_t) + p_hat * one(t_p) / sin
        # ∂θ r̂ = θ̂, ∂θ θ̂ = −r̂, ∂θ φ̂ = 0; ∂φ r̂ = sinθ φ̂, ∂φ θ̂ = cosθ φ̂,
        # ∂φ φ̂ = −sinθ r̂ − cosθ θ̂
        d_theta = (t_hat * (1 + one(sv)) + r_hat * one(s_t) + t_hat * one(t_tt) - r_hat * one(t_t)
                   + p_hat * (one(t_tp) / sin - one(t_p) * cos / sin**2))  # fmt: skip
        d_phi = (sin * p_hat * (1 + one(sv)) + r_hat * one(s_p) + t_hat * one(t_tp)
                 + cos * p_hat * one(t_t) + p_hat * one(t_pp) / sin
                 - (sin * r_hat + cos * t_hat) * one(t_p) / sin)  # fmt: skip
        return point, d_theta, d_phi


@numba.njit(cache=True, nogil=True)
def _along(n_max, theta, phi, direction, harmonic, radial, tangential, toroidal, out, rec_a,
           rec_b, rec_d):  # fmt: skip
    p = np.zeros((n_max + 1, n_max + 1))
    h = np.empty(((n_max + 1) ** 2, N_DERIVATIVES))
    _harmonics_at(n_max, theta, phi, p, h, rec_a, rec_b, rec_d)
    st, ct, sp, cp = math.sin(theta), math.cos(theta), math.sin(phi), math.cos(phi)
    d_r = direction[0] * st * cp + direction[1] * st * sp + direction[2] * ct
    d_t = direction[0] * ct * cp + direction[1] * ct * sp - direction[2] * st
    d_p = -direction[0] * sp + direction[1] * cp
    for i in range(out.shape[0]):
        k = harmonic[i]
        if toroidal:  # u = W (∂θY φ̂ − ∂φY/sinθ θ̂)
            out[i] = tangential[i] * (h[k, 1] * d_p - h[k, 2] / st * d_t)
        else:  # u = U Y r̂ + V (∂θY θ̂ + ∂φY/sinθ φ̂)
            out[i] = radial[i] * h[k, 0] * d_r + tangential[i] * (
                h[k, 1] * d_t + h[k, 2] / st * d_p
            )


def _frame(theta, phi):
    st, ct, sp, cp = np.sin(theta), np.cos(theta), np.sin(phi), np.cos(phi)
    r_hat = np.stack([st * cp, st * sp, ct], axis=-1)
    t_hat = np.stack([ct * cp, ct * sp, -st], axis=-1)
    p_hat = np.stack([-sp, cp, np.zeros_like(sp)], axis=-1)
    return r_hat, t_hat, p_hat


def mode_set(omega_max, *, n_max=None, sigma=1 / 3, radius=1.0, kind="spheroidal"):
    """The mode set Ω_ωmax (n_max given: Ω_ωmax,nmax) of a sphere, eq. (5.3).

    Parameters
    ----------
    omega_max : float
        Largest angular frequency, in units of c_t over the unit of length of
        ``radius``: modes with k c_t/radius ≤ omega_max. With radius = 1 this is the
        thesis' ω_max in units of c_t/R.
    n_max : int, optional
        Largest degree n.
    sigma : float
        Poisson number.
    radius : float
        The sphere's radius.
    kind : {"spheroidal", "toroidal"}
        Spheroidal modes, as the thesis uses; toroidal ones on request.

    Returns
    -------
    ModeSet
        ``len()`` counts the modes with their (2n + 1)-fold degeneracy.
    """
    if kind not in KINDS:
        raise ValueError(f"kind must be one of {KINDS} (got {kind!r})")
    if not radius > 0:
        raise ValueError(f"radius must be > 0 (got {radius!r})")
    if not omega_max > 0:
        raise ValueError(f"omega_max must be > 0 (got {omega_max!r})")
    spectrum = lamb_spectrum(sigma, float(omega_max) * float(radius), kind)
    if n_max is not None:
        if int(n_max) != n_max or n_max < 0:
            raise ValueError(f"n_max must be an integer >= 0 (got {n_max!r})")
        spectrum = spectrum.isel(root=np.flatnonzero(spectrum.n.values <= n_max))
    return ModeSet(spectrum, sigma, radius, kind)
