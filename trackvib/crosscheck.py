r"""The book's moving-frame solvers against the fixed-frame OpenSees model (:mod:`.opensees`).

The problem is the constant moving force (``Vehicle(kind="force")``) on the verification
track with :math:`k(x) = \bar k(1 + A\cos\kappa x)`, for the cases of :data:`CASES`.  For
each case three numbers describe u under the load in the stationary state:

* ``mean`` -- its time mean (the quasi-static :math:`\bar u(0)` shifted by the
  parametric excitation);
* ``rms_mean`` -- rms about that time mean (the oscillation alone);
* ``rms_ubar`` -- rms about :math:`\bar u(0)` of Eq. (9) (what the P-SAM chapters call
  the rms of :math:`u - \bar u`; it contains the mean shift:
  :math:`\mathrm{rms}_{\bar u}^2 = \mathrm{rms}_{mean}^2 + (\mathrm{mean} - \bar u)^2`).

The book's side (:func:`book_side`) is computed by the periodic solver (harmonic balance)
and by the moving-frame Newmark integration; the OpenSees side (:func:`opensees_side`) by
three runs per case, extrapolated in the time step and the element length with the
orders measured by :func:`convergence_study` (:func:`extrapolate`).
:func:`trackvib.crosscheck_store.store` runs everything and writes the stored result the
chapter reads.
"""
from __future__ import annotations

import math
import time

import numpy as np

from . import opensees as _os
from .fem.newmark import integrate, newmark_model
from .fem.discretisation import accurate_element_length, default_domain
from .fem.periodic import harmonic_balance
from .params import Track
from .presets import preset
from .psam import periodic_model
from .quasistatic import u_bar

__all__ = ["CASES", "case_track", "book_side", "opensees_side", "extrapolate",
           "convergence_study", "measured_orders", "opensees_run", "QUANTITIES", "BASE_DX",
           "STEPS_PER_ELEMENT", "SHEAR_G", "ORDER_TOLERANCE", "TRAVEL_TIME", "END_LENGTH", "CONVERGENCE_CASE"]

#: shear stiffness [N] of the two cases with the shear layer (the verification value)
SHEAR_G = 5e6
#: the compared cases: v [m/s], kappa [rad/m], A [-], G [N]
CASES = ([dict(v=v, kappa=k, A=A, G=0.0) for v in (25.0, 50.0) for k in (0.2, 0.6)
          for A in (0.01, 0.3)]
         + [dict(v=50.0, kappa=0.6, A=0.3, G=SHEAR_G), dict(v=25.0, kappa=0.2, A=0.3, G=SHEAR_G)])
#: the case of the convergence study (the cheapest: slow, short wavelength)
CONVERGENCE_CASE = dict(v=25.0, kappa=0.6, A=0.3, G=0.0)
#: coarse element length [m] of the OpenSees runs (an integer fraction of 2 pi/kappa)
BASE_DX = 2 * math.pi / 0.6 / 20
#: time steps per element passage of the coarse runs (halved time step: twice that)
STEPS_PER_ELEMENT = 2
#: duration of the travel [s] (the start transient decays as exp(-zeta sqrt(kbar/m) t))
TRAVEL_TIME = 4.0
#: beam length [m] behind the load's start and ahead of its end
END_LENGTH = 30.0


def case_track(G: float = 0.0) -> Track:
    """Return the verification track with shear stiffness ``G`` and the constant moving force.

    No shear damping (the fixed-frame model has none); the load is :math:`m_0 g`.

    Parameters
    ----------
    G : float, optional
        Shear stiffness of the shear layer [N], >= 0.

    Returns
    -------
    Track
        The track of the compared cases.
    """
    return preset("verification").replace(G=G, beta=0.0).with_vehicle_kind("force")


def _stats(u, ubar):
    u = np.asarray(u)
    mean = float(np.mean(u))
    return dict(mean=mean, rms_mean=float(np.sqrt(np.mean((u - mean) ** 2))),
                rms_ubar=float(np.sqrt(np.mean((u - ubar) ** 2))))


def book_side(case: dict) -> dict:
    """Compute the book's side of one case by the periodic solver and by Newmark.

    Periodic (harmonic balance, a quarter of the accurate P-SAM element) and Newmark
    (moving frame, the accurate element, the paper's rules for the step) values of
    ``mean``, ``rms_mean``, ``rms_ubar`` with their wall times [s].

    Parameters
    ----------
    case : dict
        ``v`` [m/s], ``kappa`` [rad/m], ``A`` [-], ``G`` [N] (a row of :data:`CASES`).

    Returns
    -------
    dict
        ``ubar`` [m] (:math:`\\bar u(0)`, Eq. 9 of the paper), ``periodic`` and ``newmark``:
        ``mean``, ``rms_mean``, ``rms_ubar`` [m], ``wall`` [s], ``ndof`` and the solver's
        settings.
    """
    tr = case_track(case["G"])
    v, kap, A = case["v"], case["kappa"], case["A"]
    ubar = float(u_bar(tr, v, 0.0))
    t0 = time.perf_counter()
    Le = accurate_element_length(tr, v, kap)
    model = periodic_model(tr, v, kap, Le=Le / 4)
    r = harmonic_balance(model, kap, A)
    a = r.a[:, model.mesh.iu0]
    mean = float(a[r.H].real)
    rms_mean = float(np.sqrt(2.0 * np.sum(np.abs(a[r.H + 1:]) ** 2)))
    per = dict(mean=mean, rms_mean=rms_mean, rms_ubar=math.hypot(rms_mean, mean - ubar),
               wall=time.perf_counter() - t0, ndof=model.ndof, H=r.H)
    t0 = time.perf_counter()
    xb, xf = default_domain(tr, v)
    nm = newmark_model(tr, v, kap, Le, (2 * xb, 2 * xf))
    res = integrate(nm, kap, A, keep_periods=1)
    new = _stats(res.u + res.ubar, ubar)
    new.update(wall=time.perf_counter() - t0, ndof=nm.ndof, periods=res.periods,
               steps_per_period=res.steps_per_period)
    return dict(ubar=ubar, periodic=per, newmark=new)


def opensees_run(case, n_factor, steps_per_element, end=END_LENGTH, travel_time=TRAVEL_TIME):
    """Run OpenSees once for ``case`` and return the statistics of u under the load.

    The run is :func:`trackvib.opensees.run`; the statistics are over its last period.

    Parameters
    ----------
    case : dict
        ``v`` [m/s], ``kappa`` [rad/m], ``A`` [-], ``G`` [N] (a row of :data:`CASES`).
    n_factor : int
        Elements per stiffness wavelength, in units of the coarse count (:data:`BASE_DX`).
    steps_per_element : float
        Time steps per element passage.
    end : float, optional
        Beam length behind the start and ahead of the end of the travel [m].
    travel_time : float, optional
        Duration of the travel [s].

    Returns
    -------
    dict
        ``mean``, ``rms_mean``, ``rms_ubar`` [m] and the run's settings, checks and cost.

    Raises
    ------
    EngineUnavailable
        If openseespy does not import.
    """
    kap = case["kappa"]
    n = int(round(2 * math.pi / kap / BASE_DX)) * n_factor
    setup = _os.FixedFrameSetup(elements_per_wavelength=n, steps_per_element=steps_per_element,
                                behind=end, ahead=end, travel=travel_time * case["v"])
    tr = case_track(case["G"])
    r = _os.run(tr, case["v"], kap, case["A"], setup)
    spp = r.steps_per_period
    m = int(round(spp)) if abs(spp - round(spp)) < 1e-6 else int(spp)   # the last period
    out = _stats(r.u[-m:], float(u_bar(tr, case["v"], 0.0)))
    out.update(n=n, steps_per_element=steps_per_element, dx=r.dx, dt=r.dt, end=end,
               travel=setup.travel, period_change=r.period_change, mean_change=r.mean_change,
               wall=r.wall, ndof=r.ndof, steps=r.steps)
    return out


QUANTITIES = ("mean", "rms_mean", "rms_ubar")
#: how far from an integer an observed order may be for :func:`measured_orders`
ORDER_TOLERANCE = 0.25


def extrapolate(coarse: dict, half_dt: dict, half_both: dict, orders: dict) -> dict:
    r"""Extrapolate three runs in time step and element length (Richardson).

    The runs are :math:`E_{11} = E(\Delta x, \Delta t)`, :math:`E_{12} = E(\Delta x,
    \Delta t/2)` and :math:`E_{22} = E(\Delta x/2, \Delta t/2)`, for errors :math:`E = U +
    a\,\Delta x^p + b\,\Delta t^q` (``orders[quantity] = (p, q)``): :math:`b\Delta t^q =
    (E_{11} - E_{12})/(1 - 2^{-q})`, :math:`a\Delta x^p = (E_{12} - E_{22})/(1 - 2^{-p})`
    and :math:`U = E_{22} - a(\Delta x/2)^p - b(\Delta t/2)^q`. An order ``None`` means
    :math:`p \to \infty` (or :math:`q`): that correction is zero.

    Parameters
    ----------
    coarse, half_dt, half_both : dict
        :math:`E_{11}`, :math:`E_{12}`, :math:`E_{22}`: the statistics of
        :func:`opensees_run` (``mean``, ``rms_mean``, ``rms_ubar`` [m]).
    orders : dict
        Quantity -> ``(p, q)``, the orders in element length and time step; ``None`` for
        an order that is not resolved (:func:`measured_orders`): that parameter is not
        extrapolated.

    Returns
    -------
    dict
        U per quantity [m], the two corrections applied to the finest run
        (``*_dx_correction``, ``*_dt_correction``) [m] and ``*_unresolved`` [m]: for each
        parameter not extrapolated, the last difference, which bounds the error the
        finest run keeps in it if that error falls at least linearly.
    """
    out = {}
    for k in QUANTITIES:
        p, q = orders[k]
        d_dt, d_dx = coarse[k] - half_dt[k], half_dt[k] - half_both[k]
        # an unresolved order (None): no extrapolation in that parameter; the last
        # difference bounds the error the fine run keeps (for any order >= 1)
        cdt = 0.0 if q is None else d_dt / (1 - 2.0 ** -q) * 2.0 ** -q     # b (dt/2)^q
        cdx = 0.0 if p is None else d_dx / (1 - 2.0 ** -p) * 2.0 ** -p     # a (dx/2)^p
        out[k] = half_both[k] - cdt - cdx
        out[k + "_dt_correction"] = -cdt
        out[k + "_dx_correction"] = -cdx
        out[k + "_unresolved"] = (abs(d_dt) if q is None else 0.0) + (abs(d_dx) if p is None else 0.0)
    return out


def opensees_side(case: dict, orders: dict) -> dict:
    """Run OpenSees three times (coarse; half the step; half the element and the step) and extrapolate.

    Parameters
    ----------
    case : dict
        ``v`` [m/s], ``kappa`` [rad/m], ``A`` [-], ``G`` [N] (a row of :data:`CASES`).
    orders : dict
        Quantity -> ``(p, q)`` for :func:`extrapolate` (:func:`measured_orders`).

    Returns
    -------
    dict
        ``runs`` (:func:`opensees_run`), ``extrapolated`` (:func:`extrapolate`; ``rms_ubar``
        from the extrapolated mean and oscillation, its own extrapolation kept as
        ``rms_ubar_direct``), ``wall`` and ``wall_finest`` [s].

    Raises
    ------
    EngineUnavailable
        If openseespy does not import.
    """
    runs = [opensees_run(case, 1, STEPS_PER_ELEMENT),
            opensees_run(case, 1, 2 * STEPS_PER_ELEMENT),
            opensees_run(case, 2, STEPS_PER_ELEMENT)]
    ext = extrapolate(*runs, orders)
    # rms about u_bar from the extrapolated mean and oscillation (its own extrapolation is
    # kept as rms_ubar_direct): rms_ubar^2 = rms_mean^2 + (mean - u_bar)^2
    ubar = float(u_bar(case_track(case["G"]), case["v"], 0.0))
    ext["rms_ubar_direct"] = ext["rms_ubar"]
    ext["rms_ubar"] = math.hypot(ext["rms_mean"], ext["mean"] - ubar)
    return dict(runs=runs, extrapolated=ext,
                wall=sum(r["wall"] for r in runs), wall_finest=runs[-1]["wall"])


def _order(e):
    """Observed orders from successive differences of a sequence halving the parameter."""
    e = np.asarray(e, float)
    d = np.abs(np.diff(e))
    return [float(np.log2(d[i] / d[i + 1])) if d[i + 1] > 0 else math.nan for i in range(d.size - 1)]


def convergence_study(case: dict = CONVERGENCE_CASE, progress=print) -> dict:
    """Run the OpenSees model of ``case`` varying one setting at a time.

    The time step (1, 2, 4, 8, 16 steps per element passage with elements of
    :data:`BASE_DX`), the element length at a fixed step (1, 1/2, 1/4, 1/8 of it; also with the shear layer,
    ``dx_shear``), the beam length beyond the load, and steps that are not a whole fraction
    of the element passage (aliasing).

    Parameters
    ----------
    case : dict, optional
        ``v`` [m/s], ``kappa`` [rad/m], ``A`` [-], ``G`` [N].
    progress : callable or None, optional
        Called with one message per run.

    Returns
    -------
    dict
        ``case``, the runs of every series (``dt``, ``dx``, ``dx_shear``, ``end``,
        ``aliasing``; :func:`opensees_run`), the observed orders ``dt_order``, ``dx_order``,
        ``dx_shear_order`` per quantity and ``base_elements_per_wavelength``.

    Raises
    ------
    EngineUnavailable
        If openseespy does not import.
    """
    out = {"case": case}
    series = {
        "dt": [(1, ns, END_LENGTH) for ns in (1, 2, 4, 8, 16)],
        "dx": [(1, 8, END_LENGTH), (2, 4, END_LENGTH), (4, 2, END_LENGTH),
               (8, 1, END_LENGTH)],                                            # same dt
        "end": [(1, 2, e) for e in (7.5, 15.0, 30.0, 60.0)],
        "aliasing": [(1, ns, END_LENGTH) for ns in (2.0, 2.05, 2.37, 2.5)],
    }
    shear = dict(case, G=SHEAR_G)
    series_case = {name: case for name in series}
    series["dx_shear"] = series["dx"]                    # the P-Delta string: its own order
    series_case["dx_shear"] = shear
    base_n = int(round(2 * math.pi / case["kappa"] / BASE_DX))
    for name, runs in series.items():
        res = []
        for f, ns, end in runs:
            r = opensees_run(series_case[name], f, ns, end)
            res.append(r)
            if progress:
                progress(f"{name}: n = {r['n']}, steps/element = {ns:g}, end = {end:g} m: "
                         f"mean {r['mean']:.10e}, rms {r['rms_mean']:.10e}, period change "
                         f"{r['period_change']:.1e} ({r['wall']:.1f} s)")
        out[name] = res
    for name in ("dt", "dx", "dx_shear"):
        out[name + "_order"] = {k: _order([r[k] for r in out[name]]) for k in QUANTITIES}
    out["base_elements_per_wavelength"] = base_n
    return out


def measured_orders(study: dict, shear: bool = False) -> dict:
    """Return (p, q) per quantity: the dx and dt orders that two observed orders confirm.

    An order is taken as measured when the last two observed orders of its series
    (:func:`convergence_study`; three successive differences) both lie within
    :data:`ORDER_TOLERANCE` of the same integer; otherwise it is ``None``, and
    :func:`extrapolate` does not extrapolate in that parameter.  One observed order alone is
    not a measurement.

    Parameters
    ----------
    study : dict
        A :func:`convergence_study`.
    shear : bool, optional
        Take dx from the shear-layer series (the geometric stiffness converges at its own
        rate).

    Returns
    -------
    dict
        Quantity -> ``(p, q)`` (int, or ``None`` where not confirmed).
    """
    def confirmed(o):
        o = [x for x in o[-2:] if math.isfinite(x)]
        if len(o) < 2:
            return None
        p = round(o[-1])
        return int(p) if all(abs(x - p) <= ORDER_TOLERANCE for x in o) else None

    dx = study["dx_shear_order" if shear else "dx_order"]
    return {k: (confirmed(dx[k]), confirmed(study["dt_order"][k])) for k in QUANTITIES}
