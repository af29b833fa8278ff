r"""Newmark time integration of the parametric FE model, Section 2.2.2.

:math:`M\ddot a + C\dot a + [\bar K + \hat K(t)]a = F` with
:math:`\hat k = \bar k A\cos\kappa(\tilde x + vt)` (period :math:`T = 2\pi/(\kappa v)` in the
moving frame), the narrow-band transparent boundaries of :mod:`.boundary` localised at
:math:`\omega_e = \kappa v`, Newmark's constant average acceleration
(:math:`\delta = 1/2`, :math:`\alpha = 1/4`) and the paper's discretisation rules
(:func:`rules`):

* five elements per flexural wavelength (shortest :math:`2\pi/|K_n|` at
  :math:`\omega = 0` and :math:`\omega_e`) and ten per stiffness wavelength :math:`2\pi/\kappa`;
* Courant number (Eq. 43) :math:`C = |c|\Delta t/L_e \le 0.5` for every wave component:
  the stiffness pattern (:math:`c = v` in the moving frame) and the flexural waves at
  :math:`\omega_e` (:math:`c = \omega_e/|K_n|`);
* at least 100 steps per vehicle period :math:`2\pi/\omega_0` (not for a moving force);
* a whole number :math:`N_{\Delta t}` of steps per excitation period, so the
  :math:`N_{\Delta t}` effective matrices are factorised once (banded LU, LAPACK
  ``gbtrf``) and reused from period to period.

The integration starts from the quasi-static state :math:`\bar a` (as in the paper) and
runs period by period until the rms values of :math:`z - \bar z` and
:math:`u(0) - \bar u(0)` over consecutive periods agree to ``rtol`` (twice in a row):
the stationarity test.  If ``max_periods`` pass first, :class:`StationarityError`.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import scipy.sparse as sp
from scipy.linalg import lapack

from ..dispersion import roots
from ..params import NumericalError, ParameterError, Track, check_amplitude, check_positive
from .assembly import BANDWIDTH, FEModel, assemble, make_mesh, default_domain
from .boundary import localised_boundary
from .periodic import quasi_static, sparse_solve

__all__ = ["rules", "Rules", "StationarityError", "NewmarkResult", "integrate", "newmark_model",
           "COURANT", "ELEMENTS_PER_FLEXURAL_WAVELENGTH", "ELEMENTS_PER_STIFFNESS_WAVELENGTH",
           "STEPS_PER_VEHICLE_PERIOD"]

COURANT = 0.5
ELEMENTS_PER_FLEXURAL_WAVELENGTH = 5
ELEMENTS_PER_STIFFNESS_WAVELENGTH = 10
STEPS_PER_VEHICLE_PERIOD = 100


class StationarityError(NumericalError):
    """The time integration did not reach a stationary state within ``max_periods`` (or
    diverged); a :class:`~trackvib.params.NumericalError`."""


@dataclass(frozen=True)
class Rules:
    """Largest element length and time step the discretisation rules allow."""

    Le_max: float
    dt_max: float
    flexural_wavelength: float
    stiffness_wavelength: float
    wave_speed: float          # largest |c| entering the Courant condition
    period: float              # excitation period T = 2 pi / (kappa v)


def rules(track: Track, v: float, kappa: float, Le=None) -> Rules:
    """The paper's rules (Section 2.2.2: elements per flexural and stiffness wavelength, the
    Courant number of Eq. 43) for speed ``v`` and wavenumber ``kappa`` (given ``Le`` or the
    largest allowed one)."""
    if not (np.isfinite(kappa) and kappa > 0):
        raise ParameterError(f"kappa must be > 0 [rad/m], got {kappa!r}")
    if not (np.isfinite(v) and v > 0):
        raise ParameterError(f"v must be > 0 [m/s] for a parametric excitation, got {v!r}")
    we = kappa * v
    K0 = roots(track, v, 0.0)
    Ke = roots(track, v, we)
    lam_f = float(2 * np.pi / max(np.abs(K0).max(), np.abs(Ke).max()))
    lam_k = 2 * np.pi / kappa
    Le_max = min(lam_f / ELEMENTS_PER_FLEXURAL_WAVELENGTH, lam_k / ELEMENTS_PER_STIFFNESS_WAVELENGTH)
    if Le is None:
        Le = Le_max
    c = max(v, float(we / np.abs(Ke).min()))
    dt_max = COURANT * Le / c
    if not track.vehicle.is_force:          # a moving force has no vehicle period
        dt_max = min(dt_max, 2 * np.pi / track.vehicle.omega0 / STEPS_PER_VEHICLE_PERIOD)
    return Rules(Le_max, dt_max, lam_f, lam_k, c, 2 * np.pi / we)


def newmark_model(track: Track, v: float, kappa: float, Le=None, domain=None,
                  form: str = "paper", variation: str = "exact") -> FEModel:
    """Mesh + assembly obeying :func:`rules` (``Le`` checked if given; ``domain`` =
    (behind, front) lengths, default :func:`~.assembly.default_domain`)."""
    r = rules(track, v, kappa)
    if Le is None:
        Le = r.Le_max
    elif Le > r.Le_max * (1 + 1e-12):
        raise ParameterError(
            f"Le = {Le:g} m violates the discretisation rules: at most {r.Le_max:.4g} m "
            f"(5 elements per flexural wavelength {r.flexural_wavelength:.4g} m, 10 per "
            f"stiffness wavelength {r.stiffness_wavelength:.4g} m)")
    xb, xf = default_domain(track, v) if domain is None else domain
    Le = r.stiffness_wavelength / math.ceil(r.stiffness_wavelength / Le - 1e-9) \
        if Le >= r.stiffness_wavelength / 64 else Le
    return assemble(track, v, make_mesh(Le, xb, xf), form, variation)


@dataclass
class NewmarkResult:
    """Result of :func:`integrate`: stationary rms values, run length and the histories."""

    rms_z: float
    rms_u: float
    stationary: bool
    periods: int
    steps_per_period: int
    dt: float
    t: np.ndarray            # times of the stored history
    z: np.ndarray            # z(t) - zbar
    u: np.ndarray            # u(0, t) - ubar(0)
    zbar: float
    ubar: float
    rms_history: np.ndarray  # (periods, 2) rms of z, u per period
    ndof: int
    steps: int


def _to_band(A: sp.spmatrix, n, kl, ku):
    A = A.tocoo()
    ab = np.zeros((2 * kl + ku + 1, n), dtype=A.dtype)
    ab[kl + ku + A.row - A.col, A.col] += A.data
    return ab


def integrate(model: FEModel, kappa: float, A: float, dt=None, rtol: float = 1e-5,
              max_periods: int = 2000, min_periods: int = 3, keep_periods=None,
              require_stationary: bool = True, cache_bytes: float = 3e8) -> NewmarkResult:
    """Integrate the FE equations of Eqs. (35)-(42) by Newmark (Section 2.2.2) from the quasi-static
    state to stationarity for
    :math:`k = \\bar k(1 + A\\cos\\kappa x)`.

    ``dt`` (if given) is rounded down to a whole number of steps per period and checked
    against :func:`rules`; by default the largest allowed step.  ``keep_periods`` periods of
    history (None: all) are returned for plotting.
    """
    check_amplitude(A)
    track, v, mesh = model.track, model.v, model.mesh
    r = rules(track, v, kappa, Le=mesh.Le)
    if mesh.Le > r.Le_max * (1 + 1e-9):
        raise ParameterError(f"mesh Le = {mesh.Le:g} m violates the discretisation rules "
                             f"(at most {r.Le_max:.4g} m)")
    if dt is None:
        dt = r.dt_max
    elif check_positive("dt", dt, "s") > r.dt_max * (1 + 1e-9):
        raise ParameterError(
            f"dt = {dt:g} s violates the discretisation rules: at most {r.dt_max:.4g} s "
            f"(Courant number {COURANT} for wave speed {r.wave_speed:.4g} m/s with Le = "
            f"{mesh.Le:.4g} m, and {STEPS_PER_VEHICLE_PERIOD} steps per vehicle period)")
    T = r.period
    N = max(math.ceil(T / dt - 1e-9), 4)
    dt = T / N
    we = kappa * v
    n = model.ndof
    Kb, Cb, Mb = zip(*(localised_boundary(track, v, we, s, form=model.form)
                       for s in ("behind", "front")))
    M = (model.M + model.boundary_matrix(*Mb)).tocsr()
    C = (model.C + model.boundary_matrix(*Cb)).tocsr()
    K = (model.K + model.boundary_matrix(*Kb)).tocsr()
    abar = quasi_static(model)            # K_b = S(0): the same quasi-static state
    G = model.gram_exponential(kappa)
    kA = track.kbar * A
    a0, a1 = 4.0 / dt ** 2, 2.0 / dt
    kl = ku = BANDWIDTH
    base = _to_band(K + a0 * M + a1 * C, n, kl, ku)
    gr = _to_band(G.real.tocsr(), n, kl, ku) * kA
    gi = _to_band(G.imag.tocsr(), n, kl, ku) * kA
    # K^(t) = kA Re[G e^{-i w t}] = kA (cos wt ReG + sin wt ImG)
    ph = we * dt * np.arange(N)
    cosw, sinw = np.cos(ph), np.sin(ph)
    store = N * base.nbytes * 1.2 <= cache_bytes
    lu_cache = {}

    def factor(j):
        if j in lu_cache:
            return lu_cache[j]
        ab = base + cosw[j] * gr + sinw[j] * gi
        lu, piv, info = lapack.dgbtrf(ab, kl, ku)
        if info != 0:
            raise NumericalError(f"Newmark: singular effective matrix at step {j} (LAPACK info "
                                 f"{info}); reduce dt")
        if store:
            lu_cache[j] = (lu, piv)
        return lu, piv

    # initial state: quasi-static, at rest; acceleration from the equation of motion at t = 0
    x = abar.copy()
    xd = np.zeros(n)
    Kh0 = kA * G.real
    xdd = sparse_solve(M.tocsc(), model.F - K @ x - Kh0 @ x, "mass matrix (initial acceleration)")
    iz, iu = mesh.iz, mesh.iu0
    zbar, ubar = abar[iz], abar[iu]
    hist_z, hist_u, rms_hist = [], [], []
    stationary, count = False, 0
    p = 0
    steps = 0
    for p in range(1, max_periods + 1):
        zs = np.empty(N)
        us = np.empty(N)
        for j in range(N):
            jn = (j + 1) % N            # step to t_{j+1}; K^ at that time
            rhs = model.F + M @ (a0 * x + 4.0 / dt * xd + xdd) + C @ (a1 * x + xd)
            lu, piv = factor(jn)
            xn, info = lapack.dgbtrs(lu, kl, ku, rhs, piv)
            xddn = a0 * (xn - x) - 4.0 / dt * xd - xdd
            xd = xd + 0.5 * dt * (xdd + xddn)
            x, xdd = xn, xddn
            zs[j] = x[iz] - zbar
            us[j] = x[iu] - ubar
        steps += N
        if not np.all(np.isfinite(x)):
            raise StationarityError(f"the time integration diverged in period {p} "
                                    f"(dt = {dt:.4g} s, Le = {mesh.Le:.4g} m); reduce dt")
        hist_z.append(zs)
        hist_u.append(us)
        if keep_periods is not None and len(hist_z) > keep_periods:
            hist_z.pop(0)
            hist_u.pop(0)
        rz, ru = math.sqrt(np.mean(zs ** 2)), math.sqrt(np.mean(us ** 2))
        rms_hist.append((rz, ru))
        if p >= 2:
            pz, pu = rms_hist[-2]
            # relative test, with a floor far below any physical response (round-off)
            ok = (abs(rz - pz) <= rtol * rz + 1e-13 * abs(zbar)
                  and abs(ru - pu) <= rtol * ru + 1e-13 * abs(ubar))
            count = count + 1 if ok else 0
            if count >= 2 and p >= min_periods:
                stationary = True
                break
    if not stationary and require_stationary:
        raise StationarityError(
            f"no stationary state after {p} excitation periods (rms change "
            f"{abs(rms_hist[-1][0] - rms_hist[-2][0]) / max(rms_hist[-1][0], 1e-300):.2e} "
            f"> rtol = {rtol:g}); raise max_periods")
    z = np.concatenate(hist_z)
    u = np.concatenate(hist_u)
    first = p - len(hist_z)
    t = dt * (np.arange(z.size) + 1 + first * N)
    return NewmarkResult(rms_hist[-1][0], rms_hist[-1][1], stationary, p, N, dt, t, z, u,
                         zbar, ubar, np.array(rms_hist), n, steps)
