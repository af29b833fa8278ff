r"""The moving-frame operator of Eq. (6), its roots and the side on which each decays.

This module is the single place that knows the operator.  The quasi-static solution
(Eq. 8), the Green's function and the transparent boundaries all ask it for roots.

Convention (used everywhere in trackvib): time factor :math:`e^{-i\omega t}`, spatial
waves :math:`e^{iK\tilde x}` in the coordinate :math:`\tilde x = x - vt` that moves
with the vehicle, displacements positive upward, SI units.

Inserting :math:`u = e^{i(K\tilde x - \omega t)}` into the homogeneous Eq. (6) gives
the symbol

.. math::

   P(K;\omega, v) = EI K^4 + G K^2 + \bar k - m\,\Omega^2 - i\,\Omega\,(\gamma + D K^2),
   \qquad \Omega = \omega + vK ,

i.e. the fixed-frame symbol of a beam on a damped Pasternak foundation evaluated at the
Doppler-shifted frequency :math:`\Omega` seen by a fixed observer.  In powers of K,

.. math::

   P = EI K^4 - iDv K^3 + (G - mv^2 - iD\omega) K^2 - (2m\omega v + i\gamma v) K
       + (\bar k - m\omega^2 - i\gamma\omega).

A root with :math:`\operatorname{Im} K < 0` decays for :math:`\tilde x \to -\infty`
(behind the vehicle, the paper's n = 1, 2); one with :math:`\operatorname{Im} K > 0`
decays in front (n = 3, 4).  The paper's quasi-static exponents of Eq. (9)-(10) are
:math:`\bar K = iK` at :math:`\omega = 0`.
"""
from __future__ import annotations

import numpy as np

from .params import Track
from .errors import ParameterError
from .validators import check_finite_array, check_speed

__all__ = ["operator_coefficients", "symbol", "roots", "free_wave_frequencies", "DecayError", "DECAY_TOL",
           "scaled_monic", "polish_roots", "sort_roots", "side_count"]

#: a root counts as decaying only if ``|Im K| > DECAY_TOL * |K|`` (relative to its size)
DECAY_TOL = 1e-9


class DecayError(ParameterError):
    """No unique split of the roots into two decaying behind and two in front.

    Happens without damping at or above the critical velocity (waves that neither grow
    nor decay): the radiation condition is then not decided by decay, and the method
    that asked is not valid there.
    """


def _asarrays(v, omega):
    v = check_speed(v, allow_zero=True)           # the vehicle moves towards +x
    omega = check_finite_array("omega", omega, "rad/s")
    return np.broadcast_arrays(v, omega)


def operator_coefficients(track: Track, v, omega=0.0) -> np.ndarray:
    """Return the coefficients of the harmonic symbol :math:`P(K;\\omega,v)` in powers of K.

    P is the symbol of the operator of Eq. (6) of the paper.

    Parameters
    ----------
    track : Track
        The model.
    v : array_like
        Vehicle speed(s) [m/s], >= 0.
    omega : array_like, optional
        Circular frequency [rad/s] in the moving frame (time factor e^{-i omega t}).

    Returns
    -------
    ndarray, complex, shape ``broadcast(v, omega).shape + (5,)``
        The coefficients of K^4 .. K^0, highest first (SI units, [N/m^2] for P).

    Raises
    ------
    ParameterError
        If a speed is negative or an input is not finite.
    """
    v, omega = _asarrays(v, omega)
    EI, m, kbar, G = track.EI, track.m, track.kbar, track.G
    gam, D = track.gamma, track.D
    c = np.empty(v.shape + (5,), dtype=complex)
    c[..., 0] = EI
    c[..., 1] = -1j * D * v
    c[..., 2] = G - m * v ** 2 - 1j * D * omega
    c[..., 3] = -(2.0 * m * omega * v + 1j * gam * v)
    c[..., 4] = kbar - m * omega ** 2 - 1j * gam * omega
    return c


def symbol(track: Track, K, v, omega=0.0):
    """Evaluate :math:`P(K;\\omega,v)` directly in its Doppler form.

    An independent route to :func:`operator_coefficients`.

    Parameters
    ----------
    track : Track
        The model.
    K : complex or array_like
        Wavenumber(s) [1/m].
    v : float or array_like
        Vehicle speed(s) [m/s].
    omega : float or array_like, optional
        Circular frequency [rad/s] in the moving frame.

    Returns
    -------
    ndarray, complex
        :math:`P` [N/m^2], shape ``broadcast(K, v, omega).shape``.
    """
    K = np.asarray(K, dtype=complex)
    Om = omega + v * K
    return (track.EI * K ** 4 + track.G * K ** 2 + track.kbar - track.m * Om ** 2
            - 1j * Om * (track.gamma + track.D * K ** 2))


def _horner(c, K):
    return (((c[:, :1] * K + c[:, 1:2]) * K + c[:, 2:3]) * K + c[:, 3:4]) * K + c[:, 4:5]


def scaled_monic(track: Track, c):
    r"""Scale the polynomial P to a monic one with coefficients of order one.

    Parameters
    ----------
    track : Track
        The model (its ``kbar`` and ``EI`` set the scale).
    c : ndarray, complex, shape (N, 5)
        Coefficient rows from :func:`operator_coefficients`.

    Returns
    -------
    s : float
        The scale :math:`s = (\bar k/EI)^{1/4}` [1/m].
    mon : ndarray, complex, shape (N, 4)
        The monic coefficients of P in :math:`q = K/s` (the leading 1 left out), of order one.
    """
    s = (track.kbar / track.EI) ** 0.25
    return s, c[:, 1:] / c[:, :1] / s ** np.arange(1, 5)


def polish_roots(c, K):
    """Take one Newton step on the unscaled polynomial, kept only where it lowers :math:`|P|`.

    Parameters
    ----------
    c : ndarray, complex, shape (N, 5)
        Coefficient rows from :func:`operator_coefficients`.
    K : ndarray, complex, shape (N, 4)
        Root estimates [1/m].

    Returns
    -------
    ndarray, complex, shape (N, 4)
        The polished roots [1/m].
    """
    val = _horner(c, K)
    der = (((4 * c[:, :1] * K + 3 * c[:, 1:2]) * K + 2 * c[:, 2:3]) * K + c[:, 3:4])
    with np.errstate(all="ignore"):
        Kn = K - val / der
        better = np.isfinite(Kn) & (np.abs(_horner(c, Kn)) < np.abs(val))
    return np.where(better, Kn, K)


def sort_roots(K, behind):
    """Order the roots: behind (Im K < 0) first, each pair by increasing Re K.

    Parameters
    ----------
    K : ndarray, complex, shape (N, 4)
        Roots [1/m].
    behind : ndarray of bool, shape (N, 4)
        Which roots belong behind the vehicle (Im K < 0).

    Returns
    -------
    ndarray, complex, shape (N, 4)
        The roots, reordered along the last axis.
    """
    order = np.lexsort((K.real, ~behind), axis=-1)
    return np.take_along_axis(K, order, axis=-1)


def roots(track: Track, v, omega=0.0) -> np.ndarray:
    """Return the four roots :math:`K_n` of P, sorted by the side on which they decay.

    They are the wavenumbers of Eqs. (21)-(22) of the paper.  Vectorised: all companion
    matrices go to one batched eigenvalue call.

    Parameters
    ----------
    track : Track
        The model.
    v : float or array_like
        Vehicle speed(s) [m/s], >= 0.
    omega : float or array_like, optional
        Circular frequency [rad/s] in the moving frame.

    Returns
    -------
    ndarray, complex, shape ``broadcast(v, omega).shape + (4,)``
        The roots [1/m]: entries 0, 1 have Im K < 0 (present behind the vehicle, x~ < 0; the
        paper's n = 1, 2), entries 2, 3 have Im K > 0 (in front, x~ > 0; n = 3, 4); within
        each pair by increasing Re K.

    Raises
    ------
    ParameterError
        If a speed is negative or an input is not finite.
    DecayError
        If any root is (numerically) real or the split is not two and two, e.g. an
        undamped track at or above the critical velocity.
    """
    c = operator_coefficients(track, v, omega)
    shape = c.shape[:-1]
    c = c.reshape(-1, 5)
    # scale K = s * q with s = (kbar/EI)^(1/4) so that the monic polynomial in q has
    # coefficients of order one, then take eigenvalues of the companion matrices
    s, mon = scaled_monic(track, c)
    comp = np.zeros((c.shape[0], 4, 4), dtype=complex)
    comp[:, 0, :] = -mon
    comp[:, 1, 0] = comp[:, 2, 1] = comp[:, 3, 2] = 1.0
    K = s * np.linalg.eigvals(comp)
    K = polish_roots(c, K)
    scale = np.maximum(np.abs(K), 1e-300)
    weak = np.abs(K.imag) <= DECAY_TOL * scale
    behind = K.imag < 0
    nbehind = behind.sum(axis=1)
    bad = weak.any(axis=1) | (nbehind != 2)
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        vv = np.broadcast_to(np.asarray(v, float), shape).reshape(-1)[i]
        ww = np.broadcast_to(np.asarray(omega, float), shape).reshape(-1)[i]
        raise DecayError(
            f"v = {vv:g} m/s, omega = {ww:g} rad/s: the roots do not split into two decaying "
            f"behind and two in front (roots {np.round(K[i], 6)}); without damping this happens "
            f"at and above the critical velocity v_cr; give zeta > 0 (or beta > 0 with G > 0)")
    return sort_roots(K, behind).reshape(shape + (4,))


def side_count(track: Track, v, omega=0.0):
    r"""Count the roots of P with :math:`\operatorname{Im}K < 0` and how close any comes to the real axis.

    An independent count for the side split of :func:`roots`: the roots of each
    polynomial are found by ``numpy.roots`` (companion-matrix eigenvalues) and counted by the
    sign of their imaginary part, without sorting.  Roots move continuously with
    :math:`(v, \omega)` and, for :math:`\gamma > 0`, never cross the real axis, so the count
    is the one at :math:`v = \omega = 0`, where P is even in K.

    Parameters
    ----------
    track : Track
        The model.
    v, omega : array_like
        Speeds [m/s] >= 0 and frequencies [rad/s], broadcast together.

    Returns
    -------
    count : ndarray of int
        Number of roots with Im K < 0, shape ``broadcast(v, omega).shape``.
    closest : ndarray
        :math:`\min_n|\operatorname{Im}K_n|/\max_n|K_n|` [-] (0 for a real root).

    Raises
    ------
    ParameterError
        If a speed is negative or an input is not finite.
    """
    c = operator_coefficients(track, v, omega)
    flat = c.reshape(-1, 5)
    K = np.array([np.roots(row) for row in flat])
    count = np.sum(K.imag < 0, axis=-1).reshape(c.shape[:-1])
    closest = (np.min(np.abs(K.imag), axis=-1) / np.max(np.abs(K), axis=-1)).reshape(c.shape[:-1])
    return count, closest


def free_wave_frequencies(track: Track, K, v) -> np.ndarray:
    r"""Return the two branches :math:`\omega_\pm(K)` of free undamped waves in the moving frame.

    With :math:`\gamma = D = 0`, :math:`P = 0` gives
    :math:`\omega_\pm = -vK \pm \sqrt{(EI K^4 + G K^2 + \bar k)/m}`: the fixed-frame
    branches Doppler-shifted by :math:`-vK`.  A branch touches :math:`\omega = 0` at a
    real K (a wave standing still under the vehicle) first when v reaches the
    critical velocity of Eq. (15) of the paper.

    Parameters
    ----------
    track : Track
        The model (its damping is not used).
    K : float or array_like
        Real wavenumber(s) [1/m].
    v : float
        Vehicle speed [m/s].

    Returns
    -------
    ndarray, shape ``K.shape + (2,)``
        :math:`\omega_-` and :math:`\omega_+` [rad/s].

    Raises
    ------
    ParameterError
        If ``K`` is not finite or ``v`` is negative or not finite.
    """
    K = check_finite_array("K", K, "1/m")
    v = float(check_speed(v, allow_zero=True))
    w = np.sqrt((track.EI * K ** 4 + track.G * K ** 2 + track.kbar) / track.m)
    return np.stack([-v * K - w, -v * K + w], axis=-1)
