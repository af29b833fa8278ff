r"""The variance of the random-track response to fourth order in V, and the P-SAM's share of it.

For the Gaussian field :math:`\varepsilon(x) = \int e^{-i\kappa x}\,dZ(\kappa)`,
:math:`E[dZ(\kappa)\,dZ^*(\kappa')] = S(\kappa)\delta(\kappa-\kappa')\,d\kappa\,d\kappa'`,
:math:`S = V^2\hat s`, :math:`\hat s(\kappa) = (x_c/\pi)/(1 + x_c^2\kappa^2)` (Eq. 2 divided by
:math:`\bar k^2`), and the symmetrised Volterra kernels :math:`H_n` of
:mod:`trackvib.volterra`, Isserlis' theorem gives (the chapter *The total standard deviation
to second order* derives the factors)

.. math::

   \sigma^2 = V^2 I_1 + V^4\,(2 I_2 + 6 I_3) + O(V^6),\qquad
   I_1 = \int \hat s\,|H_1|^2, \quad
   I_2 = \iint \hat s\hat s\,|H_2(\kappa,\kappa')|^2, \quad
   I_3 = \mathrm{Re}\iint \hat s\hat s\,H_1(\kappa)H_3^*(\kappa,\kappa',-\kappa'),

about the ensemble mean :math:`\bar u + E[u_2]`, :math:`E[u_2] = V^2\int\hat s\,H_2(\kappa,-\kappa)`.
So :math:`\sigma/\sigma_1 - 1 = c_2V^2 + O(V^4)` with :math:`c_2 = (I_2 + 3I_3)/I_1`.

The P-SAM applies one harmonic :math:`\bar k(1 + \sqrt2 V\cos\kappa x)` at a time and records
the mean square about the quasi-static state; to the same order its estimate is
:math:`\sigma^2_{P} = V^2 I_1 + V^4 P` with
:math:`P = \tfrac12\int\hat s\,[2|H_2(\kappa,-\kappa)|^2 + |H_2(\kappa,\kappa)|^2
+ 6\,\mathrm{Re}\,H_1H_3^*(\kappa,\kappa,-\kappa)]`, so :math:`c_{2,P} = P/(2I_1)`.

Quadrature: with :math:`\kappa = \tan\theta/x_c`, :math:`\hat s\,d\kappa = d\theta/\pi` on
:math:`(-\pi/2, \pi/2)`; the symmetries :math:`H_n(-\boldsymbol\kappa) = H_n(\boldsymbol\kappa)^*`
and the symmetry of :math:`H_3` fold the domains onto :math:`\theta > 0`, where Gauss--Legendre
rules of ``n`` nodes per half-range (``n2`` for the inner variable) are used.  The kernels are
exact (closed form), so these are the only discretisation parameters.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .params import Track
from .errors import ParameterError
from .memo import cached
from .quadrature import gauss_legendre
from .quasistatic import u_bar
from .green_operator import Waves, green_waves, quasistatic_waves
from .volterra import step

__all__ = ["SecondOrder", "coefficients", "c2", "theta_rule", "DEFAULT_N"]

#: (panels, Gauss-Legendre nodes per panel) of the outer and the inner theta rule: 1e-4
#: relative or better at the verification speeds (benchmarks/bench_second_order.py doubles them)
DEFAULT_N = ((10, 6), (10, 6))


def theta_rule(n: int, xc: float, edges=None):
    r"""Return a composite Gauss-Legendre rule in :math:`\theta` for the integrals over :math:`\hat s\,d\kappa`.

    Nodes :math:`\kappa_i = \tan\theta_i/x_c` and weights :math:`w_i/\pi` of the rule on
    :math:`0 < \theta < \pi/2`, so that
    :math:`\int_0^\infty \hat s f\,d\kappa \approx \sum_i w_i f(\kappa_i)`.

    Parameters
    ----------
    n : int
        Nodes per panel.
    xc : float
        Correlation length [m], > 0.
    edges : array_like, optional
        Panel edges in :math:`\theta` [rad] (default one panel, 0 to :math:`\pi/2`).

    Returns
    -------
    kappa : ndarray
        The nodes :math:`\kappa_i` [1/m].
    w : ndarray
        The weights [-].
    """
    edges = np.array([0.0, np.pi / 2]) if edges is None else np.asarray(edges, float)
    th, wt = gauss_legendre(n, edges[:-1], edges[1:])
    return np.tan(th.ravel()) / xc, (wt / np.pi).ravel()


@dataclass
class SecondOrder:
    """Second-order results at one speed (the integrals per unit V^2 / V^4).

    Parameters
    ----------
    v : float
        Vehicle speed [m/s].
    xc : float
        Correlation length [m].
    I1_z, I1_u : float
        :math:`I_1` of the vehicle and of the beam at x~ = 0 [m^2].
    I2_z, I2_u : float
        :math:`I_2` [m^2].
    I3_z, I3_u : float
        :math:`I_3` [m^2].
    P_z, P_u : float
        The P-SAM's :math:`P` [m^2], the sum of the three parts below.
    Pm_z, Pm_u : float
        Its mean-shift part [m^2].
    Ph_z, Ph_u : float
        Its second-harmonic part [m^2].
    Pc_z, Pc_u : float
        Its cross term [m^2].
    mean_u2 : float
        E[u_2(0)] / V^2 [m].
    ubar0 : float
        The quasi-static displacement u_bar(0) [m].
    n : tuple
        The quadrature rules ``((panels, nodes), (panels, nodes))`` used.
    """
    v: float
    xc: float
    I1_z: float
    I1_u: float
    I2_z: float
    I2_u: float
    I3_z: float
    I3_u: float
    P_z: float
    P_u: float
    Pm_z: float               # the three parts of P: mean shift, second harmonic, cross term
    Pm_u: float
    Ph_z: float
    Ph_u: float
    Pc_z: float
    Pc_u: float
    mean_u2: float            # E[u_2(0)] / V^2 [m]
    ubar0: float              # u_bar(0) [m]
    n: tuple

    @property
    def c2_z(self):
        """c2 of the vehicle: (I2_z + 3 I3_z) / I1_z (None for the moving force: no vehicle
        response, I1_z = 0)."""
        return None if self.I1_z == 0 else (self.I2_z + 3 * self.I3_z) / self.I1_z

    @property
    def c2_u(self):
        """c2 of the beam at x~ = 0: (I2_u + 3 I3_u) / I1_u."""
        return (self.I2_u + 3 * self.I3_u) / self.I1_u

    @property
    def c2_z_psam(self):
        """The P-SAM's coefficient for the vehicle: P_z / (2 I1_z) (None for the moving force)."""
        return None if self.I1_z == 0 else self.P_z / (2 * self.I1_z)

    @property
    def c2_u_psam(self):
        """The P-SAM's coefficient for the beam: P_u / (2 I1_u)."""
        return self.P_u / (2 * self.I1_u)

    @property
    def c2_rms_z(self):
        r"""Coefficient of the rms of the vehicle about the quasi-static state,
        :math:`\mathrm{rms}/\sigma_1 - 1 = c_{2,rms}V^2 + O(V^4)`:
        :math:`c_2 + E[z_2]^2/(2I_1)`, since :math:`\mathrm{rms}^2 = \sigma^2 + E[z - \bar z]^2`.
        The vehicle's mean shift equals the beam's, :math:`E[z_2] = E[u_2(0)]` (the mean
        suspension force is the constant weight).  The like-for-like counterpart of the
        P-SAM's :attr:`c2_z_psam`, which records the rms about the quasi-static state too."""
        return None if self.I1_z == 0 else self.c2_z + self.mean_u2 ** 2 / (2 * self.I1_z)

    @property
    def c2_rms_u(self):
        """:attr:`c2_rms_z` for the beam at x~ = 0: c2_u + E[u_2(0)]^2 / (2 I1_u)."""
        return self.c2_u + self.mean_u2 ** 2 / (2 * self.I1_u)

    @property
    def mean_shift_u(self):
        """E[u_2(0)] / (V^2 u_bar(0)), dimensionless."""
        return self.mean_u2 / self.ubar0

    def as_dict(self) -> dict:
        """Return the dimensionless coefficients by name (what ``sigma --order 2 --json`` prints).

        Returns
        -------
        dict
            ``c2_z``, ``c2_u``, ``c2_z_psam``, ``c2_u_psam`` and ``mean_shift_u`` [-] (None for
            the vehicle's under the moving force).
        """
        return {"c2_z": self.c2_z, "c2_u": self.c2_u, "c2_z_psam": self.c2_z_psam,
                "c2_u_psam": self.c2_u_psam, "mean_shift_u": self.mean_shift_u}


def _check(track: Track, v, xc):
    if not (np.isfinite(v) and v > 0):
        raise ParameterError(f"v must be > 0 [m/s], got {v!r}")
    if not (np.isfinite(xc) and xc > 0):
        raise ParameterError(f"xc must be > 0 [m], got {xc!r}")
    vcr = track.vcr
    if not v < vcr:
        raise ParameterError(
            f"v = {v:g} m/s is not below the critical velocity v_cr = {vcr:.6g} m/s: the "
            "second-order theory needs the subcritical, decaying quasi-static state")


def _rule(xc, spec):
    panels, nodes = int(spec[0]), int(spec[1])
    if panels < 1 or nodes < 2:
        raise ParameterError(f"n: at least 1 panel of 2 nodes, got {spec!r}")
    return theta_rule(nodes, xc, np.linspace(0.0, np.pi / 2, panels + 1))


@cached
def coefficients(track: Track, v: float, xc: float, n=DEFAULT_N) -> SecondOrder:
    r"""Compute the integrals :math:`I_1, I_2, I_3, P` and :math:`E[u_2]` for z and u(0) at one speed.

    Cached (:func:`trackvib.memo.cached`): the second-order chapter, the report and the tests
    ask for the same speeds and rules.

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Vehicle speed [m/s], 0 < v < ``track.vcr`` (subcritical).
    xc : float
        Correlation length [m], > 0.
    n : tuple, optional
        ``((panels, nodes), (panels, nodes))``: the composite Gauss-Legendre rules in
        :math:`\theta` of the outer variable :math:`\kappa` and the inner :math:`\kappa'`
        (``panel_edges``), at least 1 panel of 2 nodes each.

    Returns
    -------
    SecondOrder
        The integrals and the coefficients derived from them.

    Raises
    ------
    ParameterError
        For ``v`` or ``xc`` not > 0, ``v`` not below the critical velocity, or a malformed ``n``.
    """
    _check(track, float(v), float(xc))
    try:
        (p1, m1), (p2, m2) = n
    except (TypeError, ValueError):
        raise ParameterError(f"n must be ((panels, nodes), (panels, nodes)), got {n!r}") from None
    k, w = _rule(xc, (p1, m1))            # outer, kappa > 0
    kq, wq = _rule(xc, (p2, m2))          # inner, kappa' > 0
    n1, n2 = k.size, kq.size
    h0 = quasistatic_waves(track, v)
    gA, gmA, g0 = green_waves(track, v, k * v), green_waves(track, v, -k * v), green_waves(track, v, 0.0)
    gB, gmB = green_waves(track, v, kq * v), green_waves(track, v, -kq * v)
    # first order at the outer and inner nodes (both signs of the inner one)
    hA, zA = step(track, v, k * v, h0.broadcast(k.shape), k, gA)
    hB, zB = step(track, v, kq * v, h0.broadcast(kq.shape), kq, gB)
    hmB, _ = step(track, v, -kq * v, h0.broadcast(kq.shape), -kq, gmB)
    u1, z1 = hA.at0(), zA
    # the P-SAM's diagonal terms: H2(k, -k), H2(k, k), H3(k, k, -k)
    hAm, zAm = step(track, v, 0.0 * k, hA, -k, g0)               # (k, -k)
    hmA, _ = step(track, v, -k * v, h0.broadcast(k.shape), -k, gmA)
    hmAA, zmAA = step(track, v, 0.0 * k, hmA, k, g0)             # (-k, k)
    hAA, zAA = step(track, v, 2 * k * v, hA, k)                  # (k, k)
    u2m, z2m = (hAm.at0() + hmAA.at0()) / 2, (zAm + zmAA) / 2
    u2p, z2p = hAA.at0(), zAA
    d3 = [step(track, v, k * v, h, kap, gA) for h, kap in ((hAA, -k), (hAm, k), (hmAA, k))]
    u3d = sum(h.at0() for h, _ in d3) / 3
    z3d = sum(z for _, z in d3) / 3
    # second order on the grid (k, k'), k' = +-kq: the four orderings with k first or second
    S = (n1, n2)
    A, B = np.broadcast_to(k[:, None], S), np.broadcast_to(kq[None, :], S)
    hA2 = Waves(hA.sb[:, None], hA.cb[:, None], hA.sf[:, None], hA.cf[:, None]).broadcast(S)
    hB2, hmB2 = hB.broadcast(S), hmB.broadcast(S)
    gp, gm = green_waves(track, v, (A + B) * v), green_waves(track, v, (A - B) * v)
    hAB, zAB = step(track, v, (A + B) * v, hA2, B, gp)
    hAmB, zAmB = step(track, v, (A - B) * v, hA2, -B, gm)
    hBA, zBA = step(track, v, (A + B) * v, hB2, A, gp)
    hmBA, zmBA = step(track, v, (A - B) * v, hmB2, A, gm)
    U2p, Z2p = (hAB.at0() + hBA.at0()) / 2, (zAB + zBA) / 2     # H2(k, k')
    U2n, Z2n = (hAmB.at0() + hmBA.at0()) / 2, (zAmB + zmBA) / 2  # H2(k, -k')
    # third order H3(k, k', -k'): six orderings, all ending at the frequency k v;
    # (k', -k') and (-k', k') depend on k' only
    hBmB, _ = step(track, v, 0.0 * kq, hB, -kq, g0)
    hmBB, _ = step(track, v, 0.0 * kq, hmB, kq, g0)
    lasts = [(hAB, -B), (hAmB, B), (hBA, -B), (hmBA, B), (hBmB.broadcast(S), A),
             (hmBB.broadcast(S), A)]
    g3 = (gA[0][:, None], gA[1][:, None])
    t3 = [step(track, v, A * v, h, kap, g3) for h, kap in lasts]
    U3 = sum(h.at0() for h, _ in t3) / 6
    Z3 = sum(z for _, z in t3) / 6
    W = w[:, None] * wq[None, :]
    out = {}
    for name, h1, h2m, h2p, h3d, g2p, g2n, g3 in (
            ("z", z1, z2m, z2p, z3d, Z2p, Z2n, Z3), ("u", u1, u2m, u2p, u3d, U2p, U2n, U3)):
        out["I1_" + name] = 2 * float(np.sum(w * np.abs(h1) ** 2))
        out["I2_" + name] = 2 * float(np.sum(W * (np.abs(g2p) ** 2 + np.abs(g2n) ** 2)))
        out["I3_" + name] = 4 * float(np.sum(W * (h1[:, None] * g3.conj()).real))
        out["Pm_" + name] = 2 * float(np.sum(w * np.abs(h2m) ** 2))
        out["Ph_" + name] = float(np.sum(w * np.abs(h2p) ** 2))
        out["Pc_" + name] = 6 * float(np.sum(w * (h1 * h3d.conj()).real))
        out["P_" + name] = out["Pm_" + name] + out["Ph_" + name] + out["Pc_" + name]
    mean_u2 = 2 * float(np.sum(w * u2m.real))
    return SecondOrder(v=float(v), xc=float(xc), mean_u2=mean_u2,
                       ubar0=float(u_bar(track, v, 0.0)), n=((p1, m1), (p2, m2)), **out)


def c2(track: Track, v: float, xc: float, n=DEFAULT_N):
    r"""Return :math:`c_2` of :math:`\sigma/\sigma_1 - 1 = c_2V^2 + O(V^4)` for the vehicle and the beam.

    About the ensemble mean, the beam at :math:`\tilde x = 0` (see :func:`coefficients`).

    Parameters
    ----------
    track : Track
        The model.
    v : float
        Vehicle speed [m/s], 0 < v < ``track.vcr``.
    xc : float
        Correlation length [m], > 0.
    n : tuple, optional
        The quadrature rules of :func:`coefficients`.

    Returns
    -------
    c2_z : float or None
        The vehicle's coefficient [-] (None for the moving force).
    c2_u : float
        The beam's coefficient [-].

    Raises
    ------
    ParameterError
        As :func:`coefficients`.
    """
    r = coefficients(track, v, xc, n)
    return r.c2_z, r.c2_u
