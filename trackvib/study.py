r"""The parameter study of Section 3.2 (Figs. 9-10) and checks of the paper's statements.

:func:`figure_data` computes :math:`\bar\sigma_z, \bar\sigma_u` (Eq. 44) on a speed grid for
several bending stiffnesses and correlation lengths, for one support (preset).
:func:`statement_checks` turns the curves into the measurable form of each statement the
paper makes about Figs. 9-10, for one reading of Eq. (30).  The measures are defined here,
once, so that the chapter only prints them:

======  ==========================================================================  ==============================
key     statement (Section 3.2 / conclusions)                                       measure
======  ==========================================================================  ==============================
xc_z    vehicle response generally increases with x_c                               share of (EI, v) with sz increasing in x_c
xc_u    in most cases also the beam, a few exceptions                               same for su
grow    below v_cr both responses grow significantly with v                         sigma(v_end)/sigma(v_min), v_end = min(0.8 v_cr, v_max)
less    the vehicle response increases less than the beam response                  share of curves with growth_z < growth_u
dip     near v_cr a local dip in the vehicle (in most cases also beam) response     share of curves (v_cr < v_max) with a local minimum in [0.85, 1.1] v_cr
peak    after the dip a local or global maximum                                     share of those with a local maximum after the dip, <= 1.6 v_cr (curves still rising at v_max excluded)
decay   beyond v_cr the response decreases, in particular the vehicle's             share with sigma(v_max) < peak value, and z/u drop
======  ==========================================================================  ==============================
"""
from __future__ import annotations

import numpy as np
from scipy.signal import argrelmax, argrelmin

from .memo import cached
from .presets import preset
from .spectra import sigma_bar

__all__ = ["figure_data", "dip_and_peak", "statement_checks", "STATEMENTS", "yes", "CRITERIA",
           "dip_peak_counts"]


@cached
def figure_data(name: str, EIs, xcs, v, spectrum="consistent"):
    """Compute the data of Fig. 9 or Fig. 10 (Eq. 44 on a speed grid).

    Cached (:func:`trackvib.memo.cached`): the parameter-study chapter and the report draw
    the same figures.

    Parameters
    ----------
    name : str
        The preset of the figure's support (``"fig9"``, ``"fig10"``).
    EIs : iterable of float
        Bending stiffnesses [N m^2].
    xcs : array_like
        Correlation lengths [m].
    v : array_like
        Speeds [m/s].
    spectrum : {"consistent", "as-printed"}, optional
        The reading of Eq. (30) (:func:`trackvib.spectra.sigma_bar`).

    Returns
    -------
    data : dict
        ``{EI: (sz, su)}``, the normalised standard deviations with arrays of shape
        ``(len(v), len(xcs))`` [m^3/N].
    vcr : dict
        ``{EI: v_cr}``, the critical velocities of Eq. (15) [m/s].
    """
    v = np.asarray(v, dtype=float)
    xcs = np.asarray(xcs, dtype=float)
    data, vcr = {}, {}
    for EI in EIs:
        t = preset(name).replace(EI=EI)
        data[EI] = sigma_bar(t, v[:, None], xcs, spectrum=spectrum)
        vcr[EI] = t.vcr
    return data, vcr


def dip_and_peak(v, y, vcr):
    """Classify one curve of Figs. 9-10 near the critical velocity.

    The extrema are the strict interior local extrema of the sampled curve
    (:func:`scipy.signal.argrelmin`, :func:`scipy.signal.argrelmax`).

    Parameters
    ----------
    v : ndarray, shape (n,)
        Increasing speeds [m/s].
    y : ndarray, shape (n,)
        The curve at ``v`` (any unit).
    vcr : float
        The critical velocity of Eq. (15) [m/s].

    Returns
    -------
    dip : bool
        Whether the curve has a local minimum in [0.85, 1.1] v_cr.
    peak : bool or None
        Whether a local maximum follows it below 1.6 v_cr (None: the curve still rises at
        the end of the grid, undecidable).
    decay : bool or None
        Whether the curve decreases monotonically from that maximum to the end of the grid.
    drop : float
        The ratio y(end) / y(peak) (NaN without a peak).
    """
    y = np.asarray(y)
    mins = [i for i in argrelmin(y)[0] if 0.85 * vcr <= v[i] <= 1.1 * vcr]
    if not mins:
        return False, None, None, np.nan
    i = mins[0]
    maxs = [j for j in argrelmax(y)[0] if j > i and v[j] <= 1.6 * vcr]
    if not maxs:
        return True, (None if y[-1] > y[-2] else False), None, np.nan
    j = maxs[0]
    tail = y[j:]
    return True, True, bool(np.all(np.diff(tail) < 0)), float(y[-1] / y[j])


def statement_checks(v, figures: dict) -> dict:
    """Measure the statements about Figs. 9-10 (see the module docstring).

    Parameters
    ----------
    v : array_like
        Speed grid [m/s].
    figures : dict
        Support name -> ``(data, vcr)`` from :func:`figure_data`.

    Returns
    -------
    dict
        The measures by key of the module docstring (floats in [0, 1] for shares, ratios
        otherwise) and details (``beam_over_vehicle_growth``, the curve counts).
    """
    v = np.asarray(v, dtype=float)
    inc_z, inc_u, n_pts = 0, 0, 0
    grow_z, grow_u, less, less_by_support = [], [], [], {}
    dip = {"z": [], "u": []}
    peak = {"z": [], "u": []}
    decay = {"z": [], "u": []}
    drop = {"z": [], "u": []}
    for name, (data, vcr) in figures.items():
        ratios = []
        for EI, (sz, su) in data.items():
            inc_z += int(np.sum(np.all(np.diff(sz, axis=1) > 0, axis=1)))
            inc_u += int(np.sum(np.all(np.diff(su, axis=1) > 0, axis=1)))
            n_pts += sz.shape[0]
            v_end = min(0.8 * vcr[EI], v[-1])
            iend = int(np.argmin(np.abs(v - v_end)))
            for k in range(sz.shape[1]):
                gz, gu = sz[iend, k] / sz[0, k], su[iend, k] / su[0, k]
                grow_z.append(gz)
                grow_u.append(gu)
                less.append(gz < gu)
                ratios.append(gu / gz)
        less_by_support[name] = float(np.mean(ratios))
    for q, d, p, dec, r in _classified(v, figures):
        dip[q].append(d)
        if d and p is not None:
            peak[q].append(p)
        if p:
            decay[q].append(dec)
            drop[q].append(r)
    share = lambda x: float(np.mean(x)) if len(x) else float("nan")
    return dict(
        xc_z=inc_z / n_pts, xc_u=inc_u / n_pts,
        grow_z_median=float(np.median(grow_z)), grow_u_median=float(np.median(grow_u)),
        grow_z_min=float(np.min(grow_z)), grow_u_min=float(np.min(grow_u)),
        grow_share_2=share(np.array(grow_z + grow_u) >= 2.0),
        less=share(less), beam_over_vehicle_growth=less_by_support,
        dip_z=share(dip["z"]), dip_u=share(dip["u"]), n_dip_curves=len(dip["z"]),
        peak_z=share(peak["z"]), peak_u=share(peak["u"]), n_peak_curves=len(peak["z"]),
        decay_z=share(decay["z"]), decay_u=share(decay["u"]),
        drop_z=float(np.nanmedian(drop["z"])) if drop["z"] else float("nan"),
        drop_u=float(np.nanmedian(drop["u"])) if drop["u"] else float("nan"),
    )


def yes(flag) -> str:
    """Say whether a statement holds.

    Parameters
    ----------
    flag : bool
        The verdict.

    Returns
    -------
    str
        ``"holds"`` or ``"does not hold"``.
    """
    return "holds" if flag else "does not hold"


#: the paper's statements about Figs. 9-10 (Section 3.2): (text, measure, show, verdict), where
#: ``show(checks)`` formats the measure of :func:`statement_checks` and ``verdict(checks)``
#: decides whether the statement holds (criteria stated in the parameter-study chapter)
STATEMENTS = [
    ("1 vehicle response increases with x_c (generally)", "share of (EI, v) points",
     lambda r: f"{r['xc_z']:.0%}", lambda r: r["xc_z"] >= 0.8),
    ("2 ... also the beam, in most cases, a few exceptions", "share of (EI, v) points",
     lambda r: f"{r['xc_u']:.0%}", lambda r: 0.5 <= r["xc_u"] < 1.0),
    ("3 below v_cr both grow significantly with v", "median growth z / u; share >= 2",
     lambda r: f"x{r['grow_z_median']:.2f} / x{r['grow_u_median']:.2f}; {r['grow_share_2']:.0%}",
     lambda r: r["grow_share_2"] >= 0.8 and min(r["grow_z_min"], r["grow_u_min"]) > 1),
    ("3' ... (smallest growth, z / u)", "min growth",
     lambda r: f"x{r['grow_z_min']:.2f} / x{r['grow_u_min']:.2f}", lambda r: min(r["grow_z_min"], r["grow_u_min"]) > 1),
    ("4 vehicle increases less than beam", "share of curves",
     lambda r: f"{r['less']:.0%}", lambda r: r["less"] > 0.5),
    ("4' ... most pronounced for the stiffer support", "mean growth_u/growth_z 9 / 10",
     lambda r: f"{r['beam_over_vehicle_growth']['fig9']:.2f} / {r['beam_over_vehicle_growth']['fig10']:.2f}",
     lambda r: r["beam_over_vehicle_growth"]["fig9"] > r["beam_over_vehicle_growth"]["fig10"]),
    ("5 dip near v_cr: vehicle / (most cases) beam", "share of 12 curves z / u",
     lambda r: f"{r['dip_z']:.0%} / {r['dip_u']:.0%}", lambda r: r["dip_z"] >= 0.8 and r["dip_u"] >= 0.5),
    ("6 then a local or global maximum", "share z / u",
     lambda r: f"{r['peak_z']:.0%} / {r['peak_u']:.0%}", lambda r: min(r["peak_z"], r["peak_u"]) >= 0.8),
    ("7 beyond: decrease, in particular the vehicle", "share z / u; median end/peak z / u",
     lambda r: f"{r['decay_z']:.0%} / {r['decay_u']:.0%}; {r['drop_z']:.4f} / {r['drop_u']:.4f}",
     lambda r: min(r["decay_z"], r["decay_u"]) >= 0.8 and r["drop_z"] < r["drop_u"]),
]

#: the verdict rule of each entry of :data:`STATEMENTS`, in words (same order): the
#: statement "holds" when its measure passes this test
CRITERIA = [
    "share >= 80 %",
    "50 % <= share < 100 %",
    "share >= 80 % and every growth > 1",
    "every growth > 1",
    "share > 50 %",
    "ratio, Fig. 9 > ratio, Fig. 10",
    "vehicle share >= 80 % and beam share >= 50 %",
    "both shares >= 80 %",
    "both shares >= 80 % and vehicle drop < beam drop",
]


def dip_peak_counts(v, figures: dict) -> dict:
    """Count the curves behind the dip and peak statements (5-6), per response.

    ``figures`` as for :func:`statement_checks`.  Only curves whose critical velocity lies
    below the end of the speed grid are counted.

    Parameters
    ----------
    v : array_like
        Speed grid [m/s].
    figures : dict
        Support name -> ``(data, vcr)`` from :func:`figure_data`.

    Returns
    -------
    dict
        ``{"z": {...}, "u": {...}}`` with the integer counts ``curves`` (v_cr in range),
        ``dips`` (a local minimum in [0.85, 1.1] v_cr), ``decidable`` (curves with a dip
        whose later course decides whether a maximum follows: not still rising at the end
        of the grid) and ``peaks`` (a local maximum after the dip, <= 1.6 v_cr).
    """
    v = np.asarray(v, dtype=float)
    out = {q: dict(curves=0, dips=0, decidable=0, peaks=0) for q in ("z", "u")}
    for q, d, p, _, _ in _classified(v, figures):
        c = out[q]
        c["curves"] += 1
        c["dips"] += int(d)
        c["decidable"] += int(d and p is not None)
        c["peaks"] += int(bool(p))
    return out


def _classified(v, figures: dict):
    """``(response, *dip_and_peak(...))`` of every curve of ``figures`` (response ``"z"`` or
    ``"u"``; by support, EI, response, x_c) whose critical velocity lies below ``v[-1]``."""
    for data, vcr in figures.values():
        for EI, pair in data.items():
            if vcr[EI] < v[-1]:
                for q, s in zip(("z", "u"), pair):
                    for k in range(s.shape[1]):
                        yield (q, *dip_and_peak(v, s[:, k], vcr[EI]))
