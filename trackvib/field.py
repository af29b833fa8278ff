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

The sampler is exact on a uniform grid: the OU field is a first-order autoregression,
:math:`\hat k_{j+1} = \rho\hat k_j + \sigma_k\sqrt{1-\rho^2}\,\epsilon_j`,
:math:`\rho = e^{-\Delta x/x_c}`, started from the stationary distribution.
"""
from __future__ import annotations

import numpy as np

from .params import ParameterError, check_positive

__all__ = ["C_kk", "S_KK", "S_KK_aliased", "S_KK_moving", "SPECTRUM_READINGS", "sample_ou",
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
    r"""Eq. (1): auto-covariance :math:`\sigma_k^2 e^{-|\Delta x|/x_c}` [(N/m^2)^2]."""
    xc, sigma_k = _positive_array("xc", xc), _positive_array("sigma_k", sigma_k)
    return sigma_k ** 2 * np.exp(-np.abs(np.asarray(dx, dtype=float)) / xc)


def S_KK(kappa, xc, sigma_k=1.0):
    r"""Eq. (2): two-sided wavenumber spectrum :math:`(x_c/\pi)\sigma_k^2/(1+(x_c\kappa)^2)`
    [(N/m^2)^2 m]; :math:`\int_{-\infty}^{\infty} S_{KK}\,d\kappa = \sigma_k^2`."""
    xc, sigma_k = _positive_array("xc", xc), _positive_array("sigma_k", sigma_k)
    kappa = np.asarray(kappa, dtype=float)
    return xc / np.pi * sigma_k ** 2 / (1.0 + (xc * kappa) ** 2)


def S_KK_aliased(kappa, xc, dx, sigma_k=1.0):
    r"""Eq. (2) as seen on the grid :math:`x_j = j\Delta x`: the aliased spectrum
    :math:`\sum_{m=-\infty}^{\infty} S_{KK}(\kappa + 2m\kappa_N)`, :math:`\kappa_N = \pi/\Delta x`.

    A sampled field cannot tell the wavenumbers :math:`\kappa + 2m\kappa_N` apart, so its
    spectrum on :math:`|\kappa| \le \kappa_N` is the sum over all of them.  For the
    Lorentzian (2) the sum has the closed form of the AR(1) spectrum,

    .. math::

       \sum_m S_{KK}(\kappa + 2m\kappa_N) = \frac{\Delta x\,\sigma_k^2}{2\pi}\,
       \frac{1 - \rho^2}{1 - 2\rho\cos\kappa\Delta x + \rho^2},\qquad \rho = e^{-\Delta x/x_c}

    (the Fourier series of :math:`\sigma_k^2\rho^{|j|}`, Eq. 1 on the grid) [(N/m^2)^2 m].
    It tends to Eq. (2) as :math:`\Delta x \to 0` at fixed :math:`\kappa`.
    """
    xc, sigma_k = _positive_array("xc", xc), _positive_array("sigma_k", sigma_k)
    dx = _positive_array("dx", dx)
    kappa = np.asarray(kappa, dtype=float)
    rho = np.exp(-dx / xc)
    return (dx * sigma_k ** 2 / (2 * np.pi) * (-np.expm1(-2 * dx / xc))
            / (1.0 - 2.0 * rho * np.cos(kappa * dx) + rho ** 2))


def S_KK_moving(omega, v, xc, sigma_k=1.0, reading="consistent"):
    r"""Eq. (30): the spectrum of :math:`\hat k(\tilde x + vt)` at fixed :math:`\tilde x`
    over the moving-frame frequency :math:`\omega`.

    ``reading="consistent"``: :math:`S_{KK}(\omega/v)/v` [(N/m^2)^2 s];
    ``reading="as-printed"``: :math:`S_{KK}(\omega/v)` exactly as Eq. (30) is printed.
    """
    if reading not in SPECTRUM_READINGS:
        raise ParameterError(f"spectrum reading must be one of {SPECTRUM_READINGS}, got {reading!r}")
    v = np.asarray(v, dtype=float)
    if not np.all(np.isfinite(v)) or np.any(v <= 0):
        raise ParameterError("v must be finite and > 0 m/s")
    s = S_KK(np.asarray(omega, dtype=float) / v, xc, sigma_k)
    return s / v if reading == "consistent" else s


def sample_ou(n, dx, xc, sigma_k=1.0, size=None, seed=None):
    r"""Samples of the OU field on the grid :math:`x_j = j\Delta x`, j = 0..n-1.

    Exact (no discretisation error): an AR(1) recursion with :math:`\rho = e^{-\Delta x/x_c}`
    started from :math:`N(0,\sigma_k^2)`.

    Parameters
    ----------
    n : int
        Number of grid points (>= 1).
    dx, xc, sigma_k : float
        Spacing [m], correlation length [m], standard deviation [N/m^2].
    size : int, optional
        Number of independent realisations; the result then has shape (size, n).
    seed : int or numpy.random.Generator, optional

    Returns
    -------
    ndarray, float, shape (n,) or (size, n): :math:`\hat k(x_j)` (zero mean).
    """
    if isinstance(n, bool) or int(n) != n or n < 1:
        raise ParameterError(f"n must be a positive integer, got {n!r}")
    n = int(n)
    dx, xc = check_positive("dx", dx), check_positive("xc", xc)
    sigma_k = check_positive("sigma_k", sigma_k)
    rng = np.random.default_rng(seed)
    m = 1 if size is None else int(size)
    rho = np.exp(-dx / xc)
    eps = rng.standard_normal((m, n))
    out = np.empty((m, n))
    out[:, 0] = sigma_k * eps[:, 0]
    innov = sigma_k * np.sqrt(-np.expm1(-2 * dx / xc)) * eps[:, 1:]
    # the recursion k_j = rho k_{j-1} + e_j as a linear filter (vectorised)
    from scipy.signal import lfilter
    zi = rho * out[:, :1]
    out[:, 1:] = lfilter([1.0], [1.0, -rho], innov, axis=1, zi=zi)[0]
    return out[0] if size is None else out


def empirical_covariance(k, dx, max_lag):
    """Sample covariance :math:`\\hat C(j\\Delta x)` for lags j = 0..max_lag, averaged over
    the rows of ``k`` (each row one realisation, mean removed per row).

    Returns ``(lags [m], C)``.
    """
    k = np.atleast_2d(np.asarray(k, dtype=float))
    max_lag = int(max_lag)
    if not 0 <= max_lag < k.shape[1]:
        raise ParameterError(f"max_lag must be in [0, {k.shape[1] - 1}], got {max_lag}")
    k = k - k.mean(axis=1, keepdims=True)
    n = k.shape[1]
    C = np.array([np.mean(k[:, :n - j] * k[:, j:]) for j in range(max_lag + 1)])
    return np.arange(max_lag + 1) * dx, C


def empirical_spectrum(k, dx):
    r"""Periodogram estimate of the two-sided :math:`S_{KK}(\kappa)` for :math:`\kappa \geq 0`,
    averaged over the rows of ``k``: :math:`|\Delta x\sum_j k_j e^{-i\kappa x_j}|^2/(2\pi L)`.

    Returns ``(kappa [rad/m], S)``.
    """
    k = np.atleast_2d(np.asarray(k, dtype=float))
    n = k.shape[1]
    L = n * dx
    F = np.fft.rfft(k - k.mean(axis=1, keepdims=True), axis=1) * dx
    S = np.mean(np.abs(F) ** 2, axis=0) / (2 * np.pi * L)
    kappa = 2 * np.pi * np.fft.rfftfreq(n, dx)
    return kappa, S
