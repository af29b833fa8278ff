r"""Readings of the paper's Tables 1-2 that the book tests where it does not reproduce them.

Two readings of the cells the converged model does not give (the chapter *Which parameters
did the paper use?*):

* :func:`unnormalised_column` -- the :math:`V = 0.01` column as the error of an
  *unnormalised* discrete P-SAM sum: single-harmonic mean squares at a few wavenumbers,
  weighted by the spectrum and summed (Eqs. 33-34 on a grid), set against the integrated
  first-order :math:`\sigma`.  Unlike :func:`trackvib.psam.sigma`, whose ratio estimator is
  exact at first order by construction, such a sum carries the quadrature error of the grid.
  At :math:`V = 0.01` the single-harmonic mean squares are first order to
  :math:`10^{-4}`, so the sum is taken over the closed-form FRFs (the FE model's own
  first-order error can be added, ``fe_error``).  :func:`psam_grids` is the family of grids
  tried.
* :func:`pointload_column` -- the same column as the error of the *perturbation side*: the
  first-order :math:`\sigma` from the paper's point loads (Eqs. 14, 20, 27), truncated where
  :math:`\bar u` has fallen to ``tol`` of its peak, set against an exact FE side.

:func:`explains` is the rule the chapter applies: a reading explains a set of printed cells
if it reproduces the sign of every cell and its rms difference from them is below
:data:`EXPLAIN_RMS` percentage points.
"""
from __future__ import annotations

import math

import numpy as np

from .frf import frf
from .memo import cached
from .params import Track
from .quadrature import trapezoid_weights
from .errors import ParameterError
from .validators import check_positive
from .frequency_integral import frequency_rule
from .spectra import sigma_bar

__all__ = ["EXPLAIN_RMS", "psam_grids", "discrete_sum_error", "unnormalised_column",
           "pointload_sigma_error", "pointload_column", "explains"]

#: largest rms difference [%-points] from the printed cells of a reading that explains them
#: (the printed column's own rms is about 0.5 %-points)
EXPLAIN_RMS = 0.2


def psam_grids():
    """The family of discrete P-SAM wavenumber grids tried.

    Logarithmic grids (the paper's pseudo-spectra are drawn on log-log axes) from
    ``kappa_min`` = 0.001, 0.01, 0.03 rad/m to ``kappa_max`` = 1, 3, 10 rad/m with 5, 10 or 20
    wavenumbers per decade, and uniform grids with spacing 0.01, 0.02, 0.05 rad/m up to
    1, 2, 5 rad/m; each with the trapezoidal rule in :math:`\\kappa` (weights in rad/m, for
    :math:`\\int_0^\\infty f\\,d\\kappa`).  The log grids also with the trapezoidal rule in
    :math:`\\ln\\kappa`.

    Returns
    -------
    list of tuple
        ``[(label, kappa, weights)]``: a description, the wavenumbers [rad/m] and the weights [rad/m].
    """
    out = []
    for kmin in (0.001, 0.01, 0.03):
        for kmax in (1.0, 3.0, 10.0):
            for per in (5, 10, 20):
                n = int(round(per * math.log10(kmax / kmin))) + 1
                k = np.geomspace(kmin, kmax, n)
                out.append((f"log {kmin:g}-{kmax:g} rad/m, {per}/decade, trapezoid in kappa",
                            k, trapezoid_weights(k)))
                out.append((f"log {kmin:g}-{kmax:g} rad/m, {per}/decade, trapezoid in ln kappa",
                            k, k * trapezoid_weights(np.log(k))))
    for dk in (0.01, 0.02, 0.05):
        for kmax in (1.0, 2.0, 5.0):
            k = np.arange(1, int(round(kmax / dk)) + 1) * dk
            out.append((f"uniform {dk:g} rad/m up to {kmax:g} rad/m, trapezoid in kappa",
                        k, trapezoid_weights(k)))
    return out


def discrete_sum_error(track: Track, v: float, xc: float, kappa, weights,
                       fe_error=(0.0, 0.0), sigma=None) -> tuple[float, float]:
    r"""Relative error [%] of the unnormalised discrete sum against the integrated first-order :math:`\sigma`.

    The sum :math:`\sigma_d^2 = 2\sum_i w_i\,S_{KK}(\kappa_i)\,|H(\kappa_iv)|^2\,R_i` against
    :func:`trackvib.spectra.sigma_bar`, vehicle and beam.

    Parameters
    ----------
    track : Track
        The track and vehicle.
    v : float
        Speed [m/s], > 0.
    xc : float
        Correlation length [m], > 0.
    kappa, weights : array_like
        Wavenumbers [rad/m] (> 0) and quadrature weights [rad/m] for
        :math:`\int_0^\infty d\kappa`.
    fe_error : tuple of float, optional
        Relative first-order error [%] of the FE model's single-harmonic rms (vehicle,
        beam), taken the same at every wavenumber: :math:`R_i = (1 + e/100)^2`.
    sigma : tuple of float, optional
        :func:`trackvib.spectra.sigma_bar` at ``(v, xc)`` [m^3/N] if already known
        (computed if not given).

    Returns
    -------
    tuple of float
        ``(err_z, err_u)``: ``100 (sigma_d / sigma - 1)`` [%] of the vehicle and of the beam.

    Raises
    ------
    ParameterError
        If ``v`` or ``xc`` is not positive, or ``kappa`` is not a 1-D array of positive wavenumbers with one weight
        each.
    """
    v = check_positive("v", v, "m/s")
    xc = check_positive("xc", xc, "m")
    kappa, weights = np.asarray(kappa, float), np.asarray(weights, float)
    if kappa.shape != weights.shape or kappa.ndim != 1 or not np.all(kappa > 0):
        raise ParameterError("kappa: a 1-D array of positive wavenumbers, one weight each")
    s = (xc / math.pi) / (1.0 + (xc * kappa) ** 2)       # S_KK / sigma_k^2, two-sided
    hz, hu = frf(track, v, kappa * v)
    sz, su = (float(a) for a in (sigma_bar(track, v, xc) if sigma is None else sigma))
    out = []
    for h, sig, e in ((hz, sz, fe_error[0]), (hu, su, fe_error[1])):
        ms = 2.0 * np.sum(weights * s * np.abs(h) ** 2) * (1.0 + e / 100.0) ** 2
        out.append(100.0 * (math.sqrt(ms) / sig - 1.0))
    return out[0], out[1]


def unnormalised_column(track: Track, speeds, xc: float, grids=None, fe_error=None):
    """:func:`discrete_sum_error` for every grid and speed.

    Parameters
    ----------
    track : Track
        The track and vehicle.
    speeds : iterable of float
        Speeds [m/s].
    xc : float
        Correlation length [m].
    grids : list of tuple, optional
        ``(label, kappa, weights)`` (default :func:`psam_grids`).
    fe_error : list of tuple of float, optional
        Per speed ``(err_z, err_u)`` [%] of the FE model at first order (default zero).

    Returns
    -------
    labels : list of str
        The grids' labels.
    err : ndarray, shape (grids, speeds, 2)
        The errors of z and u [%].
    """
    grids = psam_grids() if grids is None else grids
    speeds = list(speeds)
    fe = [(0.0, 0.0)] * len(speeds) if fe_error is None else list(fe_error)
    sig = [sigma_bar(track, v, xc) for v in speeds]          # the same for every grid
    err = np.array([[discrete_sum_error(track, v, xc, k, w, fe[j], sig[j])
                     for j, v in enumerate(speeds)] for _, k, w in grids])
    return [g[0] for g in grids], err


def pointload_sigma_error(track: Track, v: float, xc: float, tol: float,
                          points_per_wavelength: float = 10.0, nodes: int = 8,
                          per_decade: float = 3.0) -> tuple[float, float]:
    r"""Relative error [%] of an exact FE side against the point-load perturbation side.

    The error :math:`100\,(\sigma_{exact}/\sigma_{PL} - 1)`, vehicle and beam.

    :math:`\sigma_{PL}` uses :func:`trackvib.frf.frf` with ``method="pointloads"`` (the
    paper's Eqs. 14, 20, 27: ``points_per_wavelength`` loads per shortest wavelength over the
    length where :math:`|\bar u|` exceeds ``tol`` of its peak).  Both sides are integrated
    with the same fixed rule (:func:`trackvib.frequency_integral.frequency_rule`, ``nodes`` Gauss points
    on ``per_decade`` panels per decade), so the rule's own error cancels in the ratio.

    Parameters
    ----------
    track : Track
        The track and vehicle.
    v : float
        Speed [m/s], > 0.
    xc : float
        Correlation length [m].
    tol : float
        Truncation: the fraction of the peak of :math:`|\bar u|`, 0 < tol < 1.
    points_per_wavelength : float, optional
        Point loads per shortest wavelength.
    nodes : int, optional
        Gauss points per panel.
    per_decade : float, optional
        Panels per decade of frequency.

    Returns
    -------
    tuple of float
        ``(err_z, err_u)``: the errors of vehicle and beam [%].

    Raises
    ------
    ParameterError
        If ``v`` is not positive or ``tol`` not in (0, 1).
    """
    v = check_positive("v", v, "m/s")
    tol = check_positive("tol", tol)
    if not tol < 1:
        raise ParameterError(f"tol must be < 1, got {tol!r}")
    om, w = frequency_rule(track, np.asarray(v), xc, nodes=nodes, per_decade=per_decade)
    s = (xc / (math.pi * v)) / (1.0 + (xc * om / v) ** 2)    # S~_KK(omega) / sigma_k^2
    ex = frf(track, v, om)
    pl = frf(track, v, om, method="pointloads", points_per_wavelength=points_per_wavelength,
             tol=tol)
    out = []
    for he, hp in zip(ex, pl):
        out.append(100.0 * (math.sqrt(np.sum(w * s * np.abs(he) ** 2)
                                      / np.sum(w * s * np.abs(hp) ** 2)) - 1.0))
    return out[0], out[1]


@cached
def pointload_column(track: Track, speeds, xc: float, tols=(0.1, 0.03, 0.01, 1e-3),
                     points_per_wavelength: float = 10.0):
    """:func:`pointload_sigma_error` for every truncation ``tol`` and speed.

    Cached (:func:`trackvib.memo.cached`): the parameter-set chapter and the report rate the
    same column.

    Parameters
    ----------
    track : Track
        The track and vehicle.
    speeds : iterable of float
        Speeds [m/s].
    xc : float
        Correlation length [m].
    tols : tuple of float, optional
        The truncations.
    points_per_wavelength : float, optional
        Point loads per shortest wavelength.

    Returns
    -------
    ndarray, shape (tols, speeds, 2)
        The errors of z and u [%].
    """
    return np.array([[pointload_sigma_error(track, v, xc, t, points_per_wavelength)
                      for v in speeds] for t in tols])


def explains(reading, printed, rms: float = EXPLAIN_RMS) -> dict:
    """Whether ``reading`` explains the ``printed`` cells: every sign reproduced, rms difference below ``rms``.

    Parameters
    ----------
    reading, printed : array_like
        The reading's and the printed cells [%], of one shape.
    rms : float, optional
        Largest rms difference [%-points].

    Returns
    -------
    dict
        ``{"explains": bool, "signs": number of signs reproduced, "rms": the rms difference [%-points]}``.

    Raises
    ------
    ParameterError
        If the shapes differ.
    """
    a, b = np.asarray(reading, float), np.asarray(printed, float)
    if a.shape != b.shape:
        raise ParameterError(f"reading has shape {a.shape}, printed {b.shape}")
    signs = int(np.sum(np.sign(a) == np.sign(b)))
    d = float(np.sqrt(np.mean((a - b) ** 2)))
    return {"explains": bool(signs == a.size and d < rms), "signs": signs, "rms": d}
