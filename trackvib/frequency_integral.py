r"""The frequency integral of the standard deviations, Eqs. (34) and (44) of the paper.

:math:`\bar\sigma^2 = 2\int_0^\infty |H(\omega)|^2\tilde S_{KK}(\omega)\,d\omega/\sigma_k^2`
(:func:`trackvib.spectra.sigma_bar`).  The integrand is even in :math:`\omega`
(:math:`H(-\omega) = H(\omega)^*`), so only :math:`\omega > 0` is evaluated.  It is flat below
the smallest of the scales :math:`v/x_c`, :math:`\omega_0`, :math:`v|\bar K|` and decays fast
above the largest, so the rule (:func:`frequency_rule`) is Gauss-Legendre on
:math:`[0, \omega_{lo}]` plus composite Gauss-Legendre in :math:`\ln\omega` on
:math:`[\omega_{lo}, \omega_{hi}]` (:func:`frequency_range`), refined panel by panel by
:func:`adaptive_integral`.  The nodes do not depend on :math:`x_c` beyond :math:`\omega_{lo}`,
so one set of FRF evaluations per speed serves a whole set of correlation lengths.
:func:`sigma_bar_quad` is an independent reference (scipy ``quad`` in another variable).
"""
from __future__ import annotations

import math

import numpy as np

from .frf import frf
from .memo import cached
from .field import SPECTRUM_READINGS
from .validators import check_finite_array, check_positive, check_positive_array, check_speed
from .params import Track
from .errors import ParameterError
from .quadrature import gauss_legendre
from .quasistatic import quasistatic_amplitudes

__all__ = ["RULE_DEFAULT", "rule_options", "frequency_range", "frequency_rule", "adaptive_integral",
           "sigma_bar_quad"]

#: default quadrature options of :func:`trackvib.spectra.sigma_bar` (see :func:`frequency_rule`,
#: :func:`adaptive_integral`)
RULE_DEFAULT = dict(nodes=8, per_decade=1.0, below=1.0, above=1.5, tol=1e-9, max_iter=40)


def _check_xc(xc) -> np.ndarray:
    return check_positive_array("xc", xc, "m")


def _scales(track: Track, v):
    """Per speed: the smallest and largest frequency scales of the FRFs [rad/s]."""
    Kbar, _ = quasistatic_amplitudes(track, v)
    aK = np.abs(Kbar)
    w0 = track.vehicle.omega0
    wb = math.sqrt(track.kbar / track.m)
    lo = np.minimum(np.minimum(v * aK.min(-1), v * np.abs(Kbar.real).min(-1)), w0)
    hi = np.maximum(np.maximum(v * aK.max(-1), w0), wb)
    return lo, hi


def rule_options(rule):
    """Return the quadrature options: :data:`RULE_DEFAULT` updated by ``rule``, checked.

    Parameters
    ----------
    rule : dict or None
        Overrides of :data:`RULE_DEFAULT` (``nodes`` >= 1; ``per_decade``, ``below``,
        ``above``, ``tol`` > 0; ``max_iter``).

    Returns
    -------
    dict
        The options, with every key of :data:`RULE_DEFAULT`.

    Raises
    ------
    ParameterError
        For an unknown option or a value outside its limit.
    """
    r = dict(RULE_DEFAULT)
    for k, val in (rule or {}).items():
        if k not in r:
            raise ParameterError(f"rule: unknown option {k!r}; known: {', '.join(r)}")
        r[k] = val
    if int(r["nodes"]) < 1:
        raise ParameterError(f"rule nodes must be >= 1, got {r['nodes']!r}")
    for name in ("per_decade", "below", "above", "tol"):
        check_positive(name, r[name])
    return r


def frequency_range(track: Track, v, xc_max, below=RULE_DEFAULT["below"],
                    above=RULE_DEFAULT["above"]):
    r"""Return the frequency range :math:`(\omega_{lo}, \omega_{hi})` of the integrals, per speed.

    :math:`\omega_{lo} = 10^{-\text{below}}\min(v/x_{c,max},\ \omega_0,\ v|\bar K|_{min},
    v|\mathrm{Re}\bar K|_{min})` (below it the integrand is flat),
    :math:`\omega_{hi} = 10^{\text{above}}\max(v|\bar K|_{max},\ \omega_0,\ \sqrt{\bar k/m})`
    (above it the FRFs have decayed by many orders).

    Parameters
    ----------
    track : Track
        The model.
    v : float or array_like
        Speed(s) [m/s], > 0.
    xc_max : float or array_like
        Largest correlation length [m] per speed, > 0.
    below, above : float, optional
        Decades below and above the FRF scales.

    Returns
    -------
    omega_lo : ndarray
        The lower end [rad/s], shape of ``v``.
    omega_hi : ndarray
        The upper end [rad/s], shape of ``v``.

    Raises
    ------
    ParameterError
        If a speed or ``xc_max`` is not finite and > 0.
    """
    v = check_speed(v)
    xc_max = np.broadcast_to(_check_xc(xc_max), v.shape)
    lo, hi = _scales(track, v)
    return np.minimum(lo, v / xc_max) * 10.0 ** (-below), hi * 10.0 ** above


def frequency_rule(track: Track, v, xc_max, nodes=RULE_DEFAULT["nodes"],
                   per_decade=RULE_DEFAULT["per_decade"], below=RULE_DEFAULT["below"],
                   above=RULE_DEFAULT["above"]):
    r"""A fixed (non-adaptive) rule for :math:`\int_0^\infty f(\omega)\,d\omega`, one row per speed.

    Gauss-Legendre with ``nodes`` points on :math:`[0,\omega_{lo}]` and on each of
    ``per_decade`` equal panels per decade in :math:`\ln\omega` up to :math:`\omega_{hi}`
    (:func:`frequency_range`); the same number of panels for all speeds.  With the defaults
    (:data:`RULE_DEFAULT`) this is the starting grid of the adaptive rule of
    :func:`trackvib.spectra.sigma_bar`.

    Parameters
    ----------
    track : Track
        The model.
    v : float or array_like
        Speed(s) [m/s], > 0.
    xc_max : float or array_like
        Largest correlation length [m] per speed, > 0.
    nodes : int, optional
        Gauss-Legendre points per panel.
    per_decade : float, optional
        Panels per decade.
    below, above : float, optional
        Decades below and above the FRF scales (:func:`frequency_range`).

    Returns
    -------
    omega : ndarray, shape ``v.shape + (N,)``
        The nodes [rad/s].
    weights : ndarray, shape ``v.shape + (N,)``
        Their weights [rad/s].

    Raises
    ------
    ParameterError
        If a speed or ``xc_max`` is not finite and > 0.
    """
    n = int(nodes)
    lo, hi = frequency_range(track, v, xc_max, below, above)
    P = max(1, int(math.ceil(float(np.log10(hi / lo).max()) * per_decade)))
    t, w = gauss_legendre(n)
    h = np.log(hi / lo)[..., None] / P
    s = np.log(lo)[..., None] + h * (np.arange(P)[:, None] + t).reshape(-1)
    om1 = np.exp(s)
    return (np.concatenate([lo[..., None] * t, om1], axis=-1),
            np.concatenate([lo[..., None] * w, np.tile(w, P) * h * om1], axis=-1))


def adaptive_integral(f, nv, lo, hi, nodes, per_decade, tol, max_iter):
    r"""Return the integrals of ``f`` over :math:`(0,\infty)` for every speed by the adaptive rule.

    :math:`[0,\omega_{lo}]` by one Gauss rule; :math:`[\omega_{lo},\omega_{hi}]` by Gauss rules
    on panels in :math:`s=\ln\omega`, each panel split in two until the two halves agree
    with the whole to ``tol`` times the running total (all panels of all speeds are
    evaluated together in one batched call per level).  Panels still above ``tol`` when
    ``max_iter`` levels are used up are accepted as they are (the caller warns).

    Why not :func:`scipy.integrate.quad_vec`: on the same integrand, range and tolerance it
    is as accurate (both agree with :func:`sigma_bar_quad` to 1e-11 or better) but 25-35
    times slower (``benchmarks/bench_adaptive_quad_vec.py``), because it evaluates the
    frequency responses at one frequency per call, where this rule evaluates every open
    panel of every speed in one batched call per level.

    Parameters
    ----------
    f : callable
        ``f(iv, om)``: the integrand at the nodes ``om`` [rad/s], shape (P, n), of panels
        of the speeds ``iv`` (shape (P,), indices into ``range(nv)``); returns an array of
        shape (P, A, M, n) (for :func:`trackvib.spectra.sigma_bar`: A = 2 responses, M
        correlation lengths).
    nv : int
        Number of speeds.
    lo, hi : ndarray, shape (nv,)
        :math:`\omega_{lo}`, :math:`\omega_{hi}` per speed [rad/s] (:func:`frequency_range`).
    nodes : int
        Gauss-Legendre points per panel, >= 1.
    per_decade : float
        Initial panels per decade, > 0.
    tol : float
        Panel tolerance relative to the running total, > 0.
    max_iter : int
        Refinement levels, >= 0.

    Returns
    -------
    I : ndarray, shape (nv, A, M)
        The integrals (unit of ``f`` times rad/s).
    err : ndarray, shape (nv, A, M)
        The sum of the accepted panels' error estimates.
    n_panels : int
        Number of accepted panels.
    n_unconverged : int
        Panels still above ``tol`` after ``max_iter`` levels.
    """
    t, w = gauss_legendre(nodes)
    iv0 = np.arange(nv)
    # panel 0 of every speed is [0, lo] in omega itself; the rest are log panels
    P = max(1, int(math.ceil(float(np.log10(hi / lo).max()) * per_decade)))
    h = np.log(hi / lo) / P
    a = np.concatenate([np.zeros(nv), (np.log(lo)[:, None] + h[:, None] * np.arange(P)).reshape(-1)])
    b = np.concatenate([lo, a[nv:] + np.repeat(h, P)])
    lin = np.concatenate([np.ones(nv, bool), np.zeros(nv * P, bool)])
    iv = np.concatenate([iv0, np.repeat(iv0, P)])

    def panel(iv, a, b, lin):
        s = a[:, None] + (b - a)[:, None] * t
        om = np.where(lin[:, None], s, np.exp(s))
        jac = np.where(lin[:, None], 1.0, om)
        vals = f(iv, om)
        return np.sum(vals * (w * (b - a)[:, None] * jac)[:, None, None, :], -1)  # (P, 2, M)

    whole = panel(iv, a, b, lin)
    accepted = np.zeros(whole.shape[:0] + (nv,) + whole.shape[1:])
    err = np.zeros_like(accepted)
    npan = unconverged = 0
    for it in range(max_iter + 1):
        m = 0.5 * (a + b)
        both = panel(np.concatenate([iv, iv]), np.concatenate([a, m]), np.concatenate([m, b]),
                     np.concatenate([lin, lin]))
        L, R = both[:iv.size], both[iv.size:]
        halves = L + R
        est = np.abs(halves - whole)
        running = accepted.copy()
        np.add.at(running, iv, halves)
        ok = np.all(est <= tol * running[iv], axis=(1, 2))
        if it == max_iter:
            unconverged = int((~ok).sum())
            ok[:] = True
        np.add.at(accepted, iv[ok], halves[ok])
        np.add.at(err, iv[ok], est[ok])
        npan += int(ok.sum())
        keep = ~ok
        if not keep.any():
            break
        iv = np.concatenate([iv[keep], iv[keep]])
        lin = np.concatenate([lin[keep], lin[keep]])
        a, b = np.concatenate([a[keep], m[keep]]), np.concatenate([m[keep], b[keep]])
        whole = np.concatenate([L[keep], R[keep]])
    return accepted, err, npan, unconverged


@cached
def sigma_bar_quad(track: Track, v: float, xc: float, spectrum="consistent", x=0.0,
                   epsrel=1e-10):
    r"""Return reference :math:`(\bar\sigma_z, \bar\sigma_u)` by adaptive quadrature (scipy ``quad``).

    Independent of :func:`frequency_rule`: the map :math:`\omega = (v/x_c)\tan\theta`
    absorbs the Lorentzian, :math:`\bar\sigma^2 = \frac{2}{\pi}\int_0^{\pi/2}|H(\omega)|^2 d\theta`
    (times v for the printed reading), split at the FRF scales.  Slow; for tests and the
    spectra chapter, which ask for the same cases: cached (:func:`trackvib.memo.cached`).

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Speed [m/s], > 0.
    xc : float
        Correlation length [m], > 0.
    spectrum : {"consistent", "as-printed"}, optional
        Reading of Eq. (30).
    x : float, optional
        Beam observation point :math:`\tilde x` [m].
    epsrel : float, optional
        Relative tolerance of ``quad``.

    Returns
    -------
    sigma_z_bar : float
        :math:`\bar\sigma_z` [m^3/N].
    sigma_u_bar : float
        :math:`\bar\sigma_u` [m^3/N].

    Raises
    ------
    ParameterError
        If ``v``, ``xc`` or ``epsrel`` is not finite and > 0, ``x`` not finite, or
        ``spectrum`` not one of the readings.
    """
    from scipy.integrate import quad      # a reference for tests: not imported by sigma_bar
    v = float(check_speed(v))
    xc = float(_check_xc(xc))
    if spectrum not in SPECTRUM_READINGS:
        raise ParameterError(f"spectrum must be one of {SPECTRUM_READINGS}, got {spectrum!r}")
    x = float(check_finite_array("x", x, "m"))
    epsrel = check_positive("epsrel", epsrel)
    ws = v / xc
    lo, hi = _scales(track, np.asarray(v))
    cuts = sorted({0.0, math.pi / 2} | {math.atan(s / ws) for s in
                                        (float(lo), float(hi), track.vehicle.omega0)})
    out = []
    for which in (0, 1):
        def f(th, which=which):
            hz, hu = frf(track, v, np.array([ws * math.tan(th)]), x)
            return float(np.abs((hz, hu)[which][0]) ** 2)
        tot = 0.0
        for a, b in zip(cuts[:-1], cuts[1:]):
            if b > a:
                tot += quad(f, a, b, epsabs=0.0, epsrel=epsrel, limit=400)[0]
        fac = 1.0 if spectrum == "consistent" else v
        out.append(math.sqrt(2.0 / math.pi * tot * fac))
    return tuple(out)
