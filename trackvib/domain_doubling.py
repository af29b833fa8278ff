"""The domain-doubling check of the P-SAM solvers: does the truncated domain change the rms?

:func:`domain_doubling` solves one harmonic of the P-SAM (:func:`trackvib.psam.single_harmonic`)
on the solver's domain (:func:`trackvib.fem.discretisation.solver_domain`) and on the domain
twice as long on both sides with the same element length, and returns the relative changes of
the stationary rms values.  The book's criterion for a long enough domain is a change of at
most 0.1 %.  Cached (:func:`trackvib.memo.cached`): the finite-element chapter and the tests
ask for the same cases.
"""
from __future__ import annotations

from .fem.discretisation import solver_domain
from .memo import cached
from .params import Track
from .psam import single_harmonic

__all__ = ["domain_doubling"]


@cached
def domain_doubling(track: Track, v: float, kappa: float, A: float,
                    method: str = "periodic") -> dict:
    r"""Return the change of the stationary rms when the domain is doubled.

    Parameters
    ----------
    track : Track
        The track and vehicle.
    v : float
        Vehicle speed [m/s].
    kappa : float
        Stiffness wavenumber [rad/m].
    A : float
        Relative amplitude of the harmonic, :math:`k = \bar k(1 + A\cos\kappa x)`.
    method : {"periodic", "newmark"}, optional
        The solver (each with its own default domain).

    Returns
    -------
    dict
        ``domain`` (behind, front) [m], ``rms_z_change`` and ``rms_u_change``: the rms on
        the doubled domain over the rms on the solver's domain, minus 1 [-].

    Raises
    ------
    ParameterError
        For an input outside its limit (:func:`trackvib.psam.single_harmonic`).
    """
    xb, xf = solver_domain(track, v, method)
    r1 = single_harmonic(track, v, kappa, A, method=method, domain=(xb, xf))
    r2 = single_harmonic(track, v, kappa, A, method=method, domain=(2 * xb, 2 * xf),
                         Le=r1["Le"])
    return {"domain": (xb, xf),
            "rms_z_change": float(r2["rms_z"] / r1["rms_z"] - 1),
            "rms_u_change": float(r2["rms_u"] / r1["rms_u"] - 1)}
