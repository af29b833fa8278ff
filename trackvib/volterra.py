r"""Volterra kernels of the full parametric problem: u(0, t) and z(t) to third order in the field.

With :math:`k(x) = \bar k\,(1 + \varepsilon(x))` and the stationary response expanded in powers of
:math:`\varepsilon`, :math:`u = \bar u + u_1 + u_2 + u_3 + \dots`, each order solves the
coupled beam--vehicle problem of Eqs. (5)-(6) with constant :math:`\bar k` and the load of the
order below,

.. math::

   \mathcal L\,[u_n] = -\bar k\,\varepsilon(\tilde x + vt)\,u_{n-1}(\tilde x, t),
   \qquad u_0 = \bar u .

For one harmonic per order, :math:`\varepsilon = e^{-i\kappa_n(\tilde x + vt)}` (Eq. 19), the
load of order n is :math:`-\bar k e^{-i\kappa_n\tilde x} h_{n-1}(\tilde x)` at the frequency
:math:`\omega_n = (\kappa_1 + \dots + \kappa_n)v`, and

.. math::

   h_n(\kappa_1,\dots,\kappa_n;\tilde x) = \mathcal G_{\omega_n}\bigl[-\bar k\,
   e^{-i\kappa_n\tilde x}\,h_{n-1}(\kappa_1,\dots,\kappa_{n-1};\cdot)\bigr](\tilde x),
   \qquad h_0 = \bar u ,

with :math:`\mathcal G_\omega` the coupled Green's operator: the beam-alone convolution
:math:`u_s = \int \tilde G(\tilde x - \xi, \omega) q(\xi)\,d\xi` (Eqs. 21-22), the vehicle
:math:`Z = (k_0 - i\omega c_0)u_s(0)/D_{ZK}` (Eqs. 24-26) and
:math:`u = u_s + m_0\omega^2 Z\,\tilde G(\tilde x, \omega)` (Eqs. 28-29).  The symmetrised
kernels :math:`H_n = \frac{1}{n!}\sum_{\text{perm}} h_n` at :math:`\tilde x = 0` (and the
vehicle's :math:`Z_n`) are the Volterra kernels: for
:math:`\varepsilon(x) = \int e^{-i\kappa x}\,dZ(\kappa)`,
:math:`u_n(0,t) = \int H_n\,e^{-i\omega_n t}\,dZ(\kappa_1)\cdots dZ(\kappa_n)`.

Each order applies the coupled Green's operator :math:`\mathcal G_\omega` in closed form
(no discretisation; :func:`trackvib.green_operator.convolve`); :func:`chain_grid` is an
independent route by direct convolution on a grid.  All arrays are batched over the leading axes.
"""
from __future__ import annotations

import itertools
import math

import numpy as np

from .green import green_function
from .green_operator import Waves, convolve, quasistatic_waves
from .params import Track
from .errors import ParameterError
from .quasistatic import u_bar

__all__ = ["chain", "H1", "H2", "H3", "kernels", "step", "chain_grid"]


def step(track: Track, v: float, omega, h: Waves, kappa, green=None):
    r"""Go one order up: :math:`\mathcal G_\omega[-\bar k e^{-i\kappa\tilde x} h]`.

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Speed [m/s], > 0.
    omega : float or array_like
        The new frequency :math:`\omega` [rad/s].
    h : Waves
        The response of the order below [m].
    kappa : float or array_like
        Wavenumber of the new harmonic [rad/m].
    green : tuple, optional
        :func:`trackvib.green_operator.green_waves` at ``omega``.

    Returns
    -------
    h : Waves
        The beam response of the new order [m].
    Z : ndarray, complex
        The vehicle amplitude [m].
    """
    return convolve(track, v, omega, h.shifted(kappa, -track.kbar), green)


def chain(track: Track, v: float, kappas):
    r"""Unsymmetrised :math:`h_n` along one ordered sequence of wavenumbers.

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Speed [m/s], > 0.
    kappas : array_like, shape S + (n,)
        The ordered wavenumbers [rad/m].

    Returns
    -------
    us : list of ndarray
        ``[u_1(0), ..., u_n(0)]`` [m], each shape S.
    zs : list of ndarray
        ``[z_1, ..., z_n]`` [m], each shape S.
    h : Waves
        The last :math:`h_n(\tilde x)` [m].

    Raises
    ------
    ParameterError
        If ``v`` is not finite and > 0.
    """
    _check(v, track)
    kappas = np.asarray(kappas, float)
    S, n = kappas.shape[:-1], kappas.shape[-1]
    h = quasistatic_waves(track, v, S)
    om = np.zeros(S)
    us, zs = [], []
    for i in range(n):
        om = om + kappas[..., i] * v
        h, Z = convolve(track, v, om, h.shifted(kappas[..., i], -track.kbar))
        us.append(h.at0())
        zs.append(Z)
    return us, zs, h


def _check(v, track):
    if not (np.isfinite(v) and v > 0):
        raise ParameterError(f"v must be > 0 [m/s], got {v!r}")


def kernels(track: Track, v: float, kappas):
    r"""Return the symmetrised kernels of order n = ``kappas.shape[-1]``: the mean of :math:`h_n` over the n! orderings.

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Speed [m/s], > 0.
    kappas : array_like, shape S + (n,)
        The wavenumbers [rad/m].

    Returns
    -------
    H_z : ndarray, complex, shape S
        The vehicle's kernel [m per unit relative stiffness^n].
    H_u : ndarray, complex, shape S
        The beam's at :math:`\tilde x = 0` [m per unit relative stiffness^n].

    Raises
    ------
    ParameterError
        If ``v`` is not finite and > 0.
    """
    _check(v, track)
    kappas = np.asarray(kappas, float)
    n = kappas.shape[-1]
    perms = list(itertools.permutations(range(n)))
    stack = np.stack([kappas[..., list(p)] for p in perms])          # (n!,) + S + (n,)
    us, zs, _ = chain(track, v, stack)
    return zs[-1].mean(0), us[-1].mean(0)


def H1(track: Track, v: float, k1):
    r"""Return the first-order kernels :math:`(Z_1, H_1)(\kappa)`.

    They equal :math:`\bar k\,(H_{ZK}, H_{UK}(0))` of Eqs. (24), (28).

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Speed [m/s], > 0.
    k1 : float or array_like
        Wavenumber(s) :math:`\kappa` [rad/m].

    Returns
    -------
    Z_1 : ndarray, complex
        The vehicle's kernel [m per unit relative stiffness].
    H_1 : ndarray, complex
        The beam's at :math:`\tilde x = 0` [m per unit relative stiffness].

    Raises
    ------
    ParameterError
        If ``v`` is not finite and > 0.
    """
    return kernels(track, v, np.asarray(k1, float)[..., None])


def H2(track: Track, v: float, k1, k2):
    """Return the symmetrised second-order kernels :math:`(Z_2, H_2)(\\kappa_1, \\kappa_2)`.

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Speed [m/s], > 0.
    k1, k2 : float or array_like
        Wavenumbers [rad/m], broadcast together.

    Returns
    -------
    Z_2 : ndarray, complex
        The vehicle's kernel [m per unit relative stiffness^2].
    H_2 : ndarray, complex
        The beam's at :math:`\\tilde x = 0` [m per unit relative stiffness^2].

    Raises
    ------
    ParameterError
        If ``v`` is not finite and > 0.
    """
    k1, k2 = np.broadcast_arrays(np.asarray(k1, float), np.asarray(k2, float))
    return kernels(track, v, np.stack([k1, k2], -1))


def H3(track: Track, v: float, k1, k2, k3):
    """Return the symmetrised third-order kernels :math:`(Z_3, H_3)(\\kappa_1, \\kappa_2, \\kappa_3)`.

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Speed [m/s], > 0.
    k1, k2, k3 : float or array_like
        Wavenumbers [rad/m], broadcast together.

    Returns
    -------
    Z_3 : ndarray, complex
        The vehicle's kernel [m per unit relative stiffness^3].
    H_3 : ndarray, complex
        The beam's at :math:`\\tilde x = 0` [m per unit relative stiffness^3].

    Raises
    ------
    ParameterError
        If ``v`` is not finite and > 0.
    """
    k = np.broadcast_arrays(*(np.asarray(a, float) for a in (k1, k2, k3)))
    return kernels(track, v, np.stack(k, -1))


def chain_grid(track: Track, v: float, kappas, dx: float, length_behind: float,
               length_front: float):
    r"""Compute :math:`h_n` by direct convolution on a uniform grid in :math:`\tilde x`.

    An independent route for the tests and the chapter.

    ``kappas``: one ordered sequence (shape (n,)).  On the grid
    :math:`\tilde x_j = j\,\Delta\tilde x` covering [-``length_behind``, ``length_front``],
    each order is :math:`u_s(\tilde x_i) = \Delta\tilde x\sum_j \tilde G(\tilde x_i - \tilde x_j)
    q(\tilde x_j)` (trapezoidal rule; the ends carry nothing) with the closed-form point-load
    Green's function (:func:`trackvib.green.green_function`), then the vehicle as in
    :func:`trackvib.green_operator.convolve`.  The integrands are twice continuously differentiable, with jumps of
    the third derivative at the grid nodes 0 and :math:`\tilde x_i` (the shear-force jump
    of the point load), so by the Euler--Maclaurin formula the error is
    :math:`O(\Delta\tilde x^4)`.

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Speed [m/s], > 0.
    kappas : array_like, shape (n,)
        One ordered sequence of wavenumbers [rad/m].
    dx : float
        Grid spacing [m], > 0.
    length_behind, length_front : float
        Extent of the grid behind and in front of the vehicle [m], > 0.

    Returns
    -------
    us : list of complex
        :math:`u_n(0)` [m], n = 1..len(kappas).
    zs : list of complex
        :math:`z_n` [m].

    Raises
    ------
    ParameterError
        If ``dx``, ``length_behind`` or ``length_front`` is not > 0.
    """
    if not (dx > 0 and length_behind > 0 and length_front > 0):
        raise ParameterError("dx, length_behind and length_front must be > 0 [m]")
    jb, jf = math.ceil(length_behind / dx), math.ceil(length_front / dx)
    x = np.arange(-jb, jf + 1) * dx
    i0 = jb
    d = np.arange(-(x.size - 1), x.size) * dx
    h = u_bar(track, v, x).astype(complex)
    m0, c0, k0 = track.vehicle.m0, track.vehicle.contact_damping, track.vehicle.contact_stiffness
    om, us, zs = 0.0, [], []
    for kap in np.asarray(kappas, float):
        om = om + kap * v
        q = -track.kbar * np.exp(-1j * kap * x) * h
        G = green_function(track, v, om, d)
        nfft = 1 << int(np.ceil(np.log2(G.size + q.size - 1)))
        full = np.fft.ifft(np.fft.fft(G, nfft) * np.fft.fft(q, nfft))
        u = dx * full[x.size - 1:2 * x.size - 1]
        G0 = green_function(track, v, om, 0.0)
        D = (k0 - 1j * om * c0 - om ** 2 * m0) + (1j * om ** 3 * m0 * c0 - om ** 2 * m0 * k0) * G0
        Z = 0.0 * u[i0] if track.vehicle.is_force else (k0 - 1j * om * c0) * u[i0] / D
        h = u + m0 * om ** 2 * Z * green_function(track, v, om, x)
        us.append(h[i0])
        zs.append(Z)
    return us, zs
