r"""Hermite cubic beam elements in the moving frame, Eqs. (37)-(41).

Element of length :math:`L_e`, local coordinate :math:`\tilde x_e \in [0, L_e]`,
:math:`\xi = \tilde x_e / L_e`, degrees of freedom :math:`(u_1, \theta_1, u_2, \theta_2)`
(:math:`\theta = \partial u / \partial \tilde x`).  Shape functions (Eqs. 37-38)

.. math::

   N_1 = 1 - 3\xi^2 + 2\xi^3,\quad N_2 = \tilde x_e (1 - \xi)^2,\quad
   N_3 = \xi^2 (3 - 2\xi),\quad N_4 = \tilde x_e\, \xi (\xi - 1).

Galerkin with :math:`\tilde N = N` gives the element matrices of Eqs. (40)-(41),
exactly as printed (only the bending term integrated by parts; the convective terms
:math:`-2mvN'`, :math:`-\gamma v N'`, :math:`(mv^2 - G) N''`, :math:`-DN''` and
:math:`vDN'''` act on the physical field, so C and K are non-symmetric):

.. math::

   M_e = \int N^T m N,\qquad C_e = \int N^T(\gamma N - 2mvN' - DN''),

   \bar K_e = \int \bigl[N''^T EI N'' + N^T(\bar k N - \gamma v N' + (mv^2 - G)N''
   + vDN''')\bigr].

The term :math:`vDN'''` is not conforming: a Hermite cubic field has a continuous
slope but a curvature :math:`u''` that jumps at the nodes, so :math:`u'''` carries
Dirac deltas there that the element-by-element integral of Eq. (41) misses.  The missing
node terms make the FE solution converge only as :math:`L_e^2` (``form="paper"``).
``form="consistent"`` integrates this one term by parts,

.. math::

   \int N^T vD\,u'''\,d\tilde x = -\int N'^T vD\,u''\,d\tilde x
   + \bigl[N^T vD\,u''\bigr]_{\tilde x_b^-}^{\tilde x_b^+},

whose element integrand needs only :math:`u''` (square-integrable) and whose end term
joins the transparent boundary (:func:`trackvib.fem.boundary.dynamic_stiffness`); the
FE solution then converges as :math:`L_e^4` (``tests/test_fem_elements.py``).

All integrands are polynomials of degree <= 6, so 4-point Gauss-Legendre quadrature
(exact to degree 7) integrates them exactly.  The stiffness variation (Eq. 41)
:math:`\hat K_e = \int N^T \hat k N` is integrated either for the complex exponential
:math:`e^{-i\kappa\tilde x}` (the analytic cosine: 16-point Gauss-Legendre, exact to
round-off for :math:`\kappa L_e \le \pi`, see :func:`exponential_gram`) or for a field
interpolated linearly between the nodes or between sub-points of the element
(:func:`linear_gram`, exact, 4 points per sub-interval).
"""
from __future__ import annotations

import numpy as np

from ..params import Track
from ..choices import FORMS
from ..quadrature import gauss_legendre
from ..errors import ParameterError

__all__ = ["shape_functions", "element_matrices", "exponential_gram",
           "linear_gram", "mass_gram", "check_form"]



def check_form(form):
    """Return ``form`` if it is one of :data:`trackvib.choices.FORMS`.

    Parameters
    ----------
    form : str
        The weak form of the convective term to check.

    Returns
    -------
    str
        ``form``, unchanged.

    Raises
    ------
    ParameterError
        If ``form`` is not one of :data:`trackvib.choices.FORMS`.
    """
    if form not in FORMS:
        raise ParameterError(f"form must be one of {FORMS}, got {form!r}")
    return form


def shape_functions(x, L: float, deriv: int = 0) -> np.ndarray:
    """The ``deriv``-th x-derivative of the Hermite cubics (N1, N2, N3, N4) (Eq. 37).

    Parameters
    ----------
    x : float or array_like
        Local points in the element, 0..L [m].
    L : float
        Element length [m].
    deriv : {0, 1, 2, 3}, optional
        Order of the derivative.

    Returns
    -------
    ndarray, shape x.shape + (4,)
        The shape functions or their derivatives [m^(1-deriv) for N2, N4, m^-deriv for
        N1, N3].

    Raises
    ------
    ParameterError
        If ``deriv`` is not 0..3.
    """
    xi = np.asarray(x, dtype=float) / L
    if deriv == 0:
        N = [1 - 3 * xi**2 + 2 * xi**3, L * (xi - 2 * xi**2 + xi**3),
             3 * xi**2 - 2 * xi**3, L * (xi**3 - xi**2)]
    elif deriv == 1:
        N = [(-6 * xi + 6 * xi**2) / L, 1 - 4 * xi + 3 * xi**2,
             (6 * xi - 6 * xi**2) / L, 3 * xi**2 - 2 * xi]
    elif deriv == 2:
        N = [(-6 + 12 * xi) / L**2, (-4 + 6 * xi) / L,
             (6 - 12 * xi) / L**2, (6 * xi - 2) / L]
    elif deriv == 3:
        one = np.ones_like(xi)
        N = [12 / L**3 * one, 6 / L**2 * one, -12 / L**3 * one, 6 / L**2 * one]
    else:
        raise ParameterError(f"deriv (the derivative order) must be 0, 1, 2 or 3, got {deriv!r}")
    return np.stack(N, axis=-1)


def _check_L(L):
    if not (np.isfinite(L) and L > 0):
        raise ParameterError(f"element length L_e must be > 0, got {L!r}")
    return float(L)


def element_matrices(track: Track, v: float, L: float, form: str = "paper"):
    """The 4x4 element matrices of Eqs. (40)-(41) of the paper for speed ``v``.

    ``K_e`` is the mean stiffness :math:`\\bar K_e` (with :math:`\\bar k`); rows are the
    virtual (weight) DOFs, columns the physical DOFs.

    Parameters
    ----------
    track : Track
        The track.
    v : float
        Vehicle speed [m/s].
    L : float
        Element length [m], > 0.
    form : {"paper", "consistent"}, optional
        The convective term as printed (``"paper"``) or integrated by parts
        (``"consistent"``); see the module docstring.

    Returns
    -------
    tuple of ndarray
        ``(M_e, C_e, K_e)``: mass, damping and stiffness element matrices.

    Raises
    ------
    ParameterError
        If ``L`` is not a finite positive number or ``form`` is unknown.
    """
    L = _check_L(L)
    x, w = gauss_legendre(4, 0.0, L)
    N0, N1, N2, N3 = (shape_functions(x, L, d) for d in range(4))
    m, EI, kbar, G = track.m, track.EI, track.kbar, track.G
    gam, D = track.gamma, track.D

    def integ(A, B):                 # int A^T B  (A rows: weight, B cols: physical)
        return np.einsum("q,qi,qj->ij", w, A, B)

    Me = m * integ(N0, N0)
    Ce = gam * integ(N0, N0) - 2 * m * v * integ(N0, N1) - D * integ(N0, N2)
    Ke = (EI * integ(N2, N2) + kbar * integ(N0, N0) - gam * v * integ(N0, N1)
          + (m * v**2 - G) * integ(N0, N2))
    if check_form(form) == "paper":
        Ke = Ke + v * D * integ(N0, N3)
    else:
        Ke = Ke - v * D * integ(N1, N2)
    return Me, Ce, Ke


def mass_gram(L: float) -> np.ndarray:
    """The consistent 'mass' Gram matrix :math:`\\int_0^{L} N^T N\\,d\\tilde x_e`.

    Parameters
    ----------
    L : float
        Element length [m], > 0.

    Returns
    -------
    ndarray, shape (4, 4)
        The Gram matrix.

    Raises
    ------
    ParameterError
        If ``L`` is not a finite positive number.
    """
    L = _check_L(L)
    x, w = gauss_legendre(4, 0.0, L)
    N0 = shape_functions(x, L)
    return np.einsum("q,qi,qj->ij", w, N0, N0)


def exponential_gram(L: float, kappa: float, npoints: int = 16) -> np.ndarray:
    """The Gram matrix :math:`\\int_0^{L} N^T N e^{-i\\kappa \\tilde x_e}\\,d\\tilde x_e`.

    The element at global position :math:`x_e` (its left node) contributes
    :math:`e^{-i\\kappa x_e}` times this.  16 Gauss points integrate the smooth
    integrand to round-off for :math:`\\kappa L \\le \\pi` (checked in the tests against
    the closed form from sympy).

    Parameters
    ----------
    L : float
        Element length [m], > 0.
    kappa : float
        Wavenumber [rad/m].
    npoints : int, optional
        Number of Gauss points.

    Returns
    -------
    complex ndarray, shape (4, 4)
        The Gram matrix.

    Raises
    ------
    ParameterError
        If ``L`` is not a finite positive number.
    """
    L = _check_L(L)
    x, w = gauss_legendre(npoints, 0.0, L)
    N0 = shape_functions(x, L)
    return np.einsum("q,qi,qj->ij", w * np.exp(-1j * kappa * x), N0, N0)


def linear_gram(L: float, n_sub: int = 1) -> np.ndarray:
    r"""Gram matrices for a field interpolated linearly on ``n_sub`` sub-intervals.

    The sub-intervals are equal; ``n_sub = 1``: linearly between the element nodes.  The
    element matrix of a field with sub-point values :math:`k_s` is :math:`\sum_s k_s G_s`
    (exact: integrand degree 7, 4 Gauss points per sub-interval).

    Parameters
    ----------
    L : float
        Element length [m], > 0.
    n_sub : int, optional
        Number of sub-intervals, >= 1.

    Returns
    -------
    ndarray, shape (n_sub + 1, 4, 4)
        ``G[s]`` = :math:`\int N^T \phi_s N` with :math:`\phi_s` the hat function of
        sub-point :math:`s L/n_{sub}`.

    Raises
    ------
    ParameterError
        If ``L`` is not a finite positive number or ``n_sub`` not an integer >= 1.
    """
    L = _check_L(L)
    if isinstance(n_sub, bool) or int(n_sub) != n_sub or n_sub < 1:
        raise ParameterError(f"n_sub (sub-intervals per element) must be an integer >= 1, got {n_sub!r}")
    n_sub = int(n_sub)
    h = L / n_sub
    G = np.zeros((n_sub + 1, 4, 4))
    xq, wq = gauss_legendre(4, 0.0, h)
    t = xq / h
    for s in range(n_sub):
        N = shape_functions(s * h + xq, L)
        G[s] += np.einsum("q,qi,qj->ij", wq * (1 - t), N, N)
        G[s + 1] += np.einsum("q,qi,qj->ij", wq * t, N, N)
    return G
