r"""The random stiffness field, Eqs. (1)-(2) and (30).

The support stiffness :math:`k(x) = \bar k + \hat k(x)` is a homogeneous Gaussian field
with the exponential (Ornstein-Uhlenbeck) covariance and two-sided spectrum

.. math::

   C_{kk}(\Delta x) = \sigma_k^2 e^{-|\Delta x|/x_c}, \qquad
   S_{KK}(\kappa) = \frac{1}{2\pi}\int C_{kk} e^{-i\kappa\Delta x}\,d\Delta x
   = \frac{x_c}{\pi}\frac{\sigma_k^2}{1 + (x_c\kappa)^2}.

Seen from the vehicle the wavenumber :math:`\kappa` appears as the frequency
:math:`\omega = \kappa v`.  A density transforms with the Jacobian,
:math:`\tilde S_{KK}(\omega) = S_{KK}(\omega/v)/v` (``reading="consistent"``, so that
:math:`\int\tilde S_{KK}\,d\omega = \sigma_k^2`); the paper's Eq. (30) is printed without the
1/v (``reading="as-printed"``, :math:`\int\tilde S_{KK}\,d\omega = v\sigma_k^2`).

The field is sampled exactly on a grid by :mod:`trackvib.ou_sampler`; :func:`S_KK_aliased` is
the spectrum of the sampled field, :func:`empirical_covariance` and :func:`empirical_spectrum`
estimate Eqs. (1)-(2) from samples.
"""
from __future__ import annotations

import numpy as np

from .errors import ParameterError
from .validators import check_finite_array, check_positive

__all__ = ["C_kk", "S_KK", "S_KK_aliased", "S_KK_moving", "SPECTRUM_READINGS",
           "empirical_covariance", "empirical_spectrum"]

SPECTRUM_READINGS = ("consistent", "as-printed")


def _positive_array(name, value):
    """``value`` as a float array (scalars stay 0-d), or ParameterError unless finite > 0."""
    if np.ndim(value) == 0:
        return check_positive(name, float(value) if isinstance(value, np.generic) else value)
    a = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(a)) or np.any(a <= 0):
        raise ParameterError(f"{name} must be finite and > 0, got {a[~(np.isfinite(a) & (a > 0))][0]!r}")
    return a


def C_kk(dx, xc, sigma_k=1.0):
    r"""Return the auto-covariance of Eq. (1), :math:`\sigma_k^2 e^{-|\Delta x|/x_c}`.

    Parameters
    ----------
    dx : float or array_like
        Lag(s) :math:`\Delta x` [m].
    xc, sigma_k : float or array_like
        Correlation length [m] and standard deviation of k(x) [N/m^2], each > 0.

    Returns
    -------
    ndarray
        :math:`C_{kk}` [(N/m^2)^2].

    Raises
    ------
    ParameterError
        Unless ``xc`` and ``sigma_k`` are finite and > 0.
    """
    xc, sigma_k = _positive_array("xc", xc), _positive_array("sigma_k", sigma_k)
    return sigma_k ** 2 * np.exp(-np.abs(np.asarray(dx, dtype=float)) / xc)


def S_KK(kappa, xc, sigma_k=1.0):
    r"""Return the two-sided wavenumber spectrum of Eq. (2), :math:`(x_c/\pi)\sigma_k^2/(1+(x_c\kappa)^2)`.

    :math:`\int_{-\infty}^{\infty} S_{KK}\,d\kappa = \sigma_k^2`.

    Parameters
    ----------
    kappa : float or array_like
        Wavenumber(s) [rad/m].
    xc, sigma_k : float or array_like
        Correlation length [m] and standard deviation of k(x) [N/m^2], each > 0.

    Returns
    -------
    ndarray
        :math:`S_{KK}` [(N/m^2)^2 m].

    Raises
    ------
    ParameterError
        Unless ``kappa`` is finite and ``xc`` and ``sigma_k`` are finite and > 0.
    """
    xc, sigma_k = _positive_array("xc", xc), _positive_array("sigma_k", sigma_k)
    kappa = check_finite_array("kappa", kappa, "rad/m")
    return xc / np.pi * sigma_k ** 2 / (1.0 + (xc * kappa) ** 2)


def S_KK_aliased(kappa, xc, dx, sigma_k=1.0):
    r"""Return Eq. (2) as seen on the grid :math:`x_j = j\Delta x`: the aliased spectrum.

    The aliased spectrum is :math:`\sum_{m=-\infty}^{\infty} S_{KK}(\kappa + 2m\kappa_N)`,
    :math:`\kappa_N = \pi/\Delta x`.

    A sampled field cannot tell the wavenumbers :math:`\kappa + 2m\kappa_N` apart, so its
    spectrum on :math:`|\kappa| \le \kappa_N` is the sum over all of them.  For the
    Lorentzian (2) the sum has the closed form of the AR(1) spectrum,

    .. math::

       \sum_m S_{KK}(\kappa + 2m\kappa_N) = \frac{\Delta x\,\sigma_k^2}{2\pi}\,
       \frac{1 - \rho^2}{1 - 2\rho\cos\kappa\Delta x + \rho^2},\qquad \rho = e^{-\Delta x/x_c}

    (the Fourier series of :math:`\sigma_k^2\rho^{|j|}`, Eq. 1 on the grid) [(N/m^2)^2 m].
    It tends to Eq. (2) as :math:`\Delta x \to 0` at fixed :math:`\kappa`.

    Parameters
    ----------
    kappa : float or array_like
        Wavenumber(s) [rad/m].
    xc : float or array_like
        Correlation length [m], > 0.
    dx : float or array_like
        Grid spacing :math:`\Delta x` [m], > 0.
    sigma_k : float or array_like, optional
        Standard deviation of k(x) [N/m^2], > 0.

    Returns
    -------
    ndarray
        The aliased spectrum [(N/m^2)^2 m].

    Raises
    ------
    ParameterError
        Unless ``xc``, ``dx`` and ``sigma_k`` are finite and > 0.
    """
    xc, sigma_k = _positive_array("xc", xc), _positive_array("sigma_k", sigma_k)
    dx = _positive_array("dx", dx)
    kappa = np.asarray(kappa, dtype=float)
    rho = np.exp(-dx / xc)
    return (dx * sigma_k ** 2 / (2 * np.pi) * (-np.expm1(-2 * dx / xc))
            / (1.0 - 2.0 * rho * np.cos(kappa * dx) + rho ** 2))


def S_KK_moving(omega, v, xc, sigma_k=1.0, reading="consistent"):
    r"""Return the spectrum of Eq. (30), of :math:`\hat k(\tilde x + vt)` over the moving-frame frequency.

    At fixed :math:`\tilde x`, over the moving-frame frequency :math:`\omega`.

    Parameters
    ----------
    omega : float or array_like
        Moving-frame circular frequency [rad/s].
    v : float or array_like
        Speed [m/s], > 0.
    xc : float or array_like
        Correlation length [m], > 0.
    sigma_k : float or array_like, optional
        Standard deviation of k(x) [N/m^2], > 0.
    reading : {"consistent", "as-printed"}, optional
        ``"consistent"``: :math:`S_{KK}(\omega/v)/v` [(N/m^2)^2 s];
        ``"as-printed"``: :math:`S_{KK}(\omega/v)` exactly as Eq. (30) is printed.

    Returns
    -------
    ndarray
        :math:`\tilde S_{KK}(\omega)` (unit as above).

    Raises
    ------
    ParameterError
        For an unknown ``reading`` or an input not finite and > 0.
    """
    if reading not in SPECTRUM_READINGS:
        raise ParameterError(f"spectrum reading must be one of {SPECTRUM_READINGS}, got {reading!r}")
    v = np.asarray(v, dtype=float)
    if not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise ParameterError("v must be finite and > 0 m/s")
    s = S_KK(check_finite_array("omega", omega, "rad/s") / v, xc, sigma_k)
    return s / v if reading == "consistent" else s


def empirical_covariance(k, dx, max_lag):
    r"""Estimate the covariance :math:`\hat C(j\Delta x)` for lags j = 0..max_lag.

    Averaged over the rows of ``k`` (each row one realisation, mean removed per row).

    :math:`\hat C_j = \frac{1}{R(n-j)}\sum_r\sum_{i<n-j} k_{r,i}k_{r,i+j}`, the sums by
    :func:`scipy.signal.correlate` (FFT).

    Parameters
    ----------
    k : array_like, shape (n,) or (R, n)
        Samples on the grid of spacing ``dx``, one realisation per row [N/m^2].
    dx : float
        Grid spacing [m].
    max_lag : int
        Largest lag in grid steps, ``0 <= max_lag < n``.

    Returns
    -------
    lags : ndarray, shape (max_lag + 1,)
        ``j dx`` [m].
    C : ndarray, shape (max_lag + 1,)
        The sample covariance [(N/m^2)^2].

    Raises
    ------
    ParameterError
        If ``max_lag`` is outside ``[0, n - 1]``.
    """
    from scipy.signal import correlate          # scipy.signal is slow to import: not at module level
    k = np.atleast_2d(np.asarray(k, dtype=float))
    max_lag = int(max_lag)
    if not 0 <= max_lag < k.shape[1]:
        raise ParameterError(f"max_lag must be in [0, {k.shape[1] - 1}], got {max_lag}")
    k = k - k.mean(axis=1, keepdims=True)
    R, n = k.shape
    sums = sum(correlate(row, row, mode="full", method="fft")[n - 1:n + max_lag] for row in k)
    return np.arange(max_lag + 1) * dx, sums / (R * (n - np.arange(max_lag + 1)))


def empirical_spectrum(k, dx):
    r"""Estimate the two-sided :math:`S_{KK}(\kappa)` for :math:`\kappa \geq 0` by the periodogram.

    Averaged over the rows of ``k``: :math:`|\Delta x\sum_j k_j e^{-i\kappa x_j}|^2/(2\pi L)`.

    The two-sided periodogram of :func:`scipy.signal.periodogram` (density per cycle/m,
    mean removed, no window) divided by :math:`2\pi` (per rad/m), at the wavenumbers
    :math:`\kappa_m = 2\pi m/L`, m = 0..n//2.

    Parameters
    ----------
    k : array_like, shape (n,) or (R, n)
        Samples on the grid of spacing ``dx``, one realisation per row [N/m^2].
    dx : float
        Grid spacing [m].

    Returns
    -------
    kappa : ndarray, shape (n // 2 + 1,)
        Wavenumbers [rad/m].
    S : ndarray, shape (n // 2 + 1,)
        The estimate of :math:`S_{KK}` [(N/m^2)^2 m], averaged over the rows.
    """
    from scipy.signal import periodogram        # scipy.signal is slow to import: not at module level
    k = np.atleast_2d(np.asarray(k, dtype=float))
    n = k.shape[1]
    f, P = periodogram(k, fs=1.0 / dx, window="boxcar", detrend="constant",
                       return_onesided=False, scaling="density", axis=1)
    m = n // 2 + 1
    return 2 * np.pi * np.abs(f[:m]), P[:, :m].mean(axis=0) / (2 * np.pi)
