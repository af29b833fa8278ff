r"""Point-load solutions of the moving-frame beam equation (Eqs. 9, 11, 21-22).

A unit point load :math:`e^{-i\omega t}\,\delta(\tilde x)` on the beam of Eq. (18)
gives, on each side of the load, a sum of the two waves that decay on that side:

.. math::

   \tilde U(\tilde x,\omega) = \sum_{n=1}^{2} U_n e^{\lambda_n \tilde x}\ (\tilde x<0),
   \qquad
   \tilde U(\tilde x,\omega) = \sum_{n=3}^{4} U_n e^{\lambda_n \tilde x}\ (\tilde x>0),

with exponents :math:`\lambda_n = iK_n` (:math:`\lambda_n = \bar K_n` of Eq. 9 at
:math:`\omega = 0`).  Continuity of displacement, rotation and moment and the unit
jump of the shear force, :math:`EI\,[\tilde U''']_{0^-}^{0^+} = 1`, give the 4x4
system of Eq. (11), which :func:`point_load_amplitudes` solves, batched.
"""
from __future__ import annotations

import numpy as np

from .dispersion import roots
from .params import Track

__all__ = ["point_load_amplitudes", "evaluate_waves", "green_function", "green_exponents"]


def point_load_amplitudes(lam, EI: float) -> np.ndarray:
    """Solve Eq. (11) for the amplitudes of a unit point load.

    Parameters
    ----------
    lam : array_like, complex, shape (..., 4)
        Exponents :math:`\\lambda_n` of :math:`e^{\\lambda_n \\tilde x}`; entries 0, 1 decay
        behind the load (Re > 0), entries 2, 3 in front (Re < 0).
    EI : float
        Bending stiffness.

    Returns
    -------
    ndarray, complex, shape (..., 4): the amplitudes :math:`U_n`.
    """
    lam = np.asarray(lam, dtype=complex)
    sign = np.array([-1.0, -1.0, 1.0, 1.0])
    A = sign * lam[..., None, :] ** np.arange(4)[:, None]       # rows: powers 0..3
    rhs = np.zeros(lam.shape[:-1] + (4, 1), dtype=complex)
    rhs[..., 3, 0] = 1.0 / EI
    return np.linalg.solve(A, rhs)[..., 0]


def evaluate_waves(lam, U, x, deriv: int = 0) -> np.ndarray:
    """The ``deriv``-th x-derivative of :math:`\\sum U_n e^{\\lambda_n \\tilde x}` on the
    side of each point: waves 0, 1 for x < 0, waves 2, 3 for x >= 0 (equal at x = 0 by
    continuity for deriv < 3).

    ``lam`` and ``U`` have shape S + (4,), ``x`` any shape X; the result has shape S + X.
    Only decaying exponentials are evaluated, so no overflow occurs for large ``|x|``.
    """
    lam = np.asarray(lam, dtype=complex)
    U = np.asarray(U, dtype=complex)
    x = np.asarray(x, dtype=float)
    S, X = lam.shape[:-1], x.shape
    lam_ = lam.reshape(S + (1,) * x.ndim + (4,))
    U_ = U.reshape(S + (1,) * x.ndim + (4,)) * lam_ ** deriv
    xb = np.minimum(x, 0.0)[..., None]
    xf = np.maximum(x, 0.0)[..., None]
    behind = (U_[..., :2] * np.exp(lam_[..., :2] * xb)).sum(-1)
    front = (U_[..., 2:] * np.exp(lam_[..., 2:] * xf)).sum(-1)
    return np.where(x < 0, behind, front).reshape(S + X)


def green_exponents(track: Track, v, omega=0.0) -> np.ndarray:
    """Exponents :math:`\\lambda_n = iK_n` of the moving-frame operator, ordered as
    :func:`point_load_amplitudes` expects (behind first)."""
    return 1j * roots(track, v, omega)


def green_function(track: Track, v, omega, x) -> np.ndarray:
    """Displacement amplitude at ``x`` for the unit load :math:`e^{-i\\omega t}\\delta(\\tilde x)`
    (Eqs. 21-22; at :math:`\\omega = 0` the amplitudes solve Eq. 11).

    Shape ``broadcast(v, omega).shape + x.shape``; complex.
    """
    lam = green_exponents(track, v, omega)
    return evaluate_waves(lam, point_load_amplitudes(lam, track.EI), x)
